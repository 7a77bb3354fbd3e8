// sixmat.Trajectory: the program's trajectory writer for a World stepped
// from Python (sixmat/trajectory_writer.h): extended XYZ, or NetCDF for a
// ".nc" name, the same files `sixmat run` writes.
#pragma once

#include <pybind11/pybind11.h>

namespace sixmat::python {

void bind_trajectory(pybind11::module_& m);

}  // namespace sixmat::python
