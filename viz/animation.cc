#include "animation.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

namespace sixmat::viz {

namespace fs = std::filesystem;

namespace {

// Enough for x264 to use most of a laptop; the same on every machine.
constexpr int kEncoderThreads = 4;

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

std::vector<std::string> ffmpeg_args(const fs::path& dir, const fs::path& output, int fps,
                                     bool quick) {
  // The clip's bytes must not depend on the machine: ffmpeg's frame-threaded
  // PNG decoder and x264's automatic thread count both follow the cores it
  // may use, so the decoder runs on one thread and the encoder on a fixed
  // kEncoderThreads (x264 is deterministic for a given thread count).
  std::vector<std::string> a = {"ffmpeg",     "-nostdin",          "-y",       "-loglevel", "error",
                                "-framerate", std::to_string(fps), "-threads", "1",
                                "-i",         (dir / "frame_%05d.png").string()};
  if (output.extension() == ".gif") {
    // One palette for the whole clip keeps the shading smooth.
    a.insert(
        a.end(),
        {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=sierra2_4a"});
  } else {
    // H.264 needs even sizes and yuv420p plays everywhere.
    a.insert(a.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt",
                       "yuv420p", "-crf", "20", "-threads", std::to_string(kEncoderThreads)});
    if (quick) a.insert(a.end(), {"-preset", "ultrafast"});
  }
  a.push_back(output.string());
  return a;
}

bool is_frame_file(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.rfind("frame_", 0) == 0 &&
         (p.extension() == ".png" || name.find(".png.tmp") != std::string::npos);
}

}  // namespace

fs::path frame_file(const fs::path& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", k);
  return dir / name;
}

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
  for (const std::string& a : ffmpeg_args(dir, output, fps, false)) {
    if (!cmd.empty()) cmd += ' ';
    cmd += shell_quote(a);
  }
  return cmd;
}

AnimationWriter::AnimationWriter(const fs::path& output, const AnimationOptions& options,
                                 int first_frame)
    : output_(output), options_(options) {
  if (output.extension() != ".mp4" && output.extension() != ".gif") {
    throw std::invalid_argument(output.string() + ": an animation must end in .mp4 or .gif");
  }
  if (options.fps < 1 || options.fps > 240)
    throw std::invalid_argument("frames per second must be 1..240");
  if (first_frame < 0 || first_frame > kMaxAnimationFrames)
    throw std::invalid_argument("an animation has at most " + std::to_string(kMaxAnimationFrames) + " frames");
  dir_ = output.parent_path() / (output.stem().string() + "_frames");
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec)
    throw std::runtime_error(dir_.string() + ": cannot create the frames folder: " + ec.message());
  for (int k = 0; k < first_frame; ++k) {
    if (!fs::is_regular_file(frame_file(dir_, k), ec)) {
      throw std::runtime_error(frame_file(dir_, k).string() + ": a frame drawn before the checkpoint is missing");
    }
  }
  for (const auto& entry : fs::directory_iterator(dir_)) {
    if (!is_frame_file(entry.path())) continue;
    const std::string name = entry.path().filename().string();
    const int k = std::atoi(name.c_str() + 6);
    if (entry.path().extension() != ".png" || k >= first_frame) fs::remove(entry.path(), ec);
  }
  frames_ = first_frame;
}

void AnimationWriter::add(const Scene& scene, const Camera& camera, const RenderOptions& render) {
  if (frames_ >= kMaxAnimationFrames)
    throw std::runtime_error(output_.string() + ": more than " + std::to_string(kMaxAnimationFrames) + " frames");
  // Atomic by itself (Canvas::write_png: an unguessable temporary, renamed),
  // so a stopped run leaves whole frames only.
  write_picture(scene, camera, frame_file(dir_, frames_), render);
  ++frames_;
}

AnimationResult AnimationWriter::finish(bool quick, bool keep_frames_anyway) {
  AnimationResult r;
  r.frames = frames_;
  r.frames_dir = dir_;
  r.output = output_;
  r.command = ffmpeg_command(dir_, output_, options_.fps);
  r.frames_kept = true;
  if (frames_ == 0) {
    r.note = output_.string() + ": no frames were drawn; no animation written";
    return r;
  }
  if (!ffmpeg_available()) {
    r.note = "ffmpeg not found: " + std::to_string(frames_) + " frames are in " + dir_.string() +
             "; encode them with: " + r.command;
    return r;
  }
  const std::vector<std::string> args = ffmpeg_args(dir_, output_, options_.fps, quick);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start ffmpeg: fork failed");
  if (pid == 0) {
    ::setpgid(0, 0);  // the terminal's Ctrl-C is for sixmat, which decides
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execvp("ffmpeg", argv.data());
    std::_Exit(127);
  }
  ::setpgid(pid, pid);
  if (options_.on_encoder) options_.on_encoder(static_cast<int>(pid));
  using Clock = std::chrono::steady_clock;
  std::optional<Clock::time_point> deadline;
  if (quick) deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.stop_grace));
  int status = 0;
  bool cut = false;
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) {
      if (options_.on_encoder) options_.on_encoder(0);
      throw std::runtime_error("waiting for ffmpeg failed: " + std::string(std::strerror(errno)));
    }
    if (!deadline && options_.stop_requested && options_.stop_requested()) {
      deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.stop_grace));
    }
    if (deadline && Clock::now() > *deadline && !cut) {
      ::kill(pid, SIGKILL);
      cut = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (options_.on_encoder) options_.on_encoder(0);
  std::error_code ec;
  if (cut) {
    fs::remove(output_, ec);
    r.note = "interrupted: encoding " + std::to_string(frames_) + " frames took longer than " +
             std::to_string(static_cast<int>(options_.stop_grace)) + " s and was stopped; the frames are in " +
             dir_.string() + "; encode them with: " + r.command;
    return r;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(output_.string() + ": ffmpeg failed (status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             "); the frames are in " + dir_.string() + "; command: " + r.command);
  }
  r.encoded = true;
  if (!options_.keep_frames && !keep_frames_anyway) {
    fs::remove_all(dir_, ec);
    r.frames_kept = false;
  }
  return r;
}

}  // namespace sixmat::viz
