// `sixmat check WORLD.toml`: the whole load, plugins and initial state
// included, without a single step.
#include <algorithm>
#include <cstdio>

#include "entity_listing.h"
#include "output_checks.h"
#include "plural.h"
#include "run_preflight.h"
#include "sixmat/stability.h"
#include "world_session.h"

namespace sixmat::cli {

namespace {
const char* kCheckHelp =
    "usage: sixmat check WORLD.toml [--plugin-path DIR]... [--set KEY=VALUE]... [--out DIR] [--allow-any-path]\n"
    "                    [--per-entity]\n"
    "\n"
    "Reads the world file, loads its plugins, checks every key, type and range,\n"
    "creates the entities and terrains and builds the initial state. Prints a\n"
    "one-line description, a line per plugin and the stability prediction and\n"
    "exits 0, or prints each problem as\n"
    "file:line:col: message and exits 2.\n"
    "\n"
    "It also predicts the stability limit of the world's method from\n"
    "lambda_max of the bond stiffness K (power iteration; docs/model.md section 6)\n"
    "and warns when the step is beyond the limit or within 10% of it, and\n"
    "when the world has entities and no terrain (they fall freely).\n"
    "\n"
    "It refuses what `run` would before its first step: output names that are\n"
    "absolute or leave the output folder with '..' (unless --allow-any-path),\n"
    "two outputs writing one file, control characters in names, an animation\n"
    "not ending in .mp4 or .gif; with --out DIR (an existing folder), also\n"
    "symbolic links, missing folders and unwritable files on the outputs' way.\n"
    "\n"
    "  --plugin-path DIR   look for plugins in DIR first (repeatable)\n"
    "  --out DIR           check the outputs can be written under DIR\n"
    "  --allow-any-path    as for run: absolute paths, '..' and links allowed\n"
    "  --per-entity        also a line per entity: its plugin, particles and bonds\n";

// One line per plugin, in the order the plugins first appear; with
// per_entity, one per entity after them.
std::string entity_lines(const Simulation& sim, bool per_entity) {
  struct Totals {
    long long entities = 0, particles = 0, bonds = 0;
  };
  std::vector<std::pair<std::string, Totals>> plugins;
  for (const ComponentInfo& e : sim.entities()) {
    auto it = std::find_if(plugins.begin(), plugins.end(), [&](const auto& p) { return p.first == e.plugin; });
    if (it == plugins.end()) it = plugins.insert(plugins.end(), {e.plugin, Totals{}});
    ++it->second.entities;
    it->second.particles += e.count;
    it->second.bonds += e.bonds;
  }
  std::string s;
  char buf[512];
  for (const auto& [name, t] : plugins) {
    std::snprintf(buf, sizeof buf, "  plugin %s: %s, %s, %s\n", name.c_str(),
                  plural(t.entities, "entity").c_str(), plural(t.particles, "moving particle").c_str(),
                  plural(t.bonds, "bond").c_str());
    s += buf;
  }
  if (!per_entity) return s;
  for (const ComponentInfo& e : sim.entities()) {
    std::snprintf(buf, sizeof buf, "  entity %s (plugin %s): %s, %s\n", e.name.c_str(), e.plugin.c_str(),
                  plural(e.count, "moving particle").c_str(), plural(static_cast<long long>(e.bonds), "bond").c_str());
    s += buf;
  }
  return s;
}
}  // namespace

int check_command(const std::vector<std::string>& argv) {
  Args args(argv, {"plugin-path", "out", "set"}, {"help", "allow-any-path", "per-entity"});
  if (args.flag("help")) {
    std::fputs(kCheckHelp, stdout);
    std::fputs(kSetHelp, stdout);
    return kOk;
  }
  if (args.positionals().size() != 1) throw UsageError{"expected one world file"};
  try {
    const Simulation sim = load_world(args, args.positionals()[0]);
    // The checks `run` makes of its outputs before its first step.
    check_output_locations(sim.outputs(), sim.file(), args.flag("allow-any-path"));
    if (auto out = args.value("out")) {
      std::error_code ec;
      if (std::filesystem::is_directory(*out, ec)) {
        check_outputs_writable(OutputFolder(*out, args.flag("allow-any-path")), sim.outputs());
      }
    }
    std::printf("%s: ok: %s (%s), %s (%s), %s\n", args.positionals()[0].c_str(),
                plural(static_cast<long long>(sim.entities().size()), "entity").c_str(),
                plural(sim.moving(), "moving particle").c_str(),
                plural(static_cast<long long>(sim.terrains().size()), "terrain").c_str(),
                plural(sim.particles() - sim.moving(), "static particle").c_str(),
                plural(static_cast<long long>(sim.figures().bonds), "bond").c_str());
    std::fputs(entity_lines(sim, args.flag("per-entity")).c_str(), stdout);
    warn_without_terrain(sim, args.positionals()[0]);
    const StabilityPrediction pred = predict_stability(sim);
    const std::string verdict = stability_verdict(sim, pred);
    if (sim.auto_method()) {
      std::printf("method auto: picked at run time for tolerance %g; the paper scheme: %s\n", sim.tolerance(),
                  verdict.c_str());
    } else if (sim.method() != method_name(Method::Implicit) && stability_level(sim, pred) > 0) {
      std::fprintf(stderr, "sixmat: warning: %s: %s\n", args.positionals()[0].c_str(), verdict.c_str());
    } else {
      std::printf("stability: %s\n", verdict.c_str());
    }
    return kOk;
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  } catch (const OutputPathError& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kBadInput;
  }
}

}  // namespace sixmat::cli
