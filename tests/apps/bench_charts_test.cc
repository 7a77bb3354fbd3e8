// The bench charts' y axes name their unit, and a stability trial stopped
// beyond the stretch limit is drawn at the limit (docs/methods.md).
#include <gtest/gtest.h>

#include "bench_charts.h"

namespace sixmat::cli {
namespace {

TEST(BenchCharts, YAxesNameTheirUnit) {
  EXPECT_NE(accuracy_y_label(false).find("(length units)"), std::string::npos) << accuracy_y_label(false);
  EXPECT_NE(accuracy_y_label(true).find("a fraction"), std::string::npos) << accuracy_y_label(true);
  const std::string s = stability_y_label(400, 3);
  EXPECT_NE(s.find("length units"), std::string::npos) << s;
  EXPECT_NE(s.find("in 400 T-steps"), std::string::npos) << s;
  EXPECT_NE(s.find("stops beyond 3"), std::string::npos) << s;
}

TEST(BenchCharts, ATrialStoppedBeyondTheLimitIsDrawnAtTheLimit) {
  EXPECT_EQ(plotted_stretch(40.0, 3.0), 3.0);
  EXPECT_EQ(plotted_stretch(1e300, 3.0), 3.0);
  EXPECT_EQ(plotted_stretch(0.25, 3.0), 0.25);
}

}  // namespace
}  // namespace sixmat::cli
