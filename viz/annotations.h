// The texts and keys around a picture: title, legend, axes and scale bar.
#pragma once

#include <vector>

#include "camera.h"
#include "canvas.h"
#include "scene.h"

namespace sixmat::viz {

/// Base font size in pixels for a picture of this size.
double font_size(int width, int height);

/// Title and subtitle in the top-left corner.
void draw_titles(const Canvas& canvas, const Scene& scene);

/// Species shown (shown[s] != 0) as shaded balls, tracks as lines, and the
/// overlay colours when the scene has overlay lines. Placed in the corner
/// that covers the fewest of the `occupied` picture points, discs of `radius`
/// pixels (top right first).
void draw_legend(const Canvas& canvas, const Scene& scene, const std::vector<char>& shown,
                 bool tracks, const std::vector<Eigen::Vector2d>& occupied = {}, double radius = 0);

/// World axes as seen by the camera (bottom left) with the view's name, and a
/// scale bar (bottom right).
void draw_view_annotations(const Canvas& canvas, const Camera& camera);

}  // namespace sixmat::viz
