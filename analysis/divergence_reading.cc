#include "divergence_reading.h"

#include "stability.h"

namespace sixmat {

std::string stability_reading_of_divergence(World& world, int e) {
  const StabilityPrediction s = predict_entity_stability(world, e);
  if (s.entity < 0) {
    return "entity '" + world.layout.entities[e].name +
           "' has no bonds, so no stability limit of K applies: deep contacts or a large R are likelier";
  }
  std::string cause = stability_verdict(world, s);
  const int level = world.settings.method == Method::Implicit ? 0 : stability_level(world, s);
  if (level == 1) cause += "; a large excursion (stretch, deep contact) can carry it over the limit";
  if (level == 0) cause += "; not the linear instability of the bonds: deep contacts or a large R are likelier";
  return cause;
}

void explain_divergences_by_stability(World& world) { world.explain_divergence = stability_reading_of_divergence; }

}  // namespace sixmat
