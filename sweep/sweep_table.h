// The sweep's CSV table: one row per run, in run order. Its columns: run,
// the varied keys, how the run ended (end, end_step, steps, entity,
// particle), the recorded values, wall_s, message (docs/sweeps.md section 3).
#pragma once

#include <string>
#include <vector>

#include "run_result.h"
#include "sweep_spec.h"

namespace sixmat::sweep {

class Table {
 public:
  /// `recorded`: the record columns of the sweep's first world (record_columns).
  Table(const SweepSpec& spec, std::vector<std::string> recorded);

  const std::vector<std::string>& columns() const { return columns_; }
  bool has(const std::string& column) const;
  std::string header() const;
  /// The row of `r`, with a newline. Numbers are written %.17g, so that they
  /// read back bit for bit; a value the run lacks is an empty cell.
  std::string row(const RunResult& r) const;
  /// Column `column` of `r` as a number (NaN for an empty or text cell).
  double number(const RunResult& r, const std::string& column) const;
  /// Column `column` of `r` as the table writes it.
  std::string text(const RunResult& r, const std::string& column) const;
  /// The JSON sidecar of the table file `table` (sixmat/table_sidecar.h):
  /// the columns' units, the sixmat version, the base world's hash and time step.
  std::string sidecar(const std::string& table, const std::string& world_text, double time_step) const;

 private:
  const SweepSpec& spec_;
  std::vector<std::string> recorded_, columns_;
};

/// A CSV cell: quoted when it holds a comma, a quote or a line break.
std::string csv_cell(const std::string& s);

}  // namespace sixmat::sweep
