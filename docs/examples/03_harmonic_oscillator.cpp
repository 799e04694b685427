// Example 3: your own law on your own problem, verified.
//
// The harmonic oscillator ẍ = −x + u, |u| ≤ 1, to rest at the origin in minimum time: Pontryagin's
// own example (Pontryagin et al. 1962, §I.6; Athans & Falb 1966, §7.2). Arcs with u = ±1 are
// circles about (±1, 0); the optimal feedback switches on a curve of unit semicircles, below the
// x1 axis about (1, 0), (3, 0), … and above it about (−1, 0), (−3, 0), …: u = −1 above the curve,
// +1 below. Here that law is written as a mintime::ControlLaw and handed to the general verifier,
// which finds the optimum numerically (collocation and switching-time refinement), runs the law
// sampled every millisecond from x0 and from 64 seeded states of a box around the optimum, and
// judges the gap; then five wrong versions of the law, each of which must fail (a soundness
// table, as in example 09).
//
// From x0 = (−1, √5) the optimum is u = −1 on the circle of radius √5 about (−1, 0) until it meets
// the last semicircle at (1, −1), an angle of π/2 + atan(1/2), then u = +1 for a quarter turn into
// the origin: T* = π + atan(1/2) = 3.605240 s, the switch at π/2 + atan(1/2) = 2.034444 s.

#include <cmath>
#include <cstdio>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/law_mutants.hpp"
#include "mintime/soundness.hpp"

struct HarmonicOscillator {
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), -x(0) + u(0)};
  }
};

// The switching curve x2 = γ(x1) for |u| ≤ U: the semicircle of radius U about the odd multiple
// of U nearest x1, below the axis for x1 > 0 and above it for x1 < 0.
double switching_curve(double x1, double U) {
  const double a = std::abs(x1) / U;
  const double centre = 2.0 * std::floor(a / 2.0) + 1.0;
  const double height = U * std::sqrt(std::max(0.0, 1.0 - (a - centre) * (a - centre)));
  return x1 > 0.0 ? -height : height;
}

// The semicircle law for |u| ≤ 1, its curve drawn for a bound `believed` times the true one
// (1: the time-optimal law).
class OscillatorLaw : public mintime::ControlLaw {
 public:
  explicit OscillatorLaw(double believed) : believed_(believed) {}
  int state_count() const override { return 2; }
  int control_count() const override { return 1; }
  void evaluate(double, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
    const double above = x(1) - switching_curve(x(0), believed_);
    // On the curve the law rides its arc: +1 on the lower semicircles (x1 > 0), −1 on the upper.
    u(0) = above > 0.0 ? -1.0 : above < 0.0 ? 1.0 : (x(0) > 0.0 ? 1.0 : -1.0);
  }

 private:
  double believed_;
};

mintime::LawUnderTest semicircle_law(const char* name, double believed) {
  return {name, [believed] { return std::make_unique<OscillatorLaw>(believed); }, {}};
}

int main() {
  using namespace mintime;
  ProblemBounds bounds;
  bounds.states = {Bound{}, Bound{}};
  bounds.controls = {Bound{-1.0, 1.0}};
  bounds.initial = {BoundaryCondition::fixed(-1.0), BoundaryCondition::fixed(std::sqrt(5.0))};
  bounds.final = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  const Problem problem = make_problem("harmonic-oscillator", HarmonicOscillator{}, bounds, {.final_time = 4.0});

  const LawUnderTest law = semicircle_law("semicircle-switching-curve", 1.0);
  // Five wrong versions, each of which must fail: the curve for a bound 5 % too large and too
  // small, the law flipped left of x1 = −1.5 (the optimum from x0 stays right of x1 = −1), at
  // half strength near the target, and a sign error.
  const Eigen::VectorXd lower = Eigen::VectorXd::Constant(1, -1.0), upper = Eigen::VectorXd::Constant(1, 1.0);
  const auto left = [](const Eigen::VectorXd& x) { return x(0) < -1.5; };
  const auto everywhere = [](const Eigen::VectorXd&) { return true; };
  const std::vector<LawUnderTest> wrong = {
      semicircle_law("curve, bound 5% high", 1.05),
      semicircle_law("curve, bound 5% low", 0.95),
      flipped_where(law, "flipped left of -1.5", left, lower, upper),
      slowed_near(law, "half strength near target", Eigen::Vector2d::Zero(), 0.2, 0.5),
      flipped_where(law, "sign error", everywhere, lower, upper),
  };
  // Default options: Ts = 1 ms, 64 coverage states from seed 1 over a box derived from the optimum.
  const std::vector<SoundnessRow> rows = soundness_rows(problem, law, wrong);
  const ProblemVerification& report = rows.front().report;
  std::printf("%s", format_table(report).c_str());
  std::printf("T* = %.9f s (known: pi + atan(1/2) = %.9f s)\n\n", report.optimum_time, M_PI + std::atan(0.5));
  std::printf("soundness, coverage: %s\n%s", report.coverage.c_str(), format_soundness(rows).c_str());
  return sound(rows) ? 0 : 1;
}
