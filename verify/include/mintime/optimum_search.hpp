#pragma once
// The numerical optimum of a minimum-time problem by two independent methods, as the general
// verifier needs it: trapezoidal collocation over a mesh sequence with Richardson extrapolation,
// and Hermite–Simpson from several final-time guesses refined to its switching times
// (solvers/switching_time_refinement.hpp). A collocation optimum is only local, so every
// method starts from several guesses and keeps the best.

#include <string>
#include <vector>

#include "mintime/problem.hpp"
#include "mintime/solve_result.hpp"
#include "mintime/switching_time_refinement.hpp"

namespace mintime {

/// How hard to look.
struct OptimumSearchOptions {
  /// N of each trapezoidal solve, each twice the last, at least two; empty: no trapezoidal method.
  std::vector<int> trapezoidal_meshes = {50, 100, 200};
  int hermite_simpson_intervals = 50;
  /// Multiples of the problem's final-time guess Hermite–Simpson starts from (the trapezoidal
  /// sequence starts from its tf, each finer mesh from the coarser one's, and from these
  /// guesses only where that does not converge).
  std::vector<double> final_time_factors = {1.0, 0.5, 0.25, 2.0};
  /// Trajectories Hermite–Simpson starts from (Transcription::guess_from) instead of the
  /// final-time guesses, e.g. a neighbouring state's optimum; empty: the guesses.
  std::vector<TrajectoryGuess> trajectory_starts;
  RefinementOptions refinement;
};

/// The trapezoidal and Hermite–Simpson bang-bang overestimate of tf, (s + 1)·T/N²: a switch
/// inside an interval of h = T/N costs about h²/T of tf, once per switch, and the rest of the
/// mesh as much.
double collocation_time_tolerance(double final_time, int switches, int intervals);

/// How far Hermite–Simpson's tf may lie from the refined one's and agree: its overestimate, and
/// 1e-8 for the NLP's own tolerance.
double hermite_simpson_agreement_tolerance(double final_time, int switches, int intervals);

/// Throws InvalidInput naming the first bad field (prefix + name).
void validate(const OptimumSearchOptions& options, const std::string& prefix = "");

/// tf of a mesh sequence (each N twice the last) extrapolated with its observed order.
struct RichardsonEstimate {
  double final_time = 0.0;  ///< extrapolated; the finest tf when fewer than three meshes
  double order = 0.0;       ///< observed, log2 of the ratio of successive differences; NaN: none
  /// |finest − extrapolated|, or with fewer than three meshes the last difference: the finest
  /// mesh's error estimate.
  double finest_error = 0.0;
};

/// Richardson extrapolation of tf over meshes that double; needs at least one value.
RichardsonEstimate richardson_extrapolation(const std::vector<double>& final_times);

/// What each method found.
struct OptimumSearch {
  std::vector<int> trapezoidal_meshes;
  std::vector<double> trapezoidal_times;  ///< per mesh, as far as they converged
  std::string trapezoidal_failure;        ///< the first mesh that did not converge, and why
  RichardsonEstimate trapezoidal;         ///< of trapezoidal_times (meaningful when non-empty)
  /// The best converged start, else the first start; on a mesh twice as fine (at most twice) while
  /// its tf and the refined one's do not agree (hermite_simpson_agreement_tolerance), so that a
  /// switch the coarse mesh places badly is judged on the mesh that resolves it.
  SolveResult hermite_simpson;
  /// How the coarser meshes disagreed ("; N = 50: …"); empty when the first mesh agreed.
  std::string hermite_simpson_coarser;
  int hermite_simpson_converged = 0;      ///< starts that converged
  int hermite_simpson_starts = 0;
  RefinementResult refined;               ///< from hermite_simpson's first mesh, when it converged
  int refined_from_intervals = 0;         ///< that mesh's N
  /// Hermite–Simpson converged and was refined and certified.
  [[nodiscard]] bool certified() const { return refined.certified(); }
};

/// Both methods on `problem` (whose initial state is fixed); a failure is reported, not thrown.
OptimumSearch search_optimum(const Problem& problem, const OptimumSearchOptions& options);

}  // namespace mintime
