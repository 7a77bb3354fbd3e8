// The checked definition of a world file (docs/world_format.md): what the
// loader reads (world_loader.h) and builds into a World.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/blocks.h"
#include "core/settings.h"
#include "error_list.h"
#include "plugin_library.h"
#include "sixmat/world_outputs.h"
#include "world_limits.h"

namespace sixmat {

/// [simulation]: the kernel's settings and what the file adds.
struct SimulationDef : WorldSettings {
  long long steps = 1000;
  bool auto_method = false;  // method = "auto": chosen before the run (method_choice.h)
  double tolerance = 0.0;    // for method = "auto" (> 0 there)
};

/// An entity's start beyond its plugin and placement: `velocity`, `state`,
/// `jitter` (docs/world_format.md section 2; kernel core/initial_motion.h).
struct InitialDef {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  std::string state_file;  // the --dump-state file, resolved ("" = the plugin's state)
  SourcePlace state_at;    // where `state` was written
  double jitter_position = 0.0, jitter_velocity = 0.0;
  std::uint64_t jitter_seed = 0;  // of a replicate's copy: replica_jitter_seed (entity_tables.h)
};

/// One [[entity]] (after replication: one per copy) or [[terrain]].
struct ComponentDef {
  std::string name;
  SourcePlace at;                        // its table in the file
  const LoadedPlugin* plugin = nullptr;  // owned by the registry
  Placement placement;                   // entities only
  InitialDef initial;                    // entities only
  ParamSet params;                       // every declared key, checked
  long long replica = -1;                // copy number within its replicate, -1 when not replicated
  long long replicas_left = 1;           // copies of its replicate from this one on
};

struct WorldDefinition {
  std::string file;  // as given, for messages
  std::string text;  // the file's text (checkpoints keep it)
  LoadLimits limits;  // what it was read under; build_world keeps to them too
  SimulationDef simulation;
  std::vector<ComponentDef> entities;
  std::vector<ComponentDef> terrains;
  OutputDef output;
};

}  // namespace sixmat
