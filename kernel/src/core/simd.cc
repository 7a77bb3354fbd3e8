#include "core/simd.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace sixmat {

const char* simd_name(Simd s) {
  switch (s) {
    case Simd::Avx2:
      return "avx2";
    case Simd::Avx512:
      return "avx512";
    default:
      return "baseline";
  }
}

bool simd_runs_here(Simd s) {
  switch (s) {
    case Simd::Baseline:
      return true;
#if defined(__x86_64__) || defined(__i386__)
    case Simd::Avx2:
      return __builtin_cpu_supports("avx2");
    case Simd::Avx512:
      return __builtin_cpu_supports("avx512f");
#endif
    default:
      return false;
  }
}

Simd widest_simd() {
  static const Simd widest = simd_runs_here(Simd::Avx512) ? Simd::Avx512
                             : simd_runs_here(Simd::Avx2) ? Simd::Avx2
                                                          : Simd::Baseline;
  return widest;
}

Simd simd_from_environment() {
  const char* value = std::getenv("SIXMAT_SIMD");
  if (value == nullptr || *value == '\0') return widest_simd();
  const std::string name(value);
  for (const Simd s : kSimdVariants) {
    if (name != simd_name(s)) continue;
    if (!simd_runs_here(s)) {
      throw std::invalid_argument("SIXMAT_SIMD=" + name + ": this CPU lacks " +
                                  (s == Simd::Avx512 ? "avx512f" : "avx2") + " (it runs up to " +
                                  simd_name(widest_simd()) + ")");
    }
    return s;
  }
  throw std::invalid_argument("SIXMAT_SIMD='" + name + "' is not a SIMD variant (baseline, avx2 or avx512)");
}

}  // namespace sixmat
