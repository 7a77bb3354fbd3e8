// Where a chart writes the labels of its points ("T/4" beside a point):
// beside each point, moved round it until it covers no label placed before
// and no other point, so that two points at one place keep both labels
// readable.
#pragma once

#include <vector>

namespace sixmat::viz {

/// A label's box in pixels: (x, y) its top left corner.
struct LabelBox {
  double x = 0, y = 0, w = 0, h = 0;
};

bool overlaps(const LabelBox& a, const LabelBox& b);

struct PointLabel {
  double x = 0, y = 0;  // the point, in pixels
  double w = 0, h = 0;  // the label's size
};

/// One box per label, in order: the first of the places round its point
/// (upper right, lower right, upper left, lower left, then the same twice
/// and three times as far out) that overlaps neither a box placed before
/// nor a point (a disc of `dot` pixels); the upper right when none is free.
std::vector<LabelBox> place_point_labels(const std::vector<PointLabel>& labels, double gap, double dot);

}  // namespace sixmat::viz
