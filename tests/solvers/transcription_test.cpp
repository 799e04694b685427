// Transcription derivatives and structure, for every factory problem and both methods: the
// Jacobian and Hessian against central differences, the sparsity against the interval structure,
// and Ipopt's own derivative checker.

#include "mintime/transcription.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "invalid_field.hpp"
#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/random.hpp"
#include "problem_factory.hpp"

namespace mintime {
namespace {

struct Case {
  std::string problem;
  CollocationMethod method;
};

// GoogleTest prints a parameter it cannot print as its bytes, padding included (which valgrind
// reports as uninitialised); by name instead.
void PrintTo(const Case& c, std::ostream* out) { *out << c.problem << "/" << to_string(c.method); }

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.problem + "_" + std::string(to_string(info.param.method));
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const std::string& p : testing::factory_problem_names())
    for (const CollocationMethod m : {CollocationMethod::Trapezoidal, CollocationMethod::HermiteSimpson})
      cases.push_back({p, m});
  return cases;
}

class TranscriptionChecks : public ::testing::TestWithParam<Case> {
 protected:
  // A small non-uniform mesh, so that τ_k enters every derivative.
  Transcription make() const {
    return Transcription(testing::factory_problem(GetParam().problem),
                         MeshOptions{GetParam().method, 4, {0.1, 0.3, 0.2, 0.4}});
  }
  // A random point away from the bounds' special values, tf in [0.5, 2].
  static std::vector<double> random_point(const Transcription& t, RandomEngine& engine) {
    std::vector<double> z(static_cast<std::size_t>(t.variable_count()));
    for (double& v : z) v = uniform(engine, -1.0, 1.0);
    z.back() = uniform(engine, 0.5, 2.0);
    return z;
  }
};

TEST_P(TranscriptionChecks, JacobianMatchesCentralDifferences) {
  // Central differences at h = 1e-6 are accurate to ~h² f''' + ε/h ≈ 1e-10 for these smooth
  // functions of O(1) values; 1e-7 leaves margin and still fails any wrong entry.
  const Transcription t = make();
  RandomEngine engine(31);
  const auto rows = static_cast<std::size_t>(t.constraint_count());
  std::vector<int> r(static_cast<std::size_t>(t.jacobian_nonzeros())), c(r.size());
  t.jacobian_structure(r.data(), c.data());
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<double> z = random_point(t, engine);
    std::vector<double> values(r.size());
    t.jacobian_values(z.data(), values.data());
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows), t.variable_count());
    for (std::size_t k = 0; k < r.size(); ++k) dense(r[k], c[k]) += values[k];
    const double h = 1e-6;
    std::vector<double> plus(rows), minus(rows);
    for (int j = 0; j < t.variable_count(); ++j) {
      const double saved = z[static_cast<std::size_t>(j)];
      z[static_cast<std::size_t>(j)] = saved + h;
      t.constraints(z.data(), plus.data());
      z[static_cast<std::size_t>(j)] = saved - h;
      t.constraints(z.data(), minus.data());
      z[static_cast<std::size_t>(j)] = saved;
      for (std::size_t i = 0; i < rows; ++i)
        ASSERT_NEAR(dense(static_cast<Eigen::Index>(i), j), (plus[i] - minus[i]) / (2 * h), 1e-7)
            << "row " << i << " column " << j;
    }
  }
}

TEST_P(TranscriptionChecks, HessianMatchesDifferencesOfTheLagrangianGradient) {
  // ∇²L by central differences of ∇L = σ∇J + Jᵀμ, both exact; same accuracy argument as above.
  const Transcription t = make();
  RandomEngine engine(32);
  const auto nv = static_cast<std::size_t>(t.variable_count());
  const auto rows = static_cast<std::size_t>(t.constraint_count());
  std::vector<int> jr(static_cast<std::size_t>(t.jacobian_nonzeros())), jc(jr.size());
  t.jacobian_structure(jr.data(), jc.data());
  std::vector<int> hr(static_cast<std::size_t>(t.hessian_nonzeros())), hc(hr.size());
  t.hessian_structure(hr.data(), hc.data());
  const double sigma = 0.7;
  std::vector<double> mu(rows);
  for (double& v : mu) v = uniform(engine, -1.0, 1.0);
  const auto lagrangian_gradient = [&](const std::vector<double>& z) {
    std::vector<double> g(nv), values(jr.size());
    t.objective_gradient(z.data(), g.data());
    for (double& v : g) v *= sigma;
    t.jacobian_values(z.data(), values.data());
    for (std::size_t k = 0; k < jr.size(); ++k) g[static_cast<std::size_t>(jc[k])] += mu[static_cast<std::size_t>(jr[k])] * values[k];
    return g;
  };
  std::vector<double> z = random_point(t, engine);
  std::vector<double> values(hr.size());
  t.hessian_values(z.data(), sigma, mu.data(), values.data());
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(nv), static_cast<Eigen::Index>(nv));
  for (std::size_t k = 0; k < hr.size(); ++k) {
    ASSERT_GE(hr[k], hc[k]) << "not in the lower triangle";
    dense(hr[k], hc[k]) += values[k];
    if (hr[k] != hc[k]) dense(hc[k], hr[k]) += values[k];
  }
  const double h = 1e-6;
  for (std::size_t j = 0; j < nv; ++j) {
    const double saved = z[j];
    z[j] = saved + h;
    const std::vector<double> plus = lagrangian_gradient(z);
    z[j] = saved - h;
    const std::vector<double> minus = lagrangian_gradient(z);
    z[j] = saved;
    for (std::size_t i = 0; i < nv; ++i)
      ASSERT_NEAR(dense(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)), (plus[i] - minus[i]) / (2 * h), 1e-7)
          << "entry " << i << ", " << j;
  }
}

TEST_P(TranscriptionChecks, EachDefectDependsOnlyOnItsIntervalTheParametersAndTheFinalTime) {
  const Transcription t = make();
  const int n = t.problem().state_count();
  const int nz = n + t.problem().control_count();
  const bool hs = t.method() == CollocationMethod::HermiteSimpson;
  const int defect_rows = t.intervals() * n * (hs ? 2 : 1);
  std::vector<int> r(static_cast<std::size_t>(t.jacobian_nonzeros())), c(r.size());
  t.jacobian_structure(r.data(), c.data());
  std::set<std::pair<int, int>> seen;
  for (std::size_t k = 0; k < r.size(); ++k) {
    ASSERT_TRUE(seen.insert({r[k], c[k]}).second) << "duplicate entry";
    if (c[k] >= t.parameter_index(0)) continue;  // the parameters and tf, shared by every row
    const int point = c[k] / nz;
    if (r[k] < defect_rows) {
      const int interval = hs ? r[k] / (2 * n) : r[k] / n;
      const int first = hs ? 2 * interval : interval, last = hs ? first + 2 : first + 1;
      ASSERT_GE(point, first);
      ASSERT_LE(point, last);
    } else if (r[k] < t.endpoint_row()) {
      ASSERT_EQ(point, (r[k] - defect_rows) / std::max(1, t.problem().path_count()));
    } else {  // an endpoint constraint: the first and last points' states only
      ASSERT_TRUE(point == 0 || point == t.point_count() - 1) << "point " << point;
      ASSERT_LT(c[k] % nz, n) << "a control in an endpoint constraint";
    }
  }
}

// Ipopt's second-order derivative checker at a random point of the bounds, without solving;
// returns its log.
std::string derivative_checker_log(const Transcription& t, IpoptOptions o, std::uint64_t seed) {
  RandomEngine engine(seed);
  const auto log = std::filesystem::temp_directory_path() /
                   ("mintime-derivative-check-" + std::to_string(::getpid()) + "-" + std::to_string(seed) + ".log");
  o.check_derivatives = true;
  o.max_iterations = 0;  // check at the starting point, do not solve
  o.output_file = log.string();
  o.file_print_level = 4;
  std::vector<double> z(static_cast<std::size_t>(t.variable_count()));
  for (double& v : z) v = uniform(engine, -1.0, 1.0);
  z.back() = uniform(engine, 0.5, 2.0);
  std::vector<double> lo(z.size()), hi(z.size());
  t.variable_bounds(lo.data(), hi.data());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = std::clamp(z[i], lo[i], hi[i]);
  (void)solve_with_ipopt(t, o, z);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(log);
  return text.str();
}

TEST_P(TranscriptionChecks, IpoptDerivativeCheckerFindsNoError) {
  IpoptOptions o;
  o.start.strategy = StartStrategy::Direct;  // the transcription's own NLP, not the feasibility phase
  const std::string log = derivative_checker_log(make(), o, 33);
  EXPECT_NE(log.find("Starting derivative checker for second derivatives"), std::string::npos);
  EXPECT_NE(log.find("No errors detected by derivative checker."), std::string::npos) << log;
}

TEST_P(TranscriptionChecks, IpoptDerivativeCheckerFindsNoErrorInTheFeasibilityPhase) {
  // The fixed-tf phase adds ½ρ‖z − z_start‖² as its objective; its derivatives are checked too.
  IpoptOptions o;
  o.start.strategy = StartStrategy::FeasibleFirst;
  o.start.final_time_growth_steps = 0;
  const std::string log = derivative_checker_log(make(), o, 34);
  EXPECT_NE(log.find("No errors detected by derivative checker."), std::string::npos) << log;
}

TEST_P(TranscriptionChecks, BothLinearSolversReachTheSameOptimum) {
  // MultifrontalLdlt (the default) and MUMPS factorize the same KKT matrices with different
  // orderings and pivots, so the iterates differ by rounding; from the same guess both must reach
  // the same optimum, to a few times the NLP tolerance (1e-10) in tf.
  const Transcription t(testing::factory_problem(GetParam().problem), MeshOptions{GetParam().method, 30, {}});
  IpoptOptions mumps;
  mumps.linear.solver = LinearSolver::Mumps;
  const SolveResult ours = solve_with_ipopt(t);
  const SolveResult theirs = solve_with_ipopt(t, mumps);
  ASSERT_TRUE(ours.converged()) << ours.solver_status;
  ASSERT_TRUE(theirs.converged()) << theirs.solver_status;
  EXPECT_FALSE(ours.linear_solver_fallback);  // the comparison is with the multifrontal solver
  EXPECT_NEAR(ours.final_time, theirs.final_time, 1e-8 * theirs.final_time)
      << ours.iterations << " against " << theirs.iterations << " iterations";
  EXPECT_NEAR(ours.objective, theirs.objective, 1e-8 * std::abs(theirs.objective));
  // A growth limit below the analysed size stops the first factorization: the solve is redone
  // with MUMPS, to MUMPS's optimum, and says so.
  IpoptOptions no_growth;
  no_growth.linear.max_factor_growth = 0.5;
  const SolveResult redone = solve_with_ipopt(t, no_growth);
  ASSERT_TRUE(redone.converged()) << redone.solver_status;
  EXPECT_TRUE(redone.linear_solver_fallback);
  EXPECT_DOUBLE_EQ(redone.final_time, theirs.final_time);
}

INSTANTIATE_TEST_SUITE_P(Factory, TranscriptionChecks, ::testing::ValuesIn(all_cases()), case_name);

TEST(Transcription, PointsAndSizes) {
  const Problem p = testing::factory_problem("double-integrator");
  const Transcription trap(p, MeshOptions{CollocationMethod::Trapezoidal, 10, {}});
  const Transcription hs(p, MeshOptions{CollocationMethod::HermiteSimpson, 10, {}});
  EXPECT_EQ(trap.point_count(), 11);
  EXPECT_EQ(hs.point_count(), 21);
  EXPECT_EQ(trap.variable_count(), 11 * 3 + 1);
  EXPECT_EQ(trap.constraint_count(), 10 * 2);
  EXPECT_EQ(hs.constraint_count(), 20 * 2);
  EXPECT_DOUBLE_EQ(hs.point_fraction(1), 0.05);
  EXPECT_FALSE(hs.is_node(1));
  EXPECT_EQ(hs.point_fraction(20), 1.0);
}

TEST(Transcription, DefaultGuessAtAFinalTimeDiffersFromTheBoundsGuessOnlyInTf) {
  // The double integrator has no guess of its own: interpolated states, mid-bound controls, tf.
  const Problem p = testing::factory_problem("double-integrator");
  const Transcription t(p, MeshOptions{CollocationMethod::HermiteSimpson, 10, {}});
  const std::vector<double> at_bounds = t.default_guess(), at_two = t.default_guess(2.0);
  EXPECT_EQ(at_bounds, t.default_guess(p.initial_guess.final_time));
  ASSERT_EQ(at_two.size(), at_bounds.size());
  EXPECT_EQ(at_two.back(), 2.0);
  EXPECT_TRUE(std::equal(at_two.begin(), at_two.end() - 1, at_bounds.begin()));
  // A problem with a guess of its own is asked for it at that final time.
  Problem own = p;
  double asked = 0.0;
  own.guess = [&](double tf) {
    asked = tf;
    return TrajectoryGuess{tf, Eigen::Vector2d(0.0, tf), Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(2, 1)};
  };
  EXPECT_EQ(Transcription(own, MeshOptions{CollocationMethod::Trapezoidal, 4, {}}).default_guess(3.0).back(), 3.0);
  EXPECT_EQ(asked, 3.0);
  EXPECT_THROW((void)t.default_guess(0.0), InvalidInput);
}

TEST(Transcription, BadMeshNamesTheField) {
  const Problem p = testing::factory_problem("double-integrator");
  const auto field_of = [&](MeshOptions mesh) { return testing::invalid_field([&] { Transcription t(p, mesh); }); };
  EXPECT_EQ(field_of({CollocationMethod::Trapezoidal, 0, {}}), "intervals");
  EXPECT_EQ(field_of({CollocationMethod::Trapezoidal, 2, {0.5}}), "fractions.size()");
  EXPECT_EQ(field_of({CollocationMethod::Trapezoidal, 2, {0.5, -0.5}}), "fractions[1]");
  EXPECT_EQ(field_of({CollocationMethod::Trapezoidal, 2, {0.5, 0.6}}), "fractions");
}

TEST(Problem, ValidationNamesTheField) {
  const auto field_of = [](const Problem& p) { return testing::invalid_field([&] { validate(p); }); };
  Problem p = testing::factory_problem("double-integrator");
  EXPECT_EQ(field_of(p), "");
  Problem q = p;
  q.bounds.controls[0] = Bound{1.0, -1.0};
  EXPECT_EQ(field_of(q), "controls[0]");
  q = p;
  q.bounds.states.pop_back();
  EXPECT_EQ(field_of(q), "states.size()");
  q = p;
  q.bounds.final_time_min = -1.0;
  EXPECT_EQ(field_of(q), "final_time_min");
  q = p;
  q.bounds.initial[1] = BoundaryCondition::fixed(NAN);
  EXPECT_EQ(field_of(q), "initial[1].lower");
  q = p;
  q.bounds.states[0] = Bound{-1.0, 1.0};  // the start π lies outside
  EXPECT_EQ(field_of(q), "initial[0]");
  q = p;
  q.initial_guess.final_time = 200.0;
  EXPECT_EQ(field_of(q), "initial_guess.final_time");
  q = p;
  q.bounds.final_time_max = 0.5;  // the guess 1 now lies above it
  EXPECT_EQ(field_of(q), "initial_guess.final_time");
  q = p;
  q.bounds.final_time_min = 2.0;
  q.bounds.final_time_max = 1.5;
  EXPECT_EQ(field_of(q), "final_time_max");
  q = p;
  q.bounds.final_time_min = q.bounds.final_time_max = q.initial_guess.final_time = 5.0;  // a fixed tf is valid
  EXPECT_EQ(field_of(q), "");
  q = p;
  q.bounds.final_time_weight = -1.0;
  EXPECT_EQ(field_of(q), "final_time_weight");
  q = p;
  q.bounds.final_time_weight = NAN;
  EXPECT_EQ(field_of(q), "final_time_weight");
  q = p;
  q.bounds.final_time_weight = 0.0;  // and no running or Mayer cost: nothing to minimize
  EXPECT_EQ(field_of(q), "final_time_weight");
  q = p;
  q.bounds.endpoint = {Bound{}};  // the model has no endpoint constraint
  EXPECT_EQ(field_of(q), "endpoint.size()");
  Problem e = testing::factory_problem("endpoint-test");
  EXPECT_EQ(field_of(e), "");
  q = e;
  q.bounds.endpoint[1] = Bound{2.0, 1.0};
  EXPECT_EQ(field_of(q), "endpoint[1]");
  q = e;
  q.bounds.endpoint[0].upper = NAN;
  EXPECT_EQ(field_of(q), "endpoint[0].upper");
  q = e;
  q.bounds.final_time_weight = 0.0;  // the running cost (weight 0.1) and Φ remain
  EXPECT_EQ(field_of(q), "");
}

TEST(Problem, NotMinimumTimeSaysWhy) {
  Problem p = testing::factory_problem("double-integrator");
  EXPECT_EQ(not_minimum_time(p), "");
  Problem q = p;
  q.bounds.final_time_min = q.bounds.final_time_max = q.initial_guess.final_time = 5.0;
  EXPECT_EQ(not_minimum_time(q), "the final time is fixed");
  q = p;
  q.bounds.final_time_weight = 2.0;
  EXPECT_EQ(not_minimum_time(q), "the objective weighs tf by 2, not 1");
  EXPECT_NE(not_minimum_time(testing::factory_problem("nonlinear-test")).find("running cost"), std::string::npos);
  EXPECT_NE(not_minimum_time(testing::factory_problem("endpoint-test")).find("running cost"), std::string::npos);
}

// The double integrator with a Mayer cost Φ = tf in place of the time term.
struct MayerTimeModel {
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), u(0)};
  }
  template <class S>
  S mayer_cost(const Eigen::Matrix<S, 2, 1>&, const Eigen::Matrix<S, 2, 1>&, const S& tf) const {
    return tf;
  }
};

TEST(Transcription, AMayerCostOfTfAloneIsTheMinimumTimeProblem) {
  // Φ = tf with w_t = 0 is the same NLP as w_t = 1 without Φ, with a Hessian pattern larger by
  // the endpoint block (zeros): both must reach the same optimum, 2√π from (π, 0), to a few
  // times the NLP tolerance (as BothLinearSolversReachTheSameOptimum).
  const Problem minimum_time = testing::factory_problem("double-integrator");
  ProblemBounds b = minimum_time.bounds;
  b.final_time_weight = 0.0;
  const Problem mayer = make_problem("mayer-time", MayerTimeModel{}, b);
  ASSERT_TRUE(mayer.has_mayer_cost());
  EXPECT_EQ(not_minimum_time(mayer), "the objective weighs tf by 0, not 1");
  const MeshOptions mesh{CollocationMethod::HermiteSimpson, 30, {}};
  const SolveResult a = solve_with_ipopt(Transcription(minimum_time, mesh));
  const SolveResult c = solve_with_ipopt(Transcription(mayer, mesh));
  ASSERT_TRUE(a.converged()) << a.solver_status;
  ASSERT_TRUE(c.converged()) << c.solver_status;
  EXPECT_NEAR(c.final_time, a.final_time, 1e-8 * a.final_time);
  EXPECT_NEAR(c.objective, c.final_time, 1e-12);                      // J = Φ = tf
  EXPECT_NEAR(a.final_time, 2.0 * std::sqrt(std::acos(-1.0)), 1e-4);  // Hermite–Simpson at N = 30, switch off the nodes
}

TEST(Transcription, DefaultGuessFollowsTheDynamicsOfAFreeFinalState) {
  // The clock's final value is free and unbounded: guessed as 0 throughout, ∂f/∂u = x₃ vanished
  // at every point (trapezoidal N = 100 then took 159 iterations and fell back to MUMPS). Rolled
  // out, it is t itself (classical Runge–Kutta is exact on ẋ₃ = 1), while the fixed components
  // keep their linear interpolation. From rest to x = 1 at rest: u = +1 then −1, x₂(tf) = 0 puts
  // the switch at tf/√2 and x₁(tf) = tf³(√2 − 1)/(3√2) = 1 gives tf = (6 + 3√2)^(1/3).
  const Transcription t(testing::clock_gain_problem(), MeshOptions{CollocationMethod::Trapezoidal, 100, {}});
  const std::vector<double> z = t.default_guess();
  for (int p = 0; p < t.point_count(); ++p) {
    const double s = t.point_fraction(p);
    EXPECT_NEAR(z[static_cast<std::size_t>(t.state_index(p, 2))], 1.5 * s, 1e-12) << p;
    EXPECT_DOUBLE_EQ(z[static_cast<std::size_t>(t.state_index(p, 0))], s) << p;
    EXPECT_DOUBLE_EQ(z[static_cast<std::size_t>(t.state_index(p, 1))], 0.0) << p;
  }
  const SolveResult r = solve_with_ipopt(t);
  ASSERT_TRUE(r.converged()) << r.solver_status;
  EXPECT_FALSE(r.linear_solver_fallback);
  const double tf = std::cbrt(6.0 + 3.0 * std::sqrt(2.0));
  EXPECT_GE(r.final_time, tf - 1e-9);                  // trapezoidal bang-bang overestimates
  EXPECT_LE(r.final_time, tf + tf / (100.0 * 100.0));  // by about T/N²
  EXPECT_LE(r.regularized_iterations, r.iterations);
}

TEST(Transcription, AFixedFinalTimeBelowTheMinimumIsInfeasible) {
  // From (π, 0) the minimum time is 2√π = 3.545: tf fixed at 3 cannot reach the target, and a
  // solve must say so rather than return a trajectory.
  Problem p = testing::factory_problem("double-integrator");
  p.bounds.final_time_min = p.bounds.final_time_max = p.initial_guess.final_time = 3.0;
  const SolveResult r = solve_with_ipopt(Transcription(p, MeshOptions{CollocationMethod::Trapezoidal, 30, {}}));
  EXPECT_FALSE(r.converged()) << r.solver_status;
  // Fixed above the minimum, it is feasible and tf stays where it is fixed.
  p.bounds.final_time_min = p.bounds.final_time_max = p.initial_guess.final_time = 4.0;
  const SolveResult s = solve_with_ipopt(Transcription(p, MeshOptions{CollocationMethod::Trapezoidal, 30, {}}));
  ASSERT_TRUE(s.converged()) << s.solver_status;
  EXPECT_EQ(s.final_time, 4.0);
}

}  // namespace
}  // namespace mintime
