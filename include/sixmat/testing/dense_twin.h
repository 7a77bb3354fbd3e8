// The dense twin: docs/model.md section 1 evaluated literally, with N x N 0/1
// matrices b and c built from the entities' own rules and loops over every j.
// A test oracle (it shares no code with the kernel's fast paths), installed
// with the SDK so a plugin's tests can hold their entity against it:
//
//   sixmat::testing::DenseTwin dense(sim);   // copies sim's state now
//   sim.step(200);
//   dense.run(200);
//   EXPECT_LE(sixmat::testing::max_relative_deviation(sim, dense), 1e-12);
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "sixmat/plugin_api.h"
#include "sixmat/testing/brute_force_moving.h"

namespace sixmat {
class Simulation;
}

namespace sixmat::testing {

/// Brute-force terrain queries: a scan of every static particle, the formulas
/// of queries.h written out. The dense twin hands this to React.
class BruteForceTerrain final : public TerrainQueries {
 public:
  BruteForceTerrain(const Eigen::Matrix3Xd& p, int first, int count);
  int count() const override { return count_; }
  int nearest(const Eigen::Vector3d& x) const override;
  bool any_within(const Eigen::Vector3d& x, double r) const override;
  bool any_near_half_line(const Eigen::Vector3d& o, const Eigen::Vector3d& u, double r) const override;
  void visit_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, TerrainVisitor& v) const override;

 private:
  const Eigen::Matrix3Xd& p_;
  int first_, count_;
};

/// What the twin copies from a world: its state now, and each entity's
/// block and object (shared: React and Remember are functions of their context).
struct DenseScene {
  Eigen::Matrix3Xd p, v, m, p0;  ///< 3 x N, entities first, then terrain
  Eigen::VectorXd d;             ///< N
  int moving = 0;                ///< particles [0, moving) move
  double time_step = 0.01;
  bool collide_entities = true;
  std::int64_t step = 0;  ///< steps done
  struct Part {
    Entity* entity = nullptr;
    Block block;
    std::string name;  ///< the entity's name, for the moving queries
  };
  std::vector<Part> entities;
};

/// The scene of a Simulation now (its method must be "paper").
DenseScene dense_scene(Simulation& sim);

class DenseTwin {
 public:
  /// Which rows a step evaluates: Moving skips the static rows (whose b and c
  /// rows are empty and R, v zero, so they provably stay put: same result,
  /// N_moving x N work); All evaluates every row as the formulas are written.
  enum class Rows { Moving, All };

  /// Evaluates the entities' rules into b and c (docs/model.md section 4's
  /// composition rules): b from the entity's bond list where it gives one
  /// (Entity::list_bonds), from bonded(i, j) otherwise.
  explicit DenseTwin(DenseScene scene, Rows rows = Rows::Moving);
  /// The twin of a Simulation as it is now.
  explicit DenseTwin(Simulation& sim, Rows rows = Rows::Moving);
  DenseTwin(const DenseTwin&) = delete;  // terrain_ reads this object's p_
  DenseTwin& operator=(const DenseTwin&) = delete;

  /// One step of docs/model.md section 1, literally.
  void step();
  void run(std::int64_t steps);

  const Eigen::Matrix3Xd& p() const { return p_; }  ///< positions (3 x N)
  const Eigen::Matrix3Xd& v() const { return v_; }  ///< velocities (3 x N)
  const Eigen::Matrix3Xd& m() const { return m_; }  ///< memory (3 x N)
  std::int64_t step_count() const { return steps_; }
  bool b(int i, int j) const { return b_[static_cast<std::size_t>(i) * n_ + j] != 0; }
  bool c(int i, int j) const { return c_[static_cast<std::size_t>(i) * n_ + j] != 0; }
  int size() const { return n_; }
  int moving() const { return moving_; }

 private:
  std::vector<DenseScene::Part> parts_;
  double time_step_;
  Rows rows_;
  int n_, moving_;
  std::vector<std::uint8_t> b_, c_;  // N x N, row-major
  Eigen::Matrix3Xd p_, v_, m_, p0_;
  Eigen::VectorXd d_;
  std::int64_t steps_ = 0;
  BruteForceTerrain terrain_;  // scans the static columns of p_ (declared after p_)
  std::vector<MovingOwner> owners_;
  BruteForceMoving moving_queries_;  // scans the moving columns of p_, with c_ (declared after both)
};

/// max over moving i of |p_i - p_dense_i| / max(1, |p_dense_i|) (docs/model.md
/// section 7), p holding at least the moving columns; infinity on a NaN.
double max_relative_deviation(const Eigen::Ref<const Eigen::Matrix3Xd>& p, const DenseTwin& dense);
/// The same for a Simulation's positions now.
double max_relative_deviation(const Simulation& sim, const DenseTwin& dense);

}  // namespace sixmat::testing
