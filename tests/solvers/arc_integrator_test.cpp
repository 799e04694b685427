// ArcIntegrator: Fehlberg 7(8) at uniform steps with the sensitivities of its discrete map,
// against solutions known in closed form.

#include "mintime/arc_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mintime/arm_problems.hpp"
#include "mintime/autodiff_point_functions.hpp"
#include "mintime/double_integrator_problem.hpp"

namespace mintime {
namespace {

/// ẋ1 = x2, ẋ2 = −x1 + u: the forced harmonic oscillator, x(t) = c + R(t)(x0 − c), c = (u, 0).
struct Oscillator {
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), -x(0) + u(0)};
  }
};

Eigen::Vector2d oscillator_exact(const Eigen::Vector2d& x0, double u, double t) {
  const Eigen::Vector2d e = x0 - Eigen::Vector2d(u, 0.0);
  return Eigen::Vector2d(u, 0.0) + Eigen::Vector2d(std::cos(t) * e(0) + std::sin(t) * e(1),
                                                   -std::sin(t) * e(0) + std::cos(t) * e(1));
}

Problem oscillator_problem() {
  ProblemBounds b;
  b.states = {Bound{}, Bound{}};
  b.controls = {Bound{-1.0, 1.0}};
  b.initial = {BoundaryCondition::fixed(1.0), BoundaryCondition::fixed(0.0)};
  b.final = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  return make_problem("oscillator", Oscillator{}, b);
}

TEST(ArcIntegrator, DoubleIntegratorArcIsExactWithItsDerivatives) {
  // u constant makes x quadratic in t, which an 8th-order method integrates exactly:
  // x1 = x1₀ + x2₀d + ud²/2, x2 = x2₀ + ud; ∂x/∂x₀ = [[1, d], [0, 1]], ∂x/∂d = f(x(d)) = (x2(d), u).
  const Problem p = double_integrator_problem({});
  const ArcIntegrator integrator(*p.functions);
  const Eigen::Vector2d x0(0.7, -1.3);
  const double u = -0.8, d = 2.4;
  const ArcEnd end = integrator.integrate(x0, Eigen::VectorXd::Constant(1, u), d, 3, true);
  EXPECT_NEAR(end.state(0), x0(0) + x0(1) * d + 0.5 * u * d * d, 1e-14);
  EXPECT_NEAR(end.state(1), x0(1) + u * d, 1e-14);
  EXPECT_NEAR(end.state_jacobian(0, 0), 1.0, 1e-14);
  EXPECT_NEAR(end.state_jacobian(0, 1), d, 1e-14);
  EXPECT_NEAR(end.state_jacobian(1, 0), 0.0, 1e-14);
  EXPECT_NEAR(end.state_jacobian(1, 1), 1.0, 1e-14);
  EXPECT_NEAR(end.duration_derivative(0), x0(1) + u * d, 1e-14);
  EXPECT_NEAR(end.duration_derivative(1), u, 1e-14);
}

TEST(ArcIntegrator, ErrorFallsAtEighthOrderOnTheOscillator) {
  // Global error C·h⁸: each halving of h divides it by 2⁸ = 256; 128 leaves room for the
  // higher-order terms at these coarse steps.
  const Problem p = oscillator_problem();
  const ArcIntegrator integrator(*p.functions);
  const Eigen::Vector2d x0(1.0, 0.5);
  const double d = 3.0;
  double previous = 0.0;
  for (const int steps : {2, 4, 8}) {
    const ArcEnd end = integrator.integrate(x0, Eigen::VectorXd::Constant(1, 0.3), d, steps, false);
    const double error = (end.state - oscillator_exact(x0, 0.3, d)).lpNorm<Eigen::Infinity>();
    if (steps > 2) {
      EXPECT_GT(previous / error, 128.0) << steps << " steps";
    }
    previous = error;
  }
  // Step doubling estimates the error of the coarser solution: within 1/255 of itself plus rounding.
  const ArcEnd coarse = integrator.integrate(x0, Eigen::VectorXd::Constant(1, 0.3), d, 4, false);
  const double actual = (coarse.state - oscillator_exact(x0, 0.3, d)).lpNorm<Eigen::Infinity>();
  EXPECT_NEAR(integrator.doubling_error(x0, Eigen::VectorXd::Constant(1, 0.3), d, 4), actual, 0.01 * actual);
}

TEST(ArcIntegrator, SensitivitiesAreTheDerivativesOfTheDiscreteMap) {
  // The arm's arc with 8 steps: ∂x_end/∂x₀ and ∂x_end/∂d against central differences of the same
  // 8-step map (truncation h², h = 1e-5 relative: agreement to about 1e-8).
  const Problem p = arm_torque_problem(ArmCase{}, Eigen::Vector2d(30.0, 30.0));
  const ArcIntegrator integrator(*p.functions);
  Eigen::VectorXd x0(4), u(2);
  x0 << -1.0, 1.5, 0.4, -0.2;
  u << 30.0, -30.0;
  const double d = 0.2;
  const ArcEnd end = integrator.integrate(x0, u, d, 8, true);
  for (int c = 0; c < 5; ++c) {
    Eigen::VectorXd up = x0, down = x0;
    double du = d, dd = d;
    const double h = 1e-5;
    if (c < 4) {
      up(c) += h;
      down(c) -= h;
    } else {
      du += h;
      dd -= h;
    }
    const Eigen::VectorXd column =
        (integrator.integrate(up, u, du, 8, false).state - integrator.integrate(down, u, dd, 8, false).state) / (2 * h);
    const Eigen::VectorXd exact = c < 4 ? Eigen::VectorXd(end.state_jacobian.col(c)) : end.duration_derivative;
    EXPECT_LT((column - exact).lpNorm<Eigen::Infinity>(), 1e-7 * (1.0 + exact.lpNorm<Eigen::Infinity>())) << "column " << c;
  }
  // The step Jacobians of path() multiply to the arc's Jacobian, and its last state is the end.
  const ArcPath path = integrator.path(x0, u, d, 8);
  Eigen::MatrixXd product = Eigen::MatrixXd::Identity(4, 4);
  for (const Eigen::MatrixXd& m : path.step_jacobians) product = m * product;
  EXPECT_LT((product - end.state_jacobian).lpNorm<Eigen::Infinity>(), 1e-12 * end.state_jacobian.lpNorm<Eigen::Infinity>());
  EXPECT_LT((path.states.bottomRows(1).transpose() - end.state).lpNorm<Eigen::Infinity>(), 1e-13);
  EXPECT_DOUBLE_EQ(path.times(path.times.size() - 1), d);
}

}  // namespace
}  // namespace mintime
