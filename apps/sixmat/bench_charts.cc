#include "bench_charts.h"

#include <algorithm>
#include <cstdio>

namespace sixmat::cli {

std::string accuracy_y_label(bool behaviour) {
  return behaviour ? "behaviour error: relative error of the centroid's displacement (a fraction)"
                   : "max particle deviation |p - p_ref| (length units)";
}

std::string stability_y_label(std::int64_t steps, double stretch_limit) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "largest bond stretch in %lld T-steps (length units; stops beyond %g)",
                static_cast<long long>(steps), stretch_limit);
  return buf;
}

double plotted_stretch(double max_stretch, double stretch_limit) { return std::min(max_stretch, stretch_limit); }

}  // namespace sixmat::cli
