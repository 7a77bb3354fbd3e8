#include "placement_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace sixmat::conform {

namespace {

// Nearer than touching, beyond rounding: the balls overlap at the start.
constexpr double kOverlap = 2.0 - 1e-9;
// Particles named in a message, at most.
constexpr int kNamed = 8;

Outcome on_the_road(const Subject& s) {
  int placed = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Placement& at : placements()) {
    testing::OneEntityWorld w;
    std::optional<Simulation> loaded;
    try {
      w = s.world(at);
      loaded.emplace(testing::load(w));
    } catch (const InputError& e) {
      return fail(placement_name(at) + ": the world does not load: " + e.what());
    }
    const Simulation& sim = *loaded;
    const Eigen::Matrix3Xd p = testing::entity_positions(sim);
    const auto road = sim.positions().rightCols(sim.particles() - sim.moving());
    std::string inside;
    int count = 0;
    for (Eigen::Index i = 0; i < p.cols(); ++i) {
      const double d = std::sqrt((road.colwise() - p.col(i)).colwise().squaredNorm().minCoeff());
      nearest = std::min(nearest, d);
      if (!(d < kOverlap)) continue;
      if (++count <= kNamed)
        inside += (inside.empty() ? "" : ", ") + std::to_string(i) + " (" + number_text(d) + ")";
    }
    if (count > 0) {
      return fail(placement_name(at) + " " + placement_text(w) + ": " + std::to_string(count) +
                  " of " + std::to_string(p.cols()) +
                  " particles start inside the road (nearer than 2 to a road particle): " + inside +
                  (count > kNamed ? ", ..." : ""));
    }
    ++placed;
  }
  return pass(std::to_string(placed) +
              " placements load, the entity resting on the road in each: its nearest particle " +
              number_text(nearest) + " from a road particle (touching is 2)");
}

}  // namespace

void add_placement_checks(const Subject& s, std::vector<Check>& out) {
  std::vector<std::string> needs = kWorldNeeds;
  needs.pop_back();  // itself
  out.push_back({"placement:on_the_road", needs, [&s] { return on_the_road(s); }});
}

}  // namespace sixmat::conform
