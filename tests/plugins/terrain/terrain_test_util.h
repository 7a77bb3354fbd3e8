// Shared by the terrain plugin tests: build a terrain from a ParamSet through
// the descriptor, and write keys as if they came from a world file.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sixmat/plugin_api.h"
#include "terrain_plugin.h"

namespace sixmat::terrain_test {

struct TerrainDeleter {
  void operator()(Terrain* t) const { kTerrainDescriptor.destroy_terrain(t); }
};
using TerrainPtr = std::unique_ptr<Terrain, TerrainDeleter>;

inline ParamSet defaults() {
  return default_params(kTerrainDescriptor.params, kTerrainDescriptor.param_count);
}

inline TerrainPtr create(const ParamSet& params, PluginError& err) {
  return TerrainPtr(kTerrainDescriptor.create_terrain(params, err));
}

// A value as the loader hands it when the key is written in the file: line != 0.
inline ParamValue written(ParamType type, int line) {
  ParamValue v;
  v.type = type;
  v.place.file = "world.toml";
  v.place.line = line;
  v.place.column = 1;
  return v;
}

inline void set_text(ParamSet& ps, const std::string& key, const std::string& text) {
  ParamValue v = written(ParamType::String, 2);
  v.text = text;
  ps.set(key, v);
}

inline void set_number(ParamSet& ps, const std::string& key, double x) {
  ParamValue v = written(ParamType::Number, 3);
  v.number = x;
  ps.set(key, v);
}

inline void set_list(ParamSet& ps, const std::string& key, std::vector<double> list) {
  ParamValue v = written(ParamType::List, 4);
  v.list = std::move(list);
  ps.set(key, v);
}

inline Eigen::Matrix3Xd positions_of(const Terrain& t) {
  Eigen::Matrix3Xd p = Eigen::Matrix3Xd::Constant(3, t.particle_count(), -12345.0);
  t.positions(MutableColumns(p.data(), 3, p.cols()));
  return p;
}

}  // namespace sixmat::terrain_test
