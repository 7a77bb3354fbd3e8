// create_component: a plugin's object from key = value lines, read with the
// world loader's own checks (TomlReader::param) and created by the plugin.
#include "sixmat/components.h"

#include <limits>
#include <toml++/toml.h>

#include "formula_plugin.h"
#include "plugin_library.h"
#include "sixmat/simulation.h"
#include "toml_values.h"

namespace sixmat {

Component create_component(const std::string& plugin, const std::vector<std::pair<std::string, std::string>>& params,
                           const std::vector<std::filesystem::path>& plugin_path, bool check_ranges) {
  PluginRegistry registry(plugin_search_path(plugin_path));
  const LoadedPlugin* loaded = nullptr;
  if (plugin == "formula") {
    // An entity written as formulas (docs/formulas.md): the file key names it.
    std::string file;
    for (const auto& [key, value] : params) {
      if (key != "file") continue;
      try {
        const toml::table t = toml::parse("file = " + value);
        file = t["file"].value_or(std::string());
      } catch (const toml::parse_error&) {
      }
    }
    if (file.empty()) throw InputError({"plugin 'formula' needs file = \"FILE.formula\" (a TOML string)"});
    loaded = &load_formula_file(file, registry);
  } else {
    try {
      loaded = &registry.load(plugin);
    } catch (const PluginLoadError& e) {
      throw InputError({e.what()});
    }
  }
  const PluginDescriptor& d = loaded->descriptor();
  const std::string source = "<" + plugin + " keys>";
  std::string text;
  for (const auto& [key, value] : params) text += key + " = " + value + "\n";
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError({source + ": malformed TOML: " + std::string(e.description())});
  }
  ErrorList errors;
  TomlReader in(source, errors);
  ParamSet set = default_params(d.params, d.param_count);
  for (auto&& [key, node] : table) {
    const std::string k(key.str());
    const ParamSpec* spec = loaded->find_param(k);
    if (!spec) {
      errors.add(in.place(key), "unknown key '" + shown(k) + "' for plugin '" + plugin + "'");
      continue;
    }
    ParamSpec wide = *spec;
    if (!check_ranges) {
      wide.min = -std::numeric_limits<double>::max();
      wide.max = std::numeric_limits<double>::max();
    }
    if (auto v = in.param(node, k, wide)) set.set(k, std::move(*v));
  }
  errors.throw_if_any();
  PluginError err;
  Component made;
  if (d.kind == PluginKind::Entity) made.entity = loaded->create_entity(set, err);
  else made.terrain = loaded->create_terrain(set, err);
  if (!made.entity && !made.terrain) {
    throw InputError({"plugin '" + plugin + "': " + (err.key.empty() ? "" : "'" + err.key + "': ") + err.message});
  }
  return made;
}

}  // namespace sixmat
