// Primal-dual warm starts (warm_start.hpp) and the reuse of symbolic analyses: a warm start
// changes where Ipopt starts, never which optimum it reaches.

#include "mintime/warm_start.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"
#include "problem_factory.hpp"

namespace mintime {
namespace {

Transcription transcription(const std::string& problem, CollocationMethod method, int intervals) {
  return Transcription(testing::factory_problem(problem), MeshOptions{method, intervals, {}});
}

// Two solves of one NLP that both meet Ipopt's tol 1e-10 on the scaled KKT conditions reach the
// same tf to well within 1e-9 (the sweep measured 8e-11 between cold and warm starts).
constexpr double same_optimum = 1e-9;

class WarmStartTest : public ::testing::TestWithParam<std::string> {};

TEST_P(WarmStartTest, AFinerMeshFromACoarserSolutionReachesTheColdStartOptimumInFewerIterations) {
  const SolveResult coarse = solve_with_ipopt(transcription(GetParam(), CollocationMethod::Trapezoidal, 50));
  ASSERT_TRUE(coarse.converged()) << coarse.solver_status;
  const Transcription fine = transcription(GetParam(), CollocationMethod::Trapezoidal, 100);
  const SolveResult cold = solve_with_ipopt(fine);
  const SolveResult warm = solve_with_ipopt(fine, {}, warm_start_point(fine, coarse));
  ASSERT_TRUE(cold.converged()) << cold.solver_status;
  ASSERT_TRUE(warm.converged()) << warm.solver_status;
  EXPECT_NEAR(warm.final_time, cold.final_time, same_optimum);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_LT(warm.max_violation, 1e-8);
  ASSERT_EQ(warm.attempts.size(), 1u);  // one direct attempt from the point, no fallback
  EXPECT_EQ(warm.attempts[0].kind, AttemptKind::WarmStart);
}

TEST_P(WarmStartTest, HermiteSimpsonFromItsOwnCoarserSolutionReachesItsOwnOptimum) {
  const SolveResult coarse = solve_with_ipopt(transcription(GetParam(), CollocationMethod::HermiteSimpson, 25));
  ASSERT_TRUE(coarse.converged()) << coarse.solver_status;
  const Transcription hs = transcription(GetParam(), CollocationMethod::HermiteSimpson, 50);
  const SolveResult cold = solve_with_ipopt(hs);
  const SolveResult warm = solve_with_ipopt(hs, {}, warm_start_point(hs, coarse));
  ASSERT_TRUE(cold.converged()) << cold.solver_status;
  ASSERT_TRUE(warm.converged()) << warm.solver_status;
  EXPECT_NEAR(warm.final_time, cold.final_time, same_optimum);
  EXPECT_LT(warm.iterations, cold.iterations);
}

TEST(WarmStart, HermiteSimpsonFromATrapezoidalDoubleIntegratorReachesItsOwnOptimum) {
  // As the paper-case verifier uses it: its f jumps by 2 at the switch, which Simpson's rule
  // accepts from the trapezoidal interpolant (the torque-limited arm's does not; warm_start.hpp).
  const SolveResult trapezoidal =
      solve_with_ipopt(transcription("double-integrator", CollocationMethod::Trapezoidal, 100));
  ASSERT_TRUE(trapezoidal.converged()) << trapezoidal.solver_status;
  const Transcription hs = transcription("double-integrator", CollocationMethod::HermiteSimpson, 50);
  const SolveResult cold = solve_with_ipopt(hs);
  const SolveResult warm = solve_with_ipopt(hs, {}, warm_start_point(hs, trapezoidal));
  ASSERT_TRUE(cold.converged()) << cold.solver_status;
  ASSERT_TRUE(warm.converged()) << warm.solver_status;
  EXPECT_NEAR(warm.final_time, cold.final_time, same_optimum);
}

// The double integrator (linear, bang-bang, free tf) and the torque-limited arm (nonlinear,
// several switches of two controls).
INSTANTIATE_TEST_SUITE_P(Problems, WarmStartTest, ::testing::Values("double-integrator", "arm-torque"),
                         [](const auto& info) { return info.param == "arm-torque" ? "ArmTorque" : "DoubleIntegrator"; });

TEST(WarmStart, MappedOntoItsOwnMeshTheSolutionGivesBackIpoptsMultipliers) {
  // The costates are Ipopt's defect multipliers through the row scaling, at the intervals'
  // midpoints; mapped back onto the same midpoints they must be those multipliers again, and at
  // the optimum the bound multipliers of the active control bounds are what stationarity leaves.
  const Transcription t = transcription("double-integrator", CollocationMethod::Trapezoidal, 40);
  const SolveResult r = solve_with_ipopt(t);
  ASSERT_TRUE(r.converged()) << r.solver_status;
  const PrimalDualPoint p = warm_start_point(t, r);
  const PrimalDualPoint& ipopt = r.final_point;
  ASSERT_EQ(p.constraint_multipliers.size(), ipopt.constraint_multipliers.size());
  for (std::size_t i = 0; i < p.constraint_multipliers.size(); ++i)
    EXPECT_NEAR(p.constraint_multipliers[i], ipopt.constraint_multipliers[i],
                1e-12 * (1.0 + std::abs(ipopt.constraint_multipliers[i])))
        << "row " << i;
  int active = 0;
  for (int k = 0; k < t.point_count(); ++k) {
    const auto i = static_cast<std::size_t>(t.control_index(k, 0));
    const double u = r.final_point.variables[i];
    const bool at_bound = std::abs(std::abs(u) - 1.0) < 1e-9;
    if (!at_bound) continue;
    ++active;
    const double mine = u < 0 ? p.lower_bound_multipliers[i] : p.upper_bound_multipliers[i];
    const double theirs = u < 0 ? ipopt.lower_bound_multipliers[i] : ipopt.upper_bound_multipliers[i];
    // Ipopt's tol 1e-10 bounds the dual infeasibility its multipliers leave.
    EXPECT_NEAR(mine, theirs, 1e-8) << "point " << k;
  }
  EXPECT_GT(active, 30);  // bang-bang: all but the switch's points sit on a bound
}

TEST(WarmStart, PontryaginsCostatesOfTheBangBangArcsStartTheCoarsestMesh) {
  // From (π, 0) the optimum is u = −1 then +1, switching at √π (x2 = −√π there); Pontryagin's
  // costates are λ1 = 1/√π and λ2 = 1 − t/√π. With them the trajectory is a primal-dual start,
  // which must reach the optimum of a primal start from the same trajectory in fewer iterations.
  const double pi = std::acos(-1.0), ts = std::sqrt(pi), tf = 2.0 * ts;
  const int samples = 201;
  TrajectoryGuess g{tf, Eigen::VectorXd(samples), Eigen::MatrixXd(samples, 2), Eigen::MatrixXd(samples, 1)};
  Eigen::MatrixXd lambda(samples, 2);
  for (int k = 0; k < samples; ++k) {
    const double t = tf * k / (samples - 1);
    const double x1 = t <= ts ? pi - 0.5 * t * t : 0.5 * (tf - t) * (tf - t);
    const double x2 = t <= ts ? -t : -(tf - t);
    g.times(k) = t;
    g.states.row(k) << x1, x2;
    g.controls(k, 0) = t < ts ? -1.0 : 1.0;
    lambda.row(k) << 1.0 / ts, 1.0 - t / ts;
  }
  const Transcription t = transcription("double-integrator", CollocationMethod::Trapezoidal, 50);
  const SolveResult primal = solve_with_ipopt(t, {}, t.guess_from(g));
  const SolveResult dual = solve_with_ipopt(t, {}, warm_start_point(t, g, g.times, lambda));
  ASSERT_TRUE(primal.converged()) << primal.solver_status;
  ASSERT_TRUE(dual.converged()) << dual.solver_status;
  EXPECT_NEAR(dual.final_time, primal.final_time, same_optimum);
  EXPECT_LT(dual.iterations, primal.iterations);
  EXPECT_THROW(warm_start_point(t, g, g.times, lambda.leftCols(1)), InvalidInput);
}

TEST(WarmStart, TheSameMeshFromItsOwnOptimumConvergesAtOnce) {
  const Transcription t = transcription("double-integrator", CollocationMethod::HermiteSimpson, 30);
  const SolveResult cold = solve_with_ipopt(t);
  ASSERT_TRUE(cold.converged()) << cold.solver_status;
  const SolveResult again = solve_with_ipopt(t, {}, cold.final_point);
  ASSERT_TRUE(again.converged()) << again.solver_status;
  EXPECT_NEAR(again.final_time, cold.final_time, same_optimum);
  EXPECT_LE(again.iterations, 3);
}

TEST(WarmStart, APointOfAnotherSizeIsRefused) {
  const Transcription small = transcription("double-integrator", CollocationMethod::Trapezoidal, 20);
  const Transcription large = transcription("double-integrator", CollocationMethod::Trapezoidal, 40);
  const SolveResult r = solve_with_ipopt(small);
  ASSERT_TRUE(r.converged());
  EXPECT_THROW(solve_with_ipopt(large, {}, r.final_point), std::invalid_argument);
  EXPECT_NO_THROW(warm_start_point(large, r));  // mapping it onto the other mesh is the way
}

TEST(AnalysisReuse, ASecondSolveOfTheSamePatternCopiesTheAnalysisAndFactorizesAlike) {
  // The analysis depends on the pattern alone, so the copy must change nothing: the same
  // iterations and the same tf to the last bit.
  const Transcription t = transcription("arm-acceleration", CollocationMethod::Trapezoidal, 37);
  const SolveResult first = solve_with_ipopt(t);
  const SolveResult second = solve_with_ipopt(t);
  ASSERT_TRUE(first.converged()) << first.solver_status;
  ASSERT_TRUE(second.converged()) << second.solver_status;
  EXPECT_GT(first.analyses, 0);
  EXPECT_EQ(second.reused_analyses, second.analyses);
  EXPECT_GT(second.reused_analyses, 0);
  EXPECT_EQ(second.iterations, first.iterations);
  EXPECT_EQ(second.final_time, first.final_time);
  // Every iteration solves with a factorization of its KKT matrix (the first one's included),
  // more when the inertia needs correcting; the copy changes none of them.
  EXPECT_GE(first.factorizations, first.iterations);
  EXPECT_EQ(second.factorizations, first.factorizations);
}

TEST(AnalysisReuse, MumpsSolvesReportNoAnalyses) {
  IpoptOptions o;
  o.linear.solver = LinearSolver::Mumps;
  const SolveResult r = solve_with_ipopt(transcription("double-integrator", CollocationMethod::Trapezoidal, 20), o);
  ASSERT_TRUE(r.converged());
  EXPECT_EQ(r.analyses, 0);
  EXPECT_EQ(r.factorizations, 0);  // counted by the multifrontal solver only
}

}  // namespace
}  // namespace mintime
