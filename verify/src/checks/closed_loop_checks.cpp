#include <cmath>
#include <limits>

#include "mintime/printf_string.hpp"
#include "problem_checks.hpp"

namespace mintime::detail {

void add_closed_loop_checks(const ClosedLoopRun& run, const Problem& problem, double horizon,
                            std::vector<Check>& checks) {
  checks.push_back(judged_check(Verifier::General, "closed_loop.arrives", run.arrival.has_value(),
                                run.arrival ? *run.arrival : std::numeric_limits<double>::infinity(), horizon,
                                run.arrival ? printf_string("arrives at %.6f s after %.0f samples", *run.arrival,
                                                            static_cast<double>(run.samples))
                                : run.failure.empty() ? printf_string("not in the arrival band within %.3f s", horizon)
                                                      : run.failure));
  // Rounding only: a law computing a bound as a sum may land an ulp outside it.
  double scale = 1.0;
  for (const Bound& b : problem.bounds.controls)
    for (const double v : {b.lower, b.upper})
      if (std::isfinite(v)) scale = std::max(scale, std::abs(v));
  const double tolerance = 1e-12 * scale;
  checks.push_back(judged_check(Verifier::General, "closed_loop.control_bounds", run.bound_violation <= tolerance,
                                run.bound_violation, tolerance,
                                "largest distance of the law's output outside the control box"));
}

double derived_gap_tolerance(const Problem& problem, int switches, double Ts) {
  return (switches + 1 + control_bound_ratio(problem)) * Ts;
}

}  // namespace mintime::detail
