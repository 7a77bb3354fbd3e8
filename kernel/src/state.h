// The six matrices' dense part: per-particle state of the whole world, and
// the next-state buffers that keep every right-hand side on start-of-step values.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "sixmat/state_view.h"

namespace sixmat {

/// Particles [0, moving) move (entities); [moving, N) are static terrain
/// (model.md section 4 puts entities first). Static columns of v and m are 0.
struct State {
  Eigen::Matrix3Xd p;   // positions (3 x N)
  Eigen::Matrix3Xd v;   // velocities (3 x N)
  Eigen::Matrix3Xd m;   // memory (3 x N)
  Eigen::Matrix3Xd p0;  // placed initial positions (3 x N)
  Eigen::VectorXd d;    // damping coefficients (N)
  int moving = 0;       // number of moving particles

  // Next-state and force buffers, moving particles only (3 x moving).
  Eigen::Matrix3Xd p_next, v_next, m_next;
  Eigen::Matrix3Xd r;       // R_i of the current step
  Eigen::Matrix3Xd bond;    // B_i of the current step
  Eigen::Matrix3Xd contact; // C_i of the current step

  /// Sizes every array for n particles of which `moving_count` move; zero-filled.
  void resize(int n, int moving_count);
  int size() const { return static_cast<int>(p.cols()); }
  bool is_static(int i) const { return i >= moving; }

  /// Const view of the start-of-step state.
  WorldView view() const;

  /// Makes the next state current (moving columns only; statics never change).
  void commit();
  /// commit() for moving columns [begin, end) only (threads split the copy).
  void commit_rows(int begin, int end);

  /// Bytes held per particle kind, for the memory report.
  std::size_t bytes() const;
};

}  // namespace sixmat
