#pragma once
// An independent method: NLopt on a switching-time parameterization. The control is bang-bang,
// alternating between its bounds over k + 1 arcs of free durations; shooting integrates the true
// dynamics arc by arc (RK4). Phase 1 (SLSQP on ½‖x(T) − x_f‖²) reaches the final state; when
// there are more arcs than states, phase 2 (SLSQP) minimizes the total duration subject to
// reaching it. With as many arcs as states the final conditions fix the durations locally, and the
// least-duration root over the starts is returned. It shares no code with the collocation
// transcriptions beyond the model itself.

#include <string>
#include <vector>

#include "mintime/problem.hpp"

namespace mintime {

/// Typed options of the switching-time solve.
struct SwitchingTimeOptions {
  int switches = 1;              ///< k: the control has k + 1 arcs
  double duration_guess = 1.0;   ///< starting duration of every arc, s
  int steps_per_arc = 64;        ///< RK4 steps on each arc (exact for polynomial states of degree ≤ 4)
  double tolerance = 1e-12;      ///< NLopt xtol_rel and ftol_rel
  double constraint_tolerance = 1e-10;  ///< on each final-state component
  int max_evaluations = 5000;
};

/// The best of the solves from 18 starts (either bound first; three scales; three patterns).
struct SwitchingTimeResult {
  bool converged = false;        ///< NLopt succeeded and the final state is met to constraint_tolerance
  std::string status;            ///< NLopt's result, e.g. "XTOL_REACHED", "ROOT_FOUND" (square case), or its exception
  double final_time = 0.0;
  double first_control = 0.0;
  std::vector<double> durations;
  std::vector<double> switch_times;
  double max_violation = 0.0;
  int evaluations = 0;
};

/// Solves `problem` (one control with finite bounds, every initial and final state fixed; else
/// InvalidInput naming the field) by shooting over switching times.
SwitchingTimeResult solve_switching_times(const Problem& problem, const SwitchingTimeOptions& options = {});

}  // namespace mintime
