// Animations: frames drawn by the picture renderer, written as numbered PNGs
// into a folder, then encoded by ffmpeg into MP4 or GIF when ffmpeg is on the
// PATH. Without ffmpeg the frames stay and the command that would encode them
// is reported, so nothing is lost.
#pragma once

#include <filesystem>
#include <string>

#include "camera.h"
#include "renderer.h"
#include "scene.h"

namespace sixmat::viz {

struct AnimationOptions {
  int fps = 20;
  bool keep_frames = false;  // keep the PNG folder after a successful encode
};

struct AnimationResult {
  int frames = 0;
  std::filesystem::path frames_dir;  // <output stem>_frames/
  std::filesystem::path output;      // the MP4 or GIF asked for
  bool encoded = false;              // ffmpeg ran and succeeded
  std::string command;               // the ffmpeg command, run or to run
};

/// True when an executable `ffmpeg` is found on PATH.
bool ffmpeg_available();

/// The ffmpeg command line (shell-quoted) that encodes frames_dir/frame_%05d.png into output.
std::string ffmpeg_command(const std::filesystem::path& frames_dir,
                           const std::filesystem::path& output, int fps);

class AnimationWriter {
 public:
  /// `output` ends in .mp4 or .gif (std::invalid_argument otherwise). The
  /// frames folder is created, and emptied of earlier frame_*.png files.
  AnimationWriter(const std::filesystem::path& output, const AnimationOptions& options = {});

  /// Draws one frame. Every frame should use one camera, so that the view holds still.
  void add(const Scene& scene, const Camera& camera, const RenderOptions& render = {});

  /// Encodes with ffmpeg when available. Throws std::runtime_error when
  /// ffmpeg fails (its status in the message); frames are kept then.
  AnimationResult finish();

  int frames() const { return frames_; }

 private:
  std::filesystem::path output_, dir_;
  AnimationOptions options_;
  int frames_ = 0;
};

}  // namespace sixmat::viz
