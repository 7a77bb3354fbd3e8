// sixmat.World's methods and properties (docs/python.md section 2).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "entity_handle.h"
#include "errors.h"
#include "terrain_view.h"
#include "thread_count.h"
#include "views.h"
#include "world.h"

namespace sixmat::python {

namespace {

using Path = std::filesystem::path;

py::list terrains_of(const Simulation& s) {
  py::list out;
  for (const ComponentInfo& t : s.terrains()) {
    py::dict d;
    d["name"] = t.name;
    d["plugin"] = t.plugin;
    d["block"] = py::slice(t.first, t.first + t.count, 1);
    out.append(d);
  }
  return out;
}

std::string repr(PyWorld& w) {
  if (w.closed()) return "<sixmat.World (closed)>";
  const Simulation& s = w.sim();
  return "<sixmat.World '" + s.file() + "' at step " + std::to_string(s.step_count()) + ", " +
         std::to_string(s.particles()) + " particles (" + std::to_string(s.moving()) + " moving)>";
}

}  // namespace

void bind_world(py::module_& m) {
  py::class_<PyWorld, std::unique_ptr<PyWorld>> world(m, "World", R"doc(
A loaded world: step it, read its state as NumPy, set it, checkpoint it.

w.p, w.v, w.m are read-only (N, 3) float64 views of the state, no copy.
Each read gives a fresh view of the state as of now; the state lives in
two buffers that every step swaps, so after a step read it again (a view
kept across a step shows another step's values). Two reads at the same
step share memory. Views keep the world's memory alive, even after close().
)doc");
  const auto load_doc = "Reads, checks and builds a world file. set: {key: value} overrides "
                        "(\"entity.roller.yaw\": 5.0), threads, plugin_path (folder or folders), "
                        "entities: {entity name: class} for [[entity]] tables with plugin = \"python\". "
                        "Raises WorldError naming file:line:col.";
  world
      .def_static("load",
                  [](const Path& file, const py::object& set, const py::object& threads, const py::object& plugin_path,
                     const py::object& entities) {
                    return open_world([&](const LoadOptions& o) { return Simulation::load(file, o); }, set, threads,
                                      plugin_path, entities, true);
                  },
                  py::arg("path"), py::kw_only(), py::arg("set") = py::none(), py::arg("threads") = py::none(),
                  py::arg("plugin_path") = py::none(), py::arg("entities") = py::none(), load_doc)
      .def_static("from_text",
                  [](const std::string& text, const std::string& name, const py::object& set, const py::object& threads,
                     const py::object& plugin_path, const py::object& entities) {
                    return open_world([&](const LoadOptions& o) { return Simulation::from_text(text, name, o); }, set,
                                      threads, plugin_path, entities, true);
                  },
                  py::arg("text"), py::arg("name") = "<text>", py::kw_only(), py::arg("set") = py::none(),
                  py::arg("threads") = py::none(), py::arg("plugin_path") = py::none(),
                  py::arg("entities") = py::none(), "As load, from TOML text; name stands for the file in messages.")
      .def_static("resume",
                  [](const Path& file, const py::object& threads, const py::object& plugin_path,
                     const py::object& entities) {
                    return open_world([&](const LoadOptions& o) { return Simulation::resume(file, o); }, py::none(),
                                      threads, plugin_path, entities, false);
                  },
                  py::arg("path"), py::kw_only(), py::arg("threads") = py::none(), py::arg("plugin_path") = py::none(),
                  py::arg("entities") = py::none(),
                  "A world from a checkpoint, bit for bit where it stopped (entities: as load's).")
      .def("step", &PyWorld::step, py::arg("n") = 1,
           "n steps, with the GIL released; Ctrl-C raises KeyboardInterrupt between steps. "
           "Raises Diverged naming step, entity and particle (the state is then that of the last whole step).")
      .def("close", &PyWorld::close, "Frees the world (once no view holds it); using it afterwards raises ClosedError.")
      .def_property_readonly("closed", &PyWorld::closed)
      .def("__enter__", [](const py::object& self) { return self; })
      .def("__exit__", [](PyWorld& w, const py::args&) { w.close(); })
      .def("__repr__", &repr)
      .def_property_readonly("p", [](PyWorld& w) {
        const auto x = w.sim().positions();
        return rows_view(x.data(), x.cols(), w.keeper());
      }, "positions (N, 3): every particle, entities first, then terrains")
      .def_property_readonly("v", [](PyWorld& w) {
        const auto x = w.sim().velocities();
        return rows_view(x.data(), x.cols(), w.keeper());
      }, "velocities (N, 3)")
      .def_property_readonly("m", [](PyWorld& w) {
        const auto x = w.sim().memory();
        return rows_view(x.data(), x.cols(), w.keeper());
      }, "memory (N, 3)")
      .def_property_readonly("d", [](PyWorld& w) {
        const auto x = w.sim().damping();
        return vector_view(x.data(), x.size(), w.keeper());
      }, "damping coefficients (N,)")
      .def("set_positions", [](PyWorld& w, const py::object& rows, const py::object& p) { w.set_rows(rows, p, true); },
           py::arg("rows"), py::arg("p"),
           "Sets the positions of moving rows between steps: rows is the first row or a slice "
           "(e.block); p is (k, 3). Checked: shape, rows, finite values.")
      .def("set_velocities", [](PyWorld& w, const py::object& rows, const py::object& v) { w.set_rows(rows, v, false); },
           py::arg("rows"), py::arg("v"), "As set_positions, for the velocities.")
      .def_property_readonly("step_count", [](PyWorld& w) { return w.sim().step_count(); }, "steps done")
      .def_property_readonly("time", [](PyWorld& w) { return w.sim().time(); }, "step_count * time_step")
      .def_property_readonly("time_step", [](PyWorld& w) { return w.sim().time_step(); })
      .def_property_readonly("planned_steps", [](PyWorld& w) { return w.sim().planned_steps(); },
                             "[simulation] steps of the file")
      .def_property_readonly("method", [](PyWorld& w) { return w.sim().method(); })
      .def_property_readonly("particles", [](PyWorld& w) { return w.sim().particles(); }, "N")
      .def_property_readonly("moving", [](PyWorld& w) { return w.sim().moving(); }, "the entities' particles")
      .def_property("threads", [](PyWorld& w) { return w.sim().threads(); },
                    [](PyWorld& w, long long k) {
                      // Not while a step on another thread runs on the pool being replaced.
                      w.require_idle("w.threads = " + std::to_string(k));
                      w.sim().set_threads(checked_thread_count(k, "w.threads"));
                    }, "threads (0 sets automatic); results do not depend on it")
      .def_property_readonly("file", [](PyWorld& w) { return w.sim().file(); })
      .def_property_readonly("text", [](PyWorld& w) { return w.sim().text(); }, "the effective world file")
      .def_property_readonly("entities", [](const py::object& self) {
        py::list out;
        const int n = static_cast<int>(self.cast<PyWorld&>().sim().entities().size());
        for (int e = 0; e < n; ++e) out.append(entity_handle(self, e));
        return out;
      })
      .def("entity", [](const py::object& self, const std::string& name) {
        const Simulation& s = self.cast<PyWorld&>().sim();
        const ComponentInfo& c = s.entity(name);
        return entity_handle(self, static_cast<int>(&c - s.entities().data()));
      }, py::arg("name"), "The entity of that name; raises WorldError listing the names otherwise.")
      .def_property_readonly("terrains", [](PyWorld& w) { return terrains_of(w.sim()); },
                             "[{name, plugin, block}] of the terrains")
      .def_property_readonly("terrain", [](PyWorld& w) {
        return TerrainView{&w.sim().terrain_queries(), w.keeper(), ""};
      }, "the terrain queries (TerrainQueries)")
      .def("progress", [](PyWorld& w, const py::object& x) -> py::object {
        const Simulation& s = w.sim();
        for (std::size_t k = 0; k < s.terrains().size(); ++k) {
          const Terrain& t = s.terrain_object(static_cast<int>(k));
          if (!t.has_progress()) continue;
          const InArray a = rows_in(x, 1, "progress(x)");
          const Progress pr = t.progress(Eigen::Vector3d(a.data()[0], a.data()[1], a.data()[2]));
          return py::make_tuple(pr.along, pr.lateral);
        }
        return py::none();
      }, py::arg("x"), "(along, lateral) of point x on the first terrain with a course (Rough Road), or None")
      .def("observables", &metrics_of,
           "{entity: {cx, cy, cz, progress, lateral, <the plugin's observables>}}: the metrics file's values now")
      .def("summary", [](PyWorld& w) { return figures_of(w.sim()); }, "the run summary's figures")
      .def("state_csv", [](PyWorld& w) { return w.sim().state_csv(); }, "the text of `sixmat run --dump-state`")
      .def("dump_state", [](PyWorld& w, const Path& file) { w.sim().dump_state(file); }, py::arg("path"),
           "writes state_csv() to path, as `sixmat run --dump-state` does")
      .def("checkpoint", [](PyWorld& w, const Path& file) {
        Simulation& s = w.sim();
        w.require_idle("checkpoint(path)");
        py::gil_scoped_release nogil;  // the checkpoint rebuilds the world once, entities included
        s.checkpoint(file);
      }, py::arg("path"), "writes a checkpoint (World.resume and `sixmat resume` go on from it)");
}

}  // namespace sixmat::python
