#include "stability.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <vector>

namespace sixmat {

Eigen::SparseMatrix<double> stiffness_matrix(const World& world, int entity) {
  const Block b = world.layout.entities[entity].block;
  const State& st = world.state;
  const BondRows& bonds = world.bonds;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < b.count; ++i) {
    const int g = b.first + i;
    for (std::uint32_t e = bonds.row_start[g]; e < bonds.row_start[g + 1]; ++e) {
      const int j = static_cast<int>(bonds.col[e]) - b.first;
      const double rest_sq = bonds.rest_sq[e];
      Eigen::Matrix3d k = Eigen::Matrix3d::Identity();  // rest length 0: the term is r itself
      if (rest_sq > 0.0) {
        const Eigen::Vector3d u = (st.p0.col(b.first + j) - st.p0.col(g)) / std::sqrt(rest_sq);
        k = 2.0 * u * u.transpose();
      }
      for (int a = 0; a < 3; ++a) {
        for (int c = 0; c < 3; ++c) {
          t.emplace_back(3 * i + a, 3 * i + c, k(a, c));
          t.emplace_back(3 * i + a, 3 * j + c, -k(a, c));
        }
      }
    }
  }
  Eigen::SparseMatrix<double> m(3 * b.count, 3 * b.count);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

PowerIteration power_iteration(const Eigen::SparseMatrix<double>& k, double tol, int max_iterations) {
  PowerIteration out;
  const Eigen::Index n = k.rows();
  if (n == 0 || k.nonZeros() == 0) {
    out.converged = true;
    return out;
  }
  // A fixed pseudo-random start: not orthogonal to the top eigenvector in
  // practice, and the same bits on every run.
  Eigen::VectorXd x(n);
  std::uint64_t seed = 0x9E3779B97F4A7C15ull;
  for (Eigen::Index i = 0; i < n; ++i) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    x[i] = static_cast<double>(seed >> 11) / 9007199254740992.0 - 0.5;
  }
  x.normalize();
  for (int it = 1; it <= max_iterations; ++it) {
    const Eigen::VectorXd y = k * x;
    out.lambda = x.dot(y);
    out.iterations = it;
    const double norm = y.norm();
    if (norm == 0.0) break;
    // For a symmetric K, |K x - lambda x| bounds the distance of lambda to
    // an eigenvalue; from a generic start that eigenvalue is the largest.
    if ((y - out.lambda * x).norm() <= tol * out.lambda) {
      out.converged = true;
      break;
    }
    x = y / norm;
  }
  return out;
}

namespace {

// Copies of one entity (replicate, or the same plugin and parameters placed
// elsewhere) have the same K up to a rotation: same spectrum. Their key: the
// row structure, rest lengths, damping and p0 in the entity's own frame
// (placement undone), rounded so that the placement's rounding does not split them.
std::string entity_key(const World& world, int e) {
  const EntitySlot& slot = world.layout.entities[e];
  const Block b = slot.block;
  const State& st = world.state;
  std::string key = slot.plugin + ":" + std::to_string(b.count) + ":";
  auto put = [&key](double x) { key.append(reinterpret_cast<const char*>(&x), sizeof x); };
  const double yaw = slot.placement.yaw_degrees * M_PI / 180.0, c = std::cos(yaw), s = std::sin(yaw);
  for (int i = 0; i < b.count; ++i) {
    const int g = b.first + i;
    const Eigen::Vector3d q = st.p0.col(g) - slot.placement.position;
    // Inverse of Placement::apply's rotation: x = c x' - s z', z = s x' + c z'.
    for (double v : {c * q.x() - s * q.z(), q.y(), s * q.x() + c * q.z()}) put(std::round(v * 1e8));
    put(st.d[g]);
    for (std::uint32_t k = world.bonds.row_start[g]; k < world.bonds.row_start[g + 1]; ++k) {
      put(static_cast<double>(world.bonds.col[k]) - b.first);
      put(std::round(world.bonds.rest_sq[k] * 1e8));
    }
    key += ';';
  }
  return key;
}

std::string fmt(const char* format, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

}  // namespace

StabilityPrediction predict_stability(const World& world) {
  StabilityPrediction out;
  std::map<std::string, PowerIteration> done;
  for (int e = 0; e < static_cast<int>(world.layout.entities.size()); ++e) {
    const std::string key = entity_key(world, e);
    auto it = done.find(key);
    if (it == done.end()) it = done.emplace(key, power_iteration(stiffness_matrix(world, e), 1e-7)).first;
    const PowerIteration& p = it->second;
    out.converged = out.converged && p.converged;
    if (p.lambda <= out.lambda_max) continue;
    const Block b = world.layout.entities[e].block;
    out.lambda_max = p.lambda;
    out.entity = e;
    out.damping = world.state.d.segment(b.first, b.count).minCoeff();
  }
  return out;
}

StabilityPrediction predict_entity_stability(const World& world, int e) {
  StabilityPrediction out;
  const PowerIteration p = power_iteration(stiffness_matrix(world, e), 1e-7);
  const Block b = world.layout.entities[e].block;
  out.lambda_max = p.lambda;
  out.entity = p.lambda > 0.0 ? e : -1;
  out.damping = world.state.d.segment(b.first, b.count).minCoeff();
  out.converged = p.converged;
  return out;
}

double paper_time_step_limit(const StabilityPrediction& s) {
  if (s.lambda_max <= 0.0) return std::numeric_limits<double>::infinity();
  return 2.0 * (1.0 + s.damping) / s.lambda_max;
}

double method_step_limit(const StabilityPrediction& s, Method method, double T) {
  const double inf = std::numeric_limits<double>::infinity();
  if (s.lambda_max <= 0.0) return inf;
  const double lam = s.lambda_max, d = s.damping;
  switch (method) {
    case Method::Paper: return paper_time_step_limit(s);
    case Method::Substep:
      // v' = (1 + q (d - 1)) v - q lambda x, x' = x + h v' with q = h / T: the
      // paper's step with damping 1 + q (d - 1) and stiffness h q lambda, so
      // h^2 lambda / T < 2 (2 + (h / T)(d - 1)); the positive root in h.
      return (-(1.0 - d) + std::sqrt((1.0 - d) * (1.0 - d) + 4.0 * lam * T)) / lam;
    case Method::Verlet: return 2.0 * std::sqrt(T / lam);  // h omega < 2, omega^2 = lambda / T
    case Method::RK4: return 2.0 * std::sqrt(2.0) * std::sqrt(T / lam);  // h omega < 2 sqrt 2
    case Method::Implicit: return inf;
  }
  return inf;
}

namespace {
bool paper_like(const World& w) {
  return w.settings.method == Method::Paper || (w.settings.method == Method::Substep && w.settings.substeps == 1);
}
double world_step(const World& w) { return w.settings.time_step / w.settings.substeps; }
double world_limit(const World& w, const StabilityPrediction& s) {
  return paper_like(w) ? paper_time_step_limit(s) : method_step_limit(s, w.settings.method, w.settings.time_step);
}
}  // namespace

int stability_level(const World& world, const StabilityPrediction& s) {
  const double lim = world_limit(world, s), h = world_step(world);
  if (h > lim) return 2;
  return h > 0.9 * lim ? 1 : 0;
}

std::string stability_verdict(const World& world, const StabilityPrediction& s) {
  if (s.entity < 0) return "the world has no bonds: no stability limit from K";
  const std::string where = fmt("lambda_max(K) = %.4g in entity '%s', d = %g; docs/model.md section 6",
                                s.lambda_max, world.layout.entities[s.entity].name.c_str(), s.damping);
  if (world.settings.method == Method::Implicit) {
    return "implicit Euler is stable for the linearised bonds at any step (" + where +
           "); its C and R are explicit";
  }
  const int level = stability_level(world, s);
  const char* rel = level == 2 ? "above" : level == 1 ? "within 10% of" : "below";
  if (paper_like(world)) {
    return fmt("t = %g is %s the predicted stability limit %.4f of the paper scheme (%s)",
               world.settings.time_step, rel, paper_time_step_limit(s), where.c_str());
  }
  return fmt("h = T/%d = %g of method %s is %s its predicted stability limit %.4g (%s)",
             world.settings.substeps, world_step(world), method_name(world.settings.method), rel,
             world_limit(world, s), where.c_str());
}

}  // namespace sixmat
