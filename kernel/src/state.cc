#include "state.h"

namespace sixmat {

void State::resize(int n, int moving_count) {
  moving = moving_count;
  p.setZero(3, n);
  v.setZero(3, n);
  m.setZero(3, n);
  p0.setZero(3, n);
  d.setZero(n);
  for (Eigen::Matrix3Xd* buf : {&p_next, &v_next, &m_next, &r, &bond, &contact}) {
    buf->setZero(3, moving_count);
  }
}

WorldView State::view() const {
  return WorldView(p.data(), v.data(), m.data(), p0.data(), p.cols(), moving);
}

void State::commit() {
  // A copy rather than a swap: the static columns exist only in p, v, m.
  p.leftCols(moving) = p_next;
  v.leftCols(moving) = v_next;
  m.leftCols(moving) = m_next;
}

void State::commit_rows(int begin, int end) {
  const int n = end - begin;
  p.middleCols(begin, n) = p_next.middleCols(begin, n);
  v.middleCols(begin, n) = v_next.middleCols(begin, n);
  m.middleCols(begin, n) = m_next.middleCols(begin, n);
}

std::size_t State::bytes() const {
  const std::size_t col = 3 * sizeof(double);
  return static_cast<std::size_t>(p.cols()) * (4 * col + sizeof(double)) +
         static_cast<std::size_t>(moving) * 6 * col;
}

}  // namespace sixmat
