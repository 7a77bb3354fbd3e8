// find_plugins: what the search path holds, copied out of the libraries.
#include <cstdio>

#include "formula_plugin.h"
#include "plugin_library.h"
#include "sixmat/simulation.h"
#include "toml_values.h"

namespace sixmat {

namespace {

std::string number_text(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

std::string default_text(const ParamSpec& s) {
  switch (s.type) {
    case ParamType::String: return std::string("\"") + (s.default_string ? s.default_string : "") + "\"";
    case ParamType::Boolean: return s.default_number != 0 ? "true" : "false";
    case ParamType::List: {
      std::string out = "[";
      for (std::uint32_t k = 0; k < s.list_length; ++k) {
        out += (k ? ", " : "") + number_text(s.default_list ? s.default_list[k] : 0.0);
      }
      return out + "]";
    }
    default: return number_text(s.default_number);
  }
}

std::string text(const char* s) { return s ? s : ""; }

// The declared keys of descriptor d, as PluginInfo lists them.
void add_params(const PluginDescriptor& d, PluginInfo& info) {
  for (std::uint32_t k = 0; k < d.param_count; ++k) {
    const ParamSpec& s = d.params[k];
    PluginParam p;
    p.key = text(s.key);
    p.type = param_type_name(s.type);
    p.default_text = default_text(s);
    p.min = s.min;
    p.max = s.max;
    if (s.type == ParamType::String) p.choices = text(s.choices);
    p.unit = text(s.unit);
    p.help = text(s.help);
    p.default_number = s.default_number;
    if (s.type == ParamType::List && s.default_list) p.default_list.assign(s.default_list, s.default_list + s.list_length);
    p.unit_declared = s.unit != nullptr;
    p.help_declared = s.help != nullptr;
    info.params.push_back(std::move(p));
  }
}

}  // namespace

std::vector<PluginInfo> find_plugins(const std::vector<std::filesystem::path>& extra) {
  PluginRegistry registry(plugin_search_path(extra));
  std::vector<PluginInfo> out;
  for (const auto& [name, file] : registry.discover()) {
    PluginInfo info;
    info.name = name;
    info.file = file.string();
    try {
      const PluginDescriptor& d = registry.load(name).descriptor();
      info.version = text(d.version);
      info.kind = d.kind == PluginKind::Entity ? "entity" : "terrain";
      info.api_version = d.api_version;
      add_params(d, info);
    } catch (const PluginLoadError& e) {
      info.refused = e.what();
    }
    out.push_back(std::move(info));
  }
  return out;
}

PluginInfo formula_plugin_info(const std::filesystem::path& file) {
  PluginRegistry registry(plugin_search_path({}));
  const PluginDescriptor& d = load_formula_file(file, registry).descriptor();
  PluginInfo info;
  info.name = "formula";
  info.file = file.string();
  info.version = text(d.version);
  info.kind = "entity";
  info.api_version = d.api_version;
  add_params(d, info);
  return info;
}

}  // namespace sixmat
