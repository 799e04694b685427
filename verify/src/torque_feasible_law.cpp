#include "mintime/torque_feasible_law.hpp"

#include <cmath>

#include "mintime/closed_loop.hpp"
#include "mintime/error.hpp"
#include "mintime/feedback_linearized_law.hpp"

namespace mintime {

TorqueFeasibleLaw torque_feasible_law(const ArmCase& c, const Eigen::Vector2d& limit,
                                      const std::function<LawUnderTest(const ControlBounds&)>& joint_law,
                                      double sample_period, double margin) {
  require_positive("torque_limit[0]", limit(0));
  require_positive("torque_limit[1]", limit(1));
  require_positive("sample_period", sample_period);
  const Problem problem = arm_torque_problem(c, limit);
  Eigen::VectorXd x0(4);
  x0 << c.start, 0.0, 0.0;
  const auto make = [&](double u) {
    FeedbackLinearizedLawOptions o;
    o.model = c.arm;
    o.coriolis = c.coriolis;
    o.target = c.target;
    o.bounds = {-u, u};
    return feedback_linearized_law("feedback-linearized", joint_law(o.bounds), o);
  };
  // Peak torques of one closed-loop run with |v| ≤ u, up to arrival; +∞ when it does not arrive.
  const auto peak = [&](double u, LawUnderTest& law) {
    law = make(u);
    ClosedLoopOptions loop;
    loop.sample_period = sample_period;
    loop.horizon = 4.0 * std::sqrt((c.start - c.target).cwiseAbs().maxCoeff() / u) + 1.0;
    loop.arrival_band = Eigen::VectorXd::Constant(4, 1e-3);
    const std::unique_ptr<ControlLaw> instance = instantiate(law, 4, 2);
    const ClosedLoopRun run = run_closed_loop(problem, *instance, x0, loop);
    return run.arrival ? Eigen::Vector2d(run.peak_control) : Eigen::Vector2d::Constant(INFINITY);
  };
  const auto fits = [&](const Eigen::Vector2d& p) { return p(0) <= margin * limit(0) && p(1) <= margin * limit(1); };
  TorqueFeasibleLaw best;
  double low = 1.0, high = 1.0;
  LawUnderTest law;
  Eigen::Vector2d p = peak(1.0, law);
  if (fits(p)) {  // grow until it no longer fits
    best = {1.0, p, law};
    for (high = 2.0; high < 1e6; high *= 2.0) {
      p = peak(high, law);
      if (!fits(p)) break;
      best = {high, p, law};
      low = high;
    }
  } else {  // shrink until it fits
    for (low = 0.5; low >= 1e-3; low *= 0.5) {
      p = peak(low, law);
      if (fits(p)) break;
      high = low;
    }
    if (low < 1e-3)
      throw InvalidInput("torque_limit", "(" + format_value(limit(0)) + ", " + format_value(limit(1)) + ") N*m",
                         "is below what the feedback-linearized law needs for any |v| >= 1e-3 rad/s^2");
    best = {low, p, law};
  }
  while (high - low > 1e-6 * high) {
    const double mid = 0.5 * (low + high);
    p = peak(mid, law);
    if (fits(p)) {
      best = {mid, p, law};
      low = mid;
    } else {
      high = mid;
    }
  }
  return best;
}

}  // namespace mintime
