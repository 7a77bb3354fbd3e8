#include "sixmat/trajectory_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "file_write.h"

namespace sixmat {

namespace {

constexpr const char* kProperties =
    "Properties=species:S:1:pos:R:3:momenta:R:3:id:I:1:radius:R:1:part:S:1:entity:S:1:local:I:1";

/// A comment-line value, quoted when it holds a blank or a quote would be needed.
std::string comment_value(const std::string& s) {
  if (!s.empty() && s.find_first_of(" \t\"=") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c != '"') out += c;
  }
  return out + "\"";
}

/// Rows [first, last) of the world as extended XYZ rows, appended to `out`.
void append_rows(std::string& out, const Simulation& sim, int first, int last) {
  const auto p = sim.positions();
  const auto v = sim.velocities();
  const int moving_rows = sim.moving();
  const std::string terrain = "terrain";
  char line[512];
  for (int g = first; g < last; ++g) {
    const bool moving = g < moving_rows;
    const ComponentInfo* e = moving ? &sim.entities()[sim.entity_of(g)] : nullptr;
    const std::string& name = moving ? e->name : terrain;
    const int local = moving ? g - e->first : g - moving_rows;
    // ASE reads `species` as chemical symbols, so it holds the dummy element
    // X and the part ("inchworm_leg") has a column of its own. Unit masses:
    // the momenta are the velocities.
    std::snprintf(line, sizeof line, "X %.10g %.10g %.10g %.10g %.10g %.10g %d 1 %s %s %d\n",
                  p(0, g), p(1, g), p(2, g), moving ? v(0, g) : 0.0,
                  moving ? v(1, g) : 0.0, moving ? v(2, g) : 0.0, g,
                  moving ? sim.species(g).c_str() : terrain.c_str(), name.c_str(), local);
    out += line;
  }
}

void write_all(std::FILE* f, const std::string& bytes, const std::filesystem::path& file) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size() || std::fflush(f) != 0) {
    throw std::runtime_error(file.string() + ": writing the trajectory failed: " + std::strerror(errno));
  }
}

}  // namespace

std::filesystem::path trajectory_terrain_file(const std::filesystem::path& file) {
  return file.parent_path() / (file.stem().string() + "_terrain" + file.extension().string());
}

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& file, bool terrain_every_frame,
                                   int frames_written)
    : file_(file),
      terrain_file_(trajectory_terrain_file(file)),
      terrain_every_frame_(terrain_every_frame),
      frames_(frames_written) {
  out_ = std::fopen(file.c_str(), frames_written > 0 ? "ab" : "wb");
  if (!out_) throw std::runtime_error(file.string() + ": cannot write trajectory: " + std::strerror(errno));
}

TrajectoryWriter::TrajectoryWriter(int fd, const std::filesystem::path& file, bool terrain_every_frame,
                                   int frames_written)
    : file_(file),
      terrain_file_(trajectory_terrain_file(file)),
      terrain_every_frame_(terrain_every_frame),
      frames_(frames_written) {
  // The descriptor was opened truncated or for appending: "a" never seeks back.
  out_ = ::fdopen(fd, "a");
  if (!out_) {
    const int err = errno;
    ::close(fd);
    throw std::runtime_error(file.string() + ": cannot write trajectory: " + std::strerror(err));
  }
}

TrajectoryWriter::~TrajectoryWriter() {
  if (out_) std::fclose(out_);
}

void TrajectoryWriter::write_terrain_file(const Simulation& sim) {
  std::string text = std::to_string(sim.particles() - sim.moving()) + "\n";
  char line[512];
  std::snprintf(line, sizeof line, "%s step=%lld time=%.17g terrain=T pbc=\"F F F\"\n", kProperties,
                static_cast<long long>(sim.step_count()), sim.step_count() * sim.time_step());
  text += line;
  append_rows(text, sim, sim.moving(), sim.particles());
  // Whole and atomic, never through a link nor over a FIFO (support/file_write.h).
  write_file_durably(terrain_file_, text);
  wrote_terrain_ = true;
}

void TrajectoryWriter::write_frame(const Simulation& sim) {
  const bool has_terrain = sim.particles() > sim.moving();
  const bool separate = has_terrain && !terrain_every_frame_;
  if (separate && frames_ == 0) write_terrain_file(sim);
  const int count = terrain_every_frame_ ? sim.particles() : sim.moving();
  buffer_.clear();
  char line[512];
  std::snprintf(line, sizeof line, "%d\n", count);
  buffer_ += line;
  std::snprintf(line, sizeof line, "%s step=%lld time=%.17g terrain=%s", kProperties,
                static_cast<long long>(sim.step_count()), sim.step_count() * sim.time_step(),
                terrain_every_frame_ && has_terrain ? "T" : "F");
  buffer_ += line;
  if (separate) buffer_ += " terrain_file=" + comment_value(terrain_file_.filename().string());
  buffer_ += " pbc=\"F F F\"\n";
  append_rows(buffer_, sim, 0, count);
  write_all(out_, buffer_, file_);
  ++frames_;
}

}  // namespace sixmat
