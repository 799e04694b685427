// A solution as functions of time: the double integrator from (π, 0) with |u| ≤ 1 is u = −1 for
// t < √π and +1 after, x₁ = π − t²/2, x₂ = −t, then x₁ = (tf − t)²/2, x₂ = −(tf − t), tf = 2√π.
// The interpolants must pass through the points, meet the next node from the left (the defects
// are zero), and follow the closed form: Hermite–Simpson exactly away from the switch (with it on
// node N/2, its cubics reproduce the quadratic arcs; the switch node's own control is free, which
// moves the two intervals beside it), trapezoidal to second order.

#include "mintime/collocation_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/random.hpp"

namespace mintime {
namespace {

const double pi = std::acos(-1.0);

Eigen::Vector2d closed_form_state(double t) {
  const double tf = 2.0 * std::sqrt(pi), ts = std::sqrt(pi);
  if (t < ts) return {pi - 0.5 * t * t, -t};
  return {0.5 * (tf - t) * (tf - t), -(tf - t)};
}

class CollocationTrajectoryTest : public ::testing::TestWithParam<CollocationMethod> {};

TEST_P(CollocationTrajectoryTest, ReproducesTheClosedFormBetweenThePoints) {
  DoubleIntegratorProblemOptions o;
  o.start = {pi, 0.0};
  o.final_time_guess = 3.0;
  const Problem p = double_integrator_problem(o);
  const int intervals = 40;  // the switch at tf/2 falls on node 20
  const SolveResult r = solve_with_ipopt(Transcription(p, MeshOptions{GetParam(), intervals, {}}));
  ASSERT_TRUE(r.converged()) << r.solver_status;
  const CollocationTrajectory x(p, r);
  EXPECT_EQ(x.final_time(), r.final_time);
  // Through the points themselves: nodes exactly, Hermite–Simpson midpoints by its Hermite
  // defect (zero to the constraint tolerance 1e-8).
  for (Eigen::Index k = 0; k < r.times.size(); ++k) {
    const double tolerance = r.is_node[static_cast<std::size_t>(k)] ? 1e-12 : 1e-8;
    EXPECT_LE((x.state(r.times(k)) - r.states.row(k).transpose()).lpNorm<Eigen::Infinity>(), tolerance) << k;
    EXPECT_LE((x.control(r.times(k)) - r.controls.row(k).transpose()).lpNorm<Eigen::Infinity>(), 1e-12) << k;
  }
  // From the left, each interval ends at the next node: its defect is zero (to 1e-8) and the
  // 1e-12·tf step back moves x by |ẋ|·1e-12·tf at most.
  for (std::size_t k = 1; k < r.is_node.size(); ++k) {
    if (!r.is_node[k]) continue;
    const double t = r.times(static_cast<Eigen::Index>(k)) - 1e-12 * r.final_time;
    EXPECT_LE((x.state(t) - r.states.row(static_cast<Eigen::Index>(k)).transpose()).lpNorm<Eigen::Infinity>(), 1e-8)
        << k;
  }
  // Between the points, against the closed form (seed 17).
  RandomEngine engine(17);
  const double h = r.final_time / intervals, switch_time = 0.5 * r.final_time;
  for (int k = 0; k < 500; ++k) {
    const double t = uniform(engine, 0.0, r.final_time);
    const bool near_switch = std::abs(t - switch_time) < h;
    const double error = (x.state(t) - closed_form_state(t)).lpNorm<Eigen::Infinity>();
    if (near_switch) {
      // The jump of u by 2 is spread over an interval either side: ẋ₂ is off by up to 2 for h.
      EXPECT_LE(error, 2.0 * h) << "t = " << t;
    } else if (GetParam() == CollocationMethod::HermiteSimpson) {
      EXPECT_LE(error, 1e-7) << "t = " << t;  // tf is 2√π to about 1e-8; the states to a few times that
    } else {
      EXPECT_LE(error, h * h) << "t = " << t;  // second order: h² max|ẍ|, max|ẍ| = 1
    }
    if (!near_switch) {  // one interval away from the switch node, u is on its bound
      EXPECT_NEAR(x.control(t)(0), t < switch_time ? -1.0 : 1.0, 1e-7) << t;
    }
  }
}

TEST_P(CollocationTrajectoryTest, RefusesATimeOutsideTheSolution) {
  const Problem p = double_integrator_problem({});
  const SolveResult r = solve_with_ipopt(Transcription(p, MeshOptions{GetParam(), 10, {}}));
  ASSERT_TRUE(r.converged()) << r.solver_status;
  const CollocationTrajectory x(p, r);
  for (const double t : {-1e-9, r.final_time * (1 + 1e-12), std::nan("")}) {
    try {
      (void)x.state(t);
      ADD_FAILURE() << "accepted t = " << t;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(e.field(), "t");
    }
  }
  EXPECT_NO_THROW((void)x.state(0.0));
  EXPECT_NO_THROW((void)x.control(r.final_time));
  EXPECT_THROW(CollocationTrajectory(p, SolveResult{}), InvalidInput);  // no trajectory
}

INSTANTIATE_TEST_SUITE_P(Methods, CollocationTrajectoryTest,
                         ::testing::Values(CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson),
                         [](const auto& info) {
                           return info.param == CollocationMethod::Trapezoidal ? "Trapezoidal" : "HermiteSimpson";
                         });

}  // namespace
}  // namespace mintime
