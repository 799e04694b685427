#pragma once
// A law in closed loop on any Problem's dynamics: u held over each sample period (zero-order
// hold), classical RK4 substeps between samples, arrival when every fixed final condition is
// met to within a band. What the general verifier measures a law's arrival time with.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "mintime/arm_simulation.hpp"
#include "mintime/bang_bang_trajectory.hpp"
#include "mintime/control_law.hpp"
#include "mintime/problem.hpp"
#include "mintime/solve_result.hpp"

namespace mintime {

/// How the loop is closed and when it counts as arrived.
struct ClosedLoopOptions {
  double sample_period = 1e-3;  ///< Ts, s: the law is evaluated at k·Ts and held
  int substeps = 4;             ///< RK4 steps per sample period
  double horizon = 0.0;         ///< s, the run gives up after it; run_closed_loop needs it > 0 (the verifier: 3 T* + 1)
  /// Per state component: arrived when |xᵢ − targetᵢ| ≤ bandᵢ for every fixed final condition (a
  /// ranged one: within its range widened by bandᵢ). run_closed_loop needs n values; empty, the
  /// general verifier derives it (derived_arrival_band).
  Eigen::VectorXd arrival_band;
  /// Keep every sample's state and held control (ClosedLoopRun::trajectory).
  bool record = false;
};

/// The fields of ClosedLoopOptions' period and substeps (named as the options that set them, since
/// a run, not a validation, finds them too fine), for require_integration_budget (arm_simulation.hpp).
extern const IntegrationFields closed_loop_fields;

/// Throws InvalidInput naming the first bad field (prefix + name) for a problem with n states.
void validate(const ClosedLoopOptions& options, int n, const std::string& prefix = "");

/// A recorded run: one row per sample instant k·Ts, through the one it arrived at or ended at,
/// with the state there and the control held from it (NaN in the last row, where none is).
struct ClosedLoopTrajectory {
  Eigen::VectorXd times;
  Eigen::MatrixXd states;
  Eigen::MatrixXd controls;
};

/// What one run did.
struct ClosedLoopRun {
  std::optional<double> arrival;  ///< the first sample instant inside the band
  /// Per control: the sample instants where it crossed the middle of its bounds' range (a
  /// bang-bang control's switches).
  std::vector<std::vector<double>> switch_times;
  double bound_violation = 0.0;  ///< the largest distance of the law's output outside the box
  Eigen::VectorXd peak_control;  ///< per control, max |uⱼ| before arrival
  std::string failure;           ///< the LawFailure, or the non-finite state, that ended the run
  long samples = 0;              ///< law evaluations
  ClosedLoopTrajectory trajectory;  ///< with ClosedLoopOptions::record; else empty
};

/// ρ: the largest ratio of a control's two bounds, max(−lower, upper) / min(−lower, upper), over
/// the controls whose bounds straddle zero; 1 when none does (and for symmetric bounds).
double control_bound_ratio(const Problem& problem);

/// (1 + ρ)·Ts·max|ẋᵢ| over the points of `optimum` and, when it has arcs, over every integrator
/// step of `refined` (floored at 1e-9), ρ = control_bound_ratio: a sampled law switches up to a
/// period late at up to the optimum's rates, and the bound it brakes with carries that lateness
/// to the target up to ρ times over (2·Ts·max|ẋᵢ| for symmetric bounds), so a narrower band makes
/// an optimal sampled law miss it and arrive on a second approach (docs/verification.md, "The
/// arrival band"). The refined arcs matter: a bang-bang optimum's peak rate is at a switch, which
/// collocation points straddle.
Eigen::VectorXd derived_arrival_band(const Problem& problem, const SolveResult& optimum,
                                     const BangBangTrajectory& refined, double sample_period);

/// Whether x meets `bounds`' final conditions to within `band`.
bool in_arrival_band(const ProblemBounds& bounds, const Eigen::VectorXd& x, const Eigen::VectorXd& band);

/// Whether x meets `bounds`' final conditions exactly: a start there has nothing to verify.
bool is_target(const ProblemBounds& bounds, const Eigen::VectorXd& x);

/// `law` (reset here) from x0 on problem's f; the law's output is clamped into the control box
/// and how far it was outside is reported (a law that leaves the box fails a check, not the run).
/// Throws InvalidInput for bad options, a horizon that is not positive or a band of the wrong size.
ClosedLoopRun run_closed_loop(const Problem& problem, ControlLaw& law, const Eigen::VectorXd& x0,
                              const ClosedLoopOptions& options);

/// The first sample instant k·Ts at which `trajectory` (integrated exactly, arc by arc) is inside
/// the band: the optimum's arrival as the closed loop would see it.
std::optional<double> band_entry_time(const Problem& problem, const BangBangTrajectory& trajectory,
                                      const Eigen::VectorXd& band, double sample_period);

/// The same for a collocation solution, its states interpolated linearly between points.
std::optional<double> band_entry_time(const Problem& problem, const SolveResult& solution, const Eigen::VectorXd& band,
                                      double sample_period);

}  // namespace mintime
