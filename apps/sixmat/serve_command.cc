// `sixmat serve WORLD.toml [--port P] [--bind ADDR]`: runs a world and streams
// its moving particles to the browser viewer over a WebSocket, like MuJoCo's
// `simulate` (docs/pictures.md, "Live: sixmat serve"). Its options and the
// world's loading; the server is live_server.cc.
#include <boost/asio/ip/address.hpp>
#include <boost/system/system_error.hpp>
#include <cstdio>
#include <optional>

#include "cli.h"
#include "interrupt.h"
#include "live_server.h"
#include "viewer/live_protocol.h"
#include "world_session.h"

namespace sixmat::cli {

namespace {

namespace asio = boost::asio;
using error_code = boost::system::error_code;

const char* kServeHelp =
    "usage: sixmat serve WORLD.toml [options]\n"
    "\n"
    "Runs the world and shows it live in the browser viewer: open the address it\n"
    "prints. The page (the same one `sixmat view` writes) gets the moving\n"
    "particles over a WebSocket and has pause, single step, reset and speed\n"
    "(steps per second); Space, Right, R and + / - do the same. Stops on Ctrl-C\n"
    "(SIGINT) or SIGTERM.\n"
    "\n"
    "  --port P             TCP port (default 8765; 0 picks a free one)\n"
    "  --bind ADDR          address to listen on (default 127.0.0.1, this machine\n"
    "                       only; anyone who can reach another address can watch\n"
    "                       and control the run)\n"
    "  --speed N|max        steps per second at the start (default 1000)\n"
    "  --steps N            pause when the run reaches step N (default [simulation]\n"
    "                       steps); play goes on beyond\n"
    "  --paused             start paused\n"
    "  --threads K          threads (default [simulation] threads)\n"
    "  --plugin-path DIR    look for plugins in DIR first (repeatable)\n"
    "  -h, --help           this text\n";

/// -h as --help.
std::vector<std::string> short_help(std::vector<std::string> argv) {
  for (auto& a : argv)
    if (a == "-h") a = "--help";
  return argv;
}

}  // namespace

int serve_command(const std::vector<std::string>& argv) {
  Args args(short_help(argv), {"port", "bind", "speed", "steps", "threads", "plugin-path"},
            {"help", "paused"});
  if (args.flag("help")) {
    std::fputs(kServeHelp, stdout);
    return kOk;
  }
  if (args.positionals().size() != 1) throw UsageError{"expected one world file"};
  const std::string file = args.positionals()[0];
  const auto port = static_cast<unsigned short>(args.integer("port", 0, 65535).value_or(8765));
  error_code ec;
  const std::string bind = args.value("bind").value_or("127.0.0.1");
  const asio::ip::address address = asio::ip::make_address(bind, ec);
  if (ec)
    throw UsageError{"--bind expects an IP address such as 127.0.0.1 or ::1, not '" + bind + "'"};
  long long speed = 1000;
  if (auto s = args.value("speed")) {
    if (*s == "max") {
      speed = 0;
    } else {
      const auto cmd = viewer::parse_live_command("speed " + *s);
      if (!cmd)
        throw UsageError{"--speed expects 1.." + std::to_string(viewer::kMaxSpeed) +
                         " or max, not '" + *s + "'"};
      speed = cmd->speed;
    }
  }
  const auto steps = args.integer("steps", 0, kMaxSteps);
  std::optional<Simulation> sim;
  std::int64_t pause_default = 0;
  try {
    sim.emplace(load_world(args, file));
    pause_default = sim->planned_steps();
    if (auto t = args.threads()) sim->set_threads(*t);
    if (sim->auto_method()) {
      const std::string report = sim->choose_method(steps.value_or(sim->planned_steps()));
      std::fprintf(stderr, "%s\n", report.c_str());
    }
  } catch (const InputError& e) {
    print_input_error(e);
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sixmat: error: %s: %s\n", file.c_str(), e.what());
    return kBadInput;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "sixmat: error: %s\n", e.what());
    return kRuntimeFailure;
  }
  install_interrupt_handlers();
  try {
    LiveStart start;
    start.speed = speed;
    start.paused = args.flag("paused");
    start.pause_at = steps.value_or(pause_default);
    serve_live(std::move(*sim), address, port, start);
  } catch (const boost::system::system_error& e) {
    std::fprintf(stderr, "sixmat: error: cannot serve on %s port %u: %s\n", bind.c_str(), port,
                 e.code().message().c_str());
    return kRuntimeFailure;
  }
  return kOk;
}

}  // namespace sixmat::cli
