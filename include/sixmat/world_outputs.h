// The [output] table of a world file (docs/world_format.md section 5): which
// files a run writes, relative to its output folder, and how often.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sixmat/export.h"
#include "sixmat/params.h"

namespace sixmat {

struct OutputDef {
  std::string trajectory;  // extended XYZ, or NetCDF for ".nc" ("" = none), relative to --out
  bool trajectory_float32 = false;  // trajectory_precision = "float32" (NetCDF only)
  long long every = 100;   // steps between trajectory frames, metrics rows, animation frames
  bool terrain_every_frame = false;
  std::string image;       // PNG of the final state with tracks ("" = none)
  std::string view = "three_quarter";  // top | side | three_quarter
  std::vector<double> image_size = {1200, 800};  // pixels [width, height]
  std::string animation;   // .mp4 / .gif, or PNG frames when ffmpeg is missing ("" = none)
  long long max_frames = 600;  // cap on the animation's frames (every k-th drawn beyond it)
  bool keep_frames = false;    // keep the animation's PNG frames after encoding
  std::string metrics;     // per-entity metrics CSV ("" = none)
  bool metrics_long = false;  // metrics_layout = "long": step,time,entity,name,value rows
  std::string plots;       // prefix of progress and speed plots ("" = none; needs metrics)
  std::string viewer;      // self-contained HTML browser viewer ("" = none; docs/pictures.md)
  std::map<std::string, SourcePlace> places;  // where each output name was written (by key)
};

/// Every file an output name stands for: the name itself, and for an
/// animation its frames folder <stem>_frames, for plots <prefix>_progress.png
/// and <prefix>_speed.png; the viewer's page. Pairs of (key, file name).
SIXMAT_API std::vector<std::pair<std::string, std::string>> output_files(const OutputDef& out);

}  // namespace sixmat
