#include "point_labels.h"

#include <algorithm>

namespace sixmat::viz {

bool overlaps(const LabelBox& a, const LabelBox& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

namespace {

bool covers_point(const LabelBox& b, double x, double y, double dot) {
  return x + dot > b.x && x - dot < b.x + b.w && y + dot > b.y && y - dot < b.y + b.h;
}

}  // namespace

std::vector<LabelBox> place_point_labels(const std::vector<PointLabel>& labels, double gap, double dot) {
  std::vector<LabelBox> placed;
  placed.reserve(labels.size());
  for (const PointLabel& l : labels) {
    LabelBox chosen{l.x + gap, l.y - gap - l.h, l.w, l.h};
    bool found = false;
    for (int ring = 1; ring <= 3 && !found; ++ring) {
      const double g = gap * ring + (ring - 1) * 0.5 * l.h;
      const LabelBox candidates[] = {
          {l.x + g, l.y - g - l.h, l.w, l.h},        // upper right
          {l.x + g, l.y + g, l.w, l.h},              // lower right
          {l.x - g - l.w, l.y - g - l.h, l.w, l.h},  // upper left
          {l.x - g - l.w, l.y + g, l.w, l.h},        // lower left
      };
      for (const LabelBox& c : candidates) {
        bool free = std::none_of(placed.begin(), placed.end(), [&](const LabelBox& p) { return overlaps(c, p); });
        for (const PointLabel& other : labels) {
          free = free && !covers_point(c, other.x, other.y, dot);
        }
        if (free) {
          chosen = c;
          found = true;
          break;
        }
      }
    }
    placed.push_back(chosen);
  }
  return placed;
}

}  // namespace sixmat::viz
