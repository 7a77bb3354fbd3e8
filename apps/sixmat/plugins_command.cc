// `sixmat plugins`: what the search path holds, with versions and keys.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli.h"
#include "sixmat/simulation.h"

namespace sixmat::cli {

namespace {
const char* kPluginsHelp =
    "usage: sixmat plugins [--plugin-path DIR]... [FILE.formula]...\n"
    "\n"
    "Lists every plugin on the search path (--plugin-path, SIXMAT_PLUGIN_PATH,\n"
    "<exe>/../lib/sixmat/plugins, the build tree), its kind, version and API\n"
    "version, and its declared keys with type, default, range and unit.\n"
    "Plugins the loader refuses are listed with the reason. Given formula files\n"
    "(docs/formulas.md), lists each one's entity and keys instead.\n";

}  // namespace

int plugins_command(const std::vector<std::string>& argv) {
  Args args(argv, {"plugin-path"}, {"help"});
  if (args.flag("help")) {
    std::fputs(kPluginsHelp, stdout);
    return kOk;
  }
  std::vector<std::filesystem::path> extra;
  for (const std::string& p : args.values("plugin-path")) extra.emplace_back(p);
  std::printf("search path:\n");
  for (const auto& dir : plugin_search_path(extra)) std::printf("  %s\n", dir.c_str());
  std::vector<PluginInfo> found;
  // Formula files named on the command line (docs/formulas.md): their keys as a plugin's.
  for (const std::string& file : args.positionals()) {
    try {
      found.push_back(formula_plugin_info(file));
    } catch (const InputError& e) {
      for (const std::string& line : e.messages()) std::fprintf(stderr, "sixmat: error: %s\n", line.c_str());
      return kBadInput;
    }
  }
  if (args.positionals().empty()) found = find_plugins(extra);
  if (found.empty()) std::printf("no plugins found\n");
  for (const PluginInfo& p : found) {
    if (!p.refused.empty()) {
      std::printf("\n%s REFUSED: %s\n", p.name.c_str(), p.refused.c_str());
      continue;
    }
    std::printf("\n%s %s (%s plugin, API %u) %s\n", p.name.c_str(), p.version.empty() ? "?" : p.version.c_str(),
                p.kind.c_str(), p.api_version, p.file.c_str());
    for (const PluginParam& k : p.params) {
      std::printf("  %-16s %-8s default %-14s %s%s%s%s\n", k.key.c_str(), k.type.c_str(), k.default_text.c_str(),
                  k.unit.empty() ? "" : "[", k.unit.c_str(), k.unit.empty() ? "" : "] ", k.help.c_str());
      if (!k.choices.empty()) std::printf("  %-16s one of: %s\n", "", k.choices.c_str());
    }
  }
  return kOk;
}

}  // namespace sixmat::cli
