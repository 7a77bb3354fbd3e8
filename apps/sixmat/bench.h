// `sixmat bench accuracy|stability WORLD`: the speed-against-accuracy chart
// and the stability sweeps (docs/methods.md).
#pragma once

#include <cstdint>

#include <string>
#include <vector>

#include "cli.h"

namespace sixmat::cli {

/// The most a CSV read back for --replot may hold: far beyond any the bench writes.
inline constexpr std::uint64_t kMaxChartCsvBytes = 64ull << 20;

int bench_command(const std::vector<std::string>& args);
int bench_accuracy(const std::vector<std::string>& args);
int bench_stability(const std::vector<std::string>& args);

/// "<out>/<prefix>.csv" written atomically; prints "wrote ...".
void write_bench_csv(const std::filesystem::path& file, const std::string& text);

}  // namespace sixmat::cli
