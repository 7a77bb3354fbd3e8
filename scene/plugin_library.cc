#include "plugin_library.h"

#include "load_failure_text.h"
#include "plugin_checks.h"

#include <dlfcn.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

namespace sixmat {

namespace fs = std::filesystem;

namespace {
constexpr const char* kDescriptorSymbol = "sixmat_plugin_descriptor";
const std::string kPrefix = "libsixmat_";
const std::string kSuffix = ".so";

std::string file_name_of(const std::string& name) { return kPrefix + name + kSuffix; }

// True when `file` lies under the folder `dir` (both canonical).
bool is_within(const fs::path& file, const fs::path& dir) {
  auto f = file.begin();
  for (auto d = dir.begin(); d != dir.end(); ++d, ++f) {
    if (d->empty()) continue;  // a trailing separator
    if (f == file.end() || *f != *d) return false;
  }
  return true;
}
}  // namespace

bool is_plugin_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char ch : name) {
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_')) return false;
  }
  return true;
}

LoadedPlugin::LoadedPlugin(std::shared_ptr<boost::dll::shared_library> library,
                           const PluginDescriptor* descriptor, fs::path file)
    : library_(std::move(library)), descriptor_(descriptor), file_(std::move(file)) {}

std::shared_ptr<Entity> LoadedPlugin::create_entity(const ParamSet& params, PluginError& err) const {
  if (factory_) return create_in_process(params, err);
  if (descriptor_->kind != PluginKind::Entity || !descriptor_->create_entity) {
    err.message = "plugin '" + name() + "' is not an entity plugin";
    return nullptr;
  }
  // A plugin must not throw across the boundary; if one does anyway, its
  // exception becomes the refusal rather than a crash.
  Entity* raw = nullptr;
  try {
    raw = descriptor_->create_entity(params, err);
  } catch (const std::bad_alloc&) {
    throw;  // out of memory, not the plugin's refusal
  } catch (const std::exception& e) {
    err.message = "plugin '" + name() + "' threw while creating the entity: " + e.what();
  } catch (...) {
    err.message = "plugin '" + name() + "' threw while creating the entity";
  }
  if (!raw) {
    if (err.message.empty()) err.message = "plugin '" + name() + "' refused to create the entity";
    return nullptr;
  }
  auto destroy = descriptor_->destroy_entity;
  auto lib = library_;  // the deleter holds the library: code outlives the object
  return std::shared_ptr<Entity>(raw, [destroy, lib](Entity* e) {
    try {
      destroy(e);
    } catch (...) {  // a deleter cannot throw; nothing is left to report to
    }
  });
}

std::shared_ptr<Terrain> LoadedPlugin::create_terrain(const ParamSet& params, PluginError& err) const {
  if (descriptor_->kind != PluginKind::Terrain || !descriptor_->create_terrain) {
    err.message = "plugin '" + name() + "' is not a terrain plugin";
    return nullptr;
  }
  Terrain* raw = nullptr;
  try {
    raw = descriptor_->create_terrain(params, err);
  } catch (const std::bad_alloc&) {
    throw;  // out of memory, not the plugin's refusal
  } catch (const std::exception& e) {
    err.message = "plugin '" + name() + "' threw while creating the terrain: " + e.what();
  } catch (...) {
    err.message = "plugin '" + name() + "' threw while creating the terrain";
  }
  if (!raw) {
    if (err.message.empty()) err.message = "plugin '" + name() + "' refused to create the terrain";
    return nullptr;
  }
  auto destroy = descriptor_->destroy_terrain;
  auto lib = library_;
  return std::shared_ptr<Terrain>(raw, [destroy, lib](Terrain* t) {
    try {
      destroy(t);
    } catch (...) {
    }
  });
}

const ParamSpec* LoadedPlugin::find_param(const std::string& key) const {
  for (std::uint32_t k = 0; k < descriptor_->param_count; ++k) {
    if (key == descriptor_->params[k].key) return &descriptor_->params[k];
  }
  return nullptr;
}

std::vector<fs::path> PluginRegistry::default_search_path(const std::vector<fs::path>& extra) {
  std::vector<fs::path> path = extra;
  if (const char* env = std::getenv("SIXMAT_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':')) {
      if (!item.empty()) path.emplace_back(item);
    }
  }
  // The binary holding this code: the sixmat program, a test, or libsixmat
  // under another program. Its install prefix's plugin folder; the build
  // tree's only for a binary of that build tree, so an installed sixmat
  // never loads stale plugins from where it was built.
  std::error_code ec;
  const fs::path self = fs::weakly_canonical(boost::dll::this_line_location(ec), ec);
  if (ec) return path;
  path.push_back(self.parent_path().parent_path() / SIXMAT_PLUGIN_INSTALL_SUBDIR);
  if (is_within(self, fs::weakly_canonical(SIXMAT_BUILD_TREE, ec)) && !ec) path.emplace_back(SIXMAT_BUILD_PLUGIN_DIR);
  return path;
}

PluginRegistry::PluginRegistry(std::vector<fs::path> search_path)
    : search_path_(std::move(search_path)) {}

std::vector<std::pair<std::string, fs::path>> PluginRegistry::discover() const {
  std::vector<std::pair<std::string, fs::path>> found;
  std::set<std::string> seen;
  for (const fs::path& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      const std::string fname = f.filename().string();
      if (fname.size() <= kPrefix.size() + kSuffix.size() || fname.rfind(kPrefix, 0) != 0 ||
          fname.compare(fname.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0) {
        continue;
      }
      const std::string name = fname.substr(kPrefix.size(), fname.size() - kPrefix.size() - kSuffix.size());
      if (is_plugin_name(name) && seen.insert(name).second) found.emplace_back(name, f);
    }
  }
  return found;
}

std::unique_ptr<LoadedPlugin> open_plugin_file(const fs::path& file, const std::string& expected_name) {
  // dlopen first, for its own message: Boost's adds the errno of some
  // earlier call ("Bad file descriptor"), which says nothing here.
  ::dlerror();
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    throw PluginLoadError(file.string() + ": cannot load plugin library: " +
                          load_failure_text(why ? why : "dlopen failed", file.string()));
  }
  auto lib = std::make_shared<boost::dll::shared_library>();
  try {
    lib->load(file, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    ::dlclose(handle);
    throw PluginLoadError(file.string() + ": cannot load plugin library: " + e.what());
  }
  ::dlclose(handle);  // the library stays: Boost's handle holds it
  if (!lib->has(kDescriptorSymbol)) {
    throw PluginLoadError(file.string() + ": not a sixmat plugin (no '" + kDescriptorSymbol +
                          "' symbol; export it with SIXMAT_EXPORT_PLUGIN)");
  }
  // The symbol's address, not what it points to: every field is checked
  // before anything is followed (plugin_checks.h).
  const PluginDescriptor* d = nullptr;
  try {
    d = checked_descriptor(&lib->get<const char>(kDescriptorSymbol), file, expected_name);
  } catch (const std::invalid_argument& e) {
    throw PluginLoadError(e.what());
  }
  return std::make_unique<LoadedPlugin>(std::move(lib), d, file);
}

const LoadedPlugin& PluginRegistry::load(const std::string& name) {
  if (!is_plugin_name(name)) {
    throw PluginLoadError("'" + name + "' is not a plugin name (names are [a-z0-9_]+, never paths)");
  }
  if (name == kInProcessPlugin) {
    throw PluginLoadError(std::string("plugin '") + kInProcessPlugin +
                          "' stands for entities made in-process (written in Python); a terrain cannot use it");
  }
  if (auto it = loaded_.find(name); it != loaded_.end()) return *it->second;
  for (const fs::path& dir : search_path_) {
    const fs::path file = dir / file_name_of(name);
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) {
      auto plugin = open_plugin_file(file, name);
      return *loaded_.emplace(name, std::move(plugin)).first->second;
    }
  }
  std::string msg = "no plugin '" + name + "' (looked for " + file_name_of(name) + " in:";
  for (const fs::path& dir : search_path_) msg += " " + dir.string();
  msg += "; plugins found:";
  const auto found = discover();
  if (found.empty()) msg += " none";
  for (const auto& [n, f] : found) msg += " " + n;
  msg += ")";
  throw PluginLoadError(msg);
}

}  // namespace sixmat
