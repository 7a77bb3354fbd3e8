#include "trajectory_scene.h"

#include <cstdio>
#include <map>

#include "part_colours.h"

namespace sixmat::viz {

void FrameTracks::add(const XyzReader& reader, const XyzFrame& frame) {
  const std::size_t entities = std::max<std::size_t>(reader.entity_names().size(), 1);
  if (points_.size() < entities) points_.resize(entities);
  std::vector<Eigen::Vector3d> sum(entities, Eigen::Vector3d::Zero());
  std::vector<int> count(entities, 0);
  for (int k = 0; k < frame.size(); ++k) {
    const int e = frame.entity[k] < 0 ? 0 : frame.entity[k];
    sum[e] += frame.pos.col(k);
    ++count[e];
  }
  for (std::size_t e = 0; e < entities; ++e) {
    if (count[e] > 0) points_[e].push_back(sum[e] / count[e]);
  }
}

std::vector<Track> FrameTracks::tracks(const XyzReader& reader) const {
  std::vector<Track> out;
  for (std::size_t e = 0; e < points_.size(); ++e) {
    Track t;
    t.name = e < reader.entity_names().size() ? reader.entity_names()[e] : "particles";
    t.colour = static_cast<int>(e);
    t.points.resize(3, points_[e].size());
    for (std::size_t k = 0; k < points_[e].size(); ++k) t.points.col(k) = points_[e][k];
    out.push_back(std::move(t));
  }
  return out;
}

Eigen::Matrix3Xd FrameTracks::all_points() const {
  std::size_t n = 0;
  for (const auto& p : points_) n += p.size();
  Eigen::Matrix3Xd out(3, n);
  std::size_t k = 0;
  for (const auto& p : points_) {
    for (const auto& x : p) out.col(k++) = x;
  }
  return out;
}

Scene scene_of_frame(const XyzReader& reader, const XyzFrame& frame, const std::string& title,
                     std::vector<Track> tracks) {
  Scene s;
  s.pos.resize(3, frame.size() + reader.terrain().size());
  s.pos.leftCols(frame.size()) = frame.pos;
  s.pos.rightCols(reader.terrain().size()) = reader.terrain().pos;
  // Coloured by entity and kind (part_colours.h); an entity's rows are
  // contiguous, so the pair of the row before is tried first.
  const std::vector<std::string>& kinds = reader.species_names();
  const std::vector<std::string>& names = reader.entity_names();
  PartColours colours(names.size());
  std::map<std::pair<int, int>, int> index;
  std::pair<int, int> last{-2, -2};
  int last_id = -1;
  s.species.reserve(static_cast<std::size_t>(s.size()));
  for (int k = 0; k < frame.size(); ++k) {
    const std::pair<int, int> key{frame.entity[k], frame.species[k]};
    if (key != last) {
      auto it = index.find(key);
      if (it == index.end()) {
        const int e = key.first;
        const auto [label, colour] =
            colours.of(e, e >= 0 && static_cast<std::size_t>(e) < names.size() ? names[e] : "", kinds[key.second]);
        it = index.emplace(key, s.species_index(label, colour)).first;
      }
      last = key;
      last_id = it->second;
    }
    s.species.push_back(last_id);
  }
  std::vector<int> terrain(kinds.size(), -1);
  for (int sp : reader.terrain().species) {
    if (terrain[sp] < 0) terrain[sp] = s.species_index(kinds[sp]);
    s.species.push_back(terrain[sp]);
  }
  s.tracks = std::move(tracks);
  s.title = title;
  char buf[128];
  std::snprintf(buf, sizeof buf, "step %lld, t = %g", static_cast<long long>(frame.step),
                frame.time);
  s.subtitle = buf;
  return s;
}

}  // namespace sixmat::viz
