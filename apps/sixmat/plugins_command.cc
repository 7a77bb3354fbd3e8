// `sixmat plugins`: what the search path holds, with versions and keys.
#include <cstdio>

#include "world_session.h"

namespace sixmat::cli {

namespace {
const char* kPluginsHelp =
    "usage: sixmat plugins [--plugin-path DIR]...\n"
    "\n"
    "Lists every plugin on the search path (--plugin-path, SIXMAT_PLUGIN_PATH,\n"
    "<exe>/../lib/sixmat/plugins, the build tree), its kind, version and API\n"
    "version, and its declared keys with type, default, range and unit.\n"
    "Plugins the loader refuses are listed with the reason.\n";

std::string default_text(const ParamSpec& s) {
  char buf[64];
  switch (s.type) {
    case ParamType::String: return std::string("\"") + (s.default_string ? s.default_string : "") + "\"";
    case ParamType::Boolean: return s.default_number != 0 ? "true" : "false";
    case ParamType::List: {
      std::string out = "[";
      for (std::uint32_t k = 0; k < s.list_length; ++k) {
        std::snprintf(buf, sizeof buf, "%s%.10g", k ? ", " : "", s.default_list ? s.default_list[k] : 0.0);
        out += buf;
      }
      return out + "]";
    }
    default:
      std::snprintf(buf, sizeof buf, "%.10g", s.default_number);
      return buf;
  }
}
}  // namespace

int plugins_command(const std::vector<std::string>& argv) {
  Args args(argv, {"plugin-path"}, {"help"});
  if (args.flag("help")) {
    std::fputs(kPluginsHelp, stdout);
    return kOk;
  }
  auto registry = make_registry(args);
  std::printf("search path:\n");
  for (const auto& dir : registry->search_path()) std::printf("  %s\n", dir.c_str());
  const auto found = registry->discover();
  if (found.empty()) std::printf("no plugins found\n");
  for (const auto& [name, file] : found) {
    try {
      const LoadedPlugin& p = registry->load(name);
      const PluginDescriptor& d = p.descriptor();
      std::printf("\n%s %s (%s plugin, API %u) %s\n", d.name, d.version ? d.version : "?",
                  d.kind == PluginKind::Entity ? "entity" : "terrain", d.api_version, file.c_str());
      for (std::uint32_t k = 0; k < d.param_count; ++k) {
        const ParamSpec& s = d.params[k];
        std::printf("  %-16s %-8s default %-14s %s%s%s%s\n", s.key, param_type_name(s.type),
                    default_text(s).c_str(), s.unit && *s.unit ? "[" : "", s.unit ? s.unit : "",
                    s.unit && *s.unit ? "] " : "", s.help ? s.help : "");
        if (s.type == ParamType::String && s.choices && *s.choices) {
          std::printf("  %-16s one of: %s\n", "", s.choices);
        }
      }
    } catch (const PluginLoadError& e) {
      std::printf("\n%s REFUSED: %s\n", name.c_str(), e.what());
    }
  }
  return kOk;
}

}  // namespace sixmat::cli
