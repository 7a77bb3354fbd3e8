#include "method_choice.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "error_list.h"

namespace sixmat {

namespace {
std::string fmt(const char* format, auto... args) {
  char buf[640];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

struct Candidate {
  Method method;
  int max_substeps;
};
// paper is substep k = 1; each method is tried at k = 1, 2, 4, ... until it meets the tolerance.
constexpr Candidate kCandidates[] = {
    {Method::Substep, 64}, {Method::Verlet, 32}, {Method::RK4, 16}, {Method::Implicit, 64}};
constexpr std::int64_t kMaxHorizon = 1000;
constexpr int kReferenceSubsteps = 64;
}  // namespace

MethodChoice choose_method(const WorldDefinition& def, double tolerance, std::int64_t run_steps) {
  MethodChoice best;
  std::int64_t horizon = std::max<std::int64_t>(1, std::min(run_steps, kMaxHorizon));
  // Beyond the chaos horizon pointwise errors measure the chaos, not the
  // method (docs/model.md section 7): measure within half of it.
  const std::int64_t chaos = chaos_horizon(def, horizon);
  if (chaos > 0) horizon = std::max<std::int64_t>(1, chaos / 2);
  best.horizon = horizon;
  const std::int64_t every = sample_interval(def, horizon, world_with_method(def, Method::Paper, 1)->moving());
  const MethodRun ref = run_method(def, Method::RK4, kReferenceSubsteps, horizon, every);
  const MethodRun ref_half = run_method(def, Method::RK4, kReferenceSubsteps / 2, horizon, every);
  best.reference_uncertainty = max_deviation(ref_half, ref);
  if (!(best.reference_uncertainty <= 0.25 * tolerance)) {
    throw InputError({fmt("%s: method = \"auto\": the reference (rk4, h = T/%d) is only converged to %.3g over "
                          "%lld steps, above a quarter of the tolerance %.3g: raise the tolerance or pick a method",
                          def.file.c_str(), kReferenceSubsteps, best.reference_uncertainty,
                          static_cast<long long>(horizon), tolerance)});
  }
  // |pick - truth| <= |pick - ref| + |ref - truth|, and the second is about
  // the reference's uncertainty (the scenes' switches make rk4 converge at
  // first order): a pick must be within the tolerance less that.
  const double budget = tolerance - best.reference_uncertainty;
  bool found = false;
  double closest = std::numeric_limits<double>::infinity();
  for (const Candidate& c : kCandidates) {
    for (int k = 1; k <= c.max_substeps; k *= 2) {
      const Method m = (c.method == Method::Substep && k == 1) ? Method::Paper : c.method;
      const MethodRun r = run_method(def, m, k, horizon, every);
      const double err = max_deviation(r, ref);
      closest = std::min(closest, err);
      if (found && r.work_per_T >= best.work_per_T) break;  // dearer than the pick already: stop this method
      if (!(err <= budget)) {
        if (found && 2.0 * r.work_per_T >= best.work_per_T) break;  // the next k costs twice as much
        continue;
      }
      best.method = m;
      best.substeps = k;
      best.error = err;
      best.work_per_T = r.work_per_T;
      found = true;
      break;  // larger k costs more for the same method
    }
  }
  if (!found) {
    throw InputError({fmt("%s: method = \"auto\": no method meets the tolerance %.3g over %lld steps "
                          "(closest: %.3g); raise the tolerance",
                          def.file.c_str(), tolerance, static_cast<long long>(horizon), closest)});
  }
  best.report = fmt("method auto: picked %s (max deviation %.3g from rk4 h=T/%d, itself within %.2g, "
                    "<= tolerance %.3g over %lld steps%s; %.4g operations per T)",
                    describe_method(best.method, best.substeps).c_str(), best.error, kReferenceSubsteps,
                    best.reference_uncertainty, tolerance, static_cast<long long>(horizon),
                    chaos > 0 ? ", half the chaos horizon" : "", best.work_per_T);
  return best;
}

}  // namespace sixmat
