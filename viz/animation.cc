#include "animation.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace sixmat::viz {

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  if (!s.empty() &&
      s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                          "_-./%:=,+") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

std::vector<std::string> ffmpeg_args(const fs::path& dir, const fs::path& output, int fps) {
  std::vector<std::string> a = {"ffmpeg",     "-y",
                                "-loglevel",  "error",
                                "-framerate", std::to_string(fps),
                                "-i",         (dir / "frame_%05d.png").string()};
  if (output.extension() == ".gif") {
    // One palette for the whole clip keeps the shading smooth.
    a.insert(
        a.end(),
        {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=sierra2_4a"});
  } else {
    a.insert(a.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt",
                       "yuv420p", "-crf", "20"});
  }
  a.push_back(output.string());
  return a;
}

}  // namespace

bool ffmpeg_available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t colon = p.find(':', start);
    const std::string dir =
        p.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    const fs::path exe = fs::path(dir.empty() ? "." : dir) / "ffmpeg";
    if (::access(exe.c_str(), X_OK) == 0) return true;
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return false;
}

std::string ffmpeg_command(const fs::path& dir, const fs::path& output, int fps) {
  std::string cmd;
  for (const std::string& a : ffmpeg_args(dir, output, fps)) {
    if (!cmd.empty()) cmd += ' ';
    cmd += shell_quote(a);
  }
  return cmd;
}

AnimationWriter::AnimationWriter(const fs::path& output, const AnimationOptions& options)
    : output_(output), options_(options) {
  if (output.extension() != ".mp4" && output.extension() != ".gif") {
    throw std::invalid_argument(output.string() + ": an animation must end in .mp4 or .gif");
  }
  if (options.fps < 1 || options.fps > 240)
    throw std::invalid_argument("frames per second must be 1..240");
  dir_ = output.parent_path() / (output.stem().string() + "_frames");
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec)
    throw std::runtime_error(dir_.string() + ": cannot create the frames folder: " + ec.message());
  for (const auto& entry : fs::directory_iterator(dir_)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png")
      fs::remove(entry.path());
  }
}

void AnimationWriter::add(const Scene& scene, const Camera& camera, const RenderOptions& render) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", frames_);
  write_picture(scene, camera, dir_ / name, render);
  ++frames_;
}

AnimationResult AnimationWriter::finish() {
  AnimationResult r;
  r.frames = frames_;
  r.frames_dir = dir_;
  r.output = output_;
  r.command = ffmpeg_command(dir_, output_, options_.fps);
  if (frames_ == 0 || !ffmpeg_available()) return r;
  const std::vector<std::string> args = ffmpeg_args(dir_, output_, options_.fps);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start ffmpeg: fork failed");
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execvp("ffmpeg", argv.data());
    std::_Exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw std::runtime_error("waiting for ffmpeg failed: " + std::string(std::strerror(errno)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(output_.string() + ": ffmpeg failed (status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             "); the frames are in " + dir_.string() + "; command: " + r.command);
  }
  r.encoded = true;
  if (!options_.keep_frames) fs::remove_all(dir_);
  return r;
}

}  // namespace sixmat::viz
