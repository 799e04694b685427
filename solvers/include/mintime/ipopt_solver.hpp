#pragma once
// Solves a Transcription with Ipopt (exact Jacobian and Hessian), reporting Ipopt's status.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mintime/enum_names.hpp"
#include "mintime/solve_result.hpp"
#include "mintime/transcription.hpp"
#include "mintime/warm_start.hpp"

namespace mintime {

/// MUMPS fill-reducing ordering (mumps_pivot_order). Amd makes runs reproducible; the build's
/// default (Automatic) may choose a randomized ordering and vary the iteration count.
enum class MumpsOrdering { Amd = 0, Amf = 2, Scotch = 3, Pord = 4, Metis = 5, Qamd = 6, Automatic = 7 };

/// The names of MumpsOrdering (enum_names.hpp), the default first.
constexpr std::array<EnumName<MumpsOrdering>, 7> enum_names(MumpsOrdering) {
  return {{{MumpsOrdering::Amd, "amd"},
           {MumpsOrdering::Amf, "amf"},
           {MumpsOrdering::Metis, "metis"},
           {MumpsOrdering::Pord, "pord"},
           {MumpsOrdering::Qamd, "qamd"},
           {MumpsOrdering::Scotch, "scotch"},
           {MumpsOrdering::Automatic, "automatic"}}};
}

/// The sparse symmetric indefinite solver of Ipopt's KKT systems. Multifrontal, the default:
/// mintime's MultifrontalLdlt, which Ipopt calls through its MA27 interface (linear_solver ma27,
/// no linear-system scaling), because MUMPS spends most of these small solves in per-call
/// overhead (docs/solvers.md, "Performance"). Mumps: Debian's MUMPS 5.5
/// (linear_solver mumps).
enum class LinearSolver { Mumps, Multifrontal };

/// The names of LinearSolver (enum_names.hpp), the default first.
constexpr std::array<EnumName<LinearSolver>, 2> enum_names(LinearSolver) {
  return {{{LinearSolver::Multifrontal, "multifrontal"}, {LinearSolver::Mumps, "mumps"}}};
}

/// Ipopt's barrier parameter update (mu_strategy).
enum class MuStrategy { Monotone, Adaptive };

/// The names of MuStrategy (enum_names.hpp), the default first; also Ipopt's.
constexpr std::array<EnumName<MuStrategy>, 2> enum_names(MuStrategy) {
  return {{{MuStrategy::Adaptive, "adaptive"}, {MuStrategy::Monotone, "monotone"}}};
}

/// How adaptive mu picks the next barrier parameter (mu_oracle). Automatic: Probing for problems
/// flagged linear_dynamics, QualityFunction (Ipopt's default) otherwise, because Mehrotra's probe
/// saves iterations on linear dynamics and costs them on the arm (docs/solvers.md, "Performance").
enum class MuOracle { Automatic, QualityFunction, Probing, Loqo };

/// The names of MuOracle (enum_names.hpp), the default first; the others are also Ipopt's.
constexpr std::array<EnumName<MuOracle>, 4> enum_names(MuOracle) {
  return {{{MuOracle::Automatic, "automatic"},
           {MuOracle::QualityFunction, "quality-function"},
           {MuOracle::Probing, "probing"},
           {MuOracle::Loqo, "loqo"}}};
}

/// How the solve starts. Direct hands the guess to Ipopt as it is. FeasibleFirst first solves
/// for any trajectory meeting every constraint at the guessed tf held fixed (for linear dynamics
/// a convex problem), multiplying tf by final_time_growth while that is infeasible, then
/// minimizes from the feasible trajectory. DirectThenFeasibleFirst, the default, tries Direct
/// without Ipopt's restoration phase, then, if mu_strategy is Adaptive, Direct again with the
/// monotone update, and falls back on FeasibleFirst; with mehrotra_iterations > 0, problems with
/// linear dynamics get a capped Mehrotra attempt before all of these. Why: Direct alone falls into
/// local infeasibility (tf → 0) from some starts, and the restoration phase is slow to find that
/// out (docs/solvers.md, "Start strategies").
enum class StartStrategy { Direct, FeasibleFirst, DirectThenFeasibleFirst };

/// The names of StartStrategy (enum_names.hpp), the default last (the command line's order).
constexpr std::array<EnumName<StartStrategy>, 3> enum_names(StartStrategy) {
  return {{{StartStrategy::Direct, "direct"},
           {StartStrategy::FeasibleFirst, "feasible-first"},
           {StartStrategy::DirectThenFeasibleFirst, "direct-then-feasible"}}};
}

/// The sparse LDLᵀ of Ipopt's KKT systems and its tuning.
struct LinearSolverOptions {
  LinearSolver solver = LinearSolver::Multifrontal;
  MumpsOrdering mumps_ordering = MumpsOrdering::Amd;  ///< with LinearSolver::Mumps
  /// With LinearSolver::Multifrontal: the threshold u of the pivot test (ma27_pivtol), and the
  /// largest u Ipopt raises it to when a solve is inaccurate (ma27_pivtolmax).
  double pivot_tolerance = 1e-8;
  double pivot_tolerance_max = 1e-4;  ///< see pivot_tolerance
  /// With LinearSolver::Multifrontal: fronts eliminating fewer variables than this merge with
  /// their parent (MultifrontalAnalysisOptions::amalgamation).
  int amalgamation = 4;
  /// With LinearSolver::Multifrontal: when delayed pivots would grow a factorization past this
  /// multiple of its analysed size, the solve is redone with Mumps (SolveResult::
  /// linear_solver_fallback; 0: never), because a chain of delays can make the root front dense
  /// (docs/solvers.md, "Performance").
  double max_factor_growth = 4.0;
};

/// How a solve starts, and what it tries next when an attempt fails (StartStrategy).
struct StartOptions {
  StartStrategy strategy = StartStrategy::DirectThenFeasibleFirst;
  /// DirectThenFeasibleFirst on a problem with linear_dynamics: a first attempt with Mehrotra's
  /// predictor–corrector of at most this many iterations (0: none, the default): fast from rest,
  /// unreliable from general states, so not a default (docs/solvers.md, "Performance").
  int mehrotra_iterations = 0;
  double final_time_growth = 2.0;    ///< FeasibleFirst: tf factor after an infeasible phase 1
  int final_time_growth_steps = 12;  ///< FeasibleFirst: at most this many growths (capped at tf_max)
};

/// Everything a solve is given: Ipopt's own options (each field maps to the Ipopt option of the
/// same name), the linear solver's and the start's.
struct IpoptOptions {
  double tolerance = 1e-10;             ///< tol
  double constraint_tolerance = 1e-10;  ///< constr_viol_tol
  int max_iterations = 3000;            ///< max_iter
  double max_cpu_seconds = 600.0;       ///< max_cpu_time
  /// Wall-clock budget of one solve, its attempts together, checked at every iteration (Ipopt
  /// 3.11 has none of its own; its CPU limit does not see a process that waits): past it the
  /// solve ends as SolveStatus::IterationLimit, "Maximum_WallTime_Exceeded". 0: none.
  double max_wall_seconds = 600.0;  ///< see wall_time_exceeded_status
  int print_level = 0;              ///< print_level (0 silent … 12)
  /// mu_strategy; Adaptive converged from more starting points in fewer iterations
  /// (docs/solvers.md, "Start strategies").
  MuStrategy mu_strategy = MuStrategy::Adaptive;
  MuOracle mu_oracle = MuOracle::Automatic;  ///< mu_oracle (used with Adaptive)
  /// Iterative refinement of each KKT solve: min_refinement_steps and residual_ratio_max. Ipopt's
  /// defaults (1 and 1e-10) refine every solve at least once; the first solve of these systems
  /// already meets 1e-6, so refining it changes no iterate (docs/solvers.md, "Performance").
  int min_refinement_steps = 0;
  double residual_ratio_max = 1e-6;  ///< see min_refinement_steps
  /// bound_relax_factor: Ipopt relaxes every bound by this factor (relative) before it starts, so
  /// a bang-bang control can end that far beyond its bound and arrive early by as much; 0 keeps
  /// the bounds exact at the same convergence (docs/solvers.md, "Bound relaxation").
  double bound_relax_factor = 0.0;
  bool check_derivatives = false;     ///< derivative_test second-order (then check the output)
  double derivative_test_tolerance = 1e-4;  ///< derivative_test_tol
  int max_restoration_iterations = -1;  ///< max_resto_iter; −1 keeps Ipopt's default
  bool mehrotra = false;                ///< mehrotra_algorithm
  std::string output_file;            ///< output_file (Ipopt's log), empty for none
  /// An Ipopt options file ("name value" lines) read after the options above, so its values win;
  /// for Ipopt options this struct does not type. Empty, the default: no file, not even an
  /// ipopt.opt in the working directory, so a result does not depend on where a solve runs.
  std::string options_file;
  int file_print_level = 5;           ///< file_print_level
  LinearSolverOptions linear;         ///< the KKT systems' solver
  StartOptions start;                 ///< the order of attempts
};

/// Throws InvalidInput naming the first field out of its range (every solve calls it).
void validate(const IpoptOptions& options);

/// SolveResult::solver_status of a solve stopped by IpoptOptions::max_wall_seconds (the name Ipopt
/// 3.14 gives its own wall-clock limit).
inline constexpr std::string_view wall_time_exceeded_status = "Maximum_WallTime_Exceeded";

/// Solves from `guess` (the transcription's default guess when empty).
SolveResult solve_with_ipopt(const Transcription& transcription, const IpoptOptions& options = {},
                             std::vector<double> guess = {});

/// Solves from a caller's trajectory: Transcription::guess_from(trajectory) in one call.
SolveResult solve_with_ipopt(const Transcription& transcription, const IpoptOptions& options,
                             const TrajectoryGuess& trajectory);

/// One direct attempt from a primal-dual point (Ipopt's warm_start_init_point), e.g.
/// warm_start_point of a coarser mesh's solution; `options.start` is not used. A caller falls
/// back on the primal overload when it does not converge.
SolveResult solve_with_ipopt(const Transcription& transcription, const IpoptOptions& options,
                             const PrimalDualPoint& start, const WarmStartOptions& warm = {});

/// Relative difference below which two converged attempts' objectives count as one optimum
/// reached twice, which the earlier start keeps: so that the kept attempt does not flip with the
/// last bits of an evaluation (the gaps measured: docs/solvers.md, "Multi-start: which attempt is kept").
inline constexpr double multistart_tie = 1e-13;

/// The index of the first converged attempt that no later one undercuts by more than
/// multistart_tie relative; −1 when none converged.
int kept_attempt(const std::vector<SolveResult>& attempts);

/// Every attempt of a multi-start solve, and which one is kept.
struct MultiStartResult {
  std::vector<double> final_time_guesses;
  std::vector<SolveResult> attempts;  ///< one per guess, in order
  /// The first converged attempt with the least objective, to rounding (multistart_tie); −1: none.
  int best = -1;
  /// The kept attempt, or the first one when none converged (whose status says so).
  [[nodiscard]] const SolveResult& result() const { return attempts[best < 0 ? 0 : static_cast<std::size_t>(best)]; }
};

/// Solves from transcription.default_guess(tf) for each final-time guess tf and keeps the best
/// converged solve: the way to step around local minima and local infeasibility from a poor start.
MultiStartResult solve_multistart(const Transcription& transcription,
                                  const std::vector<double>& final_time_guesses,
                                  const IpoptOptions& options = {});

/// Solves from each of a caller's trajectories (guess_from) and keeps the best converged solve;
/// final_time_guesses holds their final times.
MultiStartResult solve_multistart(const Transcription& transcription, std::span<const TrajectoryGuess> trajectories,
                                  const IpoptOptions& options = {});

}  // namespace mintime
