#include "mintime/torque_feasible_law.hpp"

#include <cmath>

#include "mintime/closed_loop.hpp"
#include "mintime/error.hpp"
#include "mintime/feedback_linearized_law.hpp"

namespace mintime {

namespace {

// The feedback-linearized joint law with |v| ≤ u, and the peak torques of its closed-loop run
// up to arrival (+∞ where it does not arrive).
class TorqueProbe {
 public:
  TorqueProbe(const ArmCase& c, const Eigen::Vector2d& limit,
              const std::function<LawUnderTest(const ControlBounds&)>& joint_law, double sample_period)
      : c_(c), joint_law_(joint_law), sample_period_(sample_period), problem_(arm_torque_problem(c, limit)), x0_(4) {
    x0_ << c.start, 0.0, 0.0;
  }

  LawUnderTest law(double u) const {
    FeedbackLinearizedLawOptions o;
    o.model = c_.arm;
    o.coriolis = c_.coriolis;
    o.target = c_.target;
    o.bounds = {-u, u};
    return feedback_linearized_law("feedback-linearized", joint_law_(o.bounds), o);
  }

  Eigen::Vector2d peak(double u, LawUnderTest& law) const {
    law = this->law(u);
    ClosedLoopOptions loop;
    loop.sample_period = sample_period_;
    loop.horizon = 4.0 * std::sqrt((c_.start - c_.target).cwiseAbs().maxCoeff() / u) + 1.0;
    loop.arrival_band = Eigen::VectorXd::Constant(4, 1e-3);
    const std::unique_ptr<ControlLaw> instance = instantiate(law, 4, 2);
    const ClosedLoopRun run = run_closed_loop(problem_, *instance, x0_, loop);
    return run.arrival ? Eigen::Vector2d(run.peak_control) : Eigen::Vector2d::Constant(INFINITY);
  }

 private:
  const ArmCase& c_;
  const std::function<LawUnderTest(const ControlBounds&)>& joint_law_;
  double sample_period_;
  Problem problem_;
  Eigen::VectorXd x0_;
};

}  // namespace

TorqueFeasibleLaw torque_feasible_law(const ArmCase& c, const Eigen::Vector2d& limit,
                                      const std::function<LawUnderTest(const ControlBounds&)>& joint_law,
                                      double sample_period, double margin) {
  require_positive("torque_limit[0]", limit(0));
  require_positive("torque_limit[1]", limit(1));
  require_positive("sample_period", sample_period);
  const TorqueProbe probe(c, limit, joint_law, sample_period);
  const auto fits = [&](const Eigen::Vector2d& p) { return p(0) <= margin * limit(0) && p(1) <= margin * limit(1); };
  // A bracket [low, high] of the largest fitting bound: grown from 1 by doubling while it fits,
  // or shrunk by halving until it does; then bisected to 1e-6 of it.
  TorqueFeasibleLaw best;
  double low = 1.0, high = 1.0;
  LawUnderTest law;
  Eigen::Vector2d p = probe.peak(1.0, law);
  if (fits(p)) {
    best = {1.0, p, law};
    for (high = 2.0; high < 1e6; high *= 2.0) {
      p = probe.peak(high, law);
      if (!fits(p)) break;
      best = {high, p, law};
      low = high;
    }
  } else {
    for (low = 0.5; low >= 1e-3; low *= 0.5) {
      p = probe.peak(low, law);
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
    p = probe.peak(mid, law);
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
