// The switching-time refinement from seeded states of problems with asymmetric bounds and with
// circular arcs: wherever Hermite–Simpson converged, the refinement refines and certifies its
// optimum, and on the double integrator that optimum is the closed form's time to go.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mintime/double_integrator.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/harmonic_oscillator_problem.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/random.hpp"
#include "mintime/switching_time_refinement.hpp"
#include "mintime/transcription.hpp"

namespace mintime {
namespace {

constexpr int states_per_problem = 100;

// Hermite–Simpson N = 50 from the problem's tf guess; then the refinement where it converged.
// Returns the states it converged from; every one must be refined and certified.
template <class MakeProblem, class Check>
int refine_sample(MakeProblem make, Check check) {
  RandomEngine engine(1);  // seeded: the same states every run
  int converged = 0;
  for (int k = 0; k < states_per_problem; ++k) {
    const Eigen::Vector2d x0{uniform(engine, -4.0, 4.0), uniform(engine, -3.0, 3.0)};
    const Problem p = make(x0);
    const SolveResult hs = solve_with_ipopt(Transcription(p, MeshOptions{CollocationMethod::HermiteSimpson, 50, {}}));
    if (!hs.converged()) continue;
    ++converged;
    const RefinementResult r = refine_switching_times(p, hs);
    const std::string at = "x0 = (" + std::to_string(x0(0)) + ", " + std::to_string(x0(1)) + ")";
    EXPECT_EQ(r.status, RefinementStatus::Refined) << at << ": " << r.reason << " (" << r.solver_status << ")";
    EXPECT_TRUE(r.certified()) << at;
    if (r.status == RefinementStatus::Refined) check(x0, r);
  }
  return converged;
}

class AsymmetricDoubleIntegrator : public ::testing::TestWithParam<ControlBounds> {};

TEST_P(AsymmetricDoubleIntegrator, EveryConvergedStateIsRefinedToTheClosedForm) {
  const ControlBounds bounds = GetParam();
  const auto make = [&](const Eigen::Vector2d& x0) {
    DoubleIntegratorProblemOptions po;
    po.start = x0;
    po.bounds = bounds;
    po.final_time_guess = 3.0;
    return double_integrator_problem(po);
  };
  // What the refinement promises (the general verifier's optimum.refined): 1e-10 for x(tf) met to
  // 1e-13, which moves tf by |ν|·1e-13, plus the integrator's error as it moves tf.
  const auto closed_form = [&](const Eigen::Vector2d& x0, const RefinementResult& r) {
    EXPECT_NEAR(r.final_time, time_to_go(x0, bounds), 1e-10 + r.final_time_error) << x0.transpose();
  };
  // Every start converges on this problem: a test whose states all failed would say nothing.
  EXPECT_EQ(refine_sample(make, closed_form), states_per_problem);
}

std::string bounds_name(const ::testing::TestParamInfo<ControlBounds>& info) {
  const auto shown = [](double v) {
    std::string text = std::to_string(std::abs(v));
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
    for (char& c : text) c = c == '.' ? 'p' : c;
    return (v < 0.0 ? "minus" : "") + text;
  };
  return "from_" + shown(info.param.lower) + "_to_" + shown(info.param.upper);
}

INSTANTIATE_TEST_SUITE_P(Bounds, AsymmetricDoubleIntegrator,
                         ::testing::Values(ControlBounds{-2.0, 1.0}, ControlBounds{-1.0, 3.0},
                                           ControlBounds{-0.1, 1.0}),
                         bounds_name);

TEST(OscillatorRefinement, EveryConvergedStateIsRefinedAndCertified) {
  const auto make = [](const Eigen::Vector2d& x0) { return harmonic_oscillator_problem(x0); };
  EXPECT_EQ(refine_sample(make, [](const Eigen::Vector2d&, const RefinementResult&) {}), states_per_problem);
}

}  // namespace
}  // namespace mintime
