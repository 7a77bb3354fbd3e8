#include "sixmat/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "divergence_reading.h"
#include "faults/entity_faults.h"
#include "memory_report.h"
#include "method_choice.h"
#include "checkpoint_file_impl.h"
#include "simulation_impl.h"
#include "integrators/step.h"
#include "step/paper_step.h"
#include "terrain_store_impl.h"
#include "thread_count.h"
#include "part_names.h"

namespace sixmat {

namespace {

void describe_components(Simulation::Impl& s) {
  const auto& row_pairs = s.w().bonds.row_pairs;
  for (const EntitySlot& e : s.w().layout.entities) {
    const std::int64_t bonds =
        row_pairs.empty() ? 0 : row_pairs[e.block.first + e.block.count] - row_pairs[e.block.first];
    s.entities.push_back({e.name, e.plugin, e.block.first, e.block.count, e.placement.position,
                          e.placement.yaw_degrees, bonds});
  }
  for (const TerrainSlot& t : s.w().layout.terrains) {
    s.terrains.push_back({t.name, t.plugin, t.block.first, t.block.count});
  }
}

// "auto" chooses the method over the run's planned steps from step 0, on
// fresh copies of the world (method_choice.h). Returns the choice's report,
// empty for a world with a method of its own.
std::string resolve_auto_method(Simulation::Impl& s, std::int64_t horizon) {
  if (!s.definition.simulation.auto_method) return "";
  const MethodChoice choice = choose_method(s.definition, s.definition.simulation.tolerance, horizon);
  s.w().settings.method = choice.method;
  s.w().settings.substeps = choice.substeps;
  return choice.report;
}

int observable_count(const World& w, const EntitySlot& slot) {
  return output_hook(w, slot, "observable_count", [&] { return slot.entity->observable_count(); });
}

// The definition's World at step 0 (terrains from the shared store, if any),
// with the stability reading that explains a divergence.
std::unique_ptr<World> fresh_world(const Simulation::Impl& s) {
  std::unique_ptr<World> w = build_world(s.definition, s.terrain_store ? &s.terrain_store->impl().cache : nullptr);
  explain_divergences_by_stability(*w);
  return w;
}

std::unique_ptr<Simulation::Impl> build(std::unique_ptr<Simulation::Impl> s, const LoadOptions& options) {
  if (options.threads) s->definition.simulation.threads = checked_thread_count(*options.threads, "threads");
  s->terrain_store = options.terrains;
  if (!options.build) return s;
  s->world = fresh_world(*s);
  describe_components(*s);
  return s;
}

std::unique_ptr<Simulation::Impl> fresh(const LoadOptions& options) {
  auto s = std::make_unique<Simulation::Impl>();
  s->registry = std::make_unique<PluginRegistry>(plugin_search_path(options.plugin_path));
  s->registry->set_in_process(options.entities);
  return s;
}

void check_rows(const Simulation::Impl& s, int first, const Eigen::Ref<const Eigen::Matrix3Xd>& a, const char* what) {
  const World& w = s.w();
  if (first < 0 || a.cols() > w.moving() || first > w.moving() - a.cols()) {
    throw InputError({std::string("set_") + what + ": rows [" + std::to_string(first) + ", " +
                      std::to_string(first + a.cols()) + ") are not within the moving particles [0, " +
                      std::to_string(w.moving()) + ")"});
  }
  for (Eigen::Index k = 0; k < a.cols(); ++k) {
    if (!a.col(k).allFinite()) {
      throw InputError({std::string("set_") + what + ": " + w.layout.describe(first + static_cast<int>(k)) +
                        ": value is not finite"});
    }
  }
}

}  // namespace

std::vector<std::filesystem::path> plugin_search_path(const std::vector<std::filesystem::path>& extra) {
  return PluginRegistry::default_search_path(extra);
}

const char* version() { return SIXMAT_VERSION; }

Simulation::Simulation(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Simulation Simulation::adopt(std::unique_ptr<Impl> impl) {
  if (impl->world && impl->entities.empty() && impl->terrains.empty()) describe_components(*impl);
  return Simulation(std::move(impl));
}
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::~Simulation() = default;

Simulation Simulation::load(const std::filesystem::path& world_file, const LoadOptions& options) {
  auto s = fresh(options);
  s->definition = read_world_file(world_file, *s->registry, {}, options.set);
  s = build(std::move(s), options);
  if (s->world && options.choose_method) resolve_auto_method(*s, s->definition.simulation.steps);
  return Simulation(std::move(s));
}

Simulation Simulation::from_text(std::string_view toml, std::string_view source_name, const LoadOptions& options) {
  auto s = fresh(options);
  s->definition = read_world_text(std::string(toml), std::string(source_name), *s->registry, {}, options.set);
  s = build(std::move(s), options);
  if (s->world && options.choose_method) resolve_auto_method(*s, s->definition.simulation.steps);
  return Simulation(std::move(s));
}

Simulation Simulation::resume(const std::filesystem::path& checkpoint, const LoadOptions& options) {
  try {
    const CheckpointFile ck = CheckpointFile::read(checkpoint);
    Simulation sim = rebuild(ck, options);
    sim.restore(ck);
    return sim;
  } catch (const CheckpointError& e) {
    throw InputError({e.what()});
  }
}

Simulation Simulation::rebuild(const CheckpointFile& file, const LoadOptions& options) {
  const Checkpoint& ck = file.impl().checkpoint;
  auto s = fresh(options);
  s->definition = read_world_text(ck.world_text, ck.world_file, *s->registry);
  check_plugins(ck, plugin_identities(s->definition), file.name());
  LoadOptions built = options;
  built.build = true;
  return Simulation(build(std::move(s), built));
}

void Simulation::restore(const CheckpointFile& file) {
  const Checkpoint& ck = file.impl().checkpoint;
  Impl& s = *impl_;
  // "auto" keeps the choice the run made when it began (the checkpoint records it).
  restore_checkpoint(s.w(), ck, file.name(), s.definition.simulation.auto_method);
  s.resumed_outputs = ck.outputs;
  s.resumed_target_step = ck.target_step;
}

void Simulation::step(std::int64_t count) { run(impl_->w(), count); }

void Simulation::restart() {
  Impl& s = *impl_;
  std::unique_ptr<World> fresh = fresh_world(s);
  if (!s.world) {
    s.world = std::move(fresh);
    describe_components(s);
    return;
  }
  const WorldSettings& kept = s.w().settings;
  fresh->settings.method = kept.method;
  fresh->settings.substeps = kept.substeps;
  fresh->set_threads(kept.threads);
  s.world = std::move(fresh);
}

std::int64_t Simulation::step_count() const { return impl_->w().step_count; }
std::int64_t Simulation::planned_steps() const { return impl_->definition.simulation.steps; }
double Simulation::time_step() const {
  return impl_->world ? impl_->w().settings.time_step : impl_->definition.simulation.time_step;
}
double Simulation::time() const { return static_cast<double>(step_count()) * time_step(); }
std::string Simulation::method() const { return method_name(impl_->w().settings.method); }
int Simulation::substeps() const { return impl_->w().settings.substeps; }
bool Simulation::auto_method() const { return impl_->definition.simulation.auto_method; }
double Simulation::tolerance() const { return impl_->definition.simulation.tolerance; }

std::string Simulation::choose_method() { return choose_method(impl_->definition.simulation.steps); }

std::string Simulation::choose_method(std::int64_t horizon) { return resolve_auto_method(*impl_, horizon); }

void Simulation::add_output_seconds(double seconds) { impl_->w().profile.add(Phase::Output, seconds); }
const OutputDef& Simulation::outputs() const { return impl_->definition.output; }

int Simulation::particles() const { return impl_->w().size(); }
int Simulation::moving() const { return impl_->w().moving(); }
int Simulation::threads() const { return impl_->w().pool().size(); }
void Simulation::set_threads(int threads) { impl_->w().set_threads(checked_thread_count(threads, "threads")); }

std::string Simulation::thread_shortfall() const {
  const ThreadPool& pool = impl_->w().pool();
  if (pool.start_failure().empty()) return "";
  return "the system started only " + std::to_string(pool.started()) + " of the " + std::to_string(pool.requested()) +
         " threads asked for (" + pool.start_failure() + "); running on " + std::to_string(pool.size());
}

Eigen::Map<const Eigen::Matrix3Xd> Simulation::positions() const {
  const auto& p = impl_->w().state.p;
  return {p.data(), 3, p.cols()};
}
Eigen::Map<const Eigen::Matrix3Xd> Simulation::velocities() const {
  const auto& v = impl_->w().state.v;
  return {v.data(), 3, v.cols()};
}
Eigen::Map<const Eigen::Matrix3Xd> Simulation::memory() const {
  const auto& m = impl_->w().state.m;
  return {m.data(), 3, m.cols()};
}
Eigen::Map<const Eigen::VectorXd> Simulation::damping() const {
  const auto& d = impl_->w().state.d;
  return {d.data(), d.size()};
}

Eigen::Map<const Eigen::Matrix3Xd> Simulation::initial_positions() const {
  const auto& p0 = impl_->w().state.p0;
  return {p0.data(), 3, p0.cols()};
}
bool Simulation::collide_entities() const { return impl_->w().settings.collide_entities; }

void Simulation::set_positions(int first, const Eigen::Ref<const Eigen::Matrix3Xd>& p) {
  check_rows(*impl_, first, p, "positions");
  impl_->w().state.p.middleCols(first, p.cols()) = p;
  // The contact candidates were found around the old positions.
  impl_->w().contacts.init(impl_->w().state, impl_->w().contacts.skin());
}

void Simulation::react(std::int64_t step) {
  World& w = impl_->w();
  const std::int64_t now = w.step_count;
  w.step_count = step;
  try {
    evaluate_reactions(w);
  } catch (...) {
    w.step_count = now;
    throw;
  }
  w.step_count = now;
}

void Simulation::set_velocities(int first, const Eigen::Ref<const Eigen::Matrix3Xd>& v) {
  check_rows(*impl_, first, v, "velocities");
  impl_->w().state.v.middleCols(first, v.cols()) = v;
}

const std::vector<ComponentInfo>& Simulation::entities() const { return impl_->entities; }
const std::vector<ComponentInfo>& Simulation::terrains() const { return impl_->terrains; }

const ComponentInfo& Simulation::entity(std::string_view name) const {
  std::string names;
  for (const ComponentInfo& e : impl_->entities) {
    if (e.name == name) return e;
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw InputError({"no entity '" + std::string(name) + "' (entities: " + names + ")"});
}

int Simulation::entity_of(int i) const {
  const World& w = impl_->w();
  if (i < 0 || i >= w.moving()) return -1;
  return w.layout.owner[i];
}

std::string Simulation::describe(int i) const { return impl_->w().layout.describe(i); }

const Entity& Simulation::entity_object(int e) const { return *impl_->w().layout.entities.at(e).entity; }
Entity& Simulation::entity_object(int e) { return *impl_->w().layout.entities.at(e).entity; }
const Terrain& Simulation::terrain_object(int k) const { return *impl_->w().layout.terrains.at(k).terrain; }

std::vector<std::pair<std::string, double>> Simulation::observables(int e) const {
  const World& w = impl_->w();
  const EntitySlot& slot = w.layout.entities.at(e);
  std::vector<std::pair<std::string, double>> out;
  std::vector<std::string> names = observable_names(e);
  for (std::size_t k = 0; k < names.size(); ++k) {
    out.emplace_back(std::move(names[k]), checked_observable(w, slot, static_cast<int>(k)));
  }
  return out;
}

std::vector<OverlayLine> Simulation::overlays(int e) const {
  const World& w = impl_->w();
  const EntitySlot& slot = w.layout.entities.at(e);
  std::vector<OverlayLine> out;
  const int n = output_hook(w, slot, "overlay_count", [&] { return slot.entity->overlay_count(); });
  for (int k = 0; k < n; ++k) out.push_back(checked_overlay(w, slot, k));
  return out;
}

std::vector<std::string> Simulation::observable_names(int e) const {
  const World& w = impl_->w();
  const EntitySlot& slot = w.layout.entities.at(e);
  std::vector<std::string> out;
  const int n = observable_count(w, slot);
  for (int k = 0; k < n; ++k) {
    out.push_back(output_hook(w, slot, "observable_name", [&] {
      const char* name = slot.entity->observable_name(k);
      return std::string(name ? name : "");
    }));
  }
  return out;
}

double Simulation::observable(int e, int k) const {
  const World& w = impl_->w();
  const EntitySlot& slot = w.layout.entities.at(e);
  const int n = observable_count(w, slot);
  if (k < 0 || k >= n) {
    throw std::out_of_range("observable " + std::to_string(k) + " of entity '" + slot.name + "': it has " +
                            std::to_string(n));
  }
  return checked_observable(w, slot, k);
}

std::string Simulation::species(int i) const {
  const World& w = impl_->w();
  if (i < 0 || i >= w.size()) throw std::out_of_range("species: row " + std::to_string(i) + " is not in the world");
  if (i >= w.moving()) return "terrain";
  const EntitySlot& e = w.layout.entity_of(i);
  try {
    return e.plugin + "_" + checked_part_name(e, i - e.block.first);
  } catch (const std::invalid_argument& err) {
    throw std::runtime_error(err.what());  // a plugin that changed its answer since the load
  }
}

double Simulation::max_bond_stretch(int e) const {
  const World& w = impl_->w();
  const Block b = w.layout.entities.at(e).block;
  const BondRows& bonds = w.bonds;
  const Eigen::Matrix3Xd& p = w.state.p;
  double worst = 0.0;
  for (int i = b.first; i < b.first + b.count; ++i) {
    for (std::uint32_t k = bonds.row_start[i]; k < bonds.row_start[i + 1]; ++k) {
      const double len = (p.col(bonds.col[k]) - p.col(i)).norm();
      worst = std::max(worst, std::abs(len - std::sqrt(bonds.rest_sq[k])));
    }
  }
  return worst;
}

const TerrainQueries& Simulation::terrain_queries() const { return impl_->w().grid; }

const MovingQueries& Simulation::moving_queries() const {
  World& w = impl_->w();
  w.moving_index.begin_step(w.state, w.layout, w.collisions);  // positions may have been edited
  return w.moving_index;
}

std::string Simulation::state_csv() const {
  const World& w = impl_->w();
  std::string out = "index,entity,local,x,y,z,vx,vy,vz,mx,my,mz\n";
  const State& st = w.state;
  char buf[512];
  for (int g = 0; g < w.moving(); ++g) {
    const EntitySlot& e = w.layout.entity_of(g);
    std::snprintf(buf, sizeof buf, "%d,%s,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", g,
                  e.name.c_str(), g - e.block.first, st.p(0, g), st.p(1, g), st.p(2, g), st.v(0, g), st.v(1, g),
                  st.v(2, g), st.m(0, g), st.m(1, g), st.m(2, g));
    out += buf;
  }
  return out;
}

void Simulation::dump_state(const std::filesystem::path& file) const { write_file_durably(file, state_csv()); }

void Simulation::checkpoint(const std::filesystem::path& file, std::string_view outputs) const {
  checkpoint(file, outputs, std::max<std::int64_t>(impl_->definition.simulation.steps, impl_->w().step_count));
}

void Simulation::checkpoint(const std::filesystem::path& file, std::string_view outputs,
                            std::int64_t target_step) const {
  Impl& s = *impl_;
  if (!s.identities_known) {
    s.plugins = plugin_identities(s.definition);
    s.identities_known = true;
  }
  // The rebuilt values (p0, d, the static rows) never change while stepping:
  // the world as it is gives those of a fresh build, without building one.
  if (s.rebuilt_hash == 0) s.rebuilt_hash = rebuilt_state_hash(s.w());
  Checkpoint ck = capture_checkpoint(s.w(), s.definition, s.plugins, s.rebuilt_hash);
  ck.target_step = target_step;
  ck.outputs = std::string(outputs);
  write_checkpoint(file, ck);
}

const std::string& Simulation::resumed_outputs() const { return impl_->resumed_outputs; }
std::int64_t Simulation::resumed_target_step() const { return impl_->resumed_target_step; }

RunFigures Simulation::figures() const {
  const World& w = impl_->w();
  const Profile& pr = w.profile;
  RunFigures f;
  f.steps = w.step_count;
  f.seconds = pr.total();
  f.steps_per_second = f.seconds > 0 ? static_cast<double>(pr.steps) / f.seconds : 0.0;
  f.particles = w.size();
  f.moving = w.moving();
  f.threads = threads();
  f.bonds = static_cast<std::int64_t>(w.bonds.entries() / 2);
  f.contact_candidates = static_cast<std::int64_t>(w.contacts.entries());
  const double evals = pr.evaluations > 0 ? static_cast<double>(pr.evaluations) : 1.0;
  const double contact_pairs = pr.evaluations > 0 ? pr.contact_evaluations / evals : 0.0;
  f.pairs_per_step = static_cast<double>(w.bonds.entries()) + contact_pairs;
  const double n = w.size();
  f.pairs_against_n_squared = n > 0 ? f.pairs_per_step / (n * n) : 0.0;
  const MemoryReport mem = memory_report(w);
  f.bytes_per_moving_particle = mem.per_moving;
  f.bytes_per_static_particle = mem.per_static;
  f.memory_bytes = static_cast<double>(mem.moving_bytes + mem.static_bytes);
  f.bond_entries = static_cast<std::int64_t>(w.bonds.entries());
  f.contact_pairs_per_evaluation = contact_pairs;
  f.evaluations_per_step = pr.steps > 0 ? pr.evaluations / static_cast<double>(pr.steps) : 0.0;
  f.profiled_steps = pr.steps;
  f.method_description = describe_method(w.settings.method, w.settings.substeps);
  for (int ph = 0; ph < static_cast<int>(Phase::kCount); ++ph) {
    f.phase_seconds.emplace_back(phase_name(static_cast<Phase>(ph)), pr.seconds[ph]);
  }
  return f;
}

const std::vector<std::string>& Simulation::warnings() const {
  static const std::vector<std::string> none;
  return impl_->world ? impl_->w().warnings : none;
}

const std::string& Simulation::file() const { return impl_->definition.file; }
const std::string& Simulation::text() const { return impl_->definition.text; }

}  // namespace sixmat
