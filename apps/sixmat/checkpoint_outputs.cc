#include "checkpoint_outputs.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "checkpoint_bytes.h"
#include "sixmat/world_limits.h"

namespace sixmat::cli {

namespace {

constexpr std::size_t kMaxName = 4096;
constexpr std::size_t kMaxHint = 1024;
constexpr std::uint64_t kMaxItems = std::uint64_t{1} << 32;

void put_mark(ByteWriter& w, const std::optional<FileMark>& m) {
  w.put<std::uint8_t>(m ? 1 : 0);
  if (!m) return;
  w.put_string(m->name);
  w.put(m->bytes);
  w.put(m->count);
  w.put(m->hash);
}

std::optional<FileMark> get_mark(ByteReader& r) {
  const auto present = r.get<std::uint8_t>();
  if (present > 1) r.fail("a file mark's flag is " + std::to_string(present));
  if (present == 0) return std::nullopt;
  FileMark m;
  m.name = r.get_string(kMaxName);
  m.bytes = r.get<std::uint64_t>();
  m.count = r.get<std::int64_t>();
  m.hash = r.get<std::uint64_t>();
  return m;
}

void put_vec(ByteWriter& w, const Eigen::Vector3d& x) { w.put_bytes(x.data(), 3 * sizeof(double)); }
Eigen::Vector3d get_vec(ByteReader& r) {
  Eigen::Vector3d x;
  std::memcpy(x.data(), r.take(3 * sizeof(double)), 3 * sizeof(double));
  return x;
}

// A count, refused before anything is allocated for it when the bytes left
// cannot hold that many items of min_bytes_each.
std::uint64_t count_of(ByteReader& r, std::size_t min_bytes_each) {
  const auto n = r.get<std::uint64_t>();
  if (n > kMaxItems || (min_bytes_each > 0 && n > r.left() / min_bytes_each)) {
    r.fail(std::to_string(n) + " items do not fit");
  }
  return n;
}

[[noreturn]] void refuse(const std::string& name, const std::string& why) {
  throw CheckpointError(name + ": the outputs section does not fit its world: " + why);
}

void check_mark(const std::optional<FileMark>& m, const std::string& world_name, const char* key,
                const std::string& name) {
  if (world_name.empty() != !m.has_value()) {
    refuse(name, std::string("it ") + (m ? "records" : "lacks") + " a " + key + " file the world " +
                     (m ? "does not write" : "writes"));
  }
  if (!m) return;
  if (m->name != world_name) refuse(name, std::string("its ") + key + " is not the world's " + key);
  if (m->count < 0 || m->bytes > (std::uint64_t{1} << 62)) refuse(name, std::string("its ") + key + "'s counts");
}

}  // namespace

std::string out_hint_of(const std::string& out) {
  if (out.empty() || out.size() > kMaxHint) return "";
  const std::filesystem::path p(out);
  if (p.is_absolute()) return "";
  for (const auto& part : p) {
    if (part == "..") return "";
  }
  for (const char c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "";
  }
  return out;
}

std::string encode_outputs(const OutputState& s) {
  ByteWriter w;
  w.put(s.checkpoint_every);
  put_mark(w, s.trajectory);
  put_mark(w, s.metrics);
  w.put<std::uint8_t>(s.recorder ? 1 : 0);
  if (s.recorder) {
    const viz::RecorderState& r = *s.recorder;
    w.put(r.last_metrics);
    w.put(r.last_track);
    w.put<std::uint64_t>(r.tracks.size());
    for (const auto& t : r.tracks) {
      w.put<std::uint64_t>(t.size());
      for (const auto& x : t) put_vec(w, x);
    }
    w.put(r.track_every);
    const viz::AnimationState& a = r.animation;
    w.put(a.frames);
    w.put(a.last_step);
    w.put(a.every);
    w.put<std::uint8_t>(a.camera.set ? 1 : 0);
    w.put(a.camera.scale);
    put_vec(w, a.camera.centre);
  }
  w.put<std::uint64_t>(s.contact.size());
  for (const viz::EntityContact& c : s.contact) {
    w.put<std::uint8_t>((c.on ? 1 : 0) | (c.ever_on ? 2 : 0));
    w.put(c.left_step);
    put_vec(w, c.left_at);
    w.put(c.touching);
  }
  // Last, and only when there is one: a section without it is the format
  // written before, and reads back the same.
  if (!s.out_hint.empty()) w.put_string(s.out_hint);
  return std::move(w.bytes());
}

OutputState decode_outputs(const std::string& bytes, const std::string& name) {
  OutputState s;
  if (bytes.empty()) {
    s.none = true;
    return s;
  }
  ByteReader r(bytes, "outputs");
  try {
    s.checkpoint_every = r.get<std::int64_t>();
    s.trajectory = get_mark(r);
    s.metrics = get_mark(r);
    const auto has_recorder = r.get<std::uint8_t>();
    if (has_recorder > 1) r.fail("the recorder's flag is " + std::to_string(has_recorder));
    if (has_recorder) {
      viz::RecorderState rec;
      rec.last_metrics = r.get<std::int64_t>();
      rec.last_track = r.get<std::int64_t>();
      rec.tracks.resize(count_of(r, 8));
      for (auto& t : rec.tracks) {
        t.resize(count_of(r, 3 * sizeof(double)));
        for (auto& x : t) x = get_vec(r);
      }
      rec.track_every = r.get<std::int64_t>();
      viz::AnimationState& a = rec.animation;
      a.frames = r.get<std::int64_t>();
      a.last_step = r.get<std::int64_t>();
      a.every = r.get<std::int64_t>();
      a.camera.set = r.get<std::uint8_t>() != 0;
      a.camera.scale = r.get<double>();
      a.camera.centre = get_vec(r);
      if (rec.track_every < 0 || a.frames < 0 || a.frames > viz::kMaxAnimationFrames || a.every < 0 ||
          !(a.camera.scale >= 0) || !std::isfinite(a.camera.scale) || !a.camera.centre.allFinite()) {
        r.fail("the animation's state is out of range");
      }
      s.recorder = std::move(rec);
    }
    s.contact.resize(count_of(r, 1 + 8 + 24 + 4));
    for (viz::EntityContact& c : s.contact) {
      const auto flags = r.get<std::uint8_t>();
      c.on = (flags & 1) != 0;
      c.ever_on = (flags & 2) != 0;
      c.left_step = r.get<std::int64_t>();
      c.left_at = get_vec(r);
      c.touching = r.get<std::int32_t>();
    }
    if (r.left() != 0) {
      s.out_hint = r.get_string(kMaxHint);
      if (out_hint_of(s.out_hint) != s.out_hint) r.fail("its output folder hint is not a relative folder name");
    }
    if (r.left() != 0) r.fail(std::to_string(r.left()) + " bytes left over");
  } catch (const CheckpointError& e) {
    throw CheckpointError(name + ": " + e.what());
  }
  return s;
}

void check_outputs(const OutputState& s, const Simulation& sim, const OutputDef& out, std::int64_t step,
                   const std::string& name) {
  if (s.none) return;  // nothing recorded, nothing to continue: fresh outputs
  if (s.checkpoint_every < 0 || s.checkpoint_every > kMaxSteps) refuse(name, "its checkpoint interval");
  check_mark(s.trajectory, out.trajectory, "trajectory", name);
  check_mark(s.metrics, out.metrics, "metrics", name);
  const bool records = !out.image.empty() || !out.animation.empty() || !out.metrics.empty();
  if (records != s.recorder.has_value()) {
    refuse(name, s.recorder ? "it holds pictures' state the world does not draw"
                            : "it lacks the pictures' state the world draws");
  }
  if (s.trajectory && (s.trajectory->count > step / out.every + 2 || s.trajectory->count > (1LL << 30))) {
    refuse(name, "its trajectory's frame count");
  }
  if (!s.recorder) return;
  const viz::RecorderState& r = *s.recorder;
  if (r.last_metrics < -1 || r.last_metrics > step || r.last_track < -1 || r.last_track > step) {
    refuse(name, "the recorder's last steps lie outside the run");
  }
  const std::size_t entities = sim.entities().size();
  if (r.tracks.size() != entities) {
    refuse(name, std::to_string(r.tracks.size()) + " tracks for " + std::to_string(entities) + " entities");
  }
  // One point per `every` steps, the first and the closing one: no more.
  const std::uint64_t most_points = static_cast<std::uint64_t>(step / out.every) + 2;
  for (std::size_t e = 0; e < entities; ++e) {
    if (r.tracks[e].size() > most_points) refuse(name, "entity " + std::to_string(e) + "'s track is too long");
    for (const auto& x : r.tracks[e]) {
      if (!x.allFinite()) refuse(name, "a track point is not finite");
    }
  }
  // The frames themselves are on disk; the state says how many were drawn.
  const viz::AnimationState& an = r.animation;
  if (out.animation.empty() ? an.frames != 0 : static_cast<std::uint64_t>(an.frames) > most_points) {
    refuse(name, std::to_string(an.frames) + " animation frames");
  }
  if (an.last_step > step) refuse(name, "the animation's last frame lies after the checkpoint's step");
  if (!s.contact.empty() && s.contact.size() != entities) {
    refuse(name, std::to_string(s.contact.size()) + " terrain contacts for " + std::to_string(entities) + " entities");
  }
}

}  // namespace sixmat::cli
