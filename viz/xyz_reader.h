// Reading extended XYZ trajectories as sixmat writes them (trajectory_writer.h):
// one frame at a time, so a long run's file never has to fit in memory.
//
//   <count>
//   Properties=species:S:1:pos:R:3:velo:R:3:momenta:R:3:masses:R:1:id:I:1:radius:R:1:
//     part_id:I:1:part:S:1:entity_id:I:1:entity:S:1:local:I:1
//     step=.. time=.. terrain=F terrain_file=<name>_terrain.xyz ..
//   He <x> <y> <z> <vx> <vy> <vz> <vx> <vy> <vz> 1 <id> 1 <part_id> <part> <entity_id> <entity> <local>
//
// Columns are found by name from Properties, so other extended XYZ files with
// at least species and pos read too, and so do sixmat's older files.
// Velocities are read from `momenta` (sixmat's particles have unit mass),
// `vel` (files before the momenta column) or `velo`. When a `part:S:1`
// column is present it names the particle's kind instead of species (so that
// species can hold a chemical symbol, as ASE requires). The terrain is read
// from the file a frame's `terrain_file=` names (a plain name in the same
// folder), or from terrain rows (kind "terrain") in the frames: in every
// frame, or in the first frame only as older files have it. The reader keeps
// the first terrain it sees and hands it out with every frame. A NetCDF
// trajectory is refused with a message that says so.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace sixmat::viz {

/// A malformed file: the message starts with `file:line: `.
class XyzError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The moving particles of one frame (rows other than terrain, in file order).
struct XyzFrame {
  int index = 0;             // 0 for the file's first frame
  long long line = 0;        // line of the frame's count, for messages
  std::int64_t step = 0;     // step=; the frame index when absent
  double time = 0.0;         // time=; 0 when absent
  Eigen::Matrix3Xd pos;      // positions (3 x n)
  Eigen::Matrix3Xd vel;      // velocities (3 x n); zero when the file has none
  std::vector<int> species;  // kind (part, else species): index into XyzReader::species_names() (n)
  std::vector<int> entity;   // index into XyzReader::entity_names() (n); -1 when absent
  std::vector<int> local;    // local index in the entity's block (n); row number when absent
  int size() const { return static_cast<int>(pos.cols()); }
};

/// Static terrain rows, as first seen.
struct XyzTerrain {
  Eigen::Matrix3Xd pos;      // positions (3 x n)
  std::vector<int> species;  // index into XyzReader::species_names() (n)
  int size() const { return static_cast<int>(pos.cols()); }
};

class XyzReader {
 public:
  /// Opens `file`; throws XyzError naming it when it cannot be read or is
  /// no regular file (a FIFO is refused, not waited on). A reader of a
  /// terrain file (`follow_terrain_file` false) takes no terrain_file= of
  /// its own, so a file that names itself is read once.
  explicit XyzReader(const std::filesystem::path& file, bool follow_terrain_file = true);

  /// Reads the next frame into `frame`; false at the end of the file.
  /// Throws XyzError with file:line on a malformed or truncated frame.
  bool next(XyzFrame& frame);

  /// Terrain of the first frame that had any (empty before it is read).
  const XyzTerrain& terrain() const { return terrain_; }
  /// Names interned so far: species, then entity names, in order of first appearance.
  const std::vector<std::string>& species_names() const { return species_.list; }
  const std::vector<std::string>& entity_names() const { return entities_.list; }
  const std::filesystem::path& file() const { return file_; }
  int frames_read() const { return frames_; }
  /// Why the terrain is missing although a frame named its file ("" when not).
  const std::string& terrain_warning() const { return terrain_warning_; }

  /// Number of frames in `file`, counted by skipping rows without parsing them.
  static int count_frames(const std::filesystem::path& file);

 private:
  struct Columns {
    int species = -1, part = -1, pos = -1, vel = -1, entity = -1, local = -1;
    int count = 0;  // whitespace-separated fields per row
  };
  [[noreturn]] void fail(const std::string& message) const;
  void load_terrain_file(const std::string& name);
  bool read_line();
  Columns parse_properties(const std::string& value) const;
  struct Names {
    std::vector<std::string> list;
    std::unordered_map<std::string, int> index;
    int last = -1;  // rows of one entity are contiguous: the last hit is checked first
  };
  static int intern(Names& names, std::string_view name);

  std::filesystem::path file_;
  std::uint64_t bytes_ = 0;  // the file's size when opened: no frame holds more rows than fit in it
  bool follow_terrain_file_ = true;
  std::ifstream in_;
  std::string line_;
  long long line_number_ = 0;
  int frames_ = 0;
  XyzTerrain terrain_;
  bool terrain_seen_ = false;
  std::string terrain_warning_;
  Names species_, entities_;
};

/// The `key=value` pairs of an extended XYZ comment line, quotes removed.
std::vector<std::pair<std::string, std::string>> parse_comment_line(const std::string& line);

}  // namespace sixmat::viz
