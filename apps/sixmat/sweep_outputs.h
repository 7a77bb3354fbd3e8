// What rank 0 of a sweep writes as the results come: the table's rows in run
// order (each row whole, held from a second Ctrl-C), each run's final state
// under --dump-dir, the progress line, and at the end the shares.
#pragma once

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "output_folder.h"
#include "run_result.h"
#include "sweep_table.h"

namespace sixmat::cli {

class SweepOutputs {
 public:
  /// Writes the header to `table_name` under `out` at once; the dumps go
  /// under `dumps` (none: no dumps). Both folders are written as a run
  /// writes its outputs (support/output_folder.h): no link followed, no
  /// special file replaced. Throws OutputPathError when the table cannot be
  /// made.
  SweepOutputs(const sweep::Table& table, const OutputFolder& out, const std::string& table_name,
               const OutputFolder* dumps, long long total, bool progress);
  ~SweepOutputs();
  SweepOutputs(const SweepOutputs&) = delete;
  SweepOutputs& operator=(const SweepOutputs&) = delete;

  /// A result, in any order (End::NotRun: a run handed back unrun).
  void put(sweep::RunResult r);
  /// The progress line (on a terminal): runs done, runs per second, time left.
  void tick();
  /// Closes the table; the rows written, in run order.
  const std::vector<sweep::RunResult>& finish();

  long long written() const { return static_cast<long long>(rows_.size()); }
  long long count(sweep::End end) const;
  /// Seconds from the first run to the last result (to now before finish()).
  double seconds() const;
  const std::filesystem::path& table_file() const { return table_file_; }
  /// The dump file of run `index`: run_<index>.csv, zero-padded to the last run's digits.
  std::filesystem::path dump_file(long long index) const;
  std::string dump_name(long long index) const;

 private:
  void flush();
  const sweep::Table& table_;
  std::filesystem::path table_file_;
  const OutputFolder* dumps_;
  long long total_;
  bool progress_;
  std::FILE* out_ = nullptr;
  std::map<long long, sweep::RunResult> pending_;  // come ahead of an earlier run
  long long next_ = 0;                             // the next row the table wants
  long long resolved_ = 0;                         // results in, rows or not
  std::vector<sweep::RunResult> rows_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_tick_{}, end_{};
};

/// "past ring 20: 17 of 48 runs (35.4%) have roller.furthest > 20".
std::string share_line(const sweep::ShareSpec& s, const sweep::Table& table, const std::vector<sweep::RunResult>& rows);

}  // namespace sixmat::cli
