#include "sixmat/trajectory_writer.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include "file_write.h"
#include "element_symbols.h"
#include "netcdf_trajectory.h"

namespace sixmat {

namespace {

constexpr const char* kProperties =
    "Properties=species:S:1:pos:R:3:velo:R:3:momenta:R:3:masses:R:1:id:I:1:radius:R:1:"
    "part_id:I:1:part:S:1:entity_id:I:1:entity:S:1:local:I:1";

/// A comment-line value, quoted when it holds a blank or a quote would be needed.
std::string comment_value(const std::string& s) {
  if (!s.empty() && s.find_first_of(" \t\"=") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c != '"') out += c;
  }
  return out + "\"";
}

/// x in the fewest digits that read back to the same double: the file holds
/// the state to the bit, like --dump-state (at most 24 characters).
char* put_number(char* at, double x) { return std::to_chars(at, at + 25, x).ptr; }

char* put_int(char* at, long long x) { return std::to_chars(at, at + 21, x).ptr; }

char* put_text(char* at, std::string_view s) {
  std::memcpy(at, s.data(), s.size());
  return at + s.size();
}

void write_all(std::FILE* f, const std::string& bytes, const std::filesystem::path& file) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size() || std::fflush(f) != 0) {
    throw std::runtime_error(file.string() +
                             ": writing the trajectory failed: " + std::strerror(errno));
  }
}

}  // namespace

std::filesystem::path trajectory_terrain_file(const std::filesystem::path& file) {
  return file.parent_path() / (file.stem().string() + "_terrain" + file.extension().string());
}

bool is_netcdf_trajectory(const std::filesystem::path& file) { return is_netcdf_name(file); }

static_assert(kNetcdfFrameCountAt == kNetcdfRecordsAt &&
              kNetcdfFrameCountSize == kNetcdfRecordsSize);

void set_netcdf_trajectory_frames(int fd, std::int64_t frames, const std::string& shown) {
  set_netcdf_frames(fd, frames, shown);
}

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& file, bool terrain_every_frame,
                                   int frames_written)
    : TrajectoryWriter(file, TrajectoryOptions{terrain_every_frame, false}, frames_written) {}

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& file, TrajectoryOptions options,
                                   int frames_written)
    // Opened as every output is (support/file_write.h): never through a link,
    // never into a FIFO or device.
    : TrajectoryWriter(open_file_for_writing(file, frames_written > 0), file, options, frames_written) {}

TrajectoryWriter::TrajectoryWriter(int fd, const std::filesystem::path& file,
                                   bool terrain_every_frame, int frames_written)
    : TrajectoryWriter(fd, file, TrajectoryOptions{terrain_every_frame, false}, frames_written) {}

TrajectoryWriter::TrajectoryWriter(int fd, const std::filesystem::path& file,
                                   TrajectoryOptions options, int frames_written)
    : file_(file),
      terrain_file_(trajectory_terrain_file(file)),
      options_(options),
      netcdf_(is_netcdf_name(file)),
      frames_(frames_written) {
  if (netcdf_) {
    fd_ = fd;
    return;
  }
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
  if (fd_ >= 0) ::close(fd_);
}

const TrajectoryWriter::Parts& TrajectoryWriter::parts(const Simulation& sim) {
  if (parts_) return *parts_;
  auto p = std::make_unique<Parts>();
  const int n = sim.particles(), moving = sim.moving();
  p->type.resize(static_cast<std::size_t>(n));
  p->entity.resize(static_cast<std::size_t>(n), -1);
  std::unordered_map<std::string, int> index;
  for (int g = 0; g < moving; ++g) {
    const std::string name = sim.species(g);
    auto [it, fresh] = index.emplace(name, static_cast<int>(p->names.size()) + 1);
    if (fresh) p->names.push_back(name);
    p->type[static_cast<std::size_t>(g)] = it->second;
    p->entity[static_cast<std::size_t>(g)] = sim.entity_of(g);
  }
  if (n > moving) {
    p->names.push_back("terrain");
    for (int g = moving; g < n; ++g)
      p->type[static_cast<std::size_t>(g)] = static_cast<int>(p->names.size());
  }
  parts_ = std::move(p);
  return *parts_;
}

namespace {

/// Rows [first, last) of the world as extended XYZ rows, appended to `out`.
void append_rows(std::string& out, const Simulation& sim, const std::vector<int>& type,
                 const std::vector<std::string>& names, int first, int last) {
  const auto p = sim.positions();
  const auto v = sim.velocities();
  const int moving_rows = sim.moving();
  const std::string terrain = "terrain";
  const auto& entities = sim.entities();
  std::size_t longest = terrain.size();
  for (const auto& n : names) longest = std::max(longest, n.size());
  for (const auto& e : entities) longest = std::max(longest, e.name.size());
  // 9 numbers of at most 25 bytes, 6 integers of at most 21, two names, the symbol and blanks.
  const std::size_t row_bound = 9 * 25 + 6 * 21 + 2 * longest + 32;
  std::size_t used = out.size();
  out.resize(used + static_cast<std::size_t>(last - first) * row_bound);
  char* at = out.data() + used;
  for (int g = first; g < last; ++g) {
    const bool moving = g < moving_rows;
    const int entity = moving ? sim.entity_of(g) : -1;
    const ComponentInfo* e = moving ? &entities[static_cast<std::size_t>(entity)] : nullptr;
    const int t = type[static_cast<std::size_t>(g)];
    at = put_text(at, element_symbol(t));
    for (int d = 0; d < 3; ++d) {
      *at++ = ' ';
      at = put_number(at, p(d, g));
    }
    char* velo = at;
    for (int d = 0; d < 3; ++d) {
      *at++ = ' ';
      at = put_number(at, moving ? v(d, g) : 0.0);
    }
    const std::size_t velo_size = static_cast<std::size_t>(at - velo);
    std::memmove(at, velo, velo_size);  // momenta: the velocities again (unit masses)
    at += velo_size;
    at = put_text(at, " 1 ");
    at = put_int(at, g);
    at = put_text(at, " 1 ");
    at = put_int(at, t);
    *at++ = ' ';
    at = put_text(at, names[static_cast<std::size_t>(t - 1)]);
    *at++ = ' ';
    at = put_int(at, entity);
    *at++ = ' ';
    at = put_text(at, moving ? e->name : terrain);
    *at++ = ' ';
    at = put_int(at, moving ? g - e->first : g - moving_rows);
    *at++ = '\n';
  }
  out.resize(static_cast<std::size_t>(at - out.data()));
}

std::string comment_line(const Simulation& sim, const char* terrain) {
  char line[160];
  std::snprintf(line, sizeof line, " step=%lld time=%.17g terrain=%s",
                static_cast<long long>(sim.step_count()), sim.step_count() * sim.time_step(),
                terrain);
  return kProperties + std::string(line);
}

}  // namespace

void TrajectoryWriter::write_terrain_file(const Simulation& sim) {
  const Parts& pt = parts(sim);
  std::string text = std::to_string(sim.particles() - sim.moving()) + "\n";
  text += comment_line(sim, "T") + " pbc=\"F F F\"\n";
  append_rows(text, sim, pt.type, pt.names, sim.moving(), sim.particles());
  // Whole and atomic, never through a link nor over a FIFO (support/file_write.h).
  write_file_durably(terrain_file_, text);
  wrote_terrain_ = true;
}

void TrajectoryWriter::open_netcdf(const Simulation& sim) {
  const Parts& pt = parts(sim);
  const bool has_terrain = sim.particles() > sim.moving();
  const int count = options_.terrain_every_frame ? sim.particles() : sim.moving();
  NetcdfLayout l;
  l.atoms = count;
  l.single_precision = options_.single_precision;
  l.types.assign(pt.type.begin(), pt.type.begin() + count);
  l.entity_ids.assign(pt.entity.begin(), pt.entity.begin() + count);
  l.type_names = pt.names;
  for (const auto& e : sim.entities()) l.entity_names.push_back(e.name);
  if (has_terrain && !options_.terrain_every_frame) {
    const auto p = sim.positions();
    l.terrain_positions.assign(p.data() + 3 * static_cast<std::ptrdiff_t>(sim.moving()),
                               p.data() + 3 * static_cast<std::ptrdiff_t>(sim.particles()));
    l.terrain_types.assign(pt.type.begin() + sim.moving(), pt.type.end());
    l.first_terrain_id = sim.moving();
  }
#ifdef SIXMAT_VERSION
  l.program_version = SIXMAT_VERSION;
#endif
  // A run's descriptor was opened without following links; the library
  // opens files by name, so it is handed the descriptor's own name.
  std::string open_as = file_.string();
  if (fd_ >= 0) open_as = "/proc/self/fd/" + std::to_string(fd_);
  nc_ = std::make_unique<NetcdfTrajectory>(open_as, file_.string(), std::move(l), frames_);
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void TrajectoryWriter::write_frame(const Simulation& sim) {
  const bool has_terrain = sim.particles() > sim.moving();
  if (netcdf_) {
    if (!nc_) open_netcdf(sim);
    const int count = options_.terrain_every_frame ? sim.particles() : sim.moving();
    const double* v = sim.velocities().data();
    if (count > sim.moving()) {
      // The terrain rows read as at rest, as in the XYZ trajectory.
      velocities_.assign(v, v + 3 * static_cast<std::size_t>(sim.moving()));
      velocities_.resize(3 * static_cast<std::size_t>(count), 0.0);
      v = velocities_.data();
    }
    nc_->write_frame(sim.step_count(), sim.step_count() * sim.time_step(), sim.positions().data(),
                     v);
    ++frames_;
    return;
  }
  const bool separate = has_terrain && !options_.terrain_every_frame;
  if (separate && frames_ == 0) write_terrain_file(sim);
  const Parts& pt = parts(sim);
  const int count = options_.terrain_every_frame ? sim.particles() : sim.moving();
  buffer_.clear();  // keeps its room: a frame's text is megabytes for a large world
  buffer_ += std::to_string(count) + "\n";
  buffer_ += comment_line(sim, options_.terrain_every_frame && has_terrain ? "T" : "F");
  if (separate) buffer_ += " terrain_file=" + comment_value(terrain_file_.filename().string());
  buffer_ += " pbc=\"F F F\"\n";
  append_rows(buffer_, sim, pt.type, pt.names, 0, count);
  write_all(out_, buffer_, file_);
  ++frames_;
}

}  // namespace sixmat
