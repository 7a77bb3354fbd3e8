#include "world_loader.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "entity_tables.h"
#include "toml_values.h"

namespace sixmat {

namespace fs = std::filesystem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxNameLength = 128;  // entity, terrain and plugin names
const char* const kMethods[] = {"paper", "substep", "verlet", "rk4", "implicit", "auto"};
const char* const kMethodList = "paper, substep, verlet, rk4, implicit, auto";

std::string num_text(double x) {
  std::ostringstream os;
  os.precision(15);
  os << x;
  return os.str();
}

bool is_entity_name(const std::string& s) {
  if (s.empty() || s.size() > kMaxNameLength) return false;
  for (char ch : s) {
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) return false;
  }
  return true;
}

// method, substeps, step and tolerance (docs/world_format.md [simulation];
// docs/methods.md). h = T / substeps; `step` is the same thing written as h.
void read_method(TomlReader& in, const toml::table& t, SimulationDef& sim) {
  const toml::node* method_node = t.get("method");
  if (method_node) {
    if (auto s = in.string(*method_node, "method")) {
      bool known = false;
      for (const char* m : kMethods) known = known || *s == m;
      if (!known) {
        in.errors().add(in.place(*method_node), "unknown method \"" + shown(*s) + "\" (known: " + kMethodList + ")");
      }
      sim.method = *s;
    }
  }
  const bool substepping = sim.method != "paper" && sim.method != "auto";
  const toml::node* k_node = t.get("substeps");
  if (k_node) {
    if (auto x = in.integer(*k_node, "substeps", 1, 1'000'000)) {
      sim.substeps = static_cast<int>(*x);
      if (!substepping && *x != 1) {
        in.errors().add(in.place(*k_node), "'substeps' = " + std::to_string(*x) + " needs method = \"substep\", "
                        "\"verlet\", \"rk4\" or \"implicit\" (method \"" + sim.method + "\" takes one step per time_step)");
      }
    }
  }
  if (auto n = t.get("step")) {
    if (auto h = in.positive(*n, "step", kInf)) {
      const double ratio = sim.time_step / *h, k = std::round(ratio);
      if (!substepping) {
        in.errors().add(in.place(*n), "'step' needs method = \"substep\", \"verlet\", \"rk4\" or \"implicit\" "
                        "(method \"" + sim.method + "\" steps by time_step itself)");
      } else if (ratio < 1.0 - 1e-9) {
        in.errors().add(in.place(*n), "'step' = " + num_text(*h) + " is longer than time_step = " +
                        num_text(sim.time_step) + ": runs take steps h <= T (h > T: sixmat bench stability)");
      } else if (std::abs(ratio - k) > 1e-9 * k || k > 1e6) {
        in.errors().add(in.place(*n), "'step' = " + num_text(*h) + " does not divide time_step = " +
                        num_text(sim.time_step) + " into whole substeps (time_step / step = " +
                        num_text(ratio) + ")");
      } else if (k_node && sim.substeps != static_cast<int>(k)) {
        in.errors().add(in.place(*n), "'step' = " + num_text(*h) + " means " +
                        std::to_string(static_cast<long long>(k)) + " substeps but 'substeps' = " +
                        std::to_string(sim.substeps) + ": give one of them");
      } else {
        sim.substeps = static_cast<int>(k);
      }
    }
  }
  const toml::node* tol_node = t.get("tolerance");
  if (tol_node) {
    if (auto x = in.positive(*tol_node, "tolerance", 1e6)) sim.tolerance = *x;
    if (sim.method != "auto") {
      in.errors().add(in.place(*tol_node), "'tolerance' is read by method = \"auto\" only (method is \"" +
                      sim.method + "\")");
    }
  } else if (sim.method == "auto" && method_node) {
    in.errors().add(in.place(*method_node), "method = \"auto\" needs a 'tolerance' (the largest particle "
                    "deviation allowed against a converged reference, in length units)");
  }
}

void read_simulation(TomlReader& in, const toml::table& t, SimulationDef& sim) {
  in.reject_unknown(t, {"time_step", "steps", "method", "substeps", "step", "tolerance", "runaway_stretch",
                        "threads", "skin", "collide_entities"},
                    "[simulation]");
  if (auto n = t.get("time_step")) {
    if (auto x = in.positive(*n, "time_step", kInf)) sim.time_step = *x;
  }
  if (auto n = t.get("steps")) {
    if (auto x = in.integer(*n, "steps", 0, kMaxSteps)) sim.steps = *x;
  }
  read_method(in, t, sim);
  if (auto n = t.get("runaway_stretch")) {
    if (auto x = in.number(*n, "runaway_stretch", 1.0, 1e12)) sim.runaway_stretch = *x;
  }
  if (auto n = t.get("threads")) {
    if (auto x = in.integer(*n, "threads", 0, 1024)) sim.threads = static_cast<int>(*x);
  }
  if (auto n = t.get("skin")) {
    if (auto x = in.positive(*n, "skin", 100.0)) sim.skin = *x;
  }
  if (auto n = t.get("collide_entities")) {
    if (auto b = in.boolean(*n, "collide_entities")) sim.collide_entities = *b;
  }
}

void read_output(TomlReader& in, const toml::table& t, OutputDef& out) {
  in.reject_unknown(t, {"trajectory", "every", "terrain_every_frame", "image", "view", "image_size",
                        "animation", "metrics", "plots"},
                    "[output]");
  for (auto [key, target] : {std::pair{"image", &out.image}, {"animation", &out.animation},
                             {"metrics", &out.metrics}, {"plots", &out.plots}}) {
    if (auto n = t.get(key)) {
      if (auto s = in.string(*n, key)) *target = *s;
    }
  }
  if (auto n = t.get("view")) {
    if (auto s = in.string(*n, "view")) {
      if (*s != "top" && *s != "side" && *s != "three_quarter") {
        in.errors().add(in.place(*n), "unknown view \"" + shown(*s) + "\" (known: top, side, three_quarter)");
      }
      out.view = *s;
    }
  }
  if (auto n = t.get("image_size")) {
    if (auto xs = in.numbers(*n, "image_size", 2, 16, 8192)) out.image_size = *xs;
  }
  if (!out.plots.empty() && out.metrics.empty() && t.get("plots")) {
    in.errors().add(in.place(*t.get("plots")), "'plots' are drawn from the metrics: set 'metrics' too");
  }
  if (auto n = t.get("trajectory")) {
    if (auto s = in.string(*n, "trajectory")) out.trajectory = *s;
  }
  if (auto n = t.get("every")) {
    if (auto x = in.integer(*n, "every", 1, kMaxSteps)) out.every = *x;
  }
  if (auto n = t.get("terrain_every_frame")) {
    if (auto b = in.boolean(*n, "terrain_every_frame")) out.terrain_every_frame = *b;
  }
}

// Keys of [[entity]] / [[terrain]] that the world file itself defines; all
// others belong to the plugin.
const std::set<std::string> kEntityKeys = {"name", "plugin", "position", "yaw", "replicate"};
const std::set<std::string> kTerrainKeys = {"name", "plugin"};

// Reads the plugin's own keys of one component table against its declaration.
void read_params(TomlReader& in, const toml::table& t, const std::set<std::string>& own_keys,
                 ComponentDef& c) {
  const PluginDescriptor& d = c.plugin->descriptor();
  c.params = default_params(d.params, d.param_count);
  for (auto&& [key, node] : t) {
    const std::string k(key.str());
    if (own_keys.count(k)) continue;
    const ParamSpec* spec = c.plugin->find_param(k);
    if (!spec) {
      std::string list;
      for (const std::string& o : own_keys) list += (list.empty() ? "" : ", ") + o;
      for (std::uint32_t i = 0; i < d.param_count; ++i) list += std::string(", ") + d.params[i].key;
      in.errors().add(in.place(key), "unknown key '" + shown(k) + "' for plugin '" + c.plugin->name() +
                                         "' (known keys: " + list + ")");
      continue;
    }
    if (auto v = in.param(node, k, *spec)) c.params.set(k, std::move(*v));
  }
}

// Loads the plugin named by t["plugin"], reporting at its place.
const LoadedPlugin* read_plugin(TomlReader& in, const toml::table& t, const SourcePlace& table_at,
                                PluginKind kind, PluginRegistry& registry) {
  const toml::node* n = t.get("plugin");
  if (!n) {
    in.errors().add(table_at, "missing key 'plugin'");
    return nullptr;
  }
  auto name = in.string(*n, "plugin");
  if (!name) return nullptr;
  if (name->size() > kMaxNameLength) {  // never a file name, and too long to echo
    in.errors().add(in.place(*n), "plugin name \"" + shown(*name) + "\" is longer than " +
                                      std::to_string(kMaxNameLength) + " characters");
    return nullptr;
  }
  try {
    const LoadedPlugin& p = registry.load(*name);
    if (p.descriptor().kind != kind) {
      in.errors().add(in.place(*n), "plugin '" + *name + "' is " +
                                        (p.descriptor().kind == PluginKind::Entity ? "an entity" : "a terrain") +
                                        " plugin; it cannot be used here");
      return nullptr;
    }
    return &p;
  } catch (const PluginLoadError& e) {
    in.errors().add(in.place(*n), e.what());
    return nullptr;
  }
}

EntityTable read_entity(TomlReader& in, const toml::table& t, const SourcePlace& at,
                        PluginRegistry& registry) {
  EntityTable e;
  ComponentDef& c = e.c;
  c.at = at;
  if (auto n = t.get("name")) {
    if (auto s = in.string(*n, "name")) {
      if (!is_entity_name(*s)) {
        in.errors().add(in.place(*n), "entity name \"" + shown(*s) + "\" must be letters, digits, '_' or '-'");
      }
      c.name = *s;
    }
  } else {
    in.errors().add(at, "[[entity]] needs a 'name'");
  }
  if (auto n = t.get("position")) {
    if (auto xs = in.numbers(*n, "position", 3, -1e9, 1e9)) {
      c.placement.position = Eigen::Vector3d((*xs)[0], (*xs)[1], (*xs)[2]);
    }
  }
  if (auto n = t.get("yaw")) {
    if (auto x = in.number(*n, "yaw", -36000.0, 36000.0)) c.placement.yaw_degrees = *x;
  }
  c.plugin = read_plugin(in, t, at, PluginKind::Entity, registry);
  if (c.plugin) read_params(in, t, kEntityKeys, c);

  if (auto n = t.get("replicate")) read_replicate(in, *n, e);
  return e;
}

void read_terrain(TomlReader& in, const toml::table& t, const SourcePlace& at, std::size_t index,
                  PluginRegistry& registry, std::vector<ComponentDef>& out) {
  ComponentDef c;
  c.at = at;
  c.name = "terrain" + (index == 0 ? std::string() : "_" + std::to_string(index));
  if (auto n = t.get("name")) {
    if (auto s = in.string(*n, "name")) {
      if (!is_entity_name(*s)) in.errors().add(in.place(*n), "terrain name \"" + shown(*s) + "\" must be letters, digits, '_' or '-'");
      c.name = *s;
    }
  }
  c.plugin = read_plugin(in, t, at, PluginKind::Terrain, registry);
  if (c.plugin) read_params(in, t, kTerrainKeys, c);
  out.push_back(std::move(c));
}

// Each component's table, or an error when the key holds something else.
template <class F>
void for_each_table(TomlReader& in, const toml::node& node, const char* key, F&& f) {
  auto arr = node.as_array();
  if (!arr || !arr->is_array_of_tables()) {
    in.errors().add(in.place(node), std::string("'") + key + "' must be an array of tables: write [[" + key + "]]");
    return;
  }
  for (std::size_t k = 0; k < arr->size(); ++k) {
    const toml::table& t = *arr->get(k)->as_table();
    f(t, in.place(t));
  }
}

// Where a component's name came from, for a duplicate-name message.
std::string origin_of(const ComponentDef& c) {
  if (c.replica < 0) return "written at " + c.at.str();
  return "copy " + std::to_string(c.replica) + " made by replicate of the [[entity]] at " + c.at.str();
}

void check_unique_names(TomlReader& in, const std::vector<ComponentDef>& list, const char* what) {
  std::map<std::string, const ComponentDef*> seen;
  for (const ComponentDef& c : list) {
    if (c.name.empty()) continue;
    auto [it, fresh] = seen.emplace(c.name, &c);
    if (fresh) continue;
    in.errors().add(c.at, std::string("duplicate ") + what + " name '" + c.name + "' (" +
                              (c.replica >= 0 ? "this one is " + origin_of(c) + "; " : "") +
                              "the first is " + origin_of(*it->second) + ")");
  }
}

}  // namespace

WorldDefinition read_world_text(const std::string& text, const std::string& source_name,
                                PluginRegistry& registry, const LoadLimits& limits) {
  WorldDefinition def;
  def.file = source_name;
  def.text = text;
  def.limits = limits;
  check_world_text(text, source_name, limits);
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const SourcePlace at{source_name, static_cast<int>(e.source().begin.line),
                         static_cast<int>(e.source().begin.column)};
    throw InputError({at.str() + ": malformed TOML: " + std::string(e.description())});
  }
  ErrorList errors;
  TomlReader in(source_name, errors);
  in.reject_unknown(root, {"simulation", "entity", "terrain", "output"}, "the world file");
  if (auto n = root.get("simulation")) {
    if (auto t = n->as_table()) read_simulation(in, *t, def.simulation);
    else errors.add(in.place(*n), "'simulation' must be a table: write [simulation]");
  }
  if (auto n = root.get("entity")) {
    std::vector<EntityTable> tables;
    for_each_table(in, *n, "entity", [&](const toml::table& t, const SourcePlace& at) {
      tables.push_back(read_entity(in, t, at, registry));
    });
    expand_entities(in, tables, limits, def.entities);
  }
  if (auto n = root.get("terrain")) {
    std::size_t index = 0;
    for_each_table(in, *n, "terrain", [&](const toml::table& t, const SourcePlace& at) {
      read_terrain(in, t, at, index++, registry, def.terrains);
    });
  }
  if (auto n = root.get("output")) {
    if (auto t = n->as_table()) read_output(in, *t, def.output);
    else errors.add(in.place(*n), "'output' must be a table: write [output]");
  }
  check_unique_names(in, def.entities, "entity");
  check_unique_names(in, def.terrains, "terrain");
  if (def.entities.empty() && errors.empty()) {
    errors.add({source_name, 1, 1}, "the world has no [[entity]]: nothing would move");
  }
  errors.throw_if_any();
  return def;
}

WorldDefinition read_world_file(const fs::path& file, PluginRegistry& registry,
                                const LoadLimits& limits) {
  std::ifstream f(file, std::ios::binary);
  if (!f) throw InputError({file.string() + ": cannot open the world file"});
  std::ostringstream ss;
  ss << f.rdbuf();
  return read_world_text(ss.str(), file.string(), registry, limits);
}

std::unique_ptr<World> build_world(const WorldDefinition& def) {
  ErrorList errors;
  WorldBuilder builder;
  // A plugin's refusal names a key: report it where the key was written, or
  // at the component's table when the key took its default.
  auto refusal = [&](const ComponentDef& c, const PluginError& err) {
    SourcePlace at = c.at;
    if (!err.key.empty() && c.params.has(err.key) && c.params.value(err.key).place.line > 0) {
      at = c.params.value(err.key).place;
    }
    errors.add(at, "plugin '" + c.plugin->name() + "' (" + c.name + "): " +
                       (err.key.empty() ? "" : "'" + err.key + "': ") + err.message);
  };
  long long moving = 0;
  for (const ComponentDef& c : def.entities) {
    PluginError err;
    auto e = c.plugin->create_entity(c.params, err);
    if (!e) {
      refusal(c, err);
      continue;
    }
    // Refuse an oversized crowd as soon as its size is known, before the
    // copies are made: each copy of a replicate has as many particles.
    const long long n = e->particle_count();
    const long long limit = def.limits.moving_particles;
    if (moving + n * c.replicas_left > limit) {  // n < 2^31, replicas_left <= kMaxEntities
      errors.add(c.at, "the entities would have more than " + std::to_string(limit) +
                           " moving particles ('" + c.name + "' has " + std::to_string(n) +
                           (c.replicas_left > 1 ? ", times " + std::to_string(c.replicas_left) + " copies" : "") + ")");
      break;
    }
    moving += n;
    builder.add_entity(c.name, c.plugin->name(), std::move(e), c.placement);
  }
  long long statics = 0;
  for (const ComponentDef& c : def.terrains) {
    PluginError err;
    auto t = c.plugin->create_terrain(c.params, err);
    if (!t) {
      refusal(c, err);
      continue;
    }
    // Terrains place their particles only when the World is built: their
    // sum is checked here, before that allocation (written so as not to overflow).
    const long long n = t->particle_count(), limit = def.limits.static_particles;
    if (n > limit - statics) {
      errors.add(c.at, "the terrains would have more than " + std::to_string(limit) +
                           " static particles ('" + c.name + "' has " + std::to_string(n) + ")");
      break;
    }
    statics += n;
    builder.add_terrain(c.name, c.plugin->name(), std::move(t));
  }
  errors.throw_if_any();
  WorldSettings s;
  s.time_step = def.simulation.time_step;
  s.threads = def.simulation.threads;
  s.skin = def.simulation.skin;
  s.collide_entities = def.simulation.collide_entities;
  // "auto" is resolved by the application (it measures); until then the paper's step.
  s.method = parse_method(def.simulation.method).value_or(Method::Paper);
  s.substeps = def.simulation.substeps;
  s.runaway_stretch = def.simulation.runaway_stretch;
  try {
    return builder.build(s);
  } catch (const std::invalid_argument& e) {
    throw InputError({def.file + ": " + e.what()});
  }
}

}  // namespace sixmat
