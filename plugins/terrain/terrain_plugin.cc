#include "terrain_plugin.h"

#include <exception>
#include <string>

#include "flat.h"
#include "rough_road.h"
#include "terrain_params.h"

namespace {

using sixmat::terrains::Shape;

// Nothing may cross the library boundary as an exception
// (docs/writing_a_plugin.md section 6.6): a bad parameter fills err, anything unexpected is caught here.
sixmat::Terrain* create_terrain(const sixmat::ParamSet& params, sixmat::PluginError& err) noexcept {
  try {
    sixmat::terrains::TerrainConfig config;
    if (!sixmat::terrains::read_terrain_config(params, config, err)) return nullptr;
    if (config.shape == Shape::Flat) return new sixmat::terrains::FlatRoad(config.flat);
    return new sixmat::terrains::RoughRoad(config.tiles_x, config.tiles_z);
  } catch (const std::exception& e) {
    err.key.clear();
    err.message = std::string("terrain: ") + e.what();
  } catch (...) {
    err.key.clear();
    err.message = "terrain: unknown error";
  }
  return nullptr;
}

void destroy_terrain(sixmat::Terrain* terrain) noexcept { delete terrain; }

}  // namespace

const sixmat::PluginDescriptor kTerrainDescriptor = {
    sixmat::kPluginApiVersion,
    sizeof(sixmat::PluginDescriptor),
    "terrain",
    "1.0.0",
    sixmat::PluginKind::Terrain,
    sixmat::terrains::kTerrainParams,
    sixmat::terrains::kTerrainParamCount,
    nullptr,  // create_entity
    nullptr,  // destroy_entity
    &create_terrain,
    &destroy_terrain,
};
