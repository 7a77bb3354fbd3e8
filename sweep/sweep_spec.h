// A sweep file (docs/sweeps.md): the base world, the overrides every run
// shares, the keys varied and how they combine, what is recorded of each
// run, and the table, plots and shares written at the end.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sixmat::sweep {

using Overrides = std::vector<std::pair<std::string, std::string>>;

/// One [[vary]]: a key of the world and its values, as override text.
/// `values = [...]` is kept as written; a `range` or `seeds` is kept as its
/// rule and each value made when a run asks for it, so that a list of 10^7
/// values costs no memory and the run count is checked before anything is
/// made.
struct Vary {
  std::string key;
  std::vector<std::string> values;  // as listed (empty for a range or seeds)
  struct Steps {
    bool whole = true;           // whole numbers: from_whole + k step_whole
    long long from_whole = 0, step_whole = 1;
    double from = 0, step = 1;   // otherwise from + k step, rounded to 12 digits
    long long count = 0;
  };
  std::optional<Steps> steps;       // range or seeds
  std::string place;  // "file:line:col" of its table, for messages

  long long count() const { return steps ? steps->count : static_cast<long long>(values.size()); }
  /// Value k (0 <= k < count()) as override text.
  std::string value(long long k) const;
};

/// One [[plot]]: column y against column x, one series per value of `series`.
struct PlotSpec {
  std::string x, y, series, file, title, place;
  std::string file_place;  // "file:line:col" of `file`
  std::string x_label, y_label;  // the axes' words, with their units ("" = the column's name)
};

/// One [[share]]: how many runs have `column` above and/or below a bound.
struct ShareSpec {
  std::string name, column, place;
  std::optional<double> above, below;
};

struct SweepSpec {
  std::string file;             // the sweep file as given, for messages
  std::filesystem::path world;  // the base world, resolved from the sweep file's folder
  std::string world_place;      // file:line:col of the 'world' key
  bool zip = false;             // combine = "zip": run k takes value k of every [[vary]]
  Overrides set;                // [sweep] set: put into every run before the varied keys
  std::optional<long long> steps;   // [sweep] steps: simulation.steps of every run
  std::optional<double> duration;   // [sweep] duration: steps = round(duration / time_step) per run
  int threads = 1;              // threads per run; 0: the world's own ([simulation] threads)
  std::vector<Vary> vary;

  // [record]
  bool progress = true;      // progress along the terrain (start, end, furthest, lateral)
  bool displacement = true;  // centroid displacement and speed
  bool metrics = true;       // the plugins' observables' final values
  bool wall_time = true;     // seconds per run (the only column that differs between sweeps)
  double left_terrain = 5.0;    // a run ends when every particle of an entity is farther than this from the terrain (0: never)
  long long every = 10;      // steps between samples of the furthest progress

  // [output]
  std::string table;  // CSV, relative to --out (default: <sweep file's stem>.csv)
  std::string table_place;  // "file:line:col" of `table` (the file's own place for the default)
  std::vector<PlotSpec> plots;
  std::vector<ShareSpec> shares;
};

/// At most this many runs in one sweep (a product of a few long lists grows fast).
inline constexpr long long kMaxRuns = 10'000'000;

/// Reads and checks a sweep file. Throws sixmat::InputError with every
/// problem as file:line:col: message.
SweepSpec read_sweep_file(const std::filesystem::path& file);
/// The same from text; `name` stands for the file, `folder` for its folder.
SweepSpec read_sweep_text(const std::string& text, const std::string& name, const std::filesystem::path& folder);

/// Run `run`'s values, one per [[vary]] (product: the last [[vary]] changes
/// fastest; zip: the run-th value of each).
std::vector<std::string> run_values(const SweepSpec& spec, long long run);
/// The number of runs (checked against kMaxRuns by the reader).
long long run_count(const SweepSpec& spec);

/// The overrides of run `values`: [sweep] set, then `extra` (the command
/// line's --set), then the varied keys.
Overrides run_overrides(const SweepSpec& spec, const Overrides& extra, const std::vector<std::string>& values);

}  // namespace sixmat::sweep
