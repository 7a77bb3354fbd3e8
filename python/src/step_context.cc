#include "step_context.h"

#include <pybind11/stl.h>

#include <array>

#include "views.h"

namespace sixmat::python {

namespace {

py::dict found_dict(const MovingParticle& f) {
  py::dict d;
  d["index"] = f.index;
  d["distance_sq"] = f.distance_sq;
  d["entity"] = f.entity;
  d["entity_name"] = f.entity_name;
  d["part"] = f.part;
  return d;
}

// Collects the particles a visit finds, in the order visited (ascending index).
struct FoundList final : MovingVisitor {
  py::list found;
  void visit(const MovingParticle& f) override { found.append(found_dict(f)); }
};

Eigen::Vector3d point(const std::array<double, 3>& x) { return {x[0], x[1], x[2]}; }

}  // namespace

const StepContext& PyStepContext::get() const {
  if (!ctx) throw std::runtime_error("a StepContext is valid only during the react or remember call it was given to");
  return *ctx;
}

void bind_step_context(py::module_& m) {
  py::class_<PyWorldState>(m, "WorldState",
                           "The whole world's state at the start of the step (N, 3), global rows; "
                           "terrain rows have v = m = 0. Valid during the call only.")
      .def_property_readonly("p", [](const PyWorldState& w) {
        const StepContext& c = w.owner->get();
        return rows_view(c.world.p.data(), c.world.p.cols(), w.owner->keeper);
      })
      .def_property_readonly("v", [](const PyWorldState& w) {
        const StepContext& c = w.owner->get();
        return rows_view(c.world.v.data(), c.world.v.cols(), w.owner->keeper);
      })
      .def_property_readonly("m", [](const PyWorldState& w) {
        const StepContext& c = w.owner->get();
        return rows_view(c.world.m.data(), c.world.m.cols(), w.owner->keeper);
      })
      .def_property_readonly("p0", [](const PyWorldState& w) {
        const StepContext& c = w.owner->get();
        return rows_view(c.world.p0.data(), c.world.p0.cols(), w.owner->keeper);
      })
      .def_property_readonly("moving_count", [](const PyWorldState& w) { return w.owner->get().world.moving_count; });

  py::class_<PyStepContext>(m, "StepContext",
                            "What react(ctx) and remember(ctx) may read: the start-of-step state of the "
                            "entity's block (local rows, (n, 3) read-only arrays), of the whole world "
                            "(ctx.world), the terrain queries and the queries over moving particles. Valid during the call only: copy what you keep.")
      .def_property_readonly("p", [](const PyStepContext& c) {
        const StepContext& x = c.get();
        return rows_view(x.own.p.data(), x.block.count, c.keeper);
      }, "positions of the entity's particles (n, 3)")
      .def_property_readonly("v", [](const PyStepContext& c) {
        const StepContext& x = c.get();
        return rows_view(x.own.v.data(), x.block.count, c.keeper);
      }, "velocities (n, 3)")
      .def_property_readonly("m", [](const PyStepContext& c) {
        const StepContext& x = c.get();
        return rows_view(x.own.m.data(), x.block.count, c.keeper);
      }, "memory (n, 3)")
      .def_property_readonly("p0", [](const PyStepContext& c) {
        const StepContext& x = c.get();
        return rows_view(x.own.p0.data(), x.block.count, c.keeper);
      }, "placed initial positions (n, 3)")
      .def_property_readonly("world", [](const PyStepContext& c) {
        c.get();
        return c.world;
      }, "the whole world's state (WorldState)")
      .def_property_readonly("terrain", [](const PyStepContext& c) {
        c.get();
        return c.terrain;
      }, "the terrain queries (TerrainQueries)")
      .def("nearest_moving", [](const PyStepContext& c, const std::array<double, 3>& x, bool exclude_own) -> py::object {
        const StepContext& s = c.get();
        const MovingParticle f = s.moving->nearest(point(x), exclude_own ? s.block : Block{});
        if (f.index < 0) return py::none();
        return found_dict(f);
      }, py::arg("x"), py::arg("exclude_own") = false,
         "the moving particle nearest to x (ties: lowest index) as a dict (index, distance_sq, entity, "
         "entity_name, part), or None")
      .def("moving_within", [](const PyStepContext& c, const std::array<double, 3>& x, double r, bool exclude_own) {
        const StepContext& s = c.get();
        FoundList out;
        s.moving->visit_within(point(x), r, exclude_own ? s.block : Block{}, out);
        return out.found;
      }, py::arg("x"), py::arg("r"), py::arg("exclude_own") = false,
         "every moving particle closer than r to x, in ascending index, as dicts like nearest_moving's")
      .def("contact_candidates", [](const PyStepContext& c, int i) {
        const StepContext& s = c.get();
        FoundList out;
        s.moving->visit_contact_candidates(i, out);
        return out.found;
      }, py::arg("i"),
         "the moving particles whose contact with particle i (a global index) acts this step: "
         "c_ij = 1 and |p_j - p_i| < 2, in ascending index")
      .def_property_readonly("block", [](const PyStepContext& c) {
        const Block b = c.get().block;
        return py::slice(b.first, b.first + b.count, 1);
      }, "the entity's global rows, as a slice")
      .def_property_readonly("step", [](const PyStepContext& c) { return c.get().step; },
                             "steps completed before this one")
      .def_property_readonly("time_step", [](const PyStepContext& c) { return c.get().time_step; });
}

}  // namespace sixmat::python
