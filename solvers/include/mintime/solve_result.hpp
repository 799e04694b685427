#pragma once
// What a collocation solve returns. A solve that did not converge says so; it is never an optimum.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "mintime/enum_names.hpp"
#include "mintime/transcription.hpp"
#include "mintime/warm_start.hpp"

namespace mintime {

/// How the solver ended, reduced to what a caller acts on.
enum class SolveStatus {
  Converged,           ///< Ipopt's Solve_Succeeded
  Acceptable,          ///< Solved_To_Acceptable_Level: looser tolerances; not an optimum to verify
  Infeasible,          ///< Infeasible_Problem_Detected
  IterationLimit,      ///< Maximum_Iterations_Exceeded or the CPU time limit
  Failed,              ///< anything else: restoration failure, bad numbers, exceptions
};

/// The names of SolveStatus (enum_names.hpp).
constexpr std::array<EnumName<SolveStatus>, 5> enum_names(SolveStatus) {
  return {{{SolveStatus::Converged, "converged"},
           {SolveStatus::Acceptable, "acceptable"},
           {SolveStatus::Infeasible, "infeasible"},
           {SolveStatus::IterationLimit, "iteration-limit"},
           {SolveStatus::Failed, "failed"}}};
}

/// "converged", "acceptable", "infeasible", "iteration-limit", "failed".
inline std::string to_string(SolveStatus status) { return std::string(enum_name(status)); }

/// What one Ipopt attempt of a solve was (IpoptOptions::start says which are made, in order).
enum class AttemptKind {
  Mehrotra,        ///< Mehrotra's predictor–corrector, capped (StartOptions::mehrotra_iterations)
  Direct,          ///< from the guess as it is
  DirectMonotone,  ///< from the guess, with the monotone barrier update
  FeasibleFirst,   ///< a fixed-tf feasibility phase, then the problem from its point
  WarmStart,       ///< from a primal-dual point (warm_start.hpp)
};

/// The names of AttemptKind (enum_names.hpp).
constexpr std::array<EnumName<AttemptKind>, 5> enum_names(AttemptKind) {
  return {{{AttemptKind::Mehrotra, "mehrotra"},
           {AttemptKind::Direct, "direct"},
           {AttemptKind::DirectMonotone, "direct-monotone"},
           {AttemptKind::FeasibleFirst, "feasible-first"},
           {AttemptKind::WarmStart, "warm-start"}}};
}

/// One Ipopt attempt: what it was, through which linear solver, and how it ended.
struct SolveAttempt {
  AttemptKind kind = AttemptKind::Direct;
  bool mumps = false;         ///< through MUMPS (chosen, or the multifrontal solver's fallback)
  std::string solver_status;  ///< Ipopt's name for how it ended
  int iterations = 0;         ///< feasibility phase included
  double solve_seconds = 0.0;
};

/// A collocation solution with Ipopt's diagnostics and costate estimates.
struct SolveResult {
  SolveStatus status = SolveStatus::Failed;
  std::string solver_status;  ///< Ipopt's own name for it, e.g. "Solve_Succeeded"
  int iterations = 0;           ///< all Ipopt iterations, the feasibility phase included
  /// Of them, those whose KKT matrix Ipopt regularized (δ_w > 0, its inertia correction): at
  /// every iteration, the mark of a degenerate start or a rank-deficient constraint Jacobian.
  int regularized_iterations = 0;
  int feasibility_iterations = 0;  ///< of them, in the fixed-tf feasibility phase
  double feasible_final_time = 0.0;  ///< tf at which the feasibility phase succeeded (0: none run)
  std::string direct_attempt_status;  ///< Ipopt's status for a failed direct attempt before it
  double solve_seconds = 0.0;  ///< wall time of the Ipopt call
  /// The multifrontal solver's fronts grew past IpoptOptions::max_factor_growth, and the solve was
  /// redone with MUMPS; iterations and seconds include the abandoned attempt.
  bool linear_solver_fallback = false;
  /// With the multifrontal solver: symbolic analyses of the KKT pattern Ipopt asked for, and how
  /// many of them were copies of a cached analysis of the same pattern (an earlier solve of the
  /// same size on this thread); all attempts included.
  int analyses = 0;
  int reused_analyses = 0;  ///< see analyses
  /// With the multifrontal solver: numeric factorizations of the KKT matrix, Ipopt's inertia
  /// corrections included (several per iteration when it regularizes); all attempts included.
  int factorizations = 0;
  /// Every Ipopt attempt, in order, the last one the result's; the scalar fields above sum them.
  std::vector<SolveAttempt> attempts;
  double final_time = 0.0;
  Eigen::VectorXd parameters;  ///< the static parameters' optimum (none unless the problem has them)
  double objective = 0.0;
  double max_violation = 0.0;  ///< of constraints and bounds, recomputed at the solution

  CollocationMethod method = CollocationMethod::Trapezoidal;
  Eigen::VectorXd times;       ///< every collocation point, nodes and midpoints, in order
  Eigen::MatrixXd states;      ///< one row per point
  Eigen::MatrixXd controls;    ///< one row per point
  Eigen::MatrixXd path_values;  ///< c(x, u, p, t) at each point, one row per point (nc columns)
  std::vector<bool> is_node;   ///< false for Hermite–Simpson midpoints
  Eigen::VectorXd endpoint_values;  ///< ψ(x(0), x(tf), tf, p), one per endpoint constraint

  /// Costate estimate per interval, at the interval's midpoint time: λ = −μ, μ the multipliers
  /// of the trapezoidal (or Simpson) defects written as x_{k+1} − x_k − h(…) = 0 (Ipopt's
  /// Lagrangian f + μᵀg). With this scaling the Hamiltonian 1 + λᵀf of a free-final-time
  /// problem is ≈ 0 (docs/solvers.md).
  Eigen::VectorXd costate_times;
  Eigen::MatrixXd costates;    ///< one row per interval

  /// Ipopt's final iterate, multipliers included: a start for the same transcription again
  /// (solve_with_ipopt's warm-start overload); empty when Ipopt returned none.
  PrimalDualPoint final_point;

  /// True only for SolveStatus::Converged.
  [[nodiscard]] bool converged() const { return status == SolveStatus::Converged; }
};

/// Times where `values` changes sign between consecutive samples (values within ±threshold
/// count as zero and are skipped), interpolated linearly.
std::vector<double> sign_change_times(const Eigen::VectorXd& times, const Eigen::VectorXd& values,
                                      double threshold = 0.0);

/// sign_change_times of control component j.
std::vector<double> control_switch_times(const SolveResult& result, int component,
                                         double threshold = 0.0);

}  // namespace mintime
