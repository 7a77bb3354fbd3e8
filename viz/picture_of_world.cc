#include "picture_of_world.h"

#include "part_colours.h"

#include <cstdio>


namespace sixmat::viz {

void WorldTracks::record(const Simulation& sim) {
  const auto& entities = sim.entities();
  if (points_.size() < entities.size()) points_.resize(entities.size());
  const auto p = sim.positions();
  for (std::size_t e = 0; e < entities.size(); ++e) {
    const ComponentInfo& b = entities[e];
    if (b.count > 0)
      points_[e].push_back(p.middleCols(b.first, b.count).rowwise().mean());
  }
}

std::vector<Track> WorldTracks::tracks(const Simulation& sim) const {
  std::vector<Track> out;
  for (std::size_t e = 0; e < points_.size() && e < sim.entities().size(); ++e) {
    Track t;
    t.name = sim.entities()[e].name;
    t.colour = static_cast<int>(e);
    t.points.resize(3, points_[e].size());
    for (std::size_t k = 0; k < points_[e].size(); ++k) t.points.col(k) = points_[e][k];
    out.push_back(std::move(t));
  }
  return out;
}

Scene scene_of_world(const Simulation& sim, const std::string& title, std::vector<Track> tracks) {
  Scene s;
  const int n = sim.particles();
  s.pos = sim.positions();
  s.species.resize(n);
  // Coloured by entity and part, looked up once per run of equal species.
  const std::vector<ComponentInfo>& entities = sim.entities();
  PartColours colours(entities.size());
  for (std::size_t e = 0; e < entities.size(); ++e) {
    std::string last;
    int last_id = -1;
    for (int g = entities[e].first; g < entities[e].first + entities[e].count && g < sim.moving(); ++g) {
      std::string name = sim.species(g);
      if (name != last || last_id < 0) {
        const auto [label, colour] = colours.of(static_cast<int>(e), entities[e].name, name);
        last_id = s.species_index(label, colour);
        last = std::move(name);
      }
      s.species[g] = last_id;
    }
  }
  if (n > sim.moving()) {
    const int terrain = s.species_index("terrain");
    for (int g = sim.moving(); g < n; ++g) s.species[g] = terrain;
  }
  // Overlay lines are as of the last React: before the first step there is none.
  if (sim.step_count() > 0) {
    for (std::size_t e = 0; e < sim.entities().size(); ++e) {
      for (OverlayLine& o : sim.overlays(static_cast<int>(e))) s.overlays.push_back(std::move(o));
    }
  }
  s.tracks = std::move(tracks);
  s.title = title;
  char buf[128];
  std::snprintf(buf, sizeof buf, "step %lld, t = %g", static_cast<long long>(sim.step_count()),
                sim.step_count() * sim.time_step());
  s.subtitle = buf;
  return s;
}

std::string entities_title(const Simulation& sim) {
  std::string t;
  for (const ComponentInfo& e : sim.entities()) {
    if (!t.empty()) t += ", ";
    if (t.size() > 80) {
      t += "...";
      break;
    }
    t += e.name + " (" + e.plugin + ")";
  }
  return t.empty() ? "terrain" : t;
}

void write_world_picture(const Simulation& sim, const std::vector<Track>& tracks,
                         const std::filesystem::path& file, const PictureSpec& spec) {
  const Scene scene =
      scene_of_world(sim, spec.title.empty() ? entities_title(sim) : spec.title, tracks);
  const Camera camera = frame_picture(spec.camera, scene, spec.fit, spec.width, spec.height, spec.render);
  write_picture(scene, camera, file, spec.render);
}

}  // namespace sixmat::viz
