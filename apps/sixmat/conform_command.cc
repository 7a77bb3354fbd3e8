// `sixmat conform NAME`: the plugin checked against the contract
// (sdk/conform/), one line per check; exit 0 only when every check passes.
#include <cstdio>
#include <filesystem>
#include <exception>

#include "cli.h"
#include "conform.h"
#include "sixmat/errors.h"

namespace sixmat::cli {

namespace {
const char* kConformHelp =
    "usage: sixmat conform NAME|FILE.formula [--plugin-path DIR]... [--set KEY=VALUE]...\n"
    "\n"
    "Checks the entity or terrain plugin NAME against the plugin contract and\n"
    "prints one line per check: PASS, FAIL with the reason and the particle or\n"
    "key, or SKIP when a check it needs did not pass. Each check runs in a\n"
    "process of its own, so a crash fails that check only. The checks: the\n"
    "descriptor and every declared key; creation at the defaults and at both\n"
    "ends of every range, refusal just outside; initial values, damping, part\n"
    "names; bond and collision rules; React and Remember confined to their\n"
    "block, deterministic, depending on their context only, and the same on\n"
    "two threads at once; 5000 steps on the flat road and Rough Road at three\n"
    "placements each, the first 200 held against the dense twin to 1e-12;\n"
    "memory through a checkpoint and resume; observables and overlays.\n"
    "docs/writing_a_plugin.md section 5 lists them.\n"
    "\n"
    "  --plugin-path DIR   look for plugins in DIR first (repeatable)\n"
    "  --set KEY=VALUE     a key of the plugin, as TOML, for every check (repeatable)\n"
    "\n"
    "Exit status: 0 when every check passes, 1 otherwise, 2 for bad input\n"
    "(no such plugin, a key it does not declare).\n";
}  // namespace

int conform_command(const std::vector<std::string>& argv) {
  Args args(argv, {"plugin-path", "set"}, {"help"});
  if (args.flag("help")) {
    std::fputs(kConformHelp, stdout);
    return kOk;
  }
  if (args.positionals().size() != 1) throw UsageError{"expected one plugin name"};
  conform::Options options;
  options.plugin = args.positionals()[0];
  // An entity written as formulas (docs/formulas.md): its file, made absolute
  // so that every check's world finds it.
  if (options.plugin.size() > 8 && options.plugin.rfind(".formula") == options.plugin.size() - 8) {
    options.set.emplace_back("file", "\"" + std::filesystem::absolute(options.plugin).string() + "\"");
    options.plugin = "formula";
  }
  for (const std::string& p : args.values("plugin-path")) options.plugin_path.emplace_back(p);
  for (const std::string& s : args.values("set")) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError{"--set needs KEY=VALUE, not '" + s + "'"};
    options.set.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  try {
    int passed = 0, failed = 0, skipped = 0;
    conform::run_checks(options, [&](const conform::Result& r) {
      std::printf("%s\n", conform::format(r).c_str());
      std::fflush(stdout);
      (r.verdict == conform::Verdict::Pass ? passed : r.verdict == conform::Verdict::Fail ? failed : skipped)++;
    });
    std::printf("%s: %d checks: %d passed, %d failed, %d not run\n", options.plugin.c_str(), passed + failed + skipped,
                passed, failed, skipped);
    return failed + skipped == 0 ? kOk : kRuntimeFailure;
  } catch (const InputError& e) {
    for (const std::string& line : e.messages()) std::fprintf(stderr, "sixmat: error: %s\n", line.c_str());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sixmat: runtime failure: %s\n", e.what());
    return kRuntimeFailure;
  }
}

}  // namespace sixmat::cli
