#include "trajectory.h"

#include <pybind11/stl/filesystem.h>

#include <memory>
#include <stdexcept>
#include <string>

#include <sixmat/trajectory_writer.h>

#include "world.h"

namespace sixmat::python {

namespace py = pybind11;

void bind_trajectory(py::module_& m) {
  py::class_<TrajectoryWriter>(m, "Trajectory", R"doc(
A trajectory file written frame by frame from a World, as `sixmat run` writes
it: extended XYZ, or NetCDF (AMBER convention) for a name ending in ".nc"
(docs/pictures.md).

    t = sixmat.Trajectory("run.nc")
    for _ in range(10):
        w.step(100)
        t.write(w)
)doc")
      .def(py::init([](const std::filesystem::path& path, bool terrain_every_frame,
                       const std::string& precision) {
             if (precision != "float64" && precision != "float32") {
               throw py::value_error("precision is \"float64\" or \"float32\", not \"" + precision + "\"");
             }
             if (precision == "float32" && !is_netcdf_trajectory(path)) {
               throw py::value_error("precision is for a NetCDF trajectory (a .nc name)");
             }
             return std::make_unique<TrajectoryWriter>(
                 path, TrajectoryOptions{terrain_every_frame, precision == "float32"});
           }),
           py::arg("path"), py::kw_only(), py::arg("terrain_every_frame") = false,
           py::arg("precision") = "float64",
           "opens `path` for writing (replacing it); the terrain goes once into its own file "
           "(XYZ) or variables (NetCDF) unless terrain_every_frame")
      .def(
          "write",
          [](TrajectoryWriter& t, PyWorld& w) {
            w.require_idle("Trajectory.write(world)");
            t.write_frame(w.sim());
          },
          py::arg("world"), "appends the world's state now as one frame (flushed at once)")
      .def_property_readonly("frames", &TrajectoryWriter::frames, "frames written so far");
}

}  // namespace sixmat::python
