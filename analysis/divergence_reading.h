// The likely cause in a divergence message, read from the stability
// prediction of the world's method and step (stability.h).
#pragma once

#include <string>

#include "world/world.h"

namespace sixmat {

/// "t = 0.029 is above the predicted stability limit ..." of entity e's own
/// bonds (the one that diverged, not the stiffest of the world), with a hint
/// at the likelier cause when the step is well inside its limit.
std::string stability_reading_of_divergence(World& world, int e);

/// Installs that reading as the world's World::explain_divergence.
void explain_divergences_by_stability(World& world);

}  // namespace sixmat
