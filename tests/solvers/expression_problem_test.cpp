// Expression graphs (expression_graph.hpp, expression_problem.hpp) against independent
// derivatives: every operation's value, gradient and Hessian equal to Eigen's AutoDiff nested in
// itself at random points; a few operations against their closed forms; the arm's model recorded
// into a graph equal to its compiled AutoDiffPointFunctions; and a recorded problem solving to the
// compiled one's optimum in the same iterations.

#include "mintime/expression_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "expression_tracer.hpp"
#include "mintime/arm_problems.hpp"
#include "mintime/autodiff_point_functions.hpp"
#include "mintime/error.hpp"
#include "mintime/harmonic_oscillator_problem.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/random.hpp"
#include "mintime/transcription.hpp"
#include "scalar_functions.hpp"

namespace mintime {
namespace {

using testing::Traced;

// Index of (r, c), r ≥ c, in a lower triangle packed row by row.
int packed(int r, int c) { return r * (r + 1) / 2 + c; }

TEST(ExpressionGraph, MatchesNestedAutoDiffForEveryOperation) {
  using testing::N;
  const std::vector<Traced> z = testing::begin_recording(N);
  const auto recorded = testing::functions<Traced>(z[0], z[1], z[2]);
  std::vector<Traced> outputs;
  for (const auto& [name, y] : recorded) outputs.push_back(y);
  const auto graph = expression_derivatives(testing::end_recording(outputs), "graph");
  const int count = graph->output_count();
  RandomEngine rng(20261222);  // seeded: the same 200 points every run
  for (int trial = 0; trial < 200; ++trial) {
    const double x[N] = {uniform(rng, 0.2, 0.8), uniform(rng, 0.5, 2.0), uniform(rng, 0.5, 2.0)};
    testing::Nested e[N];
    for (int i = 0; i < N; ++i) e[i] = testing::nested_variable(x[i], i);
    const auto theirs = testing::functions<testing::Nested>(e[0], e[1], e[2]);
    std::vector<double> y(static_cast<std::size_t>(count)), jacobian(static_cast<std::size_t>(count * N));
    graph->jacobian(x, y.data(), jacobian.data());
    for (int f = 0; f < count; ++f) {
      const testing::Nested& reference = theirs[static_cast<std::size_t>(f)].second;
      const std::string& name = theirs[static_cast<std::size_t>(f)].first;
      // The same operations in the same order, but for the table's formulas: to rounding.
      const double scale = 1.0 + std::abs(reference.value().value());
      EXPECT_NEAR(y[static_cast<std::size_t>(f)], reference.value().value(), 1e-13 * scale) << name;
      std::vector<double> w(static_cast<std::size_t>(count), 0.0), h(N * (N + 1) / 2), j(jacobian.size());
      w[static_cast<std::size_t>(f)] = 1.0;  // this output's own Hessian
      graph->weighted_hessian(x, w.data(), h.data(), j.data());
      for (int r = 0; r < N; ++r) {
        EXPECT_NEAR(jacobian[static_cast<std::size_t>(f * N + r)], reference.value().derivatives()(r), 1e-12 * scale)
            << name << " d/dz" << r;
        for (int c = 0; c <= r; ++c)
          EXPECT_NEAR(h[static_cast<std::size_t>(packed(r, c))], reference.derivatives()(r).derivatives()(c),
                      1e-11 * scale)
              << name << " d2/dz" << r << "dz" << c;
      }
    }
  }
}

TEST(ExpressionGraph, KnownDerivativesOfAtanAbsMinAndMax) {
  // g(x, y) = atan(x)·|y| + max(x, y) − min(x, 2y) at (0.5, −2), where max is x and min is 2y:
  // g = 2 atan(0.5) + 4.5; g_x = 2/(1 + x²) + 1 = 2.6, g_y = −atan(0.5) − 2;
  // g_xx = 2·(−2x/(1 + x²)²) = −1.28, g_xy = −1/(1 + x²) = −0.8, g_yy = 0.
  const std::vector<Traced> z = testing::begin_recording(2);
  const Traced g = atan(z[0]) * abs(z[1]) + max(z[0], z[1]) - min(z[0], z[1] * 2.0);
  const auto graph = expression_derivatives(testing::end_recording({g}), "g");
  const double x[2] = {0.5, -2.0}, w[1] = {1.0};
  double y = 0.0, jacobian[2], h[3];
  graph->jacobian(x, &y, jacobian);
  EXPECT_NEAR(y, 2.0 * std::atan(0.5) + 4.5, 1e-15);
  EXPECT_NEAR(jacobian[0], 2.6, 1e-15);
  EXPECT_NEAR(jacobian[1], -std::atan(0.5) - 2.0, 1e-15);
  graph->weighted_hessian(x, w, h, jacobian);
  EXPECT_NEAR(h[packed(0, 0)], -1.28, 1e-15);
  EXPECT_NEAR(h[packed(1, 0)], -0.8, 1e-15);
  EXPECT_EQ(h[packed(1, 1)], 0.0);
}

// The field of the InvalidInput that expression_derivatives throws for `graph`.
std::string refused_field(const ExpressionGraph& graph) {
  try {
    (void)expression_derivatives(graph, "g");
  } catch (const InvalidInput& e) {
    return e.field();
  }
  return "accepted";
}

TEST(ExpressionGraph, RefusesAMalformedGraphNamingTheNode) {
  using Op = ExpressionOperation;
  const ExpressionNode x{Op::input, 0, -1, 0.0};
  EXPECT_EQ(refused_field({0, {}, {}}), "g.input_count");
  EXPECT_EQ(refused_field({max_expression_inputs + 1, {x}, {0}}), "g.input_count");
  EXPECT_EQ(refused_field({1, {{Op::input, 1, -1, 0.0}}, {0}}), "g.nodes[0].first");
  EXPECT_EQ(refused_field({1, {x, {Op::add, 0, 1, 0.0}}, {1}}), "g.nodes[1].second");  // not an earlier node
  EXPECT_EQ(refused_field({1, {x, {Op::sin, -1, -1, 0.0}}, {1}}), "g.nodes[1].first");
  EXPECT_EQ(refused_field({1, {{Op::constant, -1, -1, std::nan("")}}, {0}}), "g.nodes[0].value");
  EXPECT_EQ(refused_field({1, {x, {Op::power, 0, -1, INFINITY}}, {1}}), "g.nodes[1].value");
  EXPECT_EQ(refused_field({1, {x, {static_cast<Op>(99), 0, -1, 0.0}}, {1}}), "g.nodes[1].operation");
  EXPECT_EQ(refused_field({1, {x}, {1}}), "g.outputs[0]");
  EXPECT_EQ(refused_field({1, {x, {Op::sin, 0, -1, 0.0}}, {1, 0}}), "accepted");
}

// The arm's model run on traced inputs z = (x, τ): its point functions as a graph.
ExpressionFunctions recorded_arm(const ArmModel& model) {
  const std::vector<Traced> z = testing::begin_recording(6);
  Eigen::Matrix<Traced, 4, 1> x;
  Eigen::Matrix<Traced, 2, 1> tau;
  x << z[0], z[1], z[2], z[3];
  tau << z[4], z[5];
  const Eigen::Matrix<Traced, 4, 1> f = model.dynamics<Traced>(x, tau);
  ExpressionFunctions functions;
  functions.state_count = 4;
  functions.control_count = 2;
  functions.point = testing::end_recording({f(0), f(1), f(2), f(3)});
  return functions;
}

TEST(ExpressionProblem, TheRecordedArmEqualsItsCompiledModelAtRandomPoints) {
  // The same model's operations in the same order through the same AD scalars: values and first
  // derivatives to rounding (1e-14 relative), weighted Hessians as the TapedDual test's, 1e-13.
  const ArmModel model{ArmCase{}.arm, ArmCase{}.coriolis};
  const Problem compiled = make_problem("arm-torque", model, {});
  const auto recorded = expression_point_functions(recorded_arm(model));
  ASSERT_EQ(recorded->input_count(), 6);
  RandomEngine rng(20261222);
  for (int trial = 0; trial < 100; ++trial) {
    double z[6], wf[4];
    for (double& v : z) v = uniform(rng, -3.0, 3.0);
    for (double& v : wf) v = uniform(rng, -2.0, 2.0);
    double f[2][4], jf[2][24], cost[2], gcost[2][6], h[2][21];
    for (int k = 0; k < 2; ++k) {
      const PointFunctions& p = k == 0 ? *compiled.functions : *recorded;
      p.first_derivatives(z, f[k], jf[k], nullptr, nullptr, &cost[k], gcost[k]);
      p.weighted_hessian(z, wf, nullptr, 0.0, h[k], jf[k], gcost[k]);
    }
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(f[1][i], f[0][i], 1e-14 * (1.0 + std::abs(f[0][i]))) << "f" << i;
    double scale = 1.0;
    for (const double v : h[0]) scale = std::max(scale, std::abs(v));
    for (int k = 0; k < 24; ++k) EXPECT_NEAR(jf[1][k], jf[0][k], 1e-13 * (1.0 + std::abs(jf[0][k]))) << "jf " << k;
    for (int k = 0; k < 21; ++k) EXPECT_NEAR(h[1][k], h[0][k], 1e-13 * scale) << "hessian " << k;
  }
}

// The oscillator ẋ = (x2, −x1 + u) recorded, with the compiled problem's bounds and guess.
Problem recorded_oscillator(const Problem& compiled) {
  const std::vector<Traced> z = testing::begin_recording(3);
  ExpressionFunctions functions;
  functions.state_count = 2;
  functions.control_count = 1;
  functions.point = testing::end_recording({z[1], -z[0] + z[2]});
  return expression_problem("oscillator", functions, compiled.bounds, compiled.initial_guess);
}

TEST(ExpressionProblem, ARecordedOscillatorSolvesAsTheCompiledOneDoes) {
  // The same NLP through the same derivatives: the same iterations and tf to rounding; its
  // affine dynamics are recognized (Problem::linear_dynamics), as the compiled problem declares.
  const Problem compiled = harmonic_oscillator_problem(Eigen::Vector2d(1.0, 0.0));
  const Problem recorded = recorded_oscillator(compiled);
  EXPECT_TRUE(recorded.linear_dynamics);
  const MeshOptions mesh{CollocationMethod::HermiteSimpson, 100, {}};
  const SolveResult a = solve_with_ipopt(Transcription(compiled, mesh));
  const SolveResult b = solve_with_ipopt(Transcription(recorded, mesh));
  ASSERT_TRUE(a.converged());
  ASSERT_TRUE(b.converged());
  EXPECT_EQ(b.iterations, a.iterations);
  EXPECT_NEAR(b.final_time, a.final_time, 1e-12);
}

TEST(ExpressionProblem, EndpointGraphsGiveTheMayerCostAndConstraints) {
  // e = (x0, xf, tf) for n = 1: ψ = x0 · xf, Φ = xf² + 3 tf at (2, −1, 0.5): ψ = −2, Φ = 2.5;
  // ∇ψ = (xf, x0, 0) = (−1, 2, 0), ∇Φ = (0, 2xf, 3) = (0, −2, 3); with weights (wψ, wΦ) = (2, 5)
  // the Hessian's only entries are ψ's x0·xf term 2 and Φ's xf² term 2·5 = 10.
  ExpressionFunctions functions;
  functions.state_count = 1;
  functions.control_count = 1;
  {
    const std::vector<Traced> z = testing::begin_recording(2);
    functions.point = testing::end_recording({z[1]});
  }
  const std::vector<Traced> e = testing::begin_recording(3);
  functions.endpoint = testing::end_recording({e[0] * e[1], e[1] * e[1] + 3.0 * e[2]});
  functions.endpoint_count = 1;
  functions.has_mayer_cost = true;
  const auto endpoints = expression_endpoint_functions(functions);
  ASSERT_TRUE(endpoints);
  const double x[3] = {2.0, -1.0, 0.5}, w[1] = {2.0};
  double psi = 0.0, phi = 0.0, jpsi[3], gphi[3], h[6];
  endpoints->first_derivatives(x, &psi, jpsi, &phi, gphi);
  EXPECT_EQ(psi, -2.0);
  EXPECT_EQ(phi, 2.5);
  EXPECT_EQ(std::vector<double>(jpsi, jpsi + 3), (std::vector<double>{-1.0, 2.0, 0.0}));
  EXPECT_EQ(std::vector<double>(gphi, gphi + 3), (std::vector<double>{0.0, -2.0, 3.0}));
  endpoints->weighted_hessian(x, w, 5.0, h);
  EXPECT_EQ(std::vector<double>(h, h + 6), (std::vector<double>{0.0, 2.0, 10.0, 0.0, 0.0, 0.0}));
}

TEST(ExpressionProblem, RefusesGraphsOfTheWrongSizesByName) {
  ExpressionFunctions functions;
  functions.state_count = 2;
  functions.control_count = 1;
  const std::vector<Traced> z = testing::begin_recording(3);
  functions.point = testing::end_recording({z[1]});  // one output for two states
  try {
    validate(functions);
    FAIL() << "accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "point.outputs.size()");
  }
  functions.point.input_count = 4;
  try {
    validate(functions);
    FAIL() << "accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "point.input_count");
  }
}

}  // namespace
}  // namespace mintime
