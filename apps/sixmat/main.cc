// sixmat: run, check and inspect six-matrix particle worlds (docs/command_line.md).
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "bench.h"
#include "cli.h"
#include "python_path.h"

namespace {

const char* kUsage =
    "usage: sixmat <command> [options]\n"
    "\n"
    "commands:\n"
    "  run WORLD.toml      simulate a world and print a summary\n"
    "  resume CHECKPOINT   go on with a run from its checkpoint, bit for bit\n"
    "  check WORLD.toml    validate a world file (plugins included) without running it\n"
    "  plugins             list the plugins found, their versions and declared keys\n"
    "  render INPUT        pictures, animations and plots of a trajectory, world or metrics file\n"
    "  bench KIND          stability and accuracy figures of the methods, with charts\n"
    "  view INPUT          the browser viewer: one HTML page of a trajectory or a world's run\n"
    "  serve WORLD.toml    run a world live in the browser viewer (HTTP + WebSocket on localhost)\n"
    "  sweep SWEEP.toml    many runs of a world with keys varied: a table, plots (docs/sweeps.md)\n"
    "  conform NAME        check a plugin against the plugin contract\n"
    "  new-plugin NAME     write a new entity plugin's folder, ready to build and test\n"
    "\n"
    "`sixmat <command> -h` (or --help) describes each command's options;\n"
    "`sixmat --version` prints the version; `sixmat --python-path` the folder to put\n"
    "on PYTHONPATH for the sixmat Python module (docs/python.md).\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace sixmat::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? kBadInput : kOk;
  }
  if (args[0] == "--version" || args[0] == "-V") {
    std::printf("sixmat %s\n", SIXMAT_VERSION);
    return kOk;
  }
  if (args[0] == "--python-path") return python_path_command();
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "run") return run_command(args);
    if (command == "resume") return resume_command(args);
    if (command == "check") return check_command(args);
    if (command == "plugins") return plugins_command(args);
    if (command == "render") return render_command(args);
    if (command == "view") return view_command(args);
    if (command == "serve") return serve_command(args);
    if (command == "sweep") return sweep_command(args);
    if (command == "bench") return bench_command(args);
    if (command == "conform") return conform_command(args);
    if (command == "new-plugin") return new_plugin_command(args);
    std::fprintf(stderr, "sixmat: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return kBadInput;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sixmat %s: %s\n(see `sixmat %s --help`)\n", command.c_str(), e.message.c_str(),
                 command.c_str());
    return kBadInput;
  } catch (const std::bad_alloc&) {
    // Not a plugin's fault, and not a crash: say what ran out.
    std::fprintf(stderr, "sixmat: runtime failure: out of memory\n");
    return kRuntimeFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sixmat: runtime failure: %s\n", e.what());
    return kRuntimeFailure;
  }
}
