// The contract between the kernel and entity/terrain plugins. A plugin
// includes only the headers in this folder and links nothing of the kernel:
// everything it calls is inline here or a virtual of an object it is handed.
#pragma once

#ifndef BOOST_DLL_USE_STD_FS
#define BOOST_DLL_USE_STD_FS
#endif

#include <boost/config.hpp>
#include <boost/dll/alias.hpp>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sixmat/moving_queries.h"
#include "sixmat/params.h"
#include "sixmat/queries.h"
#include "sixmat/state_view.h"

namespace sixmat {

/// Bumped whenever anything in this folder changes layout or meaning.
/// 2: Entity::list_bonds (a new virtual: the vtable changed).
inline constexpr std::uint32_t kPluginApiVersion = 2;

/// Initial values an entity supplies, in its local coordinates (docs/model.md
/// section 4: placement is applied by the kernel afterwards).
struct EntityInit {
  Eigen::Matrix3Xd p0;  ///< initial positions (3 x n)
  Eigen::Matrix3Xd m0;  ///< initial memory (3 x n)
  Eigen::VectorXd d;    ///< damping coefficients (n)
  /// (n) 1 where m0's column is a position, so placement moves it too
  /// (Inchworm's leg anchors), 0 where memory is not a position.
  std::vector<std::uint8_t> memory_is_position;
};

/// b of an entity as a list (Entity::list_bonds), in local indices. add(i, j)
/// sets b_ij = b_ji = 1, add_one_way(i, j) sets b_ij = 1 only. Order and
/// repeats do not matter: the kernel sorts the entries into its rows.
class BondList {
 public:
  /// One entry (row, col): b_row,col = 1.
  struct Entry {
    std::int32_t row;
    std::int32_t col;
  };
  void add(int i, int j) {
    entries_.push_back({i, j});
    entries_.push_back({j, i});
  }
  void add_one_way(int i, int j) { entries_.push_back({i, j}); }
  /// Room for `bonds` more add() calls.
  void reserve(std::size_t bonds) { entries_.reserve(entries_.size() + 2 * bonds); }
  const std::vector<Entry>& entries() const { return entries_; }
  void clear() { entries_.clear(); }

 private:
  std::vector<Entry> entries_;
};

/// What a particle may collide with besides its own entity (whose pairs the
/// entity's collides_own rule decides).
struct CollisionFilter {
  bool terrain = true;         ///< c_ij = 1 for every terrain particle j
  bool other_entities = true;  ///< c_ij = 1 for particles of other entities (if the world allows)
};

/// Everything React and Remember may read: the start-of-step state of the
/// whole world (global indices), the same state of the entity's own block
/// (local indices), the kernel's terrain queries and its queries over the
/// moving particles (the last field: plugins built before it never read it).
struct StepContext {
  WorldView world;                          ///< all particles, global indices
  LocalView own;                            ///< this entity's block, local indices
  Block block;                              ///< where the block sits globally
  const TerrainQueries* terrain = nullptr;  ///< never null during a step
  std::int64_t step = 0;                    ///< steps completed before this one
  double time_step = 0.01;                  ///< t of the model
  const MovingQueries* moving = nullptr;    ///< never null during a step

  StepContext(const WorldView& w, Block b, const TerrainQueries* t, std::int64_t steps_done,
              double dt, const MovingQueries* mq = nullptr)
      : world(w), own(w, b), block(b), terrain(t), step(steps_done), time_step(dt), moving(mq) {}
};

/// A line an entity reports for pictures (a sensor beam, say).
struct OverlayLine {
  double from[3] = {0, 0, 0};
  double to[3] = {0, 0, 0};
  int hit = 0;  ///< 1: drawn as "hit" (the beam sees terrain), 0: as "miss"
};

/// An entity: one block of particles with its rules, R and M (docs/model.md
/// sections 1-3). All indices are local to the entity's block.
///
/// React and Remember are functions of their context: whatever must persist
/// from step to step lives in the memory m, never in the object. The kernel
/// may call React several times per step (substeps), from any thread (one
/// entity at a time per object), and a test may share one object between two
/// worlds. Observables are the exception: they describe the last React call.
class BOOST_SYMBOL_VISIBLE Entity {
 public:
  virtual ~Entity() = default;

  /// Number of particles of the block.
  virtual int particle_count() const = 0;

  /// Fills p0, m0, d and memory_is_position (already sized by the kernel).
  virtual void initial_state(EntityInit& init) const = 0;

  /// b_ij for i, j of this entity; p0 is the placed initial state (3 x n).
  virtual bool bonded(int i, int j, const ConstColumns& p0) const = 0;

  /// b as a list: an entity that fills `out` and returns true is never asked
  /// bonded(i, j) for every pair at load (n^2 calls: minutes for 10^5
  /// particles). The list must say what bonded says; bonded stays for tests
  /// and small entities. The default lists nothing and returns false.
  virtual bool list_bonds(const ConstColumns& /*p0*/, BondList& /*out*/) const { return false; }

  /// What particle i may collide with outside its own entity.
  virtual CollisionFilter collision_filter(int i) const = 0;

  /// c_ij for i, j of this entity (i != j); p0 as for bonded. Evaluated when
  /// neighbour lists are rebuilt, never per step.
  virtual bool collides_own(int i, int j, const ConstColumns& p0) const = 0;

  /// Writes R_i for every particle of the block into r (3 x n, zeroed before).
  virtual void react(const StepContext& ctx, MutableColumns r) = 0;

  /// Writes m'_i = M_i(p, m) into m_next (3 x n, holding m on entry).
  virtual void remember(const StepContext& ctx, MutableColumns m_next) = 0;

  /// Name of the part particle i belongs to ("body", "leg", "wheel"...), used
  /// as the species in trajectories and for colours in pictures.
  virtual const char* part_name(int /*i*/) const { return "body"; }

  /// Lines the entity wants drawn over pictures, as of its last React
  /// (Roller's beams): world coordinates, and whether the line "hits".
  virtual int overlay_count() const { return 0; }
  virtual OverlayLine overlay(int /*k*/) const { return {}; }

  /// Observables the entity reports after each React (beam flags, phase...).
  virtual int observable_count() const { return 0; }
  virtual const char* observable_name(int /*k*/) const { return ""; }
  virtual double observable(int /*k*/) const { return 0.0; }
};

/// Where a point is along a terrain that defines a progress measure.
struct Progress {
  double along = 0.0;    ///< distance along the terrain's course, in its own unit
  double lateral = 0.0;  ///< distance from its centre line
};

/// A terrain: static particles, never integrated.
class BOOST_SYMBOL_VISIBLE Terrain {
 public:
  virtual ~Terrain() = default;
  /// Number of particles.
  virtual long long particle_count() const = 0;
  /// Writes the positions, in world coordinates and the terrain's index order (3 x n).
  virtual void positions(MutableColumns p) const = 0;
  /// True when progress() means something for this terrain.
  virtual bool has_progress() const { return false; }
  /// Progress of point x along the terrain (only when has_progress()).
  virtual Progress progress(const Eigen::Vector3d& /*x*/) const { return {}; }
  /// Unit of Progress::along for summaries ("rings", "units").
  virtual const char* progress_unit() const { return "units"; }
};

enum class PluginKind : std::uint32_t { Entity = 1, Terrain = 2 };

/// The one symbol a plugin exports (C layout). The loader reads api_version
/// and descriptor_size before touching any other field.
struct PluginDescriptor {
  std::uint32_t api_version;      ///< kPluginApiVersion the plugin was built with
  std::uint32_t descriptor_size;  ///< sizeof(PluginDescriptor) the plugin was built with
  const char* name;               ///< [a-z0-9_]+, equal to the file's libsixmat_<name>.so
  const char* version;            ///< the plugin's own version, e.g. "1.0.0"
  PluginKind kind;
  const ParamSpec* params;  ///< declared keys
  std::uint32_t param_count;
  /// Entity plugins: create from validated parameters, or fill err and return nullptr.
  Entity* (*create_entity)(const ParamSet& params, PluginError& err);
  void (*destroy_entity)(Entity* entity);
  /// Terrain plugins: as above.
  Terrain* (*create_terrain)(const ParamSet& params, PluginError& err);
  void (*destroy_terrain)(Terrain* terrain);
};

}  // namespace sixmat

/// Exports `descriptor` (a PluginDescriptor variable) under the name the loader looks for.
#define SIXMAT_EXPORT_PLUGIN(descriptor) BOOST_DLL_ALIAS(descriptor, sixmat_plugin_descriptor)
