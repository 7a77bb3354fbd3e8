// The entity placed in the worlds of the runs: that each of them loads, and
// that the entity starts resting on the road, clear of it. A fault here is
// reported once, under placement:on_the_road, not by every check that runs a
// world.
#pragma once

#include <vector>

#include "check.h"
#include "subject.h"

namespace sixmat::conform {

/// The checks every check of a world needs (in this order before them).
inline const std::vector<std::string> kWorldNeeds = {
    "descriptor",      "create:defaults",         "initial:finite",
    "initial:damping", "bonds:list_matches_rule", "placement:on_the_road"};

void add_placement_checks(const Subject& s, std::vector<Check>& out);

}  // namespace sixmat::conform
