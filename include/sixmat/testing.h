// Helpers for testing a plugin, installed with the SDK (target
// sixmat::testing; docs/writing_a_plugin.md section 5): a one-entity world
// on a flat road or Rough Road, a fake StepContext over a copy of a world's
// state with the world's real terrain grid, stepping and bit-for-bit state
// comparison, and the dense twin (sixmat/testing/dense_twin.h).
//
//   sixmat::testing::OneEntityWorld w;
//   w.plugin = "wiggler";
//   w.plugin_path = {PLUGIN_DIR};
//   sixmat::Simulation sim = sixmat::testing::load(w);
//   sixmat::testing::FakeContext ctx(sim);
//   Eigen::Matrix3Xd r = ctx.react(sim.entity_object(0));
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sixmat/plugin_api.h"
#include "sixmat/simulation.h"
#include "sixmat/testing/dense_twin.h"

namespace sixmat::testing {

/// The roads of docs/model.md section 4, from the terrain plugin.
enum class Road { Flat, RoughRoad };

/// One entity of a plugin, placed on one road.
struct OneEntityWorld {
  std::string plugin;  ///< the plugin's name
  /// Its keys as TOML values: {"count", "8"}, {"mode", "\"fast\""}.
  std::vector<std::pair<std::string, std::string>> params;
  Road road = Road::Flat;
  /// The terrain plugin's keys for the flat road ({"size", "[120, 120]"}); none: its defaults.
  std::vector<std::pair<std::string, std::string>> road_params;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< placement (docs/world_format.md)
  double yaw = 0.0;                                     ///< degrees about +y
  double time_step = 0.01;
  std::int64_t steps = 1000;  ///< [simulation] steps: what a checkpoint plans to reach
  std::string method = "paper";
  int threads = 1;
  std::string entity_name = "subject";
  /// Folders searched for plugins first (the plugin's build folder).
  std::vector<std::filesystem::path> plugin_path;
};

/// The world file of `w`, as TOML.
std::string world_text(const OneEntityWorld& w);
/// Loads it; throws InputError naming key and place as Simulation::load does.
Simulation load(const OneEntityWorld& w);

/// Entity e's columns of the positions, velocities or memory now (3 x n).
Eigen::Matrix3Xd entity_positions(const Simulation& sim, int e = 0);
Eigen::Matrix3Xd entity_velocities(const Simulation& sim, int e = 0);
Eigen::Matrix3Xd entity_memory(const Simulation& sim, int e = 0);
/// The mean of entity e's positions now.
Eigen::Vector3d centroid(const Simulation& sim, int e = 0);

/// A StepContext over a copy of a world's state, which a test may edit, with
/// the world's real terrain grid and moving queries (the simulation must
/// outlive it; the moving queries read the simulation's own positions). React and
/// Remember are called as the kernel calls them: r zeroed, m_next holding m.
class FakeContext {
 public:
  explicit FakeContext(const Simulation& sim, int entity = 0);

  Eigen::Matrix3Xd p, v, m, p0;  ///< the whole world (3 x N), global indices
  Block block;                    ///< the entity's rows
  int moving = 0;                 ///< rows [0, moving) move
  std::int64_t step = 0;          ///< steps done
  double time_step = 0.01;

  /// The context over the buffers above as they are now.
  StepContext context() const;
  /// R of `entity` in this context (3 x n).
  Eigen::Matrix3Xd react(Entity& entity) const;
  /// M of `entity` in this context: m' (3 x n).
  Eigen::Matrix3Xd remember(Entity& entity) const;
  const TerrainQueries& terrain() const { return *terrain_; }
  const MovingQueries& moving_queries() const { return *moving_queries_; }

 private:
  const TerrainQueries* terrain_;
  const MovingQueries* moving_queries_;
};

/// Where two states first differ, bit for bit (so -0 differs from +0, and a
/// NaN equals only the same NaN).
struct StateDifference {
  bool same = true;
  std::string what;  ///< "p", "v", "m", "step" or "size"
  int particle = -1;  ///< global index
  int component = -1;  ///< 0 x, 1 y, 2 z
  double a = 0.0, b = 0.0;
  /// "" when the same, else e.g. "m of particle 3 (y): 1.5 against 1.5000000000000002".
  std::string describe() const;
};
StateDifference compare_columns(const std::string& what, const Eigen::Ref<const Eigen::Matrix3Xd>& a,
                                const Eigen::Ref<const Eigen::Matrix3Xd>& b);
/// p, v and m of every particle, and the step count.
StateDifference compare_states(const Simulation& a, const Simulation& b);
/// True when the two arrays hold the same bits.
bool same_bits(const Eigen::Ref<const Eigen::Matrix3Xd>& a, const Eigen::Ref<const Eigen::Matrix3Xd>& b);

/// Steps `sim` and its dense twin (made from sim now) together, `steps`
/// steps, and returns the worst max_relative_deviation seen after any step.
double worst_dense_deviation(Simulation& sim, std::int64_t steps);

}  // namespace sixmat::testing
