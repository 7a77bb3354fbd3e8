#include "scene.h"

namespace sixmat::viz {

int Scene::species_index(const std::string& name) { return species_index(name, species_colour(name)); }

int Scene::species_index(const std::string& name, Rgb colour) {
  for (std::size_t k = 0; k < species_names.size(); ++k) {
    if (species_names[k] == name) return static_cast<int>(k);
  }
  species_colours.resize(species_names.size(), Rgb{});  // parallel to the names, whatever set them
  species_names.push_back(name);
  species_colours.push_back(colour);
  return static_cast<int>(species_names.size()) - 1;
}

void Scene::add_particles(const Eigen::Matrix3Xd& p, int species_id) {
  const Eigen::Index n0 = pos.cols();
  pos.conservativeResize(3, n0 + p.cols());
  pos.rightCols(p.cols()) = p;
  species.insert(species.end(), p.cols(), species_id);
}

}  // namespace sixmat::viz
