#pragma once
// Switching-time refinement of a bang-bang minimum-time optimum found by collocation.
//
// Collocation on a mesh cannot place a control jump between its points, so a bang-bang optimum
// converges slowly, or not visibly, in tf (Betts 2010, §4.7). The refinement takes the arc
// structure a converged collocation solution shows (arc_structure.hpp), and solves the arc
// problem: the arc durations as unknowns, the controls held at their bounds on each arc, the true
// dynamics integrated across each arc (arc_integrator.hpp, exact sensitivities), the final
// conditions as constraints, Σ durations minimized, by Ipopt. This is the switching-time
// parameterization of multiple-phase problems (Betts 2010, §4.14; Kaya & Noakes, JOTA 2003);
// arcs that shrink to zero are removed and the problem solved again. The result is checked by
// Pontryagin's conditions (pontryagin_certificate.hpp).
//
// It applies to pure minimum-time problems with a fixed initial state, controls on finite box
// bounds, no path constraints and no active state bound; anything else, or a structure with an
// interior arc, is declined as RefinementStatus::NotApplicable with the reason.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "mintime/arc_structure.hpp"
#include "mintime/bang_bang_trajectory.hpp"
#include "mintime/enum_names.hpp"
#include "mintime/pontryagin_certificate.hpp"
#include "mintime/problem.hpp"
#include "mintime/solve_result.hpp"

namespace mintime {

/// Typed options of the refinement.
struct RefinementOptions {
  ArcDetectionOptions detection;
  /// Steps per arc are doubled until step doubling changes the arc's end state by at most this,
  /// relative to 1 + ‖x‖∞ (measured before the solve and again at its solution).
  double integration_tolerance = 1e-12;
  int min_steps = 4;       ///< per arc
  int max_steps = 65536;   ///< per arc; beyond it the refinement fails
  /// Ipopt's tol and constr_viol_tol on the arc NLP: near rounding, since tf is meant to 1e-10.
  double tolerance = 1e-13;
  double constraint_tolerance = 1e-13;
  int max_iterations = 200;
  /// Arcs shorter than this fraction of tf are removed and the arc problem solved again.
  double shrink_fraction = 1e-9;
  /// Arcs shorter than this fraction of tf are tried without: they stay out when the arc problem
  /// without them is as fast to removal_tolerance·max(1, tf). Removing an arc of length d moves
  /// the optimum's tf by O(d²), 1e-12·tf² here, below the accuracy the refinement promises.
  double short_arc_fraction = 1e-6;
  double removal_tolerance = 1e-12;
  int max_removals = 10;
  CertificateOptions certificate;
};

/// What the refinement came to.
enum class RefinementStatus {
  Refined,        ///< solved; the certificate says whether Pontryagin's conditions hold
  NotApplicable,  ///< the problem or the structure is not one switching times describe
  Failed,         ///< the arc NLP or the integrator failed
};

/// The names of RefinementStatus (enum_names.hpp).
constexpr std::array<EnumName<RefinementStatus>, 3> enum_names(RefinementStatus) {
  return {{{RefinementStatus::Refined, "refined"},
           {RefinementStatus::NotApplicable, "not-applicable"},
           {RefinementStatus::Failed, "failed"}}};
}

/// "refined", "not-applicable", "failed".
inline std::string to_string(RefinementStatus status) { return std::string(enum_name(status)); }

/// The refined optimum, how accurate it is and what it cost.
struct RefinementResult {
  RefinementStatus status = RefinementStatus::Failed;
  std::string reason;                  ///< why not applicable or failed; empty when refined
  ArcStructure structure;              ///< as read from the collocation solution
  double collocation_final_time = 0.0;
  BangBangTrajectory trajectory;       ///< the refined arcs
  double final_time = 0.0;
  std::vector<std::vector<double>> switch_times;  ///< per control
  Eigen::VectorXd final_state;
  double terminal_defect = 0.0;        ///< largest violation of the final conditions
  /// ‖x(tf) with every arc's steps doubled − x(tf)‖∞: the integrator's error (step doubling).
  double integrator_error = 0.0;
  /// Σ |νᵢ|·|δxᵢ(tf)| with δx that difference: the first-order change of tf it stands for.
  double final_time_error = 0.0;
  Eigen::VectorXd terminal_multipliers;  ///< ν = λ(tf) from the arc NLP (0 for free components)
  int iterations = 0;                  ///< Ipopt iterations over every solve
  int solves = 0;                      ///< arc NLPs solved (after removals and step increases)
  int removed_arcs = 0;
  std::string solver_status;           ///< Ipopt's status of the last solve
  double seconds = 0.0;                ///< wall time of the whole refinement
  PontryaginCertificate certificate;
  /// Refined and certified.
  [[nodiscard]] bool certified() const { return status == RefinementStatus::Refined && certificate.passed(); }
};

/// Refines `collocation` (a converged solve of `problem`); throws InvalidInput only for bad
/// options or an invalid problem, and reports every other outcome in the result.
RefinementResult refine_switching_times(const Problem& problem, const SolveResult& collocation,
                                        const RefinementOptions& options = {});

/// Solves the arc problem from `start` (its controls and steps fixed, durations the guess).
RefinementResult refine_arcs(const Problem& problem, const BangBangTrajectory& start,
                             const RefinementOptions& options = {});

}  // namespace mintime
