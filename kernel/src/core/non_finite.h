// The one scan for values that are not finite (NaN or infinite), used by
// the step, the plugins' fault checks and the builder's initial values.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace sixmat {

/// Whether every one of n doubles is finite. An integer test without a
/// branch per value, which the compiler runs in lanes: the exponent field
/// plus its lowest bit carries into the sign bit exactly when the field is
/// all ones (infinite or NaN).
inline bool all_finite(const double* x, std::size_t n) {
  constexpr std::uint64_t kExponent = 0x7ff0000000000000ULL, kExponentLsb = 0x0010000000000000ULL;
  std::uint64_t any = 0;
  for (std::size_t k = 0; k < n; ++k) {
    std::uint64_t bits;
    std::memcpy(&bits, x + k, sizeof bits);
    any |= (bits & kExponent) + kExponentLsb;
  }
  return (any >> 63) == 0;
}

/// The first column in [begin, end) of `a` with a non-finite entry, or end.
inline int first_non_finite(const Eigen::Ref<const Eigen::Matrix3Xd>& a, int begin, int end) {
  // Columns side by side (the state's layout): the common case, all finite,
  // in one pass over the values.
  if (begin >= end) return end;
  if (a.outerStride() == 3 && all_finite(a.data() + 3 * static_cast<std::ptrdiff_t>(begin),
                                         3 * static_cast<std::size_t>(end - begin))) {
    return end;
  }
  for (int i = begin; i < end; ++i) {
    if (!std::isfinite(a(0, i)) || !std::isfinite(a(1, i)) || !std::isfinite(a(2, i))) return i;
  }
  return end;
}

}  // namespace sixmat
