// A World: the six matrices of one scene (state, b as rows, c as rules and
// candidates), its blocks and entities, and the static grid. Built by
// WorldBuilder from entities and terrains; stepped by step.h.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sixmat/errors.h"

#include "core/blocks.h"
#include "core/initial_motion.h"
#include "world/static_terrain.h"
#include "bonds/bonds.h"
#include "contacts/collision_rules.h"
#include "contacts/contacts.h"
#include "contacts/moving_index.h"
#include "sixmat/method.h"
#include "core/profile.h"
#include "core/settings.h"
#include "core/simd.h"
#include "parallel/row_parts.h"
#include "core/state.h"
#include "contacts/terrain_grid.h"
#include "parallel/thread_pool.h"

namespace sixmat {

struct MethodScratch;  // integrator.cc's buffers and solver (no state: results never depend on it)

/// Each bond pair's runaway length squared (faults/divergence.cc), made on
/// first use for settings.runaway_stretch; no state.
struct RunawayLimits {
  std::vector<double> limit_sq;  // (pairs)
  double factor = 0.0;           // the runaway_stretch they were made for
};

class World {
 public:
  State state;
  BlockLayout layout;
  BondRows bonds;
  CollisionRules collisions;
  TerrainGrid grid;
  ContactCandidates contacts;
  MovingIndex moving_index;  ///< StepContext::moving, pointed at state by each step
  WorldSettings settings;
  Profile profile;
  std::int64_t step_count = 0;  // steps taken
  /// The lanes the kernel's loops run in (core/simd.h): SIXMAT_SIMD's
  /// variant when the world is made, else the widest this CPU runs. Any
  /// variant gives the same bits.
  Simd simd = simd_from_environment();
  std::shared_ptr<MethodScratch> method_scratch;  // made on first use by integrator.cc
  RunawayLimits runaway_limits;
  /// The likely cause of a divergence of entity e (an index of
  /// layout.entities) for its message (faults/divergence.h); the analysis
  /// floor installs the stability prediction's reading.
  std::function<std::string(World&, int e)> explain_divergence;
  /// The shared terrain this world's static columns and grid came from (the
  /// grid reads its positions), or null when the world placed its own.
  std::shared_ptr<const StaticTerrain> static_terrain;
  /// What the build found worth saying but not refusing (a large entity whose
  /// bonds were found by asking bonded(i, j) for every pair).
  std::vector<std::string> warnings;

  /// The pool starts with one thread; WorldBuilder::build sets the count
  /// from settings.threads once the moving particles are known.
  explicit World(const WorldSettings& s) : settings(s), pool_(std::make_unique<ThreadPool>(1)) {}
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  ThreadPool& pool() { return *pool_; }
  /// The moving rows cut into one part per thread (row_parts.h), made on
  /// first use after the thread count changes.
  const RowParts& row_parts();
  /// Moves the parts' cuts towards equal times (RowParts::rebalance).
  void rebalance_row_parts(const std::vector<double>& part_seconds) {
    row_parts_.rebalance(layout, part_seconds);
  }
  /// Changes the number of threads (results do not depend on it); 0 (or
  /// less) chooses it: auto_threads().
  void set_threads(int threads);
  /// Every core, but at most one thread per kRowsPerAutoThread moving
  /// particles: a step of a small world is too short for the threads' hand-
  /// overs to pay. Measured on 2 cores with rows of Inchworms: 496 moving
  /// particles ran 6 - 12% slower on 2 threads than on one, 992 ran 20 - 31%
  /// faster; one Inchworm (62) ran at 0.44x.
  int auto_threads() const;
  static constexpr int kRowsPerAutoThread = 384;
  /// Above this many particles an entity that lists no bonds is warned
  /// about: its n^2 calls of bonded take about a second from here on.
  static constexpr int kLargePredicateEntity = 10000;
  int moving() const { return state.moving; }
  int size() const { return state.size(); }

 private:
  std::unique_ptr<ThreadPool> pool_;
  RowParts row_parts_;
};

/// Lays out blocks (entities first, then terrains, each in order of adding),
/// places entities and builds b, the collision rules and the static grid.
class WorldBuilder {
 public:
  /// `motion` is applied after the placement (initial_motion.h).
  void add_entity(std::string name, std::string plugin, std::shared_ptr<Entity> entity,
                  Placement placement = {}, InitialMotion motion = {});
  void add_terrain(std::string name, std::string plugin, std::shared_ptr<Terrain> terrain);
  /// Takes the terrains from `shared` instead (built for the same count of
  /// moving particles): no add_terrain then. The world is the same, bit for bit.
  void use_static_terrain(std::shared_ptr<const StaticTerrain> shared) { shared_ = std::move(shared); }
  /// Throws std::invalid_argument naming the entity and particle on bad initial values.
  std::unique_ptr<World> build(const WorldSettings& settings) const;

 private:
  std::vector<EntitySlot> entities_;
  std::vector<InitialMotion> motions_;  // one per entity
  std::vector<TerrainSlot> terrains_;
  std::shared_ptr<const StaticTerrain> shared_;
};

}  // namespace sixmat
