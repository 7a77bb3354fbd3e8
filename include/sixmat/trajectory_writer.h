// Extended XYZ trajectories (readable by ASE and OVITO): one frame per call,
// flushed at once, so a run that stops leaves only whole frames.
//
// Every frame holds the same particles, the moving ones (docs/pictures.md):
//
//   <moving>
//   Properties=species:S:1:pos:R:3:momenta:R:3:id:I:1:radius:R:1:part:S:1:entity:S:1:local:I:1
//     step=.. time=.. terrain=F terrain_file=<name>_terrain.xyz pbc="F F F"
//   X <x> <y> <z> <vx> <vy> <vz> <id> 1 <part> <entity> <local>
//
// The terrain goes once into <name>_terrain.xyz beside it (same columns, ids
// continuing after the moving particles), or into every frame with
// terrain_every_frame. Particles have unit mass, so momenta are the
// velocities: ASE's get_velocities() divides momenta by the masses, and the
// dummy element X has mass 1.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include "sixmat/export.h"
#include "sixmat/simulation.h"

namespace sixmat {

class SIXMAT_API TrajectoryWriter {
 public:
  /// Opens `file` for writing; terrain goes into terrain_file() once (at the
  /// first frame) unless terrain_every_frame. Throws std::runtime_error
  /// naming the file on failure. With frames_written > 0 the file already
  /// holds that many frames (a resumed run): new frames are appended and the
  /// terrain file is left as it is.
  TrajectoryWriter(const std::filesystem::path& file, bool terrain_every_frame,
                   int frames_written = 0);
  /// The same over a descriptor already open for writing (a run opens its
  /// outputs without following links); `file` names it in
  /// messages. Takes ownership of `fd`.
  TrajectoryWriter(int fd, const std::filesystem::path& file, bool terrain_every_frame, int frames_written);
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  /// Appends the simulation's current state as one frame.
  void write_frame(const Simulation& sim);
  int frames() const { return frames_; }
  /// <stem>_terrain<ext> beside the trajectory (written only when the world
  /// has terrain and terrain_every_frame is off).
  const std::filesystem::path& terrain_file() const { return terrain_file_; }
  /// True once the terrain file has been written by this writer.
  bool wrote_terrain_file() const { return wrote_terrain_; }

 private:
  void write_terrain_file(const Simulation& sim);

  std::filesystem::path file_, terrain_file_;
  std::FILE* out_ = nullptr;
  bool terrain_every_frame_;
  bool wrote_terrain_ = false;
  int frames_ = 0;
  std::string buffer_;
};

/// The terrain file of trajectory `file`: <stem>_terrain<ext> in its folder.
SIXMAT_API std::filesystem::path trajectory_terrain_file(const std::filesystem::path& file);

}  // namespace sixmat
