#pragma once
// Pontryagin's conditions checked on a bang-bang trajectory of a minimum-time problem
// (Pontryagin et al., "The Mathematical Theory of Optimal Processes", 1962, Thm. 1; for free tf
// with H = λ₀ + λᵀf, λ₀ = 1 in the normal case). The costates are integrated backward from the
// terminal multipliers, λ̇ = −(∂f/∂x)ᵀλ, λ(tf) = ν; with σⱼ = λᵀ ∂f/∂uⱼ the switching functions:
//   - H = 1 + λᵀf ≡ 0 along the trajectory (free final time, autonomous f);
//   - the minimum condition: σⱼ ≥ 0 where uⱼ is at its lower bound, σⱼ ≤ 0 at its upper bound;
//   - at each switch of uⱼ, σⱼ = 0 and it crosses zero with a non-zero slope in the direction of
//     the switch (a regular switch, not a touch or a singular junction).
// Each is a figure with a tolerance. A sign change of σⱼ inside an arc is a switch the trajectory
// lacks, and is reported with its time.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mintime/bang_bang_trajectory.hpp"
#include "mintime/problem.hpp"

namespace mintime {

/// One condition: its figure, tolerance and where that comes from.
struct CertificateCondition {
  std::string name;
  double value;
  double tolerance;
  bool passed;
  std::string tolerance_source;
  std::string detail;
};

/// A sign change of σⱼ inside an arc: the minimum condition wants a switch of control j there.
struct MissingSwitch {
  int control;
  double time;
};

/// Tolerances of the certificate; samples_per_arc is the least number of points per arc at
/// which the conditions are evaluated.
struct CertificateOptions {
  /// On max |H|: the arc NLP's stationarity (H = 0 at each arc's end to its tolerance, 1e-13) and
  /// the integrator's error keep it near 1e-12; 1e-8 leaves four orders for the propagation of λ.
  double hamiltonian_tolerance = 1e-8;
  /// On the worst wrong-signed σⱼ and on |σⱼ| at a switch, relative to max |σⱼ|: a switch time
  /// off by δ leaves σⱼ of the wrong sign by about |σ̇ⱼ|δ ≈ max|σⱼ|·δ/tf, 1e-12 relative at the
  /// refinement's accuracy; 1e-8 leaves the same four orders.
  double switching_function_tolerance = 1e-8;
  /// The least slope σ̇ⱼ·tf/max|σⱼ| at a switch for it to count as a crossing (a tangency has 0;
  /// the slope's own error is near 1e-10 of its scale).
  double minimum_slope = 1e-6;
  int samples_per_arc = 64;
};

/// The conditions, the samples they were measured on, and what is missing.
struct PontryaginCertificate {
  std::vector<CertificateCondition> conditions;
  std::vector<MissingSwitch> missing_switches;
  Eigen::VectorXd times;                ///< every sample, in order (arc ends appear twice)
  Eigen::MatrixXd states;               ///< one row per sample
  Eigen::MatrixXd costates;             ///< λ, one row per sample
  Eigen::MatrixXd switching_functions;  ///< σⱼ, one column per control
  Eigen::VectorXd hamiltonian;          ///< H = 1 + λᵀf
  /// True when there are conditions and every one passed.
  [[nodiscard]] bool passed() const;
};

/// Checks `trajectory` of `problem` (pure minimum time, bang-bang controls on box bounds) with
/// λ(tf) = terminal_multipliers (n, zero for free final components).
PontryaginCertificate certify_bang_bang(const Problem& problem, const BangBangTrajectory& trajectory,
                                        const Eigen::VectorXd& terminal_multipliers,
                                        const CertificateOptions& options = {});

}  // namespace mintime
