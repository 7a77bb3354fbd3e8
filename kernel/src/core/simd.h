// The instruction sets the kernel's lane loops are compiled for, chosen when
// a world is built: the widest this CPU runs, or the one SIXMAT_SIMD names
// (baseline, avx2 or avx512). Every variant computes the same operations in
// the same order on independent rows (no fused multiply-add, no reordered
// sum), so the results are the same bits whichever runs.
#pragma once

namespace sixmat {

enum class Simd { Baseline, Avx2, Avx512 };

inline constexpr Simd kSimdVariants[] = {Simd::Baseline, Simd::Avx2, Simd::Avx512};

/// "baseline", "avx2", "avx512": the names SIXMAT_SIMD takes.
const char* simd_name(Simd s);
/// Whether this CPU (and this build) runs the variant.
bool simd_runs_here(Simd s);
/// The widest variant this CPU runs.
Simd widest_simd();
/// The variant SIXMAT_SIMD names, or widest_simd() where it is unset or
/// empty. Throws std::invalid_argument for a name not above, or for a
/// variant this CPU does not run (the message says which it lacks).
Simd simd_from_environment();

}  // namespace sixmat
