// Static parameters p in f(x, u, p) and time-dependent f(t, x, u): problems whose optimum is known
// in closed form and which both collocation schemes integrate exactly (so the tolerances are the
// NLP's), the validation of the new fields, and the refusal of the parts that assume f(x, u).

#include <gtest/gtest.h>

#include <cmath>

#include "invalid_field.hpp"
#include "mintime/arc_integrator.hpp"
#include "mintime/autodiff_point_functions.hpp"
#include "mintime/collocation_trajectory.hpp"
#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/switching_time_refinement.hpp"
#include "mintime/transcription.hpp"
#include "problem_factory.hpp"

namespace mintime {
namespace {

// ẋ = p u, |u| ≤ 1, from 0 to 1, minimizing J = tf + c p (a faster actuator p has a price c p).
// For a given p the optimum is u = 1 and tf = 1/p, so J(p) = 1/p + c p, least at p* = 1/√c: with
// c = 1/4, p* = 2, tf* = 1/2, J* = 1. f = p is constant along the optimum, which both schemes
// integrate exactly: the optimum is the continuous one to the NLP's tolerance (1e-8) at any N.
struct ActuatorPriceModel {
  static constexpr int state_count = 1;
  static constexpr int control_count = 1;
  static constexpr int parameter_count = 1;
  template <class S>
  Eigen::Matrix<S, 1, 1> dynamics(const Eigen::Matrix<S, 1, 1>&, const Eigen::Matrix<S, 1, 1>& u,
                                  const Eigen::Matrix<S, 1, 1>& p) const {
    return Eigen::Matrix<S, 1, 1>(p(0) * u(0));
  }
  template <class S>
  S mayer_cost(const Eigen::Matrix<S, 1, 1>&, const Eigen::Matrix<S, 1, 1>&, const S&,
               const Eigen::Matrix<S, 1, 1>& p) const {
    return 0.25 * p(0);
  }
};

Problem actuator_price_problem() {
  ProblemBounds b;
  b.states = {Bound{}};
  b.controls = {Bound{-1.0, 1.0}};
  b.parameters = {Bound{0.1, 10.0}};
  b.initial = {BoundaryCondition::fixed(0.0)};
  b.final = {BoundaryCondition::fixed(1.0)};
  return make_problem("actuator-price", ActuatorPriceModel{}, b);
}

// ẋ = (1 + t) u, |u| ≤ 1, from 0 to 1 in minimum time: u = 1, x(tf) = tf + tf²/2 = 1, so
// tf* = √3 − 1. f = 1 + t is linear in t, which both schemes integrate exactly.
struct GrowingGainModel {
  static constexpr int state_count = 1;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 1, 1> dynamics(const S& t, const Eigen::Matrix<S, 1, 1>&, const Eigen::Matrix<S, 1, 1>& u) const {
    return Eigen::Matrix<S, 1, 1>((1.0 + t) * u(0));
  }
};

Problem growing_gain_problem() {
  ProblemBounds b;
  b.states = {Bound{}};
  b.controls = {Bound{-1.0, 1.0}};
  b.initial = {BoundaryCondition::fixed(0.0)};
  b.final = {BoundaryCondition::fixed(1.0)};
  return make_problem("growing-gain", GrowingGainModel{}, b);
}

class ParametersAndTime : public ::testing::TestWithParam<CollocationMethod> {};

TEST_P(ParametersAndTime, AFreeParameterReachesItsClosedFormOptimum) {
  const Transcription t(actuator_price_problem(), MeshOptions{GetParam(), 20, {}});
  EXPECT_EQ(t.problem().parameter_count(), 1);
  const SolveResult r = solve_with_ipopt(t);
  ASSERT_TRUE(r.converged()) << r.solver_status;
  ASSERT_EQ(r.parameters.size(), 1);
  // A residual δ ≤ 1e-8 in the stationarity J'(p) = 0 moves p by δ/J''(p*) = δ/(2/p*³) = 4δ, and
  // tf = 1/p by 4δ/p*² = δ; J only to second order.
  EXPECT_NEAR(r.parameters(0), 2.0, 1e-7);
  EXPECT_NEAR(r.final_time, 0.5, 1e-7);
  EXPECT_NEAR(r.objective, 1.0, 1e-8);
  EXPECT_FALSE(r.linear_solver_fallback);
}

TEST_P(ParametersAndTime, TimeDependentDynamicsReachTheirClosedFormOptimum) {
  const Transcription t(growing_gain_problem(), MeshOptions{GetParam(), 20, {}});
  EXPECT_TRUE(t.problem().time_dependent());
  const SolveResult r = solve_with_ipopt(t);
  ASSERT_TRUE(r.converged()) << r.solver_status;
  EXPECT_NEAR(r.final_time, std::sqrt(3.0) - 1.0, 1e-8);
  // x(t) = t + t²/2 at every point, the interpolant between them included (exact for both schemes).
  const CollocationTrajectory x(t.problem(), r);
  for (const double s : {0.0, 0.13, 0.5, 0.77, 1.0}) {
    const double time = s * r.final_time;
    EXPECT_NEAR(x.state(time)(0), time + 0.5 * time * time, 1e-7) << "t = " << time;
  }
}

TEST_P(ParametersAndTime, AGuessCarriesTheParameters) {
  const Transcription t(actuator_price_problem(), MeshOptions{GetParam(), 10, {}});
  // The default guess: the middle of the parameter's bounds, or the problem's own guess.
  EXPECT_DOUBLE_EQ(t.default_guess(1.0)[static_cast<std::size_t>(t.parameter_index(0))], 5.05);
  Problem guessed = actuator_price_problem();
  guessed.initial_guess.parameters = {1.5};
  const Transcription u(guessed, MeshOptions{GetParam(), 10, {}});
  EXPECT_DOUBLE_EQ(u.default_guess(1.0)[static_cast<std::size_t>(u.parameter_index(0))], 1.5);
  TrajectoryGuess g{1.0, Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 1.0),
                    Eigen::VectorXd::Constant(1, 3.0)};
  EXPECT_DOUBLE_EQ(t.guess_from(g)[static_cast<std::size_t>(t.parameter_index(0))], 3.0);
  g.parameters = Eigen::VectorXd::Constant(1, 50.0);  // clipped into the bounds, as states are
  EXPECT_DOUBLE_EQ(t.guess_from(g)[static_cast<std::size_t>(t.parameter_index(0))], 10.0);
  const SolveResult r = solve_with_ipopt(t, IpoptOptions{}, g);
  ASSERT_TRUE(r.converged()) << r.solver_status;
  EXPECT_NEAR(r.parameters(0), 2.0, 1e-7);
  const auto field_of = [&](const TrajectoryGuess& bad) {
    return testing::invalid_field([&] { (void)t.guess_from(bad); });
  };
  g.parameters = Eigen::VectorXd::Constant(2, 1.0);
  EXPECT_EQ(field_of(g), "guess.parameters.size()");
  g.parameters = Eigen::VectorXd::Constant(1, NAN);
  EXPECT_EQ(field_of(g), "guess.parameters");
}

INSTANTIATE_TEST_SUITE_P(Methods, ParametersAndTime,
                         ::testing::Values(CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson),
                         [](const auto& info) {
                           return info.param == CollocationMethod::Trapezoidal ? "Trapezoidal" : "HermiteSimpson";
                         });

TEST(ParametersAndTime, TheLayoutPutsTheParametersBeforeTf) {
  const Transcription t(actuator_price_problem(), MeshOptions{CollocationMethod::Trapezoidal, 4, {}});
  EXPECT_EQ(t.parameter_index(0), 5 * 2);  // after the 5 points' (x, u)
  EXPECT_EQ(t.final_time_index(), 5 * 2 + 1);
  EXPECT_EQ(t.variable_count(), 5 * 2 + 2);
  EXPECT_EQ(t.endpoint_variable(2), t.parameter_index(0));  // e = (x0, xf, p, tf)
  EXPECT_EQ(t.endpoint_variable(3), t.final_time_index());
  const std::vector<double> z = t.default_guess(2.0);
  // The point functions see (x_p, u_p, p) and, for a time-dependent model, t_p = s_p tf last.
  EXPECT_EQ(t.point_input(z.data(), 4).size(), 3u);
  const Transcription timed(growing_gain_problem(), MeshOptions{CollocationMethod::HermiteSimpson, 4, {}});
  const std::vector<double> y = timed.point_input(timed.default_guess(2.0).data(), 3);
  ASSERT_EQ(y.size(), 3u);
  EXPECT_DOUBLE_EQ(y[2], 2.0 * timed.point_fraction(3));
}

TEST(ParametersAndTime, ValidationNamesTheField) {
  const auto field_of = [](const Problem& p) { return testing::invalid_field([&] { validate(p); }); };
  const Problem p = actuator_price_problem();
  EXPECT_EQ(field_of(p), "");
  Problem q = p;
  q.bounds.parameters.clear();
  EXPECT_EQ(field_of(q), "parameters.size()");
  q = p;
  q.bounds.parameters[0] = Bound{2.0, 1.0};
  EXPECT_EQ(field_of(q), "parameters[0]");
  q = p;
  q.bounds.parameters[0].lower = NAN;
  EXPECT_EQ(field_of(q), "parameters[0].lower");
  q = p;
  q.initial_guess.parameters = {20.0};  // outside [0.1, 10]
  EXPECT_EQ(field_of(q), "initial_guess.parameters[0]");
  q = p;
  q.initial_guess.parameters = {1.0, 2.0};
  EXPECT_EQ(field_of(q), "initial_guess.parameters.size()");
  q = p;
  q.initial_guess.parameters = {INFINITY};
  EXPECT_EQ(field_of(q), "initial_guess.parameters[0]");
  q = testing::factory_problem("double-integrator");
  q.bounds.parameters = {Bound{}};  // the model has none
  EXPECT_EQ(field_of(q), "parameters.size()");
}

TEST(ParametersAndTime, WhatAssumesFOfXAndUAloneRefusesThem) {
  // The verifier, the refinement and the certificate describe autonomous minimum time only.
  EXPECT_EQ(not_minimum_time(actuator_price_problem()), "the objective has a Mayer cost");
  Problem free_price = actuator_price_problem();
  free_price.endpoints = nullptr;  // no Mayer cost: minimum time, with a parameter
  EXPECT_EQ(not_minimum_time(free_price), "1 static parameter(s)");
  EXPECT_EQ(not_minimum_time(growing_gain_problem()), "the dynamics, path or running cost depend on t");
  const Problem timed = growing_gain_problem();
  EXPECT_EQ(testing::invalid_field([&] { const ArcIntegrator arcs(*timed.functions); }), "functions")
      << "an arc integrator of f(x, u) must refuse f(t, x, u)";
  const Transcription t(timed, MeshOptions{CollocationMethod::Trapezoidal, 20, {}});
  const SolveResult r = solve_with_ipopt(t);
  ASSERT_TRUE(r.converged());
  const RefinementResult refined = refine_switching_times(t.problem(), r);
  EXPECT_EQ(refined.status, RefinementStatus::NotApplicable);
  EXPECT_NE(refined.reason.find("depend on t"), std::string::npos) << refined.reason;
}

}  // namespace
}  // namespace mintime
