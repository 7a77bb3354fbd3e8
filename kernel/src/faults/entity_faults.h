// Plugin hooks (React, Remember) run at the boundary: what a hook throws must
// not escape a worker thread (that would end the process), and a non-finite
// value it writes must not reach the state. Both are kept per entity while
// the hooks run, on any thread, and raised afterwards for the lowest entity,
// naming plugin, entity, particle and step. The output
// hooks (observable, overlay) are called through output_hook.
#pragma once

#include <cmath>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "core/non_finite.h"
#include "world/world.h"

namespace sixmat {

class EntityFaults {
 public:
  explicit EntityFaults(int entities = 0) { reset(entities); }

  /// No fault kept, for `entities` entities (the storage is kept: a step
  /// reuses it rather than allocating its lists again).
  void reset(int entities) {
    thrown_.resize(static_cast<std::size_t>(entities));
    for (std::string& s : thrown_) s.clear();
    non_finite_.assign(static_cast<std::size_t>(entities), -1);
    out_of_memory_.assign(static_cast<std::size_t>(entities), 0);
  }

  /// Runs hook(e) for entities [begin, end), keeping what it throws, then
  /// checks the entity's columns of `out` (while they are in cache).
  template <class Hook>
  void run(const BlockLayout& layout, int begin, int end, const Eigen::Ref<const Eigen::Matrix3Xd>& out, Hook&& hook) {
    for (int e = begin; e < end; ++e) {
      try {
        hook(e);
      } catch (const std::bad_alloc&) {
        out_of_memory_[e] = 1;  // the machine's limit, not the plugin's fault
        continue;
      } catch (const std::exception& ex) {
        thrown_[e] = ex.what();
        continue;
      } catch (...) {
        thrown_[e] = "unknown exception";
        continue;
      }
      const Block b = layout.entities[e].block;
      const int i = first_non_finite(out, b.first, b.first + b.count);
      if (i < b.first + b.count) non_finite_[e] = i;
    }
  }

  /// Throws std::bad_alloc when a hook ran out of memory; else
  /// SimulationError for the lowest entity whose hook threw ("<hook>
  /// threw: ..."), failing that for the lowest non-finite particle ("<value>
  /// is not finite"); returns when there was none of these.
  void raise(const World& world, const char* hook, const char* value) const;

 private:
  std::vector<std::string> thrown_;
  std::vector<int> non_finite_;
  std::vector<char> out_of_memory_;
};

/// Throws SimulationError "step N: entity '<name>' (plugin <p>): <what>".
[[noreturn]] void throw_output_fault(const World& world, const EntitySlot& slot, const std::string& what);

/// Calls an output hook of an entity (observable, overlay: what writers ask
/// for between steps) as hook(). What it throws becomes a SimulationError
/// "step N: entity '<name>' (plugin <p>): <what> threw: ..." (N the steps
/// taken), so that a run stops with the plugin named, its outputs whole.
template <class Hook>
auto output_hook(const World& world, const EntitySlot& slot, const std::string& what, Hook&& hook)
    -> decltype(hook()) {
  try {
    return hook();
  } catch (const std::bad_alloc&) {
    throw;  // out of memory is not the plugin's fault
  } catch (const std::exception& e) {
    throw_output_fault(world, slot, what + " threw: " + e.what());
  } catch (...) {
    throw_output_fault(world, slot, what + " threw: unknown exception");
  }
}

/// The observable k of an entity through output_hook; a non-finite value
/// stops the run the same way (a CSV must not hold a silent NaN).
double checked_observable(const World& world, const EntitySlot& slot, int k);
/// The overlay k of an entity through output_hook.
OverlayLine checked_overlay(const World& world, const EntitySlot& slot, int k);

}  // namespace sixmat
