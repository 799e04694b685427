// certify_bang_bang on the double integrator, whose costates are known in closed form:
// λ1 = ν1, λ2(t) = ν2 + ν1(tf − t); from (π, 0) the optimum has ν = (1/√π, −1).

#include "mintime/pontryagin_certificate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mintime/double_integrator_problem.hpp"
#include "mintime/error.hpp"

namespace mintime {
namespace {

const double pi = std::acos(-1.0);

BangBangTrajectory arcs_from(const Eigen::Vector2d& x0, std::initializer_list<std::pair<double, double>> arcs) {
  BangBangTrajectory t;
  t.initial_state = x0;
  for (const auto& [u, d] : arcs) t.arcs.push_back({Eigen::VectorXd::Constant(1, u), d, 4});
  return t;
}

const CertificateCondition& condition(const PontryaginCertificate& c, const std::string& name) {
  for (const CertificateCondition& k : c.conditions)
    if (k.name == name) return k;
  throw std::runtime_error("no condition " + name);
}

TEST(PontryaginCertificate, DoubleIntegratorOptimumHasItsKnownCostates) {
  // u = −1 for √π, then +1: H = 1 + λ1x2 + λ2u ≡ 0, σ = λ2 = 1 − t/√π, zero at the switch with
  // slope −1/√π; normalized by tf/max|σ| = 2√π the switch_regular figure is exactly 2.
  DoubleIntegratorProblemOptions o;
  o.start = {pi, 0.0};
  const double r = std::sqrt(pi);
  const PontryaginCertificate c = certify_bang_bang(double_integrator_problem(o),
                                                    arcs_from({pi, 0.0}, {{-1.0, r}, {1.0, r}}), Eigen::Vector2d(1.0 / r, -1.0));
  EXPECT_TRUE(c.passed());
  EXPECT_TRUE(c.missing_switches.empty());
  for (Eigen::Index i = 0; i < c.times.size(); ++i) {
    EXPECT_NEAR(c.costates(i, 0), 1.0 / r, 1e-14);
    EXPECT_NEAR(c.costates(i, 1), 1.0 - c.times(i) / r, 1e-13);
    EXPECT_NEAR(c.switching_functions(i, 0), c.costates(i, 1), 1e-15);
  }
  EXPECT_LE(condition(c, "hamiltonian_zero").value, 1e-13);
  EXPECT_NEAR(condition(c, "switch_regular").value, 2.0, 1e-12);
  EXPECT_LE(condition(c, "switch_zero").value, 1e-14);
  EXPECT_EQ(c.times.size(), 2 * 65);  // 64 samples per arc by default, both ends of each
}

TEST(PontryaginCertificate, WrongMultipliersFailTheMinimumCondition) {
  // ν of the opposite sign makes σ select the other bound on both arcs.
  DoubleIntegratorProblemOptions o;
  o.start = {pi, 0.0};
  const double r = std::sqrt(pi);
  const PontryaginCertificate c = certify_bang_bang(double_integrator_problem(o),
                                                    arcs_from({pi, 0.0}, {{-1.0, r}, {1.0, r}}), Eigen::Vector2d(-1.0 / r, 1.0));
  EXPECT_FALSE(c.passed());
  EXPECT_FALSE(condition(c, "minimum_condition").passed);
  EXPECT_FALSE(condition(c, "switch_regular").passed);  // σ crosses the wrong way
  EXPECT_FALSE(condition(c, "hamiltonian_zero").passed);
}

TEST(PontryaginCertificate, ASignChangeInsideAnArcIsAMissingSwitch) {
  // One arc u = −1 of 2 s from (0, 0) with ν = (−1, 1): σ = λ2 = 1 − (2 − t) = t − 1 is negative
  // before t = 1, where u = −1 (the lower bound) wants σ ≥ 0: a switch is missing at t = 1.
  const PontryaginCertificate c = certify_bang_bang(double_integrator_problem({}),
                                                    arcs_from({0.0, 0.0}, {{-1.0, 2.0}}), Eigen::Vector2d(-1.0, 1.0));
  EXPECT_FALSE(condition(c, "minimum_condition").passed);
  ASSERT_EQ(c.missing_switches.size(), 1u);
  EXPECT_EQ(c.missing_switches[0].control, 0);
  EXPECT_NEAR(c.missing_switches[0].time, 1.0, 1e-12);  // σ is linear, so interpolation is exact
}

TEST(PontryaginCertificate, RefusesMisshapenInput) {
  const Problem p = double_integrator_problem({});
  EXPECT_THROW(certify_bang_bang(p, arcs_from({0.0, 0.0}, {}), Eigen::Vector2d(1.0, 1.0)), InvalidInput);
  EXPECT_THROW(certify_bang_bang(p, arcs_from({0.0, 0.0}, {{1.0, -1.0}}), Eigen::Vector2d(1.0, 1.0)), InvalidInput);
  EXPECT_THROW(certify_bang_bang(p, arcs_from({0.0, 0.0}, {{1.0, 1.0}}), Eigen::VectorXd::Ones(3)), InvalidInput);
}

}  // namespace
}  // namespace mintime
