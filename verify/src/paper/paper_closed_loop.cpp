#include "paper_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "check_text.hpp"
#include "mintime/call_control.hpp"
#include "mintime/double_integrator.hpp"
#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/random.hpp"

namespace mintime::paper_case {

SampledRun sampled_double_integrator(ControlLaw& law, const Eigen::Vector2d& x0, const ControlBounds& b,
                                     double h, double horizon) {
  const double big = std::max(-b.lower, b.upper), small = std::min(-b.lower, b.upper);
  SampledRun run;
  Eigen::Vector2d x = x0;
  double speed = std::abs(x(1));
  int last = 0;
  const auto steps = static_cast<long>(horizon / h);
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * h;
    if (k % 1024 == 0) throw_if_interrupted();  // a caller's Ctrl-C (call_control.hpp)
    speed = std::max(speed, std::abs(x(1)));
    if (std::abs(x(0)) <= speed * h * (1.0 + big / small) + big * h * h && std::abs(x(1)) <= big * h) {
      run.arrival = t;
      break;
    }
    double raw = 0.0;
    try {
      raw = evaluate_scalar(law, t, x);
    } catch (const LawFailure& e) {
      run.failure = e.what();
      break;
    }
    const double u = std::clamp(raw, b.lower, b.upper);
    const int s = (u > 0.0) - (u < 0.0);
    if (s != 0) {
      if (last != 0 && s != last) run.switches.push_back(t);
      last = s;
    }
    x = propagate_constant_control(x, u, h);
  }
  return run;
}

// The law's control at x as a run of its own (reset, t = 0), clamped into the bounds; nullopt,
// and the first failure with its state kept in `failure`, where it fails.
std::optional<double> fresh_control(ControlLaw& law, const Eigen::Vector2d& x, const ControlBounds& b,
                                    std::string& failure) {
  law.reset();
  try {
    return std::clamp(evaluate_scalar(law, 0.0, x), b.lower, b.upper);
  } catch (const LawFailure& e) {
    if (failure.empty()) failure = e.what() + std::string(" at x = (") + format_value(x(0)) + ", " + format_value(x(1)) + ")";
    return std::nullopt;
  }
}

// Seeded initial states over the HJB box, each run closed loop on the double integrator: a law
// wrong only in a region the nominal trajectories never enter fails here.
void add_closed_form_coverage_check(const VerificationOptions& o, std::vector<Check>& checks) {
  if (o.coverage_samples == 0) return;
  const double h = o.closed_loop_step;
  const double tolerance = (2.0 + bound_ratio(o.bounds)) * h;
  RandomEngine engine(o.seed);
  double worst = 0.0;
  std::string detail;
  for (int k = 0; k < o.coverage_samples; ++k) {
    const Eigen::Vector2d x0{uniform(engine, -4.0, 4.0), uniform(engine, -3.0, 3.0)};
    const double T = time_to_go(x0, o.bounds);
    const std::unique_ptr<ControlLaw> law = instantiate(o.law, 2, 1);
    const SampledRun run = sampled_double_integrator(*law, x0, o.bounds, h, 3.0 * T + 1.0);
    const double gap = run.arrival ? std::abs(*run.arrival - T) : std::numeric_limits<double>::infinity();
    if (gap > worst || (k == 0 && detail.empty())) {
      worst = std::max(worst, gap);
      detail = printf_string("worst from (%.6g, %.6g): ", x0(0), x0(1)) +
               (run.arrival           ? printf_string("arrives at %.6f s, T = %.6f s", *run.arrival, T)
                : run.failure.empty() ? "never arrives within 3T + 1 s"
                                      : run.failure);
    }
  }
  checks.push_back(judged_check(Verifier::PaperCase, "coverage.closed_loop_double_integrator", worst <= tolerance, worst, tolerance,
                                std::to_string(o.coverage_samples) + " states from seed " + std::to_string(o.seed) +
                                    " uniform over [-4, 4] x [-3, 3]; " + detail));
}

}  // namespace mintime::paper_case
