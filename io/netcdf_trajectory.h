// NetCDF trajectories in the AMBER convention (ambermd.org/netcdf/nctraj.xhtml),
// which OVITO, VMD, MDAnalysis and ASE's NetCDFTrajectory read. A 64-bit
// offset ("CDF-2") file, so that each frame is one record appended at the end
// and only the record count in the header changes in place:
//
//   dimensions  frame (unlimited), atom, spatial = 3, cell_spatial = 3,
//               cell_angular = 3, label = 5, type, name_length, entity,
//               terrain_atom (when the terrain is written once)
//   per frame   time, step, coordinates (frame, atom, spatial),
//               velocities (frame, atom, spatial), cell_lengths (0: no
//               periodic box), cell_angles (90), id (frame, atom)
//   per file    atom_types (atom, part type from 1), entity_id (atom; -1 for
//               the terrain), type_name (type, name_length),
//               entity_name (entity, name_length), terrain_coordinates
//               (terrain_atom, spatial), terrain_types, terrain_id
//
// Lengths and times are the model's numbers as they are; the unit names are
// the convention's ("angstrom", "picosecond"), which its readers require.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sixmat {

/// What a trajectory holds besides its frames; fixed for a run.
struct NetcdfLayout {
  int atoms = 0;                        // particles in every frame
  bool single_precision = false;        // float32 coordinates and velocities
  std::vector<int> types;               // atom_types (atoms), from 1
  std::vector<int> entity_ids;          // entity_id (atoms), -1 for terrain
  std::vector<std::string> type_names;  // type k + 1 is type_names[k]
  std::vector<std::string> entity_names;
  std::vector<double> terrain_positions;  // 3 x terrain particles, written once
  std::vector<int> terrain_types;
  int first_terrain_id = 0;  // the terrain's ids follow the moving particles'
  std::string program_version;
};

class NetcdfTrajectory {
 public:
  /// Creates `open_as` (frames_written == 0) or opens it to append after
  /// its first `frames_written` frames; `shown` names it in messages.
  /// Throws std::runtime_error naming it on failure or when an existing
  /// file holds another layout.
  NetcdfTrajectory(const std::string& open_as, const std::string& shown, NetcdfLayout layout,
                   int frames_written);
  ~NetcdfTrajectory();
  NetcdfTrajectory(const NetcdfTrajectory&) = delete;
  NetcdfTrajectory& operator=(const NetcdfTrajectory&) = delete;

  /// Appends one frame (positions and velocities: 3 x atoms, column-major)
  /// and syncs the file, so that a run that stops leaves only whole frames.
  void write_frame(std::int64_t step, double time, const double* positions,
                   const double* velocities);
  int frames() const { return frames_; }

 private:
  void define();
  void find_variables();
  void check(int status, const char* what) const;

  std::string shown_;
  NetcdfLayout layout_;
  int ncid_ = -1;
  int frames_ = 0;
  int time_ = -1, step_ = -1, coordinates_ = -1, velocities_ = -1, cell_lengths_ = -1,
      cell_angles_ = -1, id_ = -1;
  std::vector<int> ids_;
  std::vector<float> single_;
};

/// True for a trajectory name that selects NetCDF (".nc").
bool is_netcdf_name(const std::filesystem::path& file);

/// Bytes [kNetcdfRecordsAt, kNetcdfRecordsAt + 4) of the file hold its frame
/// count (big-endian), rewritten with every frame; the rest only grows.
inline constexpr std::uint64_t kNetcdfRecordsAt = 4;
inline constexpr std::uint64_t kNetcdfRecordsSize = 4;

/// Sets the frame count of the NetCDF trajectory open on `fd` (read and
/// write) to `frames`: a resumed run cuts the file back to its checkpoint.
/// Throws std::runtime_error naming `shown` when it is no 64-bit offset file.
void set_netcdf_frames(int fd, std::int64_t frames, const std::string& shown);

}  // namespace sixmat
