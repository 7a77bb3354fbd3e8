// Trajectories, one frame per call, flushed at once, so a run that stops
// leaves only whole frames. The file's extension picks the format
// (docs/pictures.md): ".nc" NetCDF in the AMBER convention (io/netcdf_trajectory.h),
// anything else extended XYZ, readable by ASE and OVITO.
//
// Every frame holds the same particles, the moving ones:
//
//   <moving>
//   Properties=species:S:1:pos:R:3:velo:R:3:momenta:R:3:masses:R:1:id:I:1:radius:R:1:
//     part_id:I:1:part:S:1:entity_id:I:1:entity:S:1:local:I:1
//     step=.. time=.. terrain=F terrain_file=<name>_terrain.xyz pbc="F F F"
//   He <x> <y> <z> <vx> <vy> <vz> <vx> <vy> <vz> 1 <id> 1 <part_id> <part> <entity_id> <entity> <local>
//
// Numbers are written in the fewest digits that read back to the same
// double (std::to_chars), so a frame holds the state to the bit.
//
// Each part of the world has a type (part_id, from 1, in order of first
// appearance; the terrain's last) and a chemical symbol as its species (type
// 1 H, 2 He, ...): OVITO colours particle types by species, ASE's symbols
// differ by part. The velocities are written twice, as OVITO's `velo` and
// ASE's `momenta` with unit `masses` (ASE's get_velocities() divides the
// momenta by the masses); no single column name serves both readers.
//
// The terrain goes once into <name>_terrain.xyz beside it (same columns, ids
// continuing after the moving particles; entity_id -1), or into every frame
// with terrain_every_frame. A NetCDF trajectory holds the terrain once in
// variables of its own.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sixmat/export.h"
#include "sixmat/simulation.h"

namespace sixmat {

class NetcdfTrajectory;

struct TrajectoryOptions {
  bool terrain_every_frame = false;
  bool single_precision = false;  // NetCDF only: float32 coordinates and velocities
};

class SIXMAT_API TrajectoryWriter {
 public:
  /// Opens `file` for writing; terrain goes into terrain_file() once (at the
  /// first frame) unless terrain_every_frame. Throws std::runtime_error
  /// naming the file on failure. With frames_written > 0 the file already
  /// holds that many frames (a resumed run): new frames are appended and the
  /// terrain file is left as it is.
  TrajectoryWriter(const std::filesystem::path& file, bool terrain_every_frame,
                   int frames_written = 0);
  TrajectoryWriter(const std::filesystem::path& file, TrajectoryOptions options,
                   int frames_written = 0);
  /// The same over a descriptor already open for writing (a run opens its
  /// outputs without following links); `file` names it in
  /// messages. Takes ownership of `fd`.
  TrajectoryWriter(int fd, const std::filesystem::path& file, bool terrain_every_frame, int frames_written);
  TrajectoryWriter(int fd, const std::filesystem::path& file, TrajectoryOptions options,
                   int frames_written);
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  /// Appends the simulation's current state as one frame.
  void write_frame(const Simulation& sim);
  int frames() const { return frames_; }
  /// <stem>_terrain<ext> beside an XYZ trajectory (written only when the
  /// world has terrain and terrain_every_frame is off).
  const std::filesystem::path& terrain_file() const { return terrain_file_; }
  /// True once the terrain file has been written by this writer.
  bool wrote_terrain_file() const { return wrote_terrain_; }

 private:
  struct Parts {
    std::vector<int> type;              // per particle, from 1
    std::vector<int> entity;            // per particle, -1 for terrain
    std::vector<std::string> names;     // type k + 1 is names[k]
  };
  void write_terrain_file(const Simulation& sim);
  void open_netcdf(const Simulation& sim);
  const Parts& parts(const Simulation& sim);

  std::filesystem::path file_, terrain_file_;
  std::FILE* out_ = nullptr;
  int fd_ = -1;  // a NetCDF trajectory's descriptor until its first frame opens it
  TrajectoryOptions options_;
  bool netcdf_ = false;
  bool wrote_terrain_ = false;
  int frames_ = 0;
  std::string buffer_;
  std::unique_ptr<Parts> parts_;
  std::unique_ptr<NetcdfTrajectory> nc_;
  std::vector<double> velocities_;
};

/// The terrain file of trajectory `file`: <stem>_terrain<ext> in its folder.
SIXMAT_API std::filesystem::path trajectory_terrain_file(const std::filesystem::path& file);

/// True when `file` names a NetCDF trajectory (".nc").
SIXMAT_API bool is_netcdf_trajectory(const std::filesystem::path& file);

/// A NetCDF trajectory rewrites bytes [kNetcdfFrameCountAt, +kNetcdfFrameCountSize),
/// its frame count, with every frame; the rest of the file only grows.
inline constexpr std::uint64_t kNetcdfFrameCountAt = 4;
inline constexpr std::uint64_t kNetcdfFrameCountSize = 4;

/// Sets the frame count of the NetCDF trajectory open on `fd` (read and
/// write): a resumed run cuts the file back to its checkpoint's frames.
/// Throws std::runtime_error naming `shown` when the file is no NetCDF trajectory.
SIXMAT_API void set_netcdf_trajectory_frames(int fd, std::int64_t frames, const std::string& shown);

}  // namespace sixmat
