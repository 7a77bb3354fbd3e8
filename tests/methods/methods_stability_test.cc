// Stability (model.md section 6): lambda_max(K) by power iteration against a
// dense eigensolver; predicted limits of the paper scheme within 5% of the
// measured ones; Roller at t = 0.026 and 0.029; the Roller ODE at h = 4T.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "methods_scenes.h"
#include "stability.h"

namespace sixmat::testing {
namespace {

// The slow twin of the power iteration: every eigenvalue of the dense K.
double dense_lambda_max(const World& w, int e) {
  const Eigen::MatrixXd k(stiffness_matrix(w, e));
  EXPECT_LT((k - k.transpose()).norm(), 1e-12 * k.norm());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k).eigenvalues().maxCoeff();
}

TEST(MethodsStability, PowerIterationFindsLambdaMax) {
  struct Case {
    const char* world;
    double lambda;  // model.md section 6
  };
  for (Case c : {Case{"inchworm_flat.toml", 41.0}, Case{"roller_flat.toml", 147.9}}) {
    SCOPED_TRACE(c.world);
    auto w = shipped_world(c.world);
    const StabilityPrediction s = predict_stability(*w);
    EXPECT_TRUE(s.converged);
    EXPECT_EQ(s.entity, 0);
    EXPECT_NEAR(s.lambda_max, dense_lambda_max(*w, 0), 1e-5 * s.lambda_max);
    EXPECT_NEAR(s.lambda_max, c.lambda, 0.05);
  }
}

// Largest t at which `steps` paper steps run without a detected divergence,
// by bisection between a stable lo and an unstable hi, to 0.5%.
double measured_time_step_limit(const char* world, double lo, double hi, int steps) {
  while (hi - lo > 0.005 * lo) {
    const double mid = 0.5 * (lo + hi);
    auto w = shipped_world(world, mid);
    (runs_stably(*w, steps) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(MethodsStability, PredictedPaperLimitsAreWithinFivePercentOfMeasured) {
  struct Case {
    const char* world;
    double lo, hi;  // brackets
  };
  for (Case c : {Case{"inchworm_flat.toml", 0.06, 0.13}, Case{"roller_flat.toml", 0.018, 0.036}}) {
    SCOPED_TRACE(c.world);
    auto w = shipped_world(c.world);
    const double predicted = paper_time_step_limit(predict_stability(*w));
    const double measured = measured_time_step_limit(c.world, c.lo, c.hi, 400);
    EXPECT_NEAR(measured / predicted, 1.0, 0.05) << "measured " << measured << ", predicted " << predicted;
  }
}

TEST(MethodsStability, RollerPaperSchemeIsStableAt0026AndDivergesAt0029) {
  auto stable = shipped_world("roller_flat.toml", 0.026);
  std::string message;
  EXPECT_TRUE(runs_stably(*stable, 1000, &message)) << message;
  auto unstable = shipped_world("roller_flat.toml", 0.029);
  ASSERT_FALSE(runs_stably(*unstable, 1000, &message));
  EXPECT_NE(message.find("entity 'roller'"), std::string::npos) << message;
  EXPECT_NE(message.find("t = 0.029 is above the predicted stability limit 0.0270"), std::string::npos)
      << message;
}

// h = 4T on the Roller's ODE: beyond every explicit method's limit (substep
// and Verlet about 1.6 T, RK4 about 2.3 T for lambda_max = 147.9), while
// implicit Euler's bonds are stable at any h.
TEST(MethodsStability, RollerOdeAtFourTExplicitDivergeImplicitHolds) {
  for (Method m : {Method::Substep, Method::Verlet, Method::RK4, Method::Implicit}) {
    SCOPED_TRACE(method_name(m));
    auto w = shipped_world("roller_flat.toml", 0.01, m);
    const double limit = method_step_limit(predict_stability(*w), m, 0.01);
    bool stable = true;
    std::string message;
    try {
      for (int s = 0; s < 100; ++s) advance_span(*w, 4);
    } catch (const SimulationError& e) {
      stable = false;
      message = e.what();
    }
    if (m == Method::Implicit) {
      EXPECT_TRUE(stable) << message;
      EXPECT_EQ(w->step_count, 400);
      EXPECT_TRUE(w->state.p.leftCols(w->moving()).allFinite());
    } else {
      EXPECT_LT(limit, 0.04);
      EXPECT_FALSE(stable);
      EXPECT_NE(message.find("entity 'roller'"), std::string::npos) << message;
    }
  }
}

// At h = T every method is stable on the Roller's ODE (h below each limit).
TEST(MethodsStability, RollerOdeAtTIsStableForEveryMethod) {
  for (Method m : {Method::Substep, Method::Verlet, Method::RK4, Method::Implicit}) {
    SCOPED_TRACE(method_name(m));
    auto w = shipped_world("roller_flat.toml", 0.01, m);
    std::string message;
    EXPECT_TRUE(runs_stably(*w, 200, &message)) << message;
  }
}

}  // namespace
}  // namespace sixmat::testing
