// The plugin under test and what every check builds from it: its keys with
// the --set values, objects made by its create function, and the worlds it
// is run in (one entity on the flat road or Rough Road, at a few placements).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "conform.h"
#include "sixmat/components.h"
#include "sixmat/simulation.h"
#include "sixmat/testing.h"

namespace sixmat::conform {

using Params = std::vector<std::pair<std::string, std::string>>;

/// Where a run puts the entity: a flat-road offset or a Rough Road particle to
/// stand on, and a yaw about the entity's own centroid. Whatever its own
/// coordinates, the entity then rests on the road: lowered or lifted until
/// its nearest particle touches the road (centres 2 apart) and none is nearer.
struct Placement {
  testing::Road road = testing::Road::Flat;
  int index = 1;  ///< 1-based, for the check's name
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< flat road: moves the centroid by this
  int road_particle = -1;                            ///< Rough Road: the centroid above this particle
  double yaw = 0.0;
};

struct Subject {
  Options options;
  PluginInfo info;

  bool is_entity() const { return info.kind == "entity"; }
  /// The --set values, with `key` = `value` put in (replacing a --set of it).
  Params params_with(const std::string& key, const std::string& value) const;
  /// An object of the plugin from `params` (create_component).
  Component create(const Params& params, bool check_ranges = true) const;
  Component create() const { return create(options.set); }

  /// The one-entity world of placement `at`, its entity placed as `at` says.
  testing::OneEntityWorld world(const Placement& at) const;
  /// Loads it (throws InputError or SimulationError as the loader does).
  Simulation load(const Placement& at) const { return testing::load(world(at)); }
};

/// The placements of the runs: three on the flat road, three on Rough Road.
std::vector<Placement> placements();
/// The height of `across` (a placement's x and z) at which the particles
/// `turned_local` (the entity's own positions, turned by its yaw), moved by
/// it, rest on the particles `road`: none nearer than 2 to one of them, some
/// exactly 2 away.
double resting_height(const Eigen::Matrix3Xd& turned_local, const Eigen::Vector3d& across,
                      const Eigen::Ref<const Eigen::Matrix3Xd>& road);

/// "flat_road#2", "rough_road#1".
std::string placement_name(const Placement& at);
/// "at (x, y, z) yaw Y" of a world's placement, for details.
std::string placement_text(const testing::OneEntityWorld& w);

/// x as the shortest text that reads back as the same double.
std::string number_text(double x);

}  // namespace sixmat::conform
