// Finding and loading plugins (docs/writing_a_plugin.md section 6): libsixmat_<name>.so on
// the search path, descriptor checked before anything else, libraries kept
// loaded for as long as any object they created lives.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sixmat/entity_factory.h"
#include "plugin_errors.h"
#include "sixmat/plugin_api.h"

namespace boost::dll {
class shared_library;
}

namespace sixmat {

/// One loaded plugin library and its checked descriptor, or an entity made
/// in-process (entity_factory.h; in_process_plugin.cc) with a descriptor of
/// its own making.
class LoadedPlugin {
 public:
  LoadedPlugin(std::shared_ptr<boost::dll::shared_library> library,
               const PluginDescriptor* descriptor, std::filesystem::path file);
  /// The in-process entity of the [[entity]] `entity`. Throws PluginLoadError
  /// for a malformed declaration of keys.
  /// `plugin` is the name the world file gives (kInProcessPlugin, or "formula").
  static std::unique_ptr<LoadedPlugin> in_process(const std::string& entity, const EntityFactory& factory,
                                                  const char* plugin = kInProcessPlugin);

  const PluginDescriptor& descriptor() const { return *descriptor_; }
  const std::filesystem::path& file() const { return file_; }  ///< empty in-process
  std::string name() const { return descriptor_->name; }
  bool is_in_process() const { return static_cast<bool>(factory_); }
  /// What checkpoints tell plugins apart by: the name, or "python:<entity>"
  /// in-process (each entity name has its own code there).
  std::string identity() const { return is_in_process() ? name() + ":" + entity_ : name(); }
  /// In-process: what identifies the code (EntityFactory::code).
  const std::string& code() const { return code_; }

  /// Creates an entity; its deleter calls the plugin's destroy and holds the
  /// library, so the code outlives the object. nullptr with err filled on failure.
  std::shared_ptr<Entity> create_entity(const ParamSet& params, PluginError& err) const;
  std::shared_ptr<Terrain> create_terrain(const ParamSet& params, PluginError& err) const;
  /// The declared key `key`, or nullptr.
  const ParamSpec* find_param(const std::string& key) const;

 private:
  LoadedPlugin() = default;
  std::shared_ptr<Entity> create_in_process(const ParamSet& params, PluginError& err) const;

  std::shared_ptr<boost::dll::shared_library> library_;
  const PluginDescriptor* descriptor_ = nullptr;
  std::filesystem::path file_;
  // In-process only: the tables the descriptor points into, and the factory.
  std::shared_ptr<const void> tables_;
  std::function<std::shared_ptr<Entity>(const ParamSet&, PluginError&)> factory_;
  std::string entity_, code_;
};


class PluginRegistry {
 public:
  /// The search path of docs/writing_a_plugin.md section 6: `extra` (--plugin-path, in
  /// order), then SIXMAT_PLUGIN_PATH (':'-separated), then
  /// <binary>/../lib/sixmat/plugins (the binary: the program, or libsixmat
  /// under another program), then the build tree's plugin folder, only for
  /// a binary inside that build tree.
  static std::vector<std::filesystem::path> default_search_path(
      const std::vector<std::filesystem::path>& extra);

  explicit PluginRegistry(std::vector<std::filesystem::path> search_path);

  /// Loads (once) the plugin `name`. Throws PluginLoadError: for a bad name,
  /// for a missing plugin (listing the folders searched and the plugins found
  /// there), for a library without the descriptor, and for a version or size
  /// mismatch (naming the file and both versions).
  const LoadedPlugin& load(const std::string& name);

  /// Entities made in-process, by [[entity]] name (LoadOptions::entities).
  void set_in_process(EntityFactories factories) { in_process_ = std::move(factories); }
  /// The plugin for the [[entity]] `entity` whose table names plugin `name`:
  /// for kInProcessPlugin the factory of that entity (PluginLoadError when
  /// there is none), otherwise load(name).
  const LoadedPlugin& load_entity(const std::string& name, const std::string& entity);
  /// The entity of a formula file for the [[entity]] `entity` (made by
  /// formula_plugin.h), kept as long as the registry.
  const LoadedPlugin& load_formula(const std::string& entity, const EntityFactory& factory);
  /// The in-process entities that no load_entity asked for.
  std::vector<std::string> unused_in_process() const;

  /// Every libsixmat_<name>.so on the search path (first one wins per name).
  std::vector<std::pair<std::string, std::filesystem::path>> discover() const;

  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

 private:
  std::vector<std::filesystem::path> search_path_;
  std::map<std::string, std::unique_ptr<LoadedPlugin>> loaded_;
  EntityFactories in_process_;
  std::map<std::string, std::unique_ptr<LoadedPlugin>> in_process_loaded_;  // by entity name
  std::vector<std::unique_ptr<LoadedPlugin>> formula_loaded_;  // one per [[entity]] table
};

/// Opens and checks one plugin file (used by load; exposed for tests).
std::unique_ptr<LoadedPlugin> open_plugin_file(const std::filesystem::path& file,
                                               const std::string& expected_name);

}  // namespace sixmat
