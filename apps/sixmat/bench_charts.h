// What the bench charts say on their axes and where they draw a trial
// (docs/methods.md): the y axes name their unit, and a stability trial
// stopped beyond the stretch limit is drawn at the limit, not at the
// stretch its last step happened to reach.
#pragma once

#include <cstdint>
#include <string>

namespace sixmat::cli {

/// The accuracy chart's y axis: the max deviation (a length) or the
/// behaviour error (a fraction).
std::string accuracy_y_label(bool behaviour);

/// The stability chart's y axis for trials of `steps` T-steps stopped
/// beyond `stretch_limit`.
std::string stability_y_label(std::int64_t steps, double stretch_limit);

/// The y a trial is drawn at: its largest stretch, at most the limit.
double plotted_stretch(double max_stretch, double stretch_limit);

}  // namespace sixmat::cli
