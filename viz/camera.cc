#include "camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace sixmat::viz {

namespace {
constexpr double kDegree = std::numbers::pi / 180.0;
}

const std::vector<std::string>& view_names() {
  static const std::vector<std::string> names = {"top", "side", "three_quarter"};
  return names;
}

ViewAngles view_angles(const std::string& view) {
  if (view == "top") return {0.0, 90.0};
  if (view == "side") return {0.0, 0.0};
  if (view == "three_quarter" || view == "3/4") return {30.0, 35.0};
  throw std::invalid_argument("unknown view '" + view + "' (expected top, side or three_quarter)");
}

ViewAngles resolve_angles(const CameraSpec& spec) {
  ViewAngles angles = view_angles(spec.view);
  if (spec.yaw) angles.yaw = *spec.yaw;
  if (spec.pitch) angles.pitch = *spec.pitch;
  return angles;
}

Camera::Camera(const Eigen::Vector3d& centre, ViewAngles angles, double scale, int width,
               int height)
    : centre_(centre), angles_(angles), scale_(scale), width_(width), height_(height) {
  if (!(angles.pitch >= -90.0 && angles.pitch <= 90.0)) {
    throw std::invalid_argument("camera pitch must lie in [-90, 90] degrees");
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw std::invalid_argument("camera scale must be a positive number of pixels per unit");
  }
  const double cy = std::cos(angles.yaw * kDegree), sy = std::sin(angles.yaw * kDegree);
  const double cp = std::cos(angles.pitch * kDegree), sp = std::sin(angles.pitch * kDegree);
  eye_ = Eigen::Vector3d(-cp * cy, sp, -cp * sy);
  right_ = Eigen::Vector3d(-sy, 0.0, cy);
  up_ = eye_.cross(right_);
}

Camera Camera::fit(const CameraSpec& spec, const Eigen::Matrix3Xd& content, double radius,
                   int width, int height) {
  if (width < 1 || height < 1)
    throw std::invalid_argument("picture size must be at least 1 x 1 pixels");
  const ViewAngles angles = resolve_angles(spec);
  // A unit-scale camera at the origin gives the content's screen axes.
  const Camera axes(Eigen::Vector3d::Zero(), angles, 1.0, width, height);
  Eigen::Vector3d centre = spec.centre.value_or(Eigen::Vector3d::Zero());
  double extent_r = 0.0, extent_u = 0.0;  // full extents in world units
  if (content.cols() > 0) {
    const Eigen::VectorXd r = axes.right().transpose() * content;
    const Eigen::VectorXd u = axes.up().transpose() * content;
    const Eigen::VectorXd e = axes.eye().transpose() * content;
    if (spec.centre) {
      const double cr = centre.dot(axes.right()), cu = centre.dot(axes.up());
      extent_r = 2.0 * std::max(r.maxCoeff() - cr, cr - r.minCoeff());
      extent_u = 2.0 * std::max(u.maxCoeff() - cu, cu - u.minCoeff());
    } else {
      const double mr = 0.5 * (r.maxCoeff() + r.minCoeff());
      const double mu = 0.5 * (u.maxCoeff() + u.minCoeff());
      const double me = 0.5 * (e.maxCoeff() + e.minCoeff());
      centre = mr * axes.right() + mu * axes.up() + me * axes.eye();
      extent_r = r.maxCoeff() - r.minCoeff();
      extent_u = u.maxCoeff() - u.minCoeff();
    }
  }
  double scale = 10.0;
  if (spec.scale) {
    scale = *spec.scale;
  } else {
    const double free = std::max(0.0, 1.0 - 2.0 * spec.margin);
    const double sr = free * width / (extent_r + 2.0 * radius);
    const double su = free * height / (extent_u + 2.0 * radius);
    scale = std::min(sr, su);
  }
  scale *= spec.zoom;
  Camera camera(centre, angles, scale, width, height);
  camera.set_name(spec.yaw || spec.pitch ? "custom" : spec.view);
  return camera;
}

std::string Camera::describe() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s: yaw %g, pitch %g, centre (%.4g, %.4g, %.4g), %.3g px per unit, %d x %d",
                name_.c_str(), angles_.yaw, angles_.pitch, centre_.x(), centre_.y(), centre_.z(),
                scale_, width_, height_);
  return buf;
}

}  // namespace sixmat::viz
