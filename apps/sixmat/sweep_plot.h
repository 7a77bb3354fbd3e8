// The plots of a sweep ([[plot]] of docs/sweeps.md): one column against
// another over the runs, one series per value of a third. The one file of
// `sixmat sweep` that draws (viz/plot.h).
#pragma once

#include <filesystem>
#include <vector>

#include "output_folder.h"
#include "run_result.h"
#include "sweep_table.h"

namespace sixmat::cli {

/// Writes plot `p` of `rows` as PNG, as p.file under `folder`: the runs that
/// finished or left the terrain and have both values.
/// Throws std::runtime_error when no run has both values or the file
/// cannot be written.
void write_sweep_plot(const sweep::PlotSpec& p, const sweep::Table& table, const std::vector<sweep::RunResult>& rows,
                      const OutputFolder& folder);

}  // namespace sixmat::cli
