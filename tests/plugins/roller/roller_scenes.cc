#include "roller_scenes.h"

#include <stdexcept>

#include "rough_road.h"
#include "scenes.h"

namespace sixmat::roller::testing {

std::shared_ptr<RollerEntity> make_roller(const std::string& rim) {
  ParamSet params = default_params(kRollerDescriptor.params, kRollerDescriptor.param_count);
  ParamValue v = params.value("rim");
  v.text = rim;
  params.set("rim", v);
  PluginError err;
  Entity* e = kRollerDescriptor.create_entity(params, err);
  if (!e) throw std::runtime_error("roller: " + err.message);
  auto* roller = dynamic_cast<RollerEntity*>(e);
  return std::shared_ptr<RollerEntity>(
      roller, [](RollerEntity* p) { kRollerDescriptor.destroy_entity(p); });
}

std::unique_ptr<World> flat_world(std::shared_ptr<RollerEntity> roller, int nx, int nz, double x0,
                                  double z0, Placement placement) {
  WorldBuilder b;
  b.add_entity("roller", "roller", std::move(roller), placement);
  b.add_terrain("flat", "test",
                std::make_shared<sixmat::testing::PointsTerrain>(
                    sixmat::testing::flat_points(nx, nz, 1.0, 2.0, x0, z0)));
  return b.build(WorldSettings{});
}

std::unique_ptr<World> rough_road_world(std::shared_ptr<RollerEntity> roller) {
  WorldBuilder b;
  Placement at;
  at.position = Eigen::Vector3d(38.75, 9.0465, 12.5);
  b.add_entity("roller", "roller", std::move(roller), at);
  b.add_terrain("rough_road", "terrain", std::make_shared<sixmat::terrains::RoughRoad>());
  return b.build(WorldSettings{});
}

Eigen::Vector3d axle_centre(const World& world) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = kAxleFirst; i <= kAxleLast; ++i) sum += world.state.p.col(i);
  return sum / (kAxleLast - kAxleFirst + 1);
}

double rim_speed(const World& world, int ref, int first) {
  double sum = 0.0;
  for (int k = first; k < first + kRimCount; ++k)
    sum += (world.state.v.col(ref) - world.state.v.col(k)).norm();
  return sum / kRimCount;
}

}  // namespace sixmat::roller::testing
