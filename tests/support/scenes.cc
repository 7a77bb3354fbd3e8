#include "scenes.h"

#include <cmath>

namespace sixmat::testing {

namespace {
double dist(const ConstColumns& p0, int i, int j) {
  const double dx = p0(0, j) - p0(0, i), dy = p0(1, j) - p0(1, i), dz = p0(2, j) - p0(2, i);
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}
}  // namespace

ChainEntity::ChainEntity(int n, double spacing, double bond_range, Eigen::Vector3d origin,
                         Eigen::Vector3d gravity, double damping)
    : n_(n), spacing_(spacing), range_(bond_range), origin_(origin), gravity_(gravity),
      damping_(damping) {}

void ChainEntity::initial_state(EntityInit& init) const {
  for (int i = 0; i < n_; ++i) {
    init.p0.col(i) = origin_ + Eigen::Vector3d(0.0, 0.0, -spacing_ * i);
    init.d[i] = damping_;
  }
}

bool ChainEntity::bonded(int i, int j, const ConstColumns& p0) const {
  const double r = dist(p0, i, j);
  return 0.0 < r && r < range_;
}

bool ChainEntity::collides_own(int i, int j, const ConstColumns& p0) const {
  return range_ < dist(p0, i, j);
}

void ChainEntity::react(const StepContext&, MutableColumns r) { r.colwise() = gravity_; }

MatrixEntity::MatrixEntity(Eigen::Matrix3Xd p0, std::vector<std::vector<char>> b,
                           std::vector<std::vector<char>> c, Eigen::Matrix3Xd r,
                           Eigen::VectorXd d, bool collide_terrain, bool collide_others)
    : p0_(std::move(p0)), b_(std::move(b)), c_(std::move(c)), r_(std::move(r)), d_(std::move(d)),
      terrain_(collide_terrain), others_(collide_others) {}

void MatrixEntity::initial_state(EntityInit& init) const {
  init.p0 = p0_;
  init.d = d_;
}

void MatrixEntity::react(const StepContext&, MutableColumns r) { r = r_; }

void MatrixEntity::remember(const StepContext& ctx, MutableColumns m_next) {
  for (int i = 0; i < m_next.cols(); ++i) m_next(0, i) = ctx.own.m(0, i) + 1.0;
}

Eigen::Matrix3Xd flat_points(int nx, int nz, double spacing, double height, double x0, double z0) {
  Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(nx) * nz);
  for (int ix = 0; ix < nx; ++ix) {
    for (int iz = 0; iz < nz; ++iz) {
      p.col(static_cast<Eigen::Index>(ix) * nz + iz) =
          Eigen::Vector3d(x0 + ix * spacing, height, z0 + iz * spacing);
    }
  }
  return p;
}

namespace {
// A square-ish flat terrain of about `count` particles centred under x = 15, z ~ -4.
std::shared_ptr<Terrain> flat_under_chain(int count) {
  const int side = std::max(2, static_cast<int>(std::lround(std::sqrt(static_cast<double>(count)))));
  const int nx = side, nz = std::max(2, count / side);
  return std::make_shared<PointsTerrain>(
      flat_points(nx, nz, 1.0, 2.0, 15.0 - 0.5 * (nx - 1), -4.0 - 0.5 * (nz - 1)));
}
}  // namespace

std::unique_ptr<World> chain_scene(int terrain_particles, int threads) {
  WorldBuilder b;
  // Gravity makes the chain settle onto the terrain, so contacts are live.
  b.add_entity("chain", "test", std::make_shared<ChainEntity>(62, 0.3, 2.5, Eigen::Vector3d(15, 3.9, 5),
                                                              Eigen::Vector3d(0, -0.05, 0)));
  b.add_terrain("flat", "test", flat_under_chain(terrain_particles));
  WorldSettings s;
  s.threads = threads;
  return b.build(s);
}

std::unique_ptr<World> all_to_all_scene(int terrain_particles, int threads) {
  // 79 particles on Roller's axle and wheel circles (distinct rim layout), bonded all to all.
  const int n = 79;
  Eigen::Matrix3Xd p0(3, n);
  for (int i = 0; i < 40; ++i) {
    const int w = i / 20, g = i % 20;
    const double a = 0.1 * M_PI * g;
    p0.col(i) = 2.1 * Eigen::Vector3d(5.0 * w, std::cos(a), std::sin(a)) + Eigen::Vector3d(9.0, 6.0, -2.5);
  }
  for (int i = 40; i < n; ++i) p0.col(i) = Eigen::Vector3d((i - 40) / 3.0 + 8.0, 6.0, -2.5);
  std::vector<std::vector<char>> bm(n, std::vector<char>(n, 1)), cm(n, std::vector<char>(n, 0));
  for (int i = 0; i < n; ++i) bm[i][i] = 0;
  Eigen::Matrix3Xd r(3, n);
  r.colwise() = Eigen::Vector3d(0.0, -0.32, 0.0);
  WorldBuilder b;
  b.add_entity("body", "test",
               std::make_shared<MatrixEntity>(p0, bm, cm, r, Eigen::VectorXd::Constant(n, 0.999), true, false));
  b.add_terrain("flat", "test", flat_under_chain(terrain_particles));
  WorldSettings s;
  s.threads = threads;
  return b.build(s);
}

}  // namespace sixmat::testing
