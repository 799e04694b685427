// Example 9: can the verification tell your right law from wrong ones? A soundness table.
//
// The double integrator ẍ = u with asymmetric bounds −2 ≤ u ≤ 1 (a stronger push one way, as a
// gravity-loaded axis has), to rest at the origin in minimum time. Its time-optimal feedback
// (Athans & Falb 1966, §7.2) switches on the curve x1 = −x2|x2|/(2a), a the bound that brakes: 2
// while x2 > 0 (braking with u = −2), 1 while x2 < 0: u = −2 above the curve, +1 below. The law
// is written here as a mintime::ControlLaw; the general verifier checks it, and five wrong
// versions of it made by law_mutant, each of which must fail by named checks
// (docs/verification.md, "Soundness"): the curve of bounds believed 5 % too large and 5 % too
// small, the law flipped where the state moves away from the target (which the optimum from x0
// never does), the law at half strength near the target, and a sign error.
//
// From x0 = (2, 0): u = −2 for t1, then +1 for 2·t1 (the speed 2·t1 braked at 1), covering
// t1² + 2·t1² = 2: t1 = √(2/3), T* = 3·t1 = √6 = 2.449489743 s.

#include <cmath>
#include <cstdio>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/law_mutants.hpp"
#include "mintime/soundness.hpp"

struct DoubleIntegrator {
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), u(0)};
  }
};

// The switching-curve law for lower ≤ u ≤ upper, the curve drawn for bounds `believed` times the
// true ones (1: the time-optimal law).
class AsymmetricCurveLaw : public mintime::ControlLaw {
 public:
  AsymmetricCurveLaw(double lower, double upper, double believed) : lower_(lower), upper_(upper), believed_(believed) {}
  int state_count() const override { return 2; }
  int control_count() const override { return 1; }
  void evaluate(double, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
    const double braking = believed_ * (x(1) > 0.0 ? -lower_ : upper_);
    const double sigma = x(0) + x(1) * std::abs(x(1)) / (2.0 * braking);
    // On the curve the law rides its braking arc.
    u(0) = sigma > 0.0 ? lower_ : sigma < 0.0 ? upper_ : (x(1) > 0.0 ? lower_ : upper_);
  }

 private:
  double lower_, upper_, believed_;
};

mintime::LawUnderTest curve_law(const char* name, double believed) {
  return {name, [believed] { return std::make_unique<AsymmetricCurveLaw>(-2.0, 1.0, believed); }, {}};
}

int main() {
  using namespace mintime;
  ProblemBounds bounds;
  bounds.states = {Bound{}, Bound{}};
  bounds.controls = {Bound{-2.0, 1.0}};
  bounds.initial = {BoundaryCondition::fixed(2.0), BoundaryCondition::fixed(0.0)};
  bounds.final = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  const Problem problem = make_problem("asymmetric-double-integrator", DoubleIntegrator{}, bounds, {.final_time = 2.0});

  // The law for any believed bounds is all law_mutant needs to make each kind of wrong law.
  const LawForBounds law_for_bounds = [](double believed) { return curve_law("time-optimal curve", believed); };
  const Eigen::VectorXd target = Eigen::Vector2d::Zero();
  const Eigen::VectorXd lower = Eigen::VectorXd::Constant(1, -2.0), upper = Eigen::VectorXd::Constant(1, 1.0);
  std::vector<LawUnderTest> wrong;
  for (const MutantKind kind : {MutantKind::BoundHigh, MutantKind::BoundLow, MutantKind::FlippedMovingAway,
                                MutantKind::SlowNearTarget, MutantKind::SignError})
    wrong.push_back(law_mutant(kind, law_for_bounds, target, lower, upper));
  // Default options: Ts = 1 ms, 64 coverage states from seed 1 over a box derived from the optimum.
  const std::vector<SoundnessRow> rows = soundness_rows(problem, law_for_bounds(1.0), wrong);
  const ProblemVerification& report = rows.front().report;
  std::printf("%s", format_table(report).c_str());
  std::printf("T* = %.9f s (known: sqrt(6) = %.9f s)\n\n", report.optimum_time, std::sqrt(6.0));
  std::printf("soundness, coverage: %s\n%s", report.coverage.c_str(), format_soundness(rows).c_str());
  return sound(rows) ? 0 : 1;
}
