#include "xyz_reader.h"

#include <charconv>
#include <cstring>
#include <string_view>

#include "bounded_read.h"

namespace sixmat::viz {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// Splits on blanks into `out` (views into `line`).
void split_fields(const std::string& line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && is_space(line[k])) ++k;
    const std::size_t start = k;
    while (k < line.size() && !is_space(line[k])) ++k;
    if (k > start) out.emplace_back(line.data() + start, k - start);
  }
}

bool parse_double(std::string_view s, double& x) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  return ec == std::errc() && ptr == s.data() + s.size();
}

bool parse_int(std::string_view s, long long& x) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

std::vector<std::pair<std::string, std::string>> parse_comment_line(const std::string& line) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && is_space(line[k])) ++k;
    std::string key;
    while (k < line.size() && !is_space(line[k]) && line[k] != '=') key += line[k++];
    if (key.empty()) {
      ++k;
      continue;
    }
    std::string value;
    if (k < line.size() && line[k] == '=') {
      ++k;
      if (k < line.size() && line[k] == '"') {
        ++k;
        while (k < line.size() && line[k] != '"') value += line[k++];
        ++k;  // closing quote
      } else {
        while (k < line.size() && !is_space(line[k])) value += line[k++];
      }
    }
    out.emplace_back(std::move(key), std::move(value));
  }
  return out;
}

namespace {

// Checked before the stream opens it: a FIFO or a device would block or never end.
std::uint64_t trajectory_size(const std::filesystem::path& file) {
  try {
    return regular_file_size(file, "the trajectory");
  } catch (const FileReadError& e) {
    throw XyzError(e.what());
  }
}

}  // namespace

XyzReader::XyzReader(const std::filesystem::path& file, bool follow_terrain_file)
    : file_(file), bytes_(trajectory_size(file)), follow_terrain_file_(follow_terrain_file), in_(file) {
  if (!in_) throw XyzError(file.string() + ": cannot read trajectory: " + std::strerror(errno));
  char magic[3] = {};
  in_.read(magic, sizeof magic);
  if (in_.gcount() == 3 && std::string_view(magic, 3) == "CDF") {
    throw XyzError(file.string() + ": is a NetCDF trajectory; this reads extended XYZ (run the world with "
                   "an .xyz trajectory, or read the NetCDF with OVITO, VMD, MDAnalysis or ASE)");
  }
  in_.clear();
  in_.seekg(0);
}

void XyzReader::fail(const std::string& message) const {
  throw XyzError(file_.string() + ":" + std::to_string(line_number_) + ": " + message);
}

bool XyzReader::read_line() {
  if (!std::getline(in_, line_)) return false;
  ++line_number_;
  return true;
}

int XyzReader::intern(Names& names, std::string_view name) {
  if (names.last >= 0 && names.list[names.last] == name) return names.last;
  std::string key(name);
  auto it = names.index.find(key);
  if (it == names.index.end()) {
    it = names.index.emplace(key, static_cast<int>(names.list.size())).first;
    names.list.push_back(std::move(key));
  }
  names.last = it->second;
  return it->second;
}

XyzReader::Columns XyzReader::parse_properties(const std::string& value) const {
  // name:type:ncols triples, e.g. species:S:1:pos:R:3.
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= value.size()) {
    const std::size_t colon = value.find(':', start);
    parts.push_back(
        value.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() % 3 != 0) fail("Properties='" + value + "' is not a list of name:type:columns");
  Columns c;
  for (std::size_t k = 0; k < parts.size(); k += 3) {
    long long n = 0;
    if (!parse_int(parts[k + 2], n) || n < 1 || n > 64) {
      fail("Properties: '" + parts[k] + "' has a bad column count '" + parts[k + 2] + "'");
    }
    const std::string& name = parts[k];
    const std::string& type = parts[k + 1];
    auto want = [&](int& slot, const char* t, long long cols) {
      if (type != t || n != cols) {
        fail("Properties: '" + name + "' must be " + t + ":" + std::to_string(cols) + ", not " +
             type + ":" + parts[k + 2]);
      }
      slot = c.count;
    };
    if (name == "species")
      want(c.species, "S", 1);
    else if (name == "part")
      want(c.part, "S", 1);
    else if (name == "pos")
      want(c.pos, "R", 3);
    else if (name == "momenta" || name == "vel" || name == "velo")
      want(c.vel, "R", 3);
    else if (name == "entity")
      want(c.entity, "S", 1);
    else if (name == "local")
      want(c.local, "I", 1);
    c.count += static_cast<int>(n);
  }
  if (c.species < 0 || c.pos < 0) fail("Properties='" + value + "' lacks species:S:1 or pos:R:3");
  return c;
}

void XyzReader::load_terrain_file(const std::string& name) {
  // A plain file name beside the trajectory, never a path elsewhere.
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..") {
    terrain_warning_ = file_.string() + ":" + std::to_string(line_number_) + ": terrain_file='" +
                       name + "' is not a file name in the trajectory's folder; no terrain drawn";
    return;
  }
  const std::filesystem::path path = file_.parent_path() / name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    terrain_warning_ = path.string() + ": the trajectory's terrain file is missing (named at " +
                       file_.string() + ":" + std::to_string(line_number_) + "); no terrain drawn";
    return;
  }
  XyzReader sub(path, false);
  XyzFrame first;
  if (!sub.next(first) || sub.terrain().size() == 0) {
    terrain_warning_ = path.string() + ": holds no terrain rows; no terrain drawn";
    return;
  }
  terrain_.pos = sub.terrain().pos;
  terrain_.species.clear();
  for (int sp : sub.terrain().species) terrain_.species.push_back(intern(species_, sub.species_names()[sp]));
  terrain_seen_ = true;
}

bool XyzReader::next(XyzFrame& frame) {
  // The count line; blank lines between or after frames are tolerated.
  do {
    if (!read_line()) return false;
  } while (line_.find_first_not_of(" \t\r") == std::string::npos);
  std::vector<std::string_view> fields;
  split_fields(line_, fields);
  long long count = 0;
  if (fields.size() != 1 || !parse_int(fields[0], count) || count < 0) {
    fail("expected the particle count of frame " + std::to_string(frames_) + ", found '" + line_ +
         "'");
  }
  const long long count_line = line_number_;
  if (!read_line()) fail("frame " + std::to_string(frames_) + " ends before its comment line");

  Columns cols{0, -1, 1, -1, -1, -1, 4};  // plain XYZ: species x y z
  frame = XyzFrame{};
  frame.index = frames_;
  frame.line = count_line;
  frame.step = frames_;
  for (const auto& [key, value] : parse_comment_line(line_)) {
    if (key == "Properties") {
      cols = parse_properties(value);
    } else if (key == "step") {
      long long s = 0;
      if (!parse_int(value, s)) fail("step='" + value + "' is not a whole number");
      frame.step = s;
    } else if (key == "time") {
      if (!parse_double(value, frame.time)) fail("time='" + value + "' is not a number");
    } else if (key == "terrain_file" && follow_terrain_file_ && !terrain_seen_ && terrain_warning_.empty()) {
      load_terrain_file(value);
    }
  }

  // Counted before allocating: each row has cols.count fields of at least
  // one character and a separator, so a count beyond the file's bytes is a
  // lie (3e8 would ask for gigabytes before a row is read).
  if (static_cast<unsigned long long>(count) > bytes_ / (2 * static_cast<std::uint64_t>(cols.count))) {
    fail("frame " + std::to_string(frames_) + " (line " + std::to_string(count_line) + ") claims " +
         std::to_string(count) + " particle rows; the file has only " + std::to_string(bytes_) + " bytes");
  }
  const bool keep_terrain = !terrain_seen_;
  std::vector<double> tp;  // terrain positions of this frame, when kept
  std::vector<int> tspecies;
  frame.pos.resize(3, count);
  frame.vel.setZero(3, count);
  frame.species.reserve(count);
  int n = 0;
  for (long long row = 0; row < count; ++row) {
    if (!read_line()) {
      fail("frame " + std::to_string(frames_) + " (line " + std::to_string(count_line) +
           ") ends after " + std::to_string(row) + " of its " + std::to_string(count) +
           " particle rows");
    }
    split_fields(line_, fields);
    if (static_cast<int>(fields.size()) != cols.count) {
      fail("expected " + std::to_string(cols.count) + " columns, found " +
           std::to_string(fields.size()));
    }
    const int sp = intern(species_, fields[cols.part >= 0 ? cols.part : cols.species]);
    double x[3], v[3] = {0, 0, 0};
    for (int d = 0; d < 3; ++d) {
      if (!parse_double(fields[cols.pos + d], x[d])) {
        fail("position '" + std::string(fields[cols.pos + d]) + "' is not a number");
      }
      if (cols.vel >= 0 && !parse_double(fields[cols.vel + d], v[d])) {
        fail("velocity '" + std::string(fields[cols.vel + d]) + "' is not a number");
      }
    }
    if (species_.list[sp] == "terrain") {
      if (keep_terrain) {
        tp.insert(tp.end(), x, x + 3);
        tspecies.push_back(sp);
      }
      continue;
    }
    frame.pos.col(n) = Eigen::Vector3d(x[0], x[1], x[2]);
    frame.vel.col(n) = Eigen::Vector3d(v[0], v[1], v[2]);
    frame.species.push_back(sp);
    frame.entity.push_back(cols.entity >= 0 ? intern(entities_, fields[cols.entity]) : -1);
    long long local = row;
    if (cols.local >= 0 && !parse_int(fields[cols.local], local)) {
      fail("local index '" + std::string(fields[cols.local]) + "' is not a whole number");
    }
    frame.local.push_back(static_cast<int>(local));
    ++n;
  }
  frame.pos.conservativeResize(3, n);
  frame.vel.conservativeResize(3, n);
  if (keep_terrain && !tspecies.empty()) {
    terrain_.pos = Eigen::Map<const Eigen::Matrix3Xd>(tp.data(), 3, tspecies.size());
    terrain_.species = std::move(tspecies);
    terrain_seen_ = true;
  }
  ++frames_;
  return true;
}

int XyzReader::count_frames(const std::filesystem::path& file) {
  trajectory_size(file);
  std::ifstream in(file);
  if (!in) throw XyzError(file.string() + ": cannot read trajectory: " + std::strerror(errno));
  std::string line;
  long long line_number = 0;
  int frames = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    long long count = 0;
    std::vector<std::string_view> fields;
    split_fields(line, fields);
    if (fields.size() != 1 || !parse_int(fields[0], count) || count < 0) {
      throw XyzError(file.string() + ":" + std::to_string(line_number) +
                     ": expected the particle count of frame " + std::to_string(frames));
    }
    for (long long k = 0; k < count + 1; ++k) {
      if (!std::getline(in, line)) {
        throw XyzError(file.string() + ":" + std::to_string(line_number) + ": frame " +
                       std::to_string(frames) + " is cut short");
      }
    }
    line_number += count + 1;
    ++frames;
  }
  return frames;
}

}  // namespace sixmat::viz
