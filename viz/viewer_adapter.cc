#include "viewer_adapter.h"

#include <unordered_map>

#include "palette.h"
#include "part_colours.h"
#include "xyz_reader.h"

namespace sixmat::viz {

namespace {

std::array<float, 3> colour3(Rgb c) {
  return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)};
}

class PartIndex {
 public:
  explicit PartIndex(viewer::ViewerData& d) : d_(d) {}
  int operator()(const std::string& name) { return (*this)(name, species_colour(name)); }
  int operator()(const std::string& name, Rgb colour) {
    if (name == last_ && last_id_ >= 0) return last_id_;
    auto it = index_.find(name);
    if (it == index_.end()) {
      it = index_.emplace(name, static_cast<int>(d_.parts.size())).first;
      d_.parts.push_back({name, colour3(colour)});
    }
    last_ = name;
    return last_id_ = it->second;
  }

 private:
  viewer::ViewerData& d_;
  std::unordered_map<std::string, int> index_;
  std::string last_;
  int last_id_ = -1;
};

std::vector<viewer::ViewerSegment> overlays_of(const Simulation& sim) {
  std::vector<viewer::ViewerSegment> out;
  for (std::size_t e = 0; e < sim.entities().size(); ++e) {
    for (const OverlayLine& o : sim.overlays(static_cast<int>(e))) {
      viewer::ViewerSegment s;
      for (int c = 0; c < 3; ++c) {
        s.from[c] = static_cast<float>(o.from[c]);
        s.to[c] = static_cast<float>(o.to[c]);
      }
      s.hit = o.hit != 0;
      out.push_back(s);
    }
  }
  return out;
}

void moving_floats(const Simulation& sim, std::vector<float>& out) {
  const int n = sim.moving();
  const auto p = sim.positions();
  out.resize(3 * static_cast<std::size_t>(n));
  for (int g = 0; g < n; ++g)
    for (int c = 0; c < 3; ++c) out[3 * g + c] = static_cast<float>(p(c, g));
}

}  // namespace

viewer::ViewerData viewer_data_of_world(const Simulation& sim, const std::string& title) {
  viewer::ViewerData d;
  d.title = title;
  d.time_step = sim.time_step();
  PartIndex part(d);
  const int moving = sim.moving();
  const auto p = sim.positions();
  d.moving_part.assign(moving, 0);
  d.moving_entity.assign(moving, -1);
  const auto& entities = sim.entities();
  PartColours colours(entities.size());  // parts by entity and part (part_colours.h)
  for (std::size_t e = 0; e < entities.size(); ++e) {
    d.entities.push_back({entities[e].name, colour3(series_colour(static_cast<int>(e)))});
    const ComponentInfo& b = entities[e];
    for (int k = 0; k < b.count; ++k) {
      const int g = b.first + k;
      if (g >= moving) continue;
      const auto [label, colour] = colours.of(static_cast<int>(e), entities[e].name, sim.species(g));
      d.moving_part[g] = part(label, colour);
      d.moving_entity[g] = static_cast<int>(e);
    }
  }
  if (moving > 0 && d.parts.empty()) part("moving");
  const int n = sim.particles();
  d.static_part.assign(n - moving, 0);
  d.static_positions.resize(3 * static_cast<std::size_t>(n - moving));
  for (int g = moving; g < n; ++g) {
    d.static_part[g - moving] = part("terrain");
    for (int c = 0; c < 3; ++c)
      d.static_positions[3 * (g - moving) + c] = static_cast<float>(p(c, g));
  }
  return d;
}

void add_viewer_frame(viewer::ViewerData& d, const Simulation& sim) {
  viewer::ViewerFrame f;
  f.step = sim.step_count();
  f.time = static_cast<double>(sim.step_count()) * sim.time_step();
  moving_floats(sim, f.moving);
  f.overlays = overlays_of(sim);
  d.frames.push_back(std::move(f));
}

std::string live_frame_of_world(const Simulation& sim, bool paused) {
  static thread_local std::vector<float> moving;
  moving_floats(sim, moving);
  return viewer::encode_live_frame(
      sim.step_count(), static_cast<double>(sim.step_count()) * sim.time_step(), paused,
      moving.data(), static_cast<std::size_t>(sim.moving()), overlays_of(sim));
}

viewer::ViewerData viewer_data_of_trajectory(const std::filesystem::path& file,
                                             const std::string& title,
                                             const std::function<void(int)>& progress) {
  XyzReader reader(file);
  viewer::ViewerData d;
  d.title = title;
  XyzFrame frame;
  std::vector<int> species0, entity0;
  bool terrain_taken = false;
  while (reader.next(frame)) {
    if (frame.index == 0) {
      species0 = frame.species;
      entity0 = frame.entity;
    } else if (frame.size() != static_cast<int>(species0.size()) || frame.entity != entity0) {
      throw viewer::ViewerDataError(
          file.string() + ":" + std::to_string(frame.line) + ": frame " +
          std::to_string(frame.index) + " holds other particles (" + std::to_string(frame.size()) +
          " moving) than the first frame (" + std::to_string(species0.size()) +
          "); the viewer needs the same moving particles in every frame");
    }
    if (!terrain_taken && reader.terrain().size() > 0) {
      // The reader keeps the first terrain it saw and hands it out with every frame.
      const XyzTerrain& t = reader.terrain();
      d.static_part = t.species;
      d.static_positions.resize(3 * static_cast<std::size_t>(t.size()));
      for (int k = 0; k < t.size(); ++k)
        for (int c = 0; c < 3; ++c) d.static_positions[3 * k + c] = static_cast<float>(t.pos(c, k));
      terrain_taken = true;
    }
    viewer::ViewerFrame f;
    f.step = frame.step;
    f.time = frame.time;
    f.moving.resize(3 * static_cast<std::size_t>(frame.size()));
    for (int k = 0; k < frame.size(); ++k)
      for (int c = 0; c < 3; ++c) f.moving[3 * k + c] = static_cast<float>(frame.pos(c, k));
    d.frames.push_back(std::move(f));
    if (progress && (frame.index & 15) == 0) progress(frame.index + 1);
  }
  // Parts are the reader's kinds (species, or the part column) of each
  // entity (part_colours.h), in order of first appearance; the terrain's as they are.
  const std::vector<std::string>& kinds = reader.species_names();
  const std::vector<std::string>& names = reader.entity_names();
  for (const std::string& name : kinds) d.parts.push_back({name, colour3(species_colour(name))});
  PartColours colours(names.size());
  PartIndex part(d);
  d.moving_part.resize(species0.size());
  for (std::size_t k = 0; k < species0.size(); ++k) {
    const int e = entity0[k];
    const std::string& name = e >= 0 && static_cast<std::size_t>(e) < names.size() ? names[e] : kinds[species0[k]];
    const auto [label, colour] = colours.of(e, name, kinds[species0[k]]);
    d.moving_part[k] = label == kinds[species0[k]] ? species0[k] : part(label, colour);
  }
  for (std::size_t e = 0; e < names.size(); ++e)
    d.entities.push_back({names[e], colour3(series_colour(static_cast<int>(e)))});
  d.moving_entity = entity0;
  viewer::check_viewer_data(d);
  return d;
}

ViewerRecorder::ViewerRecorder(const Simulation& sim, std::filesystem::path file, std::int64_t every,
                               const std::string& title)
    : file_(std::move(file)),
      every_(std::max<std::int64_t>(1, every)),
      data_(viewer_data_of_world(sim, title)) {
  record(sim, false);
}

void ViewerRecorder::record(const Simulation& sim, bool may_thin) {
  add_viewer_frame(data_, sim);
  if (!may_thin) return;
  const std::size_t floats =
      data_.frames.size() * 3 * static_cast<std::size_t>(data_.moving_count());
  if (data_.frames.size() > kMaxFrames || floats > kMaxFloats) {
    // Keep frames 0, 2, 4, ...: those on the doubled schedule.
    std::vector<viewer::ViewerFrame> kept;
    for (std::size_t f = 0; f < data_.frames.size(); f += 2)
      kept.push_back(std::move(data_.frames[f]));
    data_.frames = std::move(kept);
    every_ *= 2;
  }
}

void ViewerRecorder::after_step(const Simulation& sim) {
  if (sim.step_count() % every_ == 0) record(sim, true);
}

void ViewerRecorder::record_final(const Simulation& sim) {
  if (data_.frames.empty() || data_.frames.back().step != sim.step_count()) record(sim, false);
}

std::filesystem::path ViewerRecorder::finish(const Simulation& sim) {
  record_final(sim);
  viewer::write_viewer_page(data_, file_);
  return file_;
}

}  // namespace sixmat::viz
