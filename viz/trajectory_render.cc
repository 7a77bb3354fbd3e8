#include "trajectory_render.h"

#include <algorithm>
#include <stdexcept>

#include "trajectory_scene.h"

namespace sixmat::viz {

namespace fs = std::filesystem;

namespace {

int resolve_index(int k, int count) { return k < 0 ? count + k : k; }

std::string default_title(const TrajectoryRenderSpec& spec) {
  return spec.title.empty() ? spec.trajectory.filename().string() : spec.title;
}

/// The frame's scene with tracks up to it; throws when the file has fewer frames.
Scene frame_scene(const TrajectoryRenderSpec& spec, int frame) {
  const int count = XyzReader::count_frames(spec.trajectory);
  const int target = resolve_index(frame, count);
  if (target < 0 || target >= count) {
    throw std::invalid_argument(spec.trajectory.string() + " has " + std::to_string(count) +
                                " frames; there is no frame " + std::to_string(frame));
  }
  XyzReader reader(spec.trajectory);
  XyzFrame f;
  FrameTracks tracks;
  while (reader.next(f)) {
    tracks.add(reader, f);
    if (f.index == target) break;
  }
  Scene scene = scene_of_frame(reader, f, default_title(spec), tracks.tracks(reader));
  if (spec.overlays) scene.overlays = spec.overlays(reader, f);
  return scene;
}

/// The points among pts (3 x n) at the extremes of the camera's screen axes:
/// all a fit needs of them.
void push_extremes(const Camera& axes, const Eigen::Matrix3Xd& pts,
                   std::vector<Eigen::Vector3d>& out) {
  if (pts.cols() == 0) return;
  const Eigen::VectorXd r = axes.right().transpose() * pts;
  const Eigen::VectorXd u = axes.up().transpose() * pts;
  Eigen::Index k;
  r.minCoeff(&k), out.push_back(pts.col(k));
  r.maxCoeff(&k), out.push_back(pts.col(k));
  u.minCoeff(&k), out.push_back(pts.col(k));
  u.maxCoeff(&k), out.push_back(pts.col(k));
}

}  // namespace

std::vector<int> FrameRange::resolve(int count) const {
  if (count <= 0) throw std::invalid_argument("the trajectory has no frames");
  if (stride < 1) throw std::invalid_argument("the frame stride must be at least 1");
  const int a = resolve_index(first, count), b = resolve_index(last, count);
  if (a < 0 || a >= count || b < 0 || b >= count) {
    throw std::invalid_argument("frames " + std::to_string(first) + ":" + std::to_string(last) +
                                " lie outside the trajectory's " + std::to_string(count) +
                                " frames");
  }
  if (a > b)
    throw std::invalid_argument("the frame range " + std::to_string(first) + ":" +
                                std::to_string(last) + " is empty");
  std::vector<int> out;
  for (int k = a; k <= b; k += stride) out.push_back(k);
  return out;
}

std::vector<fs::path> render_trajectory_views(const TrajectoryRenderSpec& spec, int frame,
                                              const std::vector<std::string>& views,
                                              const fs::path& file) {
  const Scene scene = frame_scene(spec, frame);
  const Eigen::Matrix3Xd content = scene_content(scene, spec.fit_terrain && spec.render.terrain);
  std::vector<fs::path> out;
  for (const std::string& v : views) {
    CameraSpec cs = spec.camera;
    cs.view = v;
    fs::path f = file;
    if (views.size() > 1)
      f = file.parent_path() / (file.stem().string() + "_" + v + file.extension().string());
    write_picture(scene, Camera::fit(cs, content, 1.0, spec.width, spec.height), f, spec.render);
    out.push_back(f);
    if (spec.progress) spec.progress(static_cast<int>(out.size()), static_cast<int>(views.size()));
  }
  return out;
}

void render_trajectory_picture(const TrajectoryRenderSpec& spec, int frame, const fs::path& file) {
  render_trajectory_views(spec, frame, {spec.camera.view}, file);
}

AnimationResult render_trajectory_animation(const TrajectoryRenderSpec& spec,
                                            const FrameRange& range, const fs::path& output,
                                            const AnimationOptions& options) {
  const std::vector<int> chosen = range.resolve(XyzReader::count_frames(spec.trajectory));
  std::vector<char> wanted(chosen.back() + 1, 0);
  for (int k : chosen) wanted[k] = 1;
  const bool with_terrain = spec.fit_terrain && spec.render.terrain;

  // Pass 1: what the one camera must hold (extremes of every chosen frame, the tracks, the
  // terrain).
  const Camera axes(Eigen::Vector3d::Zero(), resolve_angles(spec.camera), 1.0, spec.width,
                    spec.height);
  std::vector<Eigen::Vector3d> extremes;
  {
    XyzReader reader(spec.trajectory);
    XyzFrame f;
    FrameTracks tracks;
    while (reader.next(f)) {
      tracks.add(reader, f);
      if (wanted[f.index]) push_extremes(axes, f.pos, extremes);
      if (f.index == chosen.back()) break;
    }
    push_extremes(axes, tracks.all_points(), extremes);
    if (with_terrain) push_extremes(axes, reader.terrain().pos, extremes);
  }
  Eigen::Matrix3Xd content(3, extremes.size());
  for (std::size_t k = 0; k < extremes.size(); ++k) content.col(k) = extremes[k];
  const Camera camera = Camera::fit(spec.camera, content, 1.0, spec.width, spec.height);

  // Pass 2: draw.
  AnimationWriter writer(output, options);
  XyzReader reader(spec.trajectory);
  XyzFrame f;
  FrameTracks tracks;
  int done = 0;
  while (reader.next(f)) {
    tracks.add(reader, f);
    if (wanted[f.index]) {
      Scene scene = scene_of_frame(reader, f, default_title(spec), tracks.tracks(reader));
      if (spec.overlays) scene.overlays = spec.overlays(reader, f);
      writer.add(scene, camera, spec.render);
      if (spec.progress) spec.progress(++done, static_cast<int>(chosen.size()));
    }
    if (f.index == chosen.back()) break;
  }
  return writer.finish();
}

}  // namespace sixmat::viz
