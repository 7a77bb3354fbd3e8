// Cost and size of a trajectory frame, NetCDF against extended XYZ, in one
// run: the same moving world written frame by frame through
// TrajectoryWriter (the path `sixmat run` takes) into each format in turn.
// Prints a Markdown table: per frame the seconds and bytes of each format
// and their ratios (NetCDF / XYZ), the best of several rounds.
//
// usage: trajectory_bench [WORLD] [FRAMES] [xyz|nc]   (default worlds/crowd_100.toml, 20, both)
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "sixmat/simulation.h"
#include "sixmat/trajectory_writer.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Figures {
  double seconds = 1e300;  // per frame, best round
  double bytes = 0;        // per frame
};

void measure(const sixmat::Simulation& sim, const std::filesystem::path& file, int frames,
             Figures& f) {
  std::filesystem::remove(file);
  sixmat::TrajectoryWriter w(file, sixmat::TrajectoryOptions{});
  w.write_frame(sim);  // the header and the terrain, once: not a frame's cost
  const auto first = std::filesystem::file_size(file);
  const auto t0 = Clock::now();
  for (int k = 0; k < frames; ++k) w.write_frame(sim);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count() / frames;
  f.seconds = std::min(f.seconds, s);
  f.bytes = static_cast<double>(std::filesystem::file_size(file) - first) / frames;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path world =
      argc > 1 ? std::filesystem::path(argv[1])
               : std::filesystem::path(SIXMAT_WORLDS_DIR) / "crowd_100.toml";
  const int frames = argc > 2 ? std::max(1, std::atoi(argv[2])) : 20;
  sixmat::LoadOptions o;
  o.threads = 1;
  sixmat::Simulation sim = sixmat::Simulation::load(world, o);
  sim.step(20);  // moving: velocities and positions of every digit
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("sixmat_trajectory_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Figures xyz, nc;
  const std::string only = argc > 3 ? argv[3] : "";  // "xyz" or "nc": one format, for a profile
  for (int round = 0; round < 3; ++round) {
    if (only != "nc") measure(sim, dir / "frames.xyz", frames, xyz);
    if (only != "xyz") measure(sim, dir / "frames.nc", frames, nc);
  }
  std::filesystem::remove_all(dir);
  std::printf(
      "| %s: %d moving particles, %d frames, best of 3 | XYZ | NetCDF float64 | NetCDF / XYZ |\n",
      world.filename().c_str(), sim.moving(), frames);
  std::printf("|---|---|---|---|\n");
  std::printf("| ms per frame | %.3f | %.3f | %.1f%% |\n", xyz.seconds * 1e3, nc.seconds * 1e3,
              100.0 * nc.seconds / xyz.seconds);
  std::printf("| bytes per frame | %.0f | %.0f | %.1f%% |\n", xyz.bytes, nc.bytes,
              100.0 * nc.bytes / xyz.bytes);
  std::printf("| bytes per particle-frame | %.1f | %.1f | |\n", xyz.bytes / sim.moving(),
              nc.bytes / sim.moving());
  return 0;
}
