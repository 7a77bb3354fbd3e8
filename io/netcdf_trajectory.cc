#include "netcdf_trajectory.h"

#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace sixmat {

namespace {

// The library's I/O buffer, and the frame size (particles) from which frames
// bypass it (trajectory_bench and callgrind: 6,200 particles cost 0.6 ms a
// frame through the buffer, 0.1 ms past it; 62 particles take fewer system
// calls through it).
constexpr std::size_t kChunkBytes = std::size_t{1} << 20;
constexpr int kDirectAtoms = 2000;

constexpr const char* kUnitsNote =
    "sixmat model units: lengths and times are the model's numbers; the unit names are the "
    "AMBER convention's";

void put_text(int ncid, int var, const char* name, const std::string& text, int& status) {
  if (status == NC_NOERR) status = nc_put_att_text(ncid, var, name, text.size(), text.c_str());
}

/// Names as a (count, width) char array, each padded with NULs.
std::vector<char> name_table(const std::vector<std::string>& names, std::size_t width) {
  std::vector<char> out(names.size() * width, '\0');
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::copy_n(names[k].data(), std::min(width, names[k].size()), out.data() + k * width);
  }
  return out;
}

/// The float of x, infinite beyond float's range (a plain cast is undefined there).
float narrow(double x) {
  if (x > FLT_MAX) return std::numeric_limits<float>::infinity();
  if (x < -FLT_MAX) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(x);
}

}  // namespace

bool is_netcdf_name(const std::filesystem::path& file) { return file.extension() == ".nc"; }

NetcdfTrajectory::NetcdfTrajectory(const std::string& open_as, const std::string& shown,
                                   NetcdfLayout layout, int frames_written)
    : shown_(shown), layout_(std::move(layout)), frames_(frames_written) {
  if (layout_.atoms <= 0) {
    throw std::runtime_error(shown_ +
                             ": a NetCDF trajectory needs moving particles; the world has none");
  }
  ids_.resize(static_cast<std::size_t>(layout_.atoms));
  for (int a = 0; a < layout_.atoms; ++a) ids_[static_cast<std::size_t>(a)] = a;
  // Large frames go straight to the file (NC_SHARE: no page buffer to read
  // back, fill and copy); small ones through the library's buffer, a few
  // system calls a frame. The bytes are the same either way.
  const int io = layout_.atoms >= kDirectAtoms ? NC_SHARE : 0;
  if (frames_written == 0) {
    std::size_t chunk = kChunkBytes;
    check(nc__create(open_as.c_str(), NC_CLOBBER | NC_64BIT_OFFSET | io, 0, &chunk, &ncid_),
          "cannot write trajectory");
  } else {
    std::size_t chunk = kChunkBytes;
    check(nc__open(open_as.c_str(), NC_WRITE | io, &chunk, &ncid_),
          "cannot open the trajectory to continue");
  }
  try {
    if (frames_written == 0) {
      define();
    } else {
      int old = 0;
      check(nc_set_fill(ncid_, NC_NOFILL, &old), "cannot open the trajectory to continue");
      find_variables();
    }
  } catch (...) {
    nc_close(ncid_);  // no destructor runs for a constructor that throws
    ncid_ = -1;
    throw;
  }
}

NetcdfTrajectory::~NetcdfTrajectory() {
  if (ncid_ >= 0) nc_close(ncid_);
}

void NetcdfTrajectory::check(int status, const char* what) const {
  if (status != NC_NOERR)
    throw std::runtime_error(shown_ + ": " + what + ": " + nc_strerror(status));
}

void NetcdfTrajectory::define() {
  const NetcdfLayout& l = layout_;
  const char* fail = "cannot define the NetCDF trajectory";
  int old = 0;
  check(nc_set_fill(ncid_, NC_NOFILL, &old), fail);
  std::size_t width = 1;
  for (const auto& n : l.type_names) width = std::max(width, n.size());
  for (const auto& n : l.entity_names) width = std::max(width, n.size());
  const int terrain = static_cast<int>(l.terrain_types.size());
  int frame = 0, spatial = 0, atom = 0, cell_spatial = 0, cell_angular = 0, label = 0, type = 0,
      name_length = 0, entity = 0, terrain_atom = 0;
  int s = nc_def_dim(ncid_, "frame", NC_UNLIMITED, &frame);
  if (s == NC_NOERR) s = nc_def_dim(ncid_, "spatial", 3, &spatial);
  if (s == NC_NOERR) s = nc_def_dim(ncid_, "atom", static_cast<std::size_t>(l.atoms), &atom);
  if (s == NC_NOERR) s = nc_def_dim(ncid_, "cell_spatial", 3, &cell_spatial);
  if (s == NC_NOERR) s = nc_def_dim(ncid_, "cell_angular", 3, &cell_angular);
  if (s == NC_NOERR) s = nc_def_dim(ncid_, "label", 5, &label);
  if (s == NC_NOERR)
    s = nc_def_dim(ncid_, "type", std::max<std::size_t>(1, l.type_names.size()), &type);
  if (s == NC_NOERR) s = nc_def_dim(ncid_, "name_length", width, &name_length);
  if (s == NC_NOERR && !l.entity_names.empty())
    s = nc_def_dim(ncid_, "entity", l.entity_names.size(), &entity);
  if (s == NC_NOERR && terrain > 0)
    s = nc_def_dim(ncid_, "terrain_atom", static_cast<std::size_t>(terrain), &terrain_atom);
  check(s, fail);

  const nc_type real = l.single_precision ? NC_FLOAT : NC_DOUBLE;
  int v_spatial = 0, v_cell_spatial = 0, v_cell_angular = 0, v_types = 0, v_entity_id = 0,
      v_type_name = 0, v_entity_name = -1, v_terrain = -1, v_terrain_types = -1, v_terrain_id = -1;
  auto def = [&](const char* name, nc_type t, std::initializer_list<int> dims, int& id) {
    const std::vector<int> d(dims);
    if (s == NC_NOERR) s = nc_def_var(ncid_, name, t, static_cast<int>(d.size()), d.data(), &id);
  };
  def("spatial", NC_CHAR, {spatial}, v_spatial);
  def("cell_spatial", NC_CHAR, {cell_spatial}, v_cell_spatial);
  def("cell_angular", NC_CHAR, {cell_angular, label}, v_cell_angular);
  def("atom_types", NC_INT, {atom}, v_types);
  def("entity_id", NC_INT, {atom}, v_entity_id);
  def("type_name", NC_CHAR, {type, name_length}, v_type_name);
  if (!l.entity_names.empty()) def("entity_name", NC_CHAR, {entity, name_length}, v_entity_name);
  if (terrain > 0) {
    def("terrain_coordinates", NC_DOUBLE, {terrain_atom, spatial}, v_terrain);
    def("terrain_types", NC_INT, {terrain_atom}, v_terrain_types);
    def("terrain_id", NC_INT, {terrain_atom}, v_terrain_id);
  }
  def("time", NC_DOUBLE, {frame}, time_);
  def("step", NC_DOUBLE, {frame}, step_);
  def("coordinates", real, {frame, atom, spatial}, coordinates_);
  def("velocities", real, {frame, atom, spatial}, velocities_);
  def("cell_lengths", NC_DOUBLE, {frame, cell_spatial}, cell_lengths_);
  def("cell_angles", NC_DOUBLE, {frame, cell_angular}, cell_angles_);
  def("id", NC_INT, {frame, atom}, id_);
  check(s, fail);

  put_text(ncid_, NC_GLOBAL, "title", "sixmat trajectory", s);
  put_text(ncid_, NC_GLOBAL, "application", "sixmat", s);
  put_text(ncid_, NC_GLOBAL, "program", "sixmat", s);
  put_text(ncid_, NC_GLOBAL, "programVersion", l.program_version, s);
  put_text(ncid_, NC_GLOBAL, "Conventions", "AMBER", s);
  put_text(ncid_, NC_GLOBAL, "ConventionVersion", "1.0", s);
  put_text(ncid_, NC_GLOBAL, "units_note", kUnitsNote, s);
  put_text(ncid_, time_, "units", "picosecond", s);
  put_text(ncid_, step_, "long_name", "steps done", s);
  put_text(ncid_, coordinates_, "units", "angstrom", s);
  put_text(ncid_, velocities_, "units", "angstrom/picosecond", s);
  put_text(ncid_, cell_lengths_, "units", "angstrom", s);
  put_text(ncid_, cell_angles_, "units", "degree", s);
  put_text(ncid_, v_types, "long_name", "part type (type_name names it)", s);
  put_text(ncid_, v_entity_id, "long_name", "entity index (entity_name names it); -1 for terrain",
           s);
  if (terrain > 0) put_text(ncid_, v_terrain, "units", "angstrom", s);
  check(s, fail);
  check(nc_enddef(ncid_), fail);

  // The data that never changes, written before the first frame.
  const char* write = "writing the trajectory failed";
  const std::vector<char> types = name_table(l.type_names, width);
  s = nc_put_var_text(ncid_, v_spatial, "xyz");
  if (s == NC_NOERR) s = nc_put_var_text(ncid_, v_cell_spatial, "abc");
  if (s == NC_NOERR) s = nc_put_var_text(ncid_, v_cell_angular, "alphabeta gamma");
  if (s == NC_NOERR) s = nc_put_var_int(ncid_, v_types, l.types.data());
  if (s == NC_NOERR) s = nc_put_var_int(ncid_, v_entity_id, l.entity_ids.data());
  if (s == NC_NOERR && !types.empty()) s = nc_put_var_text(ncid_, v_type_name, types.data());
  if (s == NC_NOERR && v_entity_name >= 0) {
    s = nc_put_var_text(ncid_, v_entity_name, name_table(l.entity_names, width).data());
  }
  if (s == NC_NOERR && terrain > 0) {
    std::vector<int> ids(static_cast<std::size_t>(terrain));
    for (int k = 0; k < terrain; ++k) ids[static_cast<std::size_t>(k)] = l.first_terrain_id + k;
    s = nc_put_var_double(ncid_, v_terrain, l.terrain_positions.data());
    if (s == NC_NOERR) s = nc_put_var_int(ncid_, v_terrain_types, l.terrain_types.data());
    if (s == NC_NOERR) s = nc_put_var_int(ncid_, v_terrain_id, ids.data());
  }
  check(s, write);
  check(nc_sync(ncid_), write);
}

void NetcdfTrajectory::find_variables() {
  const char* fail = "is not a sixmat NetCDF trajectory of this world";
  int atom = 0, frame = 0;
  std::size_t atoms = 0, frames = 0;
  int s = nc_inq_dimid(ncid_, "atom", &atom);
  if (s == NC_NOERR) s = nc_inq_dimlen(ncid_, atom, &atoms);
  if (s == NC_NOERR) s = nc_inq_dimid(ncid_, "frame", &frame);
  if (s == NC_NOERR) s = nc_inq_dimlen(ncid_, frame, &frames);
  for (auto [name, id] : {std::pair{"time", &time_},
                          {"step", &step_},
                          {"coordinates", &coordinates_},
                          {"velocities", &velocities_},
                          {"cell_lengths", &cell_lengths_},
                          {"cell_angles", &cell_angles_},
                          {"id", &id_}}) {
    if (s == NC_NOERR) s = nc_inq_varid(ncid_, name, id);
  }
  nc_type real = NC_NAT;
  if (s == NC_NOERR) s = nc_inq_vartype(ncid_, coordinates_, &real);
  check(s, fail);
  if (atoms != static_cast<std::size_t>(layout_.atoms) ||
      real != (layout_.single_precision ? NC_FLOAT : NC_DOUBLE)) {
    throw std::runtime_error(shown_ + ": " + fail + " (" + std::to_string(atoms) +
                             " particles of " + (real == NC_FLOAT ? "float32" : "float64") +
                             ", the run has " + std::to_string(layout_.atoms) + " of " +
                             (layout_.single_precision ? "float32" : "float64") + ")");
  }
  if (frames != static_cast<std::size_t>(frames_)) {
    throw std::runtime_error(shown_ + ": holds " + std::to_string(frames) +
                             " frames where the run continues after " + std::to_string(frames_));
  }
}

void NetcdfTrajectory::write_frame(std::int64_t step, double time, const double* positions,
                                   const double* velocities) {
  const std::size_t n = static_cast<std::size_t>(layout_.atoms);
  const std::size_t at = static_cast<std::size_t>(frames_);
  const std::size_t start[3] = {at, 0, 0}, count[3] = {1, n, 3};
  const double lengths[3] = {0.0, 0.0, 0.0}, angles[3] = {90.0, 90.0, 90.0};
  const double step_value = static_cast<double>(step);
  int s = nc_put_var1_double(ncid_, time_, start, &time);
  if (s == NC_NOERR) s = nc_put_var1_double(ncid_, step_, start, &step_value);
  auto put_real = [&](int var, const double* x) {
    if (s != NC_NOERR) return;
    if (!layout_.single_precision) {
      s = nc_put_vara_double(ncid_, var, start, count, x);
      return;
    }
    single_.resize(3 * n);
    for (std::size_t k = 0; k < 3 * n; ++k) single_[k] = narrow(x[k]);
    s = nc_put_vara_float(ncid_, var, start, count, single_.data());
  };
  put_real(coordinates_, positions);
  put_real(velocities_, velocities);
  const std::size_t cell_count[2] = {1, 3};
  if (s == NC_NOERR) s = nc_put_vara_double(ncid_, cell_lengths_, start, cell_count, lengths);
  if (s == NC_NOERR) s = nc_put_vara_double(ncid_, cell_angles_, start, cell_count, angles);
  if (s == NC_NOERR) s = nc_put_vara_int(ncid_, id_, start, count, ids_.data());
  if (s == NC_NOERR) s = nc_sync(ncid_);
  check(s, "writing the trajectory failed");
  ++frames_;
}

void set_netcdf_frames(int fd, std::int64_t frames, const std::string& shown) {
  unsigned char magic[4] = {};
  ssize_t got = 0;
  do {
    got = ::pread(fd, magic, sizeof magic, 0);
  } while (got < 0 && errno == EINTR);
  if (got != 4 || std::memcmp(magic, "CDF\x02", 4) != 0) {
    throw std::runtime_error(shown +
                             ": is no 64-bit offset NetCDF file; cannot set its frame count");
  }
  if (frames < 0 || frames > std::numeric_limits<std::int32_t>::max()) {
    throw std::runtime_error(shown + ": frame count " + std::to_string(frames) + " out of range");
  }
  const auto f = static_cast<std::uint32_t>(frames);
  const unsigned char be[4] = {static_cast<unsigned char>(f >> 24),
                               static_cast<unsigned char>(f >> 16),
                               static_cast<unsigned char>(f >> 8), static_cast<unsigned char>(f)};
  ssize_t put = 0;
  do {
    put = ::pwrite(fd, be, sizeof be, static_cast<off_t>(kNetcdfRecordsAt));
  } while (put < 0 && errno == EINTR);
  if (put != 4) {
    throw std::runtime_error(shown + ": cannot set its frame count: " +
                             (put < 0 ? std::strerror(errno) : "short write"));
  }
}

}  // namespace sixmat
