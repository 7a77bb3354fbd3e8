#include "world.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "errors.h"
#include "python_factory.h"
#include "thread_count.h"
#include "views.h"

namespace sixmat::python {

namespace {

using Clock = std::chrono::steady_clock;

// Python's signal handlers run between chunks of steps this long: Ctrl-C is
// seen within a few hundredths of a second, and the GIL changes hands a few
// dozen times a second however short the steps are.
constexpr double kChunkSeconds = 0.02;
constexpr std::int64_t kMaxChunk = std::int64_t{1} << 20;

void delete_simulation(void* p) { delete static_cast<std::shared_ptr<Simulation>*>(p); }

// The velocities an entity written in Python starts with, turned by its
// placement's yaw as the kernel turns positions (docs/model.md section 4).
void apply_initial_velocities(Simulation& sim, const WorldLink& link) {
  for (std::size_t e = 0; e < sim.entities().size(); ++e) {
    const ComponentInfo& info = sim.entities()[e];
    const Entity* object = &sim.entity_object(static_cast<int>(e));
    for (const PythonEntity* a : link.entities) {
      if (a != object || a->initial_velocities().cols() == 0) continue;
      const double yaw = info.yaw_degrees * (std::numbers::pi / 180.0);
      const double c = info.yaw_degrees == 0.0 ? 1.0 : std::cos(yaw);
      const double s = info.yaw_degrees == 0.0 ? 0.0 : std::sin(yaw);
      Eigen::Matrix3Xd v = a->initial_velocities();
      for (Eigen::Index i = 0; i < v.cols(); ++i) {
        const double x = v(0, i), z = v(2, i);
        v(0, i) = c * x + s * z;
        v(2, i) = -s * x + c * z;
      }
      sim.set_velocities(info.first, v);
    }
  }
}

void add_note(const py::object& exception, const std::string& note) {
  if (py::hasattr(exception, "add_note")) exception.attr("add_note")(note);
}

const Terrain* progress_terrain(const Simulation& s) {
  for (std::size_t k = 0; k < s.terrains().size(); ++k) {
    const Terrain& t = s.terrain_object(static_cast<int>(k));
    if (t.has_progress()) return &t;
  }
  return nullptr;
}

}  // namespace

std::vector<std::filesystem::path> paths_of(const py::object& x) {
  std::vector<std::filesystem::path> out;
  if (x.is_none()) return out;
  const py::object fspath = py::module_::import("os").attr("fspath");
  if (py::isinstance<py::str>(x) || py::hasattr(x, "__fspath__")) {
    out.emplace_back(fspath(x).cast<std::string>());
    return out;
  }
  for (const py::handle p : x) out.emplace_back(fspath(p).cast<std::string>());
  return out;
}

PyWorld::PyWorld(Simulation sim, std::shared_ptr<WorldLink> link) : link_(std::move(link)) {
  auto* owner = new std::shared_ptr<Simulation>(std::make_shared<Simulation>(std::move(sim)));
  sim_ = owner->get();
  keeper_ = py::capsule(owner, &delete_simulation);
  link_->keeper = keeper_.ptr();
}

PyWorld::~PyWorld() { close(); }

Simulation& PyWorld::sim() {
  if (!sim_) throw ClosedWorld();
  return *sim_;
}

void PyWorld::close() {
  // Views and a step running on another thread hold the keeper: the
  // Simulation goes when the last of them does.
  sim_ = nullptr;
  keeper_ = py::none();
}

void PyWorld::raise_simulation_error(const SimulationError& e) {
  const py::object own = link_->take_pending(sim_);
  if (!own.is_none()) {
    add_note(own, e.what());
    raise_python(own);
  }
  raise_python(make_error("Diverged", e.what()));
}

void PyWorld::step(std::int64_t count) {
  if (count < 0) value_error("step(n): n must be 0 or more, not " + std::to_string(count));
  Simulation& s = sim();
  if (stepping_) throw std::runtime_error("the world is being stepped on another thread");
  stepping_ = true;
  struct Done {
    bool& flag;
    ~Done() { flag = false; }
  } done{stepping_};
  const py::object hold = keeper_;  // close() on another thread leaves the Simulation to this step
  std::int64_t left = count, chunk = 1;
  while (left > 0) {
    const std::int64_t k = std::min(chunk, left);
    double seconds = 0.0;
    try {
      py::gil_scoped_release nogil;
      const auto t0 = Clock::now();
      s.step(k);
      seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    } catch (const SimulationError& e) {
      raise_simulation_error(e);
    }
    left -= k;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (seconds < kChunkSeconds / 2) {
      chunk = std::min(chunk * 2, kMaxChunk);
    } else if (seconds > 2 * kChunkSeconds && chunk > 1) {
      chunk /= 2;
    }
  }
}

void PyWorld::require_idle(const std::string& what) const {
  if (stepping_) throw std::runtime_error(what + ": the world is being stepped on another thread");
}

namespace {

// compute() clips a slice to the rows that exist, so slice(70, 90) over 9
// rows would become the empty 9:9; a bound beyond the moving rows (after a
// negative one counts from the end) is refused instead, naming the slice.
void refuse_outside(const py::object& rows, int moving, const char* what) {
  const auto bound = [&](const char* name) -> std::optional<long long> {
    const py::object b = rows.attr(name);
    if (b.is_none()) return std::nullopt;
    try {
      return b.cast<long long>();
    } catch (const py::cast_error&) {  // beyond 64 bits: as far out as a bound can be
      return b < py::int_(0) ? std::numeric_limits<long long>::min() : std::numeric_limits<long long>::max();
    }
  };
  const std::optional<long long> start = bound("start"), stop = bound("stop");
  const auto inside = [&](std::optional<long long> b) {
    if (!b) return true;
    const long long at = *b < 0 ? *b + moving : *b;
    return at >= 0 && at <= moving;
  };
  if (inside(start) && inside(stop)) return;
  const auto text = [](std::optional<long long> b) { return b ? std::to_string(*b) : std::string(); };
  value_error(std::string(what) + ": the slice " + text(start) + ":" + text(stop) +
              " is outside the world's moving rows 0:" + std::to_string(moving));
}

}  // namespace

void PyWorld::set_rows(const py::object& rows, const py::object& values, bool positions) {
  Simulation& s = sim();
  const char* what = positions ? "set_positions(rows, p)" : "set_velocities(rows, v)";
  require_idle(what);
  const InArray a = rows_in(values, -1, what);
  int first = 0;
  if (py::isinstance<py::slice>(rows)) {
    py::ssize_t start = 0, stop = 0, step = 0, length = 0;
    if (!py::reinterpret_borrow<py::slice>(rows).compute(s.moving(), &start, &stop, &step, &length)) {
      throw py::error_already_set();
    }
    if (step != 1) value_error(std::string(what) + ": rows must be a slice with step 1");
    refuse_outside(rows, s.moving(), what);
    if (length != a.shape(0)) {
      value_error(std::string(what) + ": " + std::to_string(a.shape(0)) + " rows of values for a slice of " +
                  std::to_string(length) + " rows");
    }
    first = static_cast<int>(start);
  } else {
    first = rows.cast<int>();
  }
  const Eigen::Map<const Eigen::Matrix3Xd> cols(a.data(), 3, a.shape(0));
  py::gil_scoped_release nogil;  // set_positions renews the contact candidates
  if (positions) {
    s.set_positions(first, cols);
  } else {
    s.set_velocities(first, cols);
  }
}

std::unique_ptr<PyWorld> open_world(const std::function<Simulation(const LoadOptions&)>& how, const py::object& set,
                                    const py::object& threads, const py::object& plugin_path,
                                    const py::object& entities, bool fresh) {
  LoadOptions options;
  if (!set.is_none()) {
    const py::object toml_value = py::module_::import("sixmat._support").attr("toml_value");
    for (const py::handle kv : set.attr("items")()) {
      const py::tuple pair = py::reinterpret_borrow<py::tuple>(kv);
      options.set.emplace_back(py::str(pair[0]), toml_value(pair[1]).cast<std::string>());
    }
  }
  if (!threads.is_none()) options.threads = checked_thread_count(threads.cast<long long>(), "World.load(threads=...)");
  options.plugin_path = paths_of(plugin_path);
  auto link = std::make_shared<WorldLink>();
  options.entities = python_factories(entities, link);
  std::optional<Simulation> sim;
  try {
    py::gil_scoped_release nogil;  // building may run an entity written in Python on the world's threads
    sim.emplace(how(options));
  } catch (const InputError& e) {
    raise_python(make_error("WorldError", e.what(), link->take_pending(nullptr)));
  } catch (const SimulationError& e) {
    raise_python(make_error("Diverged", e.what(), link->take_pending(nullptr)));
  }
  auto world = std::make_unique<PyWorld>(std::move(*sim), link);
  if (fresh) apply_initial_velocities(world->sim(), *link);
  return world;
}

py::dict figures_of(const Simulation& s) {
  const RunFigures f = s.figures();
  py::dict d;
  d["steps"] = f.steps;
  d["seconds"] = f.seconds;
  d["steps_per_second"] = f.steps_per_second;
  d["particles"] = f.particles;
  d["moving"] = f.moving;
  d["threads"] = f.threads;
  d["bonds"] = f.bonds;
  d["contact_candidates"] = f.contact_candidates;
  d["pairs_per_step"] = f.pairs_per_step;
  d["pairs_against_n_squared"] = f.pairs_against_n_squared;
  d["bytes_per_moving_particle"] = f.bytes_per_moving_particle;
  d["bytes_per_static_particle"] = f.bytes_per_static_particle;
  py::dict phases;
  for (const auto& [name, seconds] : f.phase_seconds) phases[py::str(name)] = seconds;
  d["phase_seconds"] = phases;
  d["method"] = s.method();
  d["time_step"] = s.time_step();
  d["time"] = s.time();
  return d;
}

py::dict metrics_of(PyWorld& w) {
  Simulation& s = w.sim();
  const Terrain* road = progress_terrain(s);
  py::dict out;
  for (std::size_t e = 0; e < s.entities().size(); ++e) {
    const ComponentInfo& info = s.entities()[e];
    // The centroid as the metrics file has it: the mean of the block's columns.
    const Eigen::Vector3d c = s.positions().middleCols(info.first, info.count).rowwise().mean();
    py::dict row;
    row["cx"] = c.x();
    row["cy"] = c.y();
    row["cz"] = c.z();
    if (road) {
      const Progress pr = road->progress(c);
      row["progress"] = pr.along;
      row["lateral"] = pr.lateral;
    }
    for (const auto& [name, value] : w.guarded([&] { return s.observables(static_cast<int>(e)); })) {
      row[py::str(name)] = value;
    }
    out[py::str(info.name)] = row;
  }
  return out;
}

}  // namespace sixmat::python
