// The part of the closing Markdown summaries that kernel_bench and
// product_bench share: a console reporter that keeps every repetition of
// every benchmark so that the summary can give medians over the repetitions
// of the same run (the machine is shared and noisy), and the small helpers
// that format the table cells. Kept in one place so the two tables count and
// print alike.

#ifndef SIXMAT_BENCH_SUMMARY_REPORTER_H_
#define SIXMAT_BENCH_SUMMARY_REPORTER_H_

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace sixmat::bench {

/// Median of `v` (the mean of the middle two for an even count); NaN if empty.
inline double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

/// The tabular console output of Google Benchmark, and every iteration run
/// (one per repetition; aggregates and failed runs are left out) kept by
/// benchmark name for medians.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  struct Sample {
    double iterations = 0.0;
    double cpu_seconds = 0.0;   // per-thread CPU time over all iterations
    double wall_seconds = 0.0;  // wall time over all iterations
    std::map<std::string, double> counters;  // as reported (rates already divided)
  };

  explicit SummaryReporter(OutputOptions options) : ConsoleReporter(options) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred || r.iterations == 0) continue;
      Sample s;
      s.iterations = static_cast<double>(r.iterations);
      s.cpu_seconds = r.cpu_accumulated_time;
      s.wall_seconds = r.real_accumulated_time;
      for (const auto& [name, c] : r.counters) s.counters[name] = c.value;
      samples_[r.run_name.function_name].push_back(s);
    }
    ConsoleReporter::ReportRuns(runs);
  }

  /// Median of counter `c`, or of CPU ("seconds") or wall ("wall_seconds") time per
  /// iteration; NaN if not run (or no repetition reported the counter).
  double median(const std::string& name, const std::string& c) const {
    return median_of(name, [&c](const Sample& s) -> std::optional<double> {
      if (c == "seconds") return s.cpu_seconds / s.iterations;
      if (c == "wall_seconds") return s.wall_seconds / s.iterations;
      if (auto f = s.counters.find(c); f != s.counters.end()) return f->second;
      return std::nullopt;
    });
  }

  /// Median iterations per second of per-thread CPU time (or of wall time); NaN if not run.
  double median_rate(const std::string& name, bool wall) const {
    return median_of(name, [wall](const Sample& s) -> std::optional<double> {
      return s.iterations / (wall ? s.wall_seconds : s.cpu_seconds);
    });
  }

  /// Median of `value` over the repetitions of `name` for which it has one; NaN if none.
  template <class F>
  double median_of(const std::string& name, F value) const {
    auto it = samples_.find(name);
    if (it == samples_.end()) return NAN;
    std::vector<double> v;
    for (const Sample& s : it->second) {
      if (const std::optional<double> x = value(s)) v.push_back(*x);
    }
    return bench::median(std::move(v));
  }

  std::size_t repetitions(const std::string& name) const {
    auto it = samples_.find(name);
    return it == samples_.end() ? 0 : it->second.size();
  }

 private:
  std::map<std::string, std::vector<Sample>> samples_;
};

/// 1234567.8 -> "1,234,568"; NaN -> "not run".
inline std::string grouped(double x) {
  if (!std::isfinite(x)) return "not run";
  std::string digits = std::to_string(static_cast<long long>(std::llround(x)));
  std::string out;
  const int n = static_cast<int>(digits.size());
  for (int k = 0; k < n; ++k) {
    out += digits[k];
    if (digits[k] != '-' && (n - 1 - k) % 3 == 0 && k != n - 1) out += ',';
  }
  return out;
}

/// `x` with `decimals` decimals; NaN -> "not run".
inline std::string fixed(double x, int decimals) {
  if (!std::isfinite(x)) return "not run";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

/// The "met?" cell: "n/a" if the figure is unknown, else "yes" or "**no**".
inline const char* met(bool known, bool ok) { return !known ? "n/a" : ok ? "yes" : "**no**"; }

/// True when some argument starts with `flag`.
inline bool has_flag(int argc, char** argv, const std::string& flag) {
  for (int k = 1; k < argc; ++k) {
    if (std::string(argv[k]).rfind(flag, 0) == 0) return true;
  }
  return false;
}

/// Runs the registered benchmarks through a SummaryReporter, 3 interleaved
/// repetitions by default (the caller's flags, parsed later, win; `own_flag`
/// is the program's own and is not passed on), then hands the reporter to
/// `summarise`. Returns the process status.
template <class Summarise>
int run_with_summary(int argc, char** argv, const char* own_flag, Summarise&& summarise) {
  std::vector<char*> args{argv[0]};
  std::string reps = "--benchmark_repetitions=3";
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  args.push_back(reps.data());
  args.push_back(interleave.data());
  for (int k = 1; k < argc; ++k) {
    if (!own_flag || std::string(argv[k]) != own_flag) args.push_back(argv[k]);
  }
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  // A reporter handed to RunSpecifiedBenchmarks does not read --benchmark_color
  // itself: colour only on a terminal and unless switched off.
  int options = benchmark::ConsoleReporter::OO_Tabular;
  if (isatty(STDOUT_FILENO) && !has_flag(argc, argv, "--benchmark_color=false")) {
    options |= benchmark::ConsoleReporter::OO_Color;
  }
  SummaryReporter reporter(static_cast<benchmark::ConsoleReporter::OutputOptions>(options));
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::fflush(stdout);
  summarise(reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace sixmat::bench

#endif  // SIXMAT_BENCH_SUMMARY_REPORTER_H_
