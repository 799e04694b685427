// The model consistency check accepts the Euler–Lagrange C and flags the printed one.

#include "mintime/energy_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mintime {
namespace {

TEST(EnergyCheck, PassesForEulerLagrangeCoriolis) {
  const EnergyCheckResult r = check_energy_identity(ArmParameters{}, CoriolisModel::EulerLagrange);
  EXPECT_TRUE(r.passed);
  EXPECT_LT(r.max_relative_residual, 1e-12);
  EXPECT_EQ(r.samples, 1000);
}

TEST(EnergyCheck, FlagsThePrintedCoriolis) {
  // θ̇ᵀ(C_printed − C_EL) = −h θ̇1²(θ̇1 + θ̇2): of the order of the terms themselves.
  const EnergyCheckResult r = check_energy_identity(ArmParameters{}, CoriolisModel::PaperPrinted);
  EXPECT_FALSE(r.passed);
  EXPECT_GT(r.max_relative_residual, 0.5);
  EXPECT_GT(std::abs(energy_identity_residual(ArmParameters{}, CoriolisModel::PaperPrinted,
                                              r.worst_theta, r.worst_theta_dot)),
            0.0);
}

TEST(EnergyCheck, ResidualAtAKnownState) {
  // θ2 = π/2 (h = 1), θ̇ = (1, 0): θ̇ᵀC_printed = −h·θ̇1² = −1, ½θ̇ᵀṀθ̇ = 0, so the residual is −1;
  // the Euler–Lagrange C gives θ̇ᵀC = 0 there.
  const Eigen::Vector2d q(0.0, std::numbers::pi / 2), qd(1.0, 0.0);
  EXPECT_NEAR(energy_identity_residual(ArmParameters{}, CoriolisModel::PaperPrinted, q, qd), -1.0, 1e-15);
  EXPECT_NEAR(energy_identity_residual(ArmParameters{}, CoriolisModel::EulerLagrange, q, qd), 0.0, 1e-15);
}

TEST(EnergyCheck, IsDeterministicForASeed) {
  const EnergyCheckResult a = check_energy_identity(ArmParameters{}, CoriolisModel::PaperPrinted, 500, 7);
  const EnergyCheckResult b = check_energy_identity(ArmParameters{}, CoriolisModel::PaperPrinted, 500, 7);
  EXPECT_EQ(a.max_relative_residual, b.max_relative_residual);
  EXPECT_EQ(a.worst_theta, b.worst_theta);
  EXPECT_EQ(a.seed, 7u);
}

}  // namespace
}  // namespace mintime
