#pragma once
// A primal-dual starting point for Ipopt, carried from a solution on one mesh to another: with
// its multipliers a finer mesh starts next to its optimum instead of at Ipopt's barrier start.

#include <Eigen/Core>
#include <vector>

#include "mintime/problem.hpp"
#include "mintime/transcription.hpp"

namespace mintime {

struct SolveResult;

/// Ipopt's iterate (x, z_L, z_U, λ) of one Transcription: its variables, the multipliers of
/// their lower and upper bounds (0 where there is no bound), and the constraint multipliers,
/// in the transcription's order and Ipopt's sign convention (Lagrangian f + λᵀg − z_Lᵀx + z_Uᵀx).
struct PrimalDualPoint {
  std::vector<double> variables;
  std::vector<double> lower_bound_multipliers;
  std::vector<double> upper_bound_multipliers;
  std::vector<double> constraint_multipliers;
};

/// How a primal-dual start is handed to Ipopt (warm_start_* and mu_init, with the monotone
/// barrier update). The start is next to an optimum, so the barrier starts at Ipopt's floor
/// (mu_min, 1e-11), and small pushes keep it where it is: Ipopt's defaults (1e-3) move bang-bang
/// controls off their bounds by more than a finer mesh's whole correction. Monotone from 1e-11
/// took the fewest iterations of the choices measured in docs/verification.md, "Sweep throughput".
struct WarmStartOptions {
  double barrier = 1e-11;            ///< mu_init: the complementarity the start is built for
  double bound_push = 1e-9;          ///< warm_start_bound_push and warm_start_slack_bound_push
  double bound_fraction = 1e-9;      ///< warm_start_bound_frac and warm_start_slack_bound_frac
  double multiplier_bound_push = 1e-9;  ///< warm_start_mult_bound_push
};

/// The solution `from` (any mesh, either method) as a start on `target`: states and controls
/// sampled at the target's points (Transcription::guess_from); defect multipliers from the
/// costates interpolated at each interval's midpoint (Hermite rows and path rows 0); bound
/// multipliers from stationarity of the Lagrangian at that point where a bound is active, and
/// barrier/slack where it is not. Throws InvalidInput when `from` has no trajectory.
/// Made for a finer mesh of the same method: the sampled controls are the source's interpolant,
/// which another method's quadrature may not accept near a switch (a trapezoidal torque-limited
/// arm started Hermite–Simpson with a defect of 25 and failed; on the double integrator, whose f
/// jumps by 2 at a switch, it converged in 2 iterations). A caller falls back on a primal start.
PrimalDualPoint warm_start_point(const Transcription& target, const SolveResult& from,
                                 const WarmStartOptions& options = {});

/// The same from a trajectory and costates λ(t) known apart from a solve (one row per time of
/// `costate_times`, increasing), e.g. from Pontryagin's conditions on an independent method's arcs.
PrimalDualPoint warm_start_point(const Transcription& target, const TrajectoryGuess& trajectory,
                                 const Eigen::VectorXd& costate_times, const Eigen::MatrixXd& costates,
                                 const WarmStartOptions& options = {});

}  // namespace mintime
