#include "world_loader.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "bounded_read.h"
#include "entity_tables.h"
#include "formula_plugin.h"
#include "initial_tables.h"
#include "part_names.h"
#include "settings_tables.h"
#include "state_file.h"
#include "toml_values.h"

namespace sixmat {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxNameLength = 128;  // entity, terrain and plugin names

bool is_entity_name(const std::string& s) {
  if (s.empty() || s.size() > kMaxNameLength) return false;
  for (char ch : s) {
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) return false;
  }
  return true;
}

// Keys of [[entity]] / [[terrain]] that the world file itself defines; all
// others belong to the plugin.
const std::set<std::string> kEntityKeys = {"name",      "plugin", "position", "yaw",
                                           "replicate", "velocity", "state",   "jitter"};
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

// Loads the plugin named by t["plugin"], reporting at its place; `entity`
// names an [[entity]] (its plugin may be made in-process).
const LoadedPlugin* read_plugin(TomlReader& in, const toml::table& t, const SourcePlace& table_at,
                                PluginKind kind, PluginRegistry& registry, const std::string* entity = nullptr) {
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
  if (entity && *name == "formula") return read_formula_plugin(in, t, table_at, registry, *entity);
  try {
    const LoadedPlugin& p = entity ? registry.load_entity(*name, *entity) : registry.load(*name);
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
  read_initial(in, t, c.initial);
  c.plugin = read_plugin(in, t, at, PluginKind::Entity, registry, &c.name);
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
                                PluginRegistry& registry, const LoadLimits& limits, const Overrides& overrides) {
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
  if (!overrides.empty()) {
    apply_overrides(root, overrides);
    // A checkpoint keeps the effective world, so a resumed run has the overrides too.
    std::ostringstream effective;
    effective << "# " << source_name << " with";
    for (const auto& [k, v] : overrides) effective << " --set " << k << "=" << v;
    effective << "\n" << root << "\n";
    def.text = effective.str();
  }
  ErrorList errors;
  TomlReader in(source_name, errors);
  in.reject_unknown(root, {"simulation", "entity", "terrain", "output"}, "the world file");
  if (auto n = root.get("simulation")) {
    if (auto t = n->as_table()) read_simulation(in, *t, def.simulation, limits.substeps);
    else errors.add(in.place(*n), "'simulation' must be a table: write [simulation]");
  }
  if (auto n = root.get("entity")) {
    std::vector<EntityTable> tables;
    for_each_table(in, *n, "entity", [&](const toml::table& t, const SourcePlace& at) {
      tables.push_back(read_entity(in, t, at, registry));
    });
    expand_entities(in, tables, limits, def.entities);
  }
  for (const std::string& name : registry.unused_in_process()) {
    errors.add({source_name, 1, 1}, "an entity is given in-process for '" + name + "', but no [[entity]] named '" +
                                        name + "' has plugin = \"" + kInProcessPlugin + "\"");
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
                                const LoadLimits& limits, const Overrides& overrides) {
  // Size first, then a capped read: /dev/zero, a FIFO or a 20 GB file is
  // refused before anything is allocated (a directory is named as such).
  std::string text;
  try {
    text = read_bounded_file(file, limits.world_bytes, "the world file");
  } catch (const FileReadError& e) {
    if (e.too_large()) {
      throw InputError({file.string() + ":1:1: the world file has " + std::to_string(e.size()) +
                        " bytes; the limit is " + std::to_string(limits.world_bytes)});
    }
    // A relative path is read from the working folder, which is not always
    // the one the user thinks of (a script, an IDE, a sweep's runner).
    std::string where;
    if (file.is_relative()) {
      std::error_code ec;
      const fs::path cwd = fs::current_path(ec);
      if (!ec) where = ": the path is relative to the folder " + cwd.string();
    }
    throw InputError({e.what() + where});
  }
  return read_world_text(text, file.string(), registry, limits, overrides);
}

namespace {

// The state files the entities start from, each read once for every entity
// that names it (the copies of a replicate name one file).
class StateFiles {
 public:
  explicit StateFiles(const WorldDefinition& def) {
    for (const ComponentDef& c : def.entities) {
      if (!c.initial.state_file.empty()) wanted_[c.initial.state_file].insert(c.name);
    }
  }
  const StateFile& get(const ComponentDef& c) {
    auto it = read_.find(c.initial.state_file);
    if (it == read_.end()) {
      it = read_.emplace(c.initial.state_file, read_state_rows(c.initial.state_file, wanted_[c.initial.state_file],
                                                               place_text(c.initial.state_at)))
               .first;
      // The file's own problems are said once, by the first entity that reads it.
      file_errors_ = it->second.errors;
    } else {
      file_errors_.clear();
    }
    return it->second;
  }
  const std::vector<std::string>& new_file_errors() const { return file_errors_; }

 private:
  std::map<std::string, std::set<std::string>> wanted_;
  std::map<std::string, StateFile> read_;
  std::vector<std::string> file_errors_;
};

// The entity's start beyond its plugin (initial_motion.h); its state file
// is read now that the entity's particle count is known.
InitialMotion initial_motion(const ComponentDef& c, int particles, StateFiles& files, ErrorList& errors) {
  InitialMotion m;
  m.velocity = c.initial.velocity;
  m.jitter = {c.initial.jitter_position, c.initial.jitter_velocity, c.initial.jitter_seed};
  if (!c.initial.state_file.empty()) {
    const StateFile& f = files.get(c);
    if (!f.errors.empty()) {
      for (const std::string& line : files.new_file_errors()) errors.add_plain(line);
      return m;
    }
    try {
      m.state = std::make_shared<StartState>(state_of(f, c.name, particles));
    } catch (const InputError& e) {
      for (const std::string& line : e.messages()) errors.add_plain(line);
    }
  }
  return m;
}

}  // namespace

std::unique_ptr<World> build_world(const WorldDefinition& def, TerrainCache* terrains) {
  ErrorList errors;
  WorldBuilder builder;
  // A plugin's refusal names a key: report it where the key was written, or
  // at the component's table when the key took its default.
  auto refusal = [](ErrorList& out, const ComponentDef& c, const PluginError& err) {
    SourcePlace at = c.at;
    if (!err.key.empty() && c.params.has(err.key) && c.params.value(err.key).place.line > 0) {
      at = c.params.value(err.key).place;
    }
    out.add(at, "plugin '" + c.plugin->name() + "' (" + c.name + "): " +
                    (err.key.empty() ? "" : "'" + err.key + "': ") + err.message);
  };
  long long moving = 0;
  StateFiles state_files(def);
  for (const ComponentDef& c : def.entities) {
    PluginError err;
    auto e = c.plugin->create_entity(c.params, err);
    if (!e) {
      refusal(errors, c, err);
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
    InitialMotion motion = initial_motion(c, static_cast<int>(n), state_files, errors);
    builder.add_entity(c.name, c.plugin->name(), std::move(e), c.placement, std::move(motion));
  }
  // Terrains: made here, or once per set in `terrains` and shared.
  std::vector<TerrainSlot> made;
  auto make_terrains = [&](ErrorList& out) {
    long long statics = 0;
    for (const ComponentDef& c : def.terrains) {
      PluginError err;
      auto t = c.plugin->create_terrain(c.params, err);
      if (!t) {
        refusal(out, c, err);
        continue;
      }
      // Terrains place their particles only when the World is built: their
      // sum is checked here, before that allocation (written so as not to overflow).
      const long long n = t->particle_count(), limit = def.limits.static_particles;
      if (n > limit - statics) {
        out.add(c.at, "the terrains would have more than " + std::to_string(limit) +
                          " static particles ('" + c.name + "' has " + std::to_string(n) + ")");
        break;
      }
      statics += n;
      TerrainSlot slot;
      slot.name = c.name;
      slot.plugin = c.plugin->name();
      slot.terrain = std::move(t);
      made.push_back(std::move(slot));
    }
  };
  if (terrains && errors.empty()) {
    const std::string key = TerrainCache::key(def, static_cast<int>(moving));
    try {
      builder.use_static_terrain(terrains->get(key, [&] {
        ErrorList own;
        make_terrains(own);
        own.throw_if_any();
        try {
          return build_static_terrain(std::move(made), static_cast<int>(moving));
        } catch (const std::invalid_argument& e) {
          throw InputError({def.file + ": " + e.what()});
        }
      }));
    } catch (const InputError& e) {
      for (const std::string& line : e.messages()) errors.add_plain(line);
    }
  } else {
    make_terrains(errors);
    for (TerrainSlot& t : made) builder.add_terrain(t.name, t.plugin, std::move(t.terrain));
  }
  errors.throw_if_any();
  // "auto" is resolved by the application (it measures); until then the paper's step.
  const WorldSettings& s = def.simulation;
  std::unique_ptr<World> world;
  try {
    world = builder.build(s);
  } catch (const std::invalid_argument& e) {
    throw InputError({def.file + ": " + e.what()});
  }
  try {
    check_part_names(*world);  // before any of them reaches a file
  } catch (const std::invalid_argument& e) {
    throw InputError({def.file + ": " + e.what()});
  }
  return world;
}

}  // namespace sixmat
