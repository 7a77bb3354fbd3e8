// Entities made in-process (sixmat/entity_factory.h): a descriptor made from
// the factory's keys, so the loader reads and checks their values as it does
// a plugin library's, and the registry's lookup by [[entity]] name.
#include <set>

#include "plugin_library.h"
#include "toml_values.h"

namespace sixmat {

namespace {

// The descriptor and the C tables it points into, owned by the LoadedPlugin.
struct InProcessTables {
  PluginDescriptor descriptor{};
  std::vector<EntityKey> keys;  // the strings and lists the specs point into
  std::vector<ParamSpec> specs;
  std::string version;
};

void check_keys(const std::string& entity, const std::vector<EntityKey>& keys) {
  std::set<std::string> seen;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const EntityKey& key = keys[k];
    const std::string where = "entity '" + entity + "' (plugin " + kInProcessPlugin + "): key " + std::to_string(k);
    if (!is_plugin_name(key.key)) {
      throw PluginLoadError(where + " '" + key.key + "' is malformed (keys are [a-z0-9_]+)");
    }
    if (!seen.insert(key.key).second) throw PluginLoadError(where + " '" + key.key + "' is declared twice");
    for (const char* reserved : {"name", "plugin", "position", "yaw", "replicate"}) {
      if (key.key == reserved) {
        throw PluginLoadError(where + " '" + key.key + "' is a key the world file itself defines");
      }
    }
    if (!(key.min <= key.max)) throw PluginLoadError(where + " '" + key.key + "' has min above max");
    const std::string range = "[" + shortest_text(key.min) + ", " + shortest_text(key.max) + "]";
    if ((key.type == ParamType::Number || key.type == ParamType::Integer) &&
        !(key.default_number >= key.min && key.default_number <= key.max)) {
      throw PluginLoadError(where + " '" + key.key + "' has the default " + shortest_text(key.default_number) +
                            ", outside its range " + range);
    }
    for (std::size_t j = 0; key.type == ParamType::List && j < key.default_list.size(); ++j) {
      if (!(key.default_list[j] >= key.min && key.default_list[j] <= key.max)) {
        throw PluginLoadError(where + " '" + key.key + "' has the default element " + std::to_string(j) + " = " +
                              shortest_text(key.default_list[j]) + ", outside its range " + range);
      }
    }
  }
}

}  // namespace

std::unique_ptr<LoadedPlugin> LoadedPlugin::in_process(const std::string& entity, const EntityFactory& factory,
                                                       const char* plugin) {
  if (!factory.create) {
    throw PluginLoadError("entity '" + entity + "' (plugin " + kInProcessPlugin + "): no create function");
  }
  check_keys(entity, factory.keys);
  auto tables = std::make_shared<InProcessTables>();
  tables->keys = factory.keys;
  tables->version = factory.version;
  for (const EntityKey& k : tables->keys) {
    tables->specs.push_back({k.key.c_str(), k.type, k.default_number, k.default_string.c_str(), k.min, k.max,
                             k.choices.c_str(), k.default_list.data(),
                             static_cast<std::uint32_t>(k.default_list.size()), k.unit.c_str(), k.help.c_str()});
  }
  PluginDescriptor& d = tables->descriptor;
  d.api_version = kPluginApiVersion;
  d.descriptor_size = sizeof(PluginDescriptor);
  d.name = plugin;
  d.version = tables->version.c_str();
  d.kind = PluginKind::Entity;
  d.params = tables->specs.data();
  d.param_count = static_cast<std::uint32_t>(tables->specs.size());
  std::unique_ptr<LoadedPlugin> p(new LoadedPlugin());
  p->descriptor_ = &tables->descriptor;
  p->tables_ = std::move(tables);
  p->factory_ = factory.create;
  p->entity_ = entity;
  p->code_ = factory.code;
  return p;
}

std::shared_ptr<Entity> LoadedPlugin::create_in_process(const ParamSet& params, PluginError& err) const {
  std::shared_ptr<Entity> e;
  try {
    e = factory_(params, err);
  } catch (const std::exception& ex) {
    err.message = ex.what();
  } catch (...) {
    err.message = "the factory threw while creating the entity";
  }
  if (!e && err.message.empty()) err.message = "the factory refused to create the entity";
  return e;
}

const LoadedPlugin& PluginRegistry::load_entity(const std::string& name, const std::string& entity) {
  if (name != kInProcessPlugin) return load(name);
  if (auto it = in_process_loaded_.find(entity); it != in_process_loaded_.end()) return *it->second;
  auto f = in_process_.find(entity);
  if (f == in_process_.end()) {
    throw PluginLoadError("entity '" + entity + "' has plugin = \"" + kInProcessPlugin +
                          "\": an entity written in Python, made only when the world is loaded from Python "
                          "with its class (sixmat.World.load(file, entities={\"" + entity +
                          "\": TheClass}); docs/python.md)");
  }
  return *in_process_loaded_.emplace(entity, LoadedPlugin::in_process(entity, f->second)).first->second;
}

const LoadedPlugin& PluginRegistry::load_formula(const std::string& entity, const EntityFactory& factory) {
  formula_loaded_.push_back(LoadedPlugin::in_process(entity, factory, "formula"));
  return *formula_loaded_.back();
}

std::vector<std::string> PluginRegistry::unused_in_process() const {
  std::vector<std::string> out;
  for (const auto& [entity, factory] : in_process_) {
    if (!in_process_loaded_.count(entity)) out.push_back(entity);
  }
  return out;
}

}  // namespace sixmat
