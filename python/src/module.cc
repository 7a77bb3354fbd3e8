// The compiled core of the Python package sixmat (python/sixmat/__init__.py
// imports it): docs/python.md.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sixmat/simulation.h>

#include "errors.h"
#include "python_entity.h"
#include "terrain_view.h"
#include "trajectory.h"
#include "world.h"

namespace py = pybind11;

namespace {

py::dict plugin_dict(const sixmat::PluginInfo& p) {
  py::dict d;
  d["name"] = p.name;
  d["version"] = p.version;
  d["kind"] = p.kind;
  d["file"] = p.file;
  d["api_version"] = p.api_version;
  py::list params;
  for (const sixmat::PluginParam& k : p.params) {
    py::dict q;
    q["key"] = k.key;
    q["type"] = k.type;
    q["default"] = k.default_text;
    q["min"] = k.min;
    q["max"] = k.max;
    q["choices"] = k.choices;
    q["unit"] = k.unit;
    q["help"] = k.help;
    params.append(q);
  }
  d["params"] = params;
  d["refused"] = p.refused;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  using namespace sixmat::python;
  m.doc() = "sixmat's application API for Python (docs/python.md)";
  register_translators();
  bind_terrain_view(m);
  bind_step_context(m);
  bind_entity_handle(m);
  bind_world(m);
  bind_trajectory(m);
  m.def("plugins",
        [](const py::object& plugin_path) {
          const std::vector<std::filesystem::path> extra = paths_of(plugin_path);
          py::list out;
          for (const sixmat::PluginInfo& p : sixmat::find_plugins(extra)) out.append(plugin_dict(p));
          return out;
        },
        py::arg("plugin_path") = py::none(), "What `sixmat plugins` lists, as a list of dicts.");
  m.def("plugin_search_path", [] {
    std::vector<std::string> out;
    for (const auto& p : sixmat::plugin_search_path()) out.push_back(p.string());
    return out;
  }, "The folders searched for plugins, in order.");
  m.def("version", &sixmat::version, "The version of libsixmat.");
}
