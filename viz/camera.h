// Orthographic cameras for sixmat's scenes. World y is up (Roller's gravity is
// -y) and the paper's entities start out travelling +z, so every preset puts
// +z to the right of the picture:
//
//   top            looking down -y; right = +z, up = +x
//   side           looking along +x (from the -x side); right = +z, up = +y
//   three_quarter  from behind the start (-z), on the -x side, and above:
//                  yaw 30, pitch 35 degrees
//
// A camera is an orbit about a centre: the eye direction (from the centre
// towards the viewer) is e = (-cos(pitch) cos(yaw), sin(pitch), -cos(pitch) sin(yaw)),
// screen right r = (-sin(yaw), 0, cos(yaw)) and screen up u = e x r. yaw = 0,
// pitch = 0 is "side"; pitch = 90 is "top"; a positive yaw moves the eye
// towards -z (behind the start), a positive pitch raises it.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace sixmat::viz {

struct ViewAngles {
  double yaw = 0.0;    // degrees
  double pitch = 0.0;  // degrees, -90..90
};

/// The preset views by name: "top", "side", "three_quarter" (also "3/4").
/// Throws std::invalid_argument listing the names for anything else.
ViewAngles view_angles(const std::string& view);
/// The names view_angles accepts, for help texts.
const std::vector<std::string>& view_names();

/// What the user asked of the camera; unset fields are fitted to the content.
struct CameraSpec {
  std::string view = "three_quarter";
  std::optional<double> yaw, pitch;       // degrees; override the view's
  std::optional<Eigen::Vector3d> centre;  // world point at the picture's centre
  std::optional<double> scale;            // pixels per unit length
  double zoom = 1.0;                      // multiplies the fitted scale
  double margin = 0.04;                   // fraction of the picture kept free on each side
};

/// The spec's view with its yaw and pitch overrides applied.
ViewAngles resolve_angles(const CameraSpec& spec);

class Camera {
 public:
  Camera(const Eigen::Vector3d& centre, ViewAngles angles, double scale, int width, int height);

  /// Fits `spec` to content points (3 x n) drawn as balls of `radius`: the
  /// projected bounding box, grown by the radius, fills the picture less its margins.
  static Camera fit(const CameraSpec& spec, const Eigen::Matrix3Xd& content, double radius,
                    int width, int height);

  /// Picture coordinates of x in pixels: (0, 0) is the top-left corner.
  Eigen::Vector2d project(const Eigen::Vector3d& x) const {
    const Eigen::Vector3d q = x - centre_;
    return {0.5 * width_ + scale_ * q.dot(right_), 0.5 * height_ - scale_ * q.dot(up_)};
  }
  /// Distance towards the viewer: larger is nearer (drawn later).
  double nearness(const Eigen::Vector3d& x) const { return (x - centre_).dot(eye_); }

  double scale() const { return scale_; }
  int width() const { return width_; }
  int height() const { return height_; }
  const Eigen::Vector3d& centre() const { return centre_; }
  const Eigen::Vector3d& right() const { return right_; }
  const Eigen::Vector3d& up() const { return up_; }
  const Eigen::Vector3d& eye() const { return eye_; }
  ViewAngles angles() const { return angles_; }
  /// The preset's name ("top", ...) or "custom"; for captions and messages.
  const std::string& name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }
  /// "three_quarter: yaw 30, pitch 35, centre (1, 2, 3), 12.5 px per unit, 800 x 600" for messages.
  std::string describe() const;

 private:
  Eigen::Vector3d centre_;
  ViewAngles angles_;
  double scale_;
  int width_, height_;
  Eigen::Vector3d right_, up_, eye_;
  std::string name_ = "custom";
};

}  // namespace sixmat::viz
