// Metrics CSV: one row per entity each time write() is called (every K steps
// of a run), flushed at once, so a run that stops leaves each write's rows whole.
//
//   step,time,entity,cx,cy,cz,progress,lateral,progress_unit,on_terrain,
//   left_terrain_step,max_bond_stretch,<observables...>
//
// c = centroid of the entity's particles; progress and lateral = the first
// terrain with a progress measure at the centroid, progress_unit its unit
// ("rings"; all three empty when no terrain has one); on_terrain = 1 while
// a particle of the entity is within reach of the terrain, 0 once none is
// (terrain_contact.h), left_terrain_step = the step it left at while it is
// off (both empty without a contact tracker or without terrain);
// max_bond_stretch = max over the entity's bonds of | |p_j - p_i| - sqrt(rest_sq) |
// (docs/model.md section 1's rest length |p0_j - p0_i|); observables = each plugin's
// Entity::observable values as of its last React, one column per distinct
// name over all entities in order of first appearance (empty where an entity
// has no such observable). Numbers are %.10g.
//
// The long layout (metrics_layout = "long") has the same values as rows of
//   step,time,entity,name,value
// one per entity and quantity that has a value (progress_unit, a label, goes
// to the sidecar), so that its columns never shift with the entities.
// Either layout has a JSON sidecar <file>.json with the units of its
// columns, the sixmat version and the world's hash (sixmat/table_sidecar.h).
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sixmat/simulation.h"
#include "terrain_contact.h"

namespace sixmat::viz {

class MetricsWriter {
 public:
  /// Opens `file` and writes the header for the world's entities. Throws
  /// std::runtime_error naming the file when it cannot be written. With
  /// `append`, adds rows to an existing file (a resumed run) without a header.
  enum class Layout { Wide, Long };
  MetricsWriter(const std::filesystem::path& file, const Simulation& sim, bool append = false,
                Layout layout = Layout::Wide);
  ~MetricsWriter();
  MetricsWriter(const MetricsWriter&) = delete;
  MetricsWriter& operator=(const MetricsWriter&) = delete;

  /// Appends one row per entity for the world's current state; `contact`
  /// (updated to this step) fills on_terrain and left_terrain_step.
  void write(const Simulation& sim, const TerrainContact* contact = nullptr);

  const std::vector<std::string>& columns() const { return columns_; }
  int rows() const { return rows_; }

 private:
  void write_sidecar(const Simulation& sim) const;

  std::filesystem::path file_;
  std::FILE* out_ = nullptr;
  Layout layout_;
  std::vector<std::string> wide_;         // the wide layout's columns
  std::vector<std::string> columns_;      // the header, split
  std::vector<std::string> observables_;  // names of the observable columns
  std::vector<std::vector<int>>
      obs_column_;  // per entity: observable k -> column index among observables_
  int rows_ = 0;
  std::string buffer_;
  std::vector<std::string> cells_;  // one entity's row, by wide column
};

}  // namespace sixmat::viz
