#include "scene.h"

namespace sixmat::viz {

int Scene::species_index(const std::string& name) {
  for (std::size_t k = 0; k < species_names.size(); ++k) {
    if (species_names[k] == name) return static_cast<int>(k);
  }
  species_names.push_back(name);
  return static_cast<int>(species_names.size()) - 1;
}

void Scene::add_particles(const Eigen::Matrix3Xd& p, int species_id) {
  const Eigen::Index n0 = pos.cols();
  pos.conservativeResize(3, n0 + p.cols());
  pos.rightCols(p.cols()) = p;
  species.insert(species.end(), p.cols(), species_id);
}

}  // namespace sixmat::viz
