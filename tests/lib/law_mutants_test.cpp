// The harmonic oscillator's semicircle law on tiny known cases, and the law mutants
// (law_mutants.hpp) on a law whose control is known everywhere.

#include <gtest/gtest.h>

#include <cmath>

#include "mintime/control_law.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/law_mutants.hpp"

namespace mintime {
namespace {

TEST(SemicircleLaw, SwitchesOnTheSemicirclesOfRadiusTheBound) {
  const JointLaw law = make_semicircle_law(1.0);
  // On the lower semicircle about (1, 0): (1, −1) rides it with +1; above it (1, 0) brakes with −1.
  EXPECT_EQ(law(Eigen::Vector2d(1.0, -1.0)), 1.0);
  EXPECT_EQ(law(Eigen::Vector2d(1.0, 0.0)), -1.0);
  EXPECT_EQ(law(Eigen::Vector2d(1.0, -1.5)), 1.0);
  // The upper semicircle about (−3, 0) has height 1 at x1 = −3: below it +1, above −1.
  EXPECT_EQ(law(Eigen::Vector2d(-3.0, 0.5)), 1.0);
  EXPECT_EQ(law(Eigen::Vector2d(-3.0, 1.5)), -1.0);
  // For bound 2 the semicircles have radius 2 about ±2, ±6, …: (2, −2) is on the lower one.
  EXPECT_EQ(make_semicircle_law(2.0)(Eigen::Vector2d(2.0, -2.0)), 2.0);
  EXPECT_EQ(make_semicircle_law(2.0)(Eigen::Vector2d(2.0, -1.9)), -2.0);
}

// u = 1 whatever the state; the mutants below act in the box [−2, 1].
LawUnderTest constant_law() {
  return joint_law_under_test("constant", [](const Eigen::Vector2d&) { return 1.0; });
}

double control_at(const LawUnderTest& law, const Eigen::Vector2d& x) {
  const std::unique_ptr<ControlLaw> instance = instantiate(law, 2, 1);
  Eigen::VectorXd u(1);
  instance->evaluate(0.0, x, u);
  return u(0);
}

TEST(LawMutants, EachKindChangesTheControlWhereItSays) {
  const Eigen::VectorXd lower = Eigen::VectorXd::Constant(1, -2.0), upper = Eigen::VectorXd::Constant(1, 1.0);
  const Eigen::Vector2d target = Eigen::Vector2d::Zero();
  double believed = 0.0;
  const LawForBounds for_bounds = [&](double scale) {
    believed = scale;
    return constant_law();
  };
  // Reflected within the box: 1 ↦ −2 + 1 − 1 = −2, where (q − q*)·q̇ > 0.05 only.
  const LawUnderTest flipped = law_mutant(MutantKind::FlippedMovingAway, for_bounds, target, lower, upper);
  EXPECT_EQ(flipped.name, "constant, flipped-moving-away");
  EXPECT_EQ(control_at(flipped, Eigen::Vector2d(1.0, 0.1)), -2.0);
  EXPECT_EQ(control_at(flipped, Eigen::Vector2d(1.0, 0.04)), 1.0);
  EXPECT_EQ(control_at(flipped, Eigen::Vector2d(-1.0, 0.1)), 1.0);
  EXPECT_EQ(control_at(law_mutant(MutantKind::SignError, for_bounds, target, lower, upper), Eigen::Vector2d(-1.0, 0.1)),
            -2.0);
  // Half the control within 0.2 of the target (‖·‖∞), the whole of it beyond.
  const LawUnderTest slow = law_mutant(MutantKind::SlowNearTarget, for_bounds, target, lower, upper);
  EXPECT_EQ(control_at(slow, Eigen::Vector2d(0.1, -0.19)), 0.5);
  EXPECT_EQ(control_at(slow, Eigen::Vector2d(0.1, -0.21)), 1.0);
  // The bound kinds ask the maker for the law of bounds believed 5 % off.
  (void)law_mutant(MutantKind::BoundHigh, for_bounds, target, lower, upper);
  EXPECT_EQ(believed, 1.05);
  EXPECT_EQ(law_mutant(MutantKind::BoundLow, for_bounds, target, lower, upper).name, "constant, bound-low");
  EXPECT_EQ(believed, 0.95);
  EXPECT_EQ(law_mutant(MutantKind::None, for_bounds, target, lower, upper).name, "constant");
}

TEST(LawMutants, MovingAwayNeedsPositionsAndRates) {
  EXPECT_TRUE(moving_away(Eigen::Vector4d(1.0, 0.0, 0.1, 0.0), Eigen::Vector4d::Zero()));
  EXPECT_FALSE(moving_away(Eigen::Vector4d(1.0, 1.0, 0.1, -0.1), Eigen::Vector4d::Zero()));  // 0.1 − 0.1 = 0
  EXPECT_FALSE(moving_away(Eigen::Vector3d(1.0, 1.0, 1.0), Eigen::Vector3d::Zero()));       // n odd
}

}  // namespace
}  // namespace mintime
