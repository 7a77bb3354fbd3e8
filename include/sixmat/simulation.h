// The application API: load a world, step it, read and set its state,
// checkpoint it. What the sixmat command, the pictures, the Python module
// and any outside program use; the engine's own headers stay inside it.
//
//   sixmat::Simulation sim = sixmat::Simulation::load("worlds/roller_flat.toml");
//   sim.step(1000);
//   Eigen::Vector3d first = sim.positions().col(0);
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sixmat/entity_factory.h"
#include "sixmat/errors.h"
#include "sixmat/export.h"
#include "sixmat/checkpoint_file.h"
#include "sixmat/plugin_api.h"
#include "sixmat/world_outputs.h"

namespace sixmat {

/// Terrains built once and shared by every world loaded with this store
/// (LoadOptions::terrains), for many runs in one process (`sixmat sweep`): a
/// world whose terrains, parameters and moving particle count are those of
/// an earlier load copies that load's terrain particles and static grid
/// instead of building them. Results are the same, bit for bit. Thread-safe.
class SIXMAT_API TerrainStore {
 public:
  TerrainStore();
  ~TerrainStore();
  TerrainStore(const TerrainStore&) = delete;
  TerrainStore& operator=(const TerrainStore&) = delete;
  /// Terrain sets built so far (each once).
  int built() const;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// How a world is loaded.
struct LoadOptions {
  /// Folders searched for plugins first (then SIXMAT_PLUGIN_PATH, then the
  /// folders beside the installed program).
  std::vector<std::filesystem::path> plugin_path;
  /// Key overrides applied to the file before it is checked: the key's path
  /// in the file ("simulation.time_step", "entity.roller.yaw",
  /// "terrain.0.size") and a TOML value ("5.0", "[1, 0, 0]", "\"flat\"").
  std::vector<std::pair<std::string, std::string>> set;
  /// Threads (0: automatic); unset keeps the file's [simulation] threads.
  std::optional<int> threads;
  /// Build the world (false: read and check the file only).
  bool build = true;
  /// Choose the method of a world whose [simulation] method is "auto" while
  /// loading (false: left to Simulation::choose_method, which reports why).
  bool choose_method = true;
  /// Entities made in this process, by [[entity]] name: a table with
  /// plugin = "python" is made by the factory of its name (entity_factory.h).
  /// A resumed checkpoint needs the same factories.
  EntityFactories entities;
  /// Where terrains are shared between loads (null: each load builds its own).
  std::shared_ptr<TerrainStore> terrains;
};

/// One entity or terrain of a world: its block of rows and its plugin.
struct ComponentInfo {
  std::string name;
  std::string plugin;
  int first = 0;  ///< its block: global rows [first, first + count)
  int count = 0;
  /// Entities: where the world file placed it (docs/model.md section 4:
  /// p = position + Ry(yaw) p_local); zero for terrains.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw_degrees = 0.0;
  std::int64_t bonds = 0;  ///< entities: its bonds, each pair once (bonds never cross entities)
};

/// A key a plugin declares (copied out of the library).
struct PluginParam {
  std::string key, type;   ///< type: "number", "integer", "boolean", "string", "array of numbers"
  std::string default_text;///< the default as TOML ("0.5", "\"paper\"", "[0, 0, 0]")
  double min = 0.0, max = 0.0;
  std::string choices;     ///< strings only: allowed values separated by '|'
  std::string unit, help;
  double default_number = 0.0;       ///< number, integer, boolean (0 or 1): the declared default
  std::vector<double> default_list;  ///< lists: the declared default (list_length numbers)
  bool unit_declared = false;        ///< the declaration has a unit ("" for none), not a null pointer
  bool help_declared = false;        ///< the declaration has a help line, not a null pointer
};

/// A plugin found on the search path.
struct PluginInfo {
  std::string name;
  std::string version;
  std::string kind;  ///< "entity" or "terrain"
  std::string file;
  std::uint32_t api_version = 0;
  std::vector<PluginParam> params;
  std::string refused;  ///< why the loader refused the file ("" when loadable)
};

/// The figures of a run's summary.
struct RunFigures {
  std::int64_t steps = 0;              ///< steps done
  double seconds = 0.0;                ///< time spent stepping, as profiled
  double steps_per_second = 0.0;
  int particles = 0, moving = 0, threads = 1;
  std::int64_t bonds = 0;              ///< bonds (each pair once)
  std::int64_t contact_candidates = 0; ///< contact pairs the broad phase keeps now
  double pairs_per_step = 0.0;         ///< bond and contact terms computed per step
  double pairs_against_n_squared = 0.0;///< that against N^2 (the dense formula's count)
  double bytes_per_moving_particle = 0.0, bytes_per_static_particle = 0.0;
  double memory_bytes = 0.0;           ///< of the moving and the static particles together
  std::int64_t bond_entries = 0;       ///< b's entries: each bond from both ends (b_ij and b_ji)
  double contact_pairs_per_evaluation = 0.0;  ///< contact candidates per evaluation of C, averaged
  double evaluations_per_step = 0.0;   ///< evaluations of R, B and C per step (1 for the paper step)
  std::int64_t profiled_steps = 0;     ///< steps the phase times cover (this run's steps)
  std::string method_description;      ///< "paper", "substep k=4", "rk4 h=T/2"
  std::vector<std::pair<std::string, double>> phase_seconds;  ///< per phase of the step
};

/// Every plugin on the search path made of `extra` (first), the
/// environment and the default folders.
SIXMAT_API std::vector<PluginInfo> find_plugins(const std::vector<std::filesystem::path>& extra = {});

/// The entity of formula file `file` (docs/formulas.md) as find_plugins
/// lists a plugin: name "formula", its version and declared keys (the file
/// key first). Throws InputError when the file cannot be read or compiled.
SIXMAT_API PluginInfo formula_plugin_info(const std::filesystem::path& file);

/// The search path that find_plugins and loading use.
SIXMAT_API std::vector<std::filesystem::path> plugin_search_path(const std::vector<std::filesystem::path>& extra = {});

/// The version of the library ("0.1.0").
SIXMAT_API const char* version();

class SIXMAT_API Simulation {
 public:
  /// Reads, checks and builds a world file. Throws InputError naming
  /// file:line:col for every problem found.
  static Simulation load(const std::filesystem::path& world_file, const LoadOptions& options = {});
  /// The same from TOML text; `source_name` stands for the file in messages.
  static Simulation from_text(std::string_view toml, std::string_view source_name = "<text>",
                              const LoadOptions& options = {});
  /// A world from a checkpoint (sixmat resume), bit for bit where it stopped.
  /// Throws InputError on a damaged or foreign checkpoint.
  static Simulation resume(const std::filesystem::path& checkpoint, const LoadOptions& options = {});
  /// resume() in two halves, for a program that looks at the world between
  /// them: rebuild() builds the world `ck` holds as of step 0 and checks its
  /// plugins against the ones that wrote it (CheckpointError otherwise; bad
  /// world text is an InputError), restore() puts back its state, step and
  /// method (CheckpointError when the world no longer builds the same).
  static Simulation rebuild(const CheckpointFile& ck, const LoadOptions& options = {});
  void restore(const CheckpointFile& ck);

  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  ~Simulation();

  /// `count` steps of the world's method. Throws SimulationError naming step,
  /// entity, particle and likely cause when the run diverges (the state is
  /// then that of the last whole step).
  void step(std::int64_t count = 1);
  /// Back to step 0: the world built again from its file and overrides (the
  /// bits of a fresh load), keeping the method in use and the thread count.
  /// A simulation loaded with build = false is built here. Throws as a load
  /// does; the simulation is then left as it was.
  void restart();

  std::int64_t step_count() const;   ///< steps done (0-based: the next step is step_count() + 1)
  std::int64_t planned_steps() const;///< [simulation] steps of the file
  double time_step() const;          ///< t of the model
  double time() const;               ///< step_count() * time_step()
  std::string method() const;        ///< the method in use ("paper", "rk4"...; "auto" resolved)
  int substeps() const;              ///< the method's substeps per step (1 for most)
  bool auto_method() const;          ///< the file asked for method = "auto"
  double tolerance() const;          ///< its accuracy target (method = "auto")
  /// For method = "auto": measures the methods on fresh copies of the world
  /// over planned_steps() and takes the cheapest within tolerance(); returns
  /// the report of that choice ("" when the method is not "auto").
  std::string choose_method();
  /// The same over `horizon` steps instead of planned_steps().
  std::string choose_method(std::int64_t horizon);

  int particles() const;  ///< N: every particle, entities first (moving), then terrains
  int moving() const;     ///< the entities' particles: rows [0, moving())
  int threads() const;
  void set_threads(int threads);  ///< results do not depend on it; 0: automatic
  /// "the system started only 1 of the 4 threads asked for (why); running on
  /// 1" when it did, "" when every thread started.
  std::string thread_shortfall() const;

  /// Views of the state (3 x N, global index order). They are valid until
  /// the next call that changes the state (step, set_*, resume): the state
  /// lives in two buffers swapped by every step, so read them afresh.
  Eigen::Map<const Eigen::Matrix3Xd> positions() const;
  Eigen::Map<const Eigen::Matrix3Xd> velocities() const;
  Eigen::Map<const Eigen::Matrix3Xd> memory() const;
  /// The damping coefficients (N).
  Eigen::Map<const Eigen::VectorXd> damping() const;
  /// p0: the placed initial positions (3 x N), which fix the bonds' rest lengths.
  Eigen::Map<const Eigen::Matrix3Xd> initial_positions() const;
  /// [simulation] collide_entities: whether particles of different entities collide.
  bool collide_entities() const;

  /// Sets the positions or velocities of rows [first, first + cols) between
  /// steps. Throws InputError when the rows are outside the moving particles
  /// or a value is not finite (naming entity and particle).
  void set_positions(int first, const Eigen::Ref<const Eigen::Matrix3Xd>& p);
  void set_velocities(int first, const Eigen::Ref<const Eigen::Matrix3Xd>& v);
  /// Runs every entity's React on the state as it is, as at step `step`,
  /// without stepping: what their overlays show after it (a saved frame's
  /// beams drawn again). The state and the step count stay as they were.
  void react(std::int64_t step);

  const std::vector<ComponentInfo>& entities() const;
  const std::vector<ComponentInfo>& terrains() const;
  /// The entity of that name; throws InputError "no entity 'x' (entities: ...)".
  const ComponentInfo& entity(std::string_view name) const;
  /// The entity index of global row i (-1 for a terrain particle).
  int entity_of(int i) const;
  /// "entity 'worm' (plugin inchworm) particle 3 (global 3)".
  std::string describe(int i) const;

  /// The plugin object of entity e or terrain k (for pictures: part names,
  /// overlays, progress). Owned by the simulation.
  const Entity& entity_object(int e) const;
  /// The same object, for calling React and Remember outside a step (the
  /// dense twin, conformance checks): they are functions of their context.
  Entity& entity_object(int e);
  const Terrain& terrain_object(int k) const;
  /// Entity e's observables now, each checked finite (throws SimulationError
  /// naming the plugin otherwise).
  std::vector<std::pair<std::string, double>> observables(int e) const;
  /// The names of entity e's observables, in the order observables() gives.
  std::vector<std::string> observable_names(int e) const;
  /// Entity e's observable k now (k in the order observables() gives), checked
  /// like observables(): what a writer asks every row without the names.
  /// Throws std::out_of_range for a k the entity does not have.
  double observable(int e, int k) const;
  /// Entity e's overlay lines now (after a step: what its last React saw).
  std::vector<OverlayLine> overlays(int e) const;
  /// The species of global row i as trajectories name it: "<plugin>_<part>"
  /// for an entity's particle, "terrain" for a terrain's.
  std::string species(int i) const;
  /// The largest | |p_j - p_i| - rest length | over entity e's bonds now.
  double max_bond_stretch(int e) const;
  /// The terrain queries of the world's static grid.
  const TerrainQueries& terrain_queries() const;
  /// The queries over the moving particles at the positions as they are now
  /// (StepContext::moving); the answers follow the state as it changes.
  const MovingQueries& moving_queries() const;

  /// Time the application spent on its outputs between steps: it shows as
  /// the "output" phase of figures(), apart from the step's own phases.
  void add_output_seconds(double seconds);
  /// The [output] table of the world file.
  const OutputDef& outputs() const;

  /// The final-state CSV of `sixmat run --dump-state`
  /// (index,entity,local,x,y,z,vx,vy,vz,mx,my,mz; %.17g).
  std::string state_csv() const;
  /// Writes state_csv() to `file` atomically.
  void dump_state(const std::filesystem::path& file) const;

  /// Writes a checkpoint atomically: the world file's text, the state and the
  /// step. `outputs` is the application's own section (the CLI keeps where
  /// its output files stand), returned by resumed_outputs().
  void checkpoint(const std::filesystem::path& file, std::string_view outputs = {}) const;
  /// The same with the step the run means to reach (resume goes on to it;
  /// the other form records the file's steps, or the step reached if later).
  void checkpoint(const std::filesystem::path& file, std::string_view outputs, std::int64_t target_step) const;
  /// The outputs section of the checkpoint this simulation was resumed from
  /// ("" otherwise), and the step the resumed run planned to reach.
  const std::string& resumed_outputs() const;
  std::int64_t resumed_target_step() const;

  /// The summary's figures now.
  RunFigures figures() const;

  /// What loading found worth a warning but not a refusal, one line each
  /// (a large entity whose bonds had to be found pair by pair).
  const std::vector<std::string>& warnings() const;

  /// The world file's name as given, and its text.
  const std::string& file() const;
  const std::string& text() const;

  struct Impl;
  /// A simulation over an engine the engine's own floors built (their tests'
  /// worlds made in code); Impl is theirs alone to make.
  static Simulation adopt(std::unique_ptr<Impl> impl);
  /// The engine behind the API (for the engine's own floors only).
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  explicit Simulation(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sixmat
