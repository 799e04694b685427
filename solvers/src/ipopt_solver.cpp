// The start strategy: which attempts a solve makes, in which order, and what they share (the
// wall-clock budget, the switch to MUMPS); one attempt is ipopt_attempt.cpp's.

#include "mintime/ipopt_solver.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ipopt_attempt.hpp"
#include "mintime/error.hpp"

namespace mintime {

using detail::solve_attempt;
using detail::with_linear_solver;

namespace {

// DirectThenFeasibleFirst's attempts in order: Mehrotra's (opt-in, linear dynamics), direct without
// restoration, direct with the monotone barrier, the feasibility phase. `plain_direct` is the
// index of the plain direct attempt, whose failed status a result keeps.
std::vector<IpoptOptions> start_attempts(const Transcription& t, const IpoptOptions& o, std::size_t& plain_direct) {
  IpoptOptions direct = o;
  direct.start.strategy = StartStrategy::Direct;
  direct.max_restoration_iterations = 0;
  std::vector<IpoptOptions> attempts;
  if (t.problem().linear_dynamics && o.start.mehrotra_iterations > 0 && !o.mehrotra) {
    IpoptOptions mehrotra = direct;
    mehrotra.mehrotra = true;
    mehrotra.max_iterations = std::min(o.max_iterations, o.start.mehrotra_iterations);
    attempts.push_back(mehrotra);
  }
  plain_direct = attempts.size();
  attempts.push_back(direct);
  // Direct with the monotone barrier update before the feasibility phase: where the adaptive
  // one stalls (Hermite–Simpson double integrator at N = 100 and 200: 61 and 65 iterations
  // through the feasibility phase), monotone converges directly in 20.
  if (o.mu_strategy == MuStrategy::Adaptive) {
    IpoptOptions monotone = direct;
    monotone.mu_strategy = MuStrategy::Monotone;
    attempts.push_back(monotone);
  }
  IpoptOptions feasible = o;
  feasible.start.strategy = StartStrategy::FeasibleFirst;
  attempts.push_back(feasible);
  return attempts;
}

// What the attempts before one spent, which its result includes.
struct Spent {
  int iterations = 0, analyses = 0, regularized_iterations = 0, reused_analyses = 0, factorizations = 0;
  double seconds = 0.0;
  std::vector<SolveAttempt> attempts;
  std::string direct_status;  ///< the failed plain direct attempt's
  bool fell_back = false;     ///< an attempt was handed to MUMPS
};

// `r` with what the attempts before it spent added.
void add_spent(const Spent& spent, SolveResult& r) {
  r.iterations += spent.iterations;
  r.solve_seconds += spent.seconds;
  r.analyses += spent.analyses;
  r.regularized_iterations += spent.regularized_iterations;
  r.reused_analyses += spent.reused_analyses;
  r.factorizations += spent.factorizations;
  r.direct_attempt_status = spent.direct_status;
  r.linear_solver_fallback = r.linear_solver_fallback || spent.fell_back;
  r.attempts.insert(r.attempts.begin(), spent.attempts.begin(), spent.attempts.end());
}

}  // namespace

SolveResult solve_with_ipopt(const Transcription& t, const IpoptOptions& o, std::vector<double> guess) {
  if (o.start.strategy != StartStrategy::DirectThenFeasibleFirst)
    return with_linear_solver(o, [&](const IpoptOptions& attempt) { return solve_attempt(t, attempt, guess); });
  // The attempts in order, each only when none before it converged; iterations and seconds add
  // up, and a failed plain direct attempt's status is kept in direct_attempt_status.
  std::size_t plain_direct = 0;
  std::vector<IpoptOptions> attempts = start_attempts(t, o, plain_direct);
  Spent spent;
  for (std::size_t k = 0;; ++k) {
    // The attempts share the solve's wall-clock budget.
    if (o.max_wall_seconds > 0.0) attempts[k].max_wall_seconds = std::max(1e-3, o.max_wall_seconds - spent.seconds);
    SolveResult r = solve_with_ipopt(t, attempts[k], guess);
    add_spent(spent, r);
    if (r.converged() || k + 1 == attempts.size() || r.solver_status == wall_time_exceeded_status) return r;
    if (r.linear_solver_fallback && !spent.fell_back) {  // the later attempts go straight to MUMPS
      spent.fell_back = true;
      for (IpoptOptions& a : attempts) a.linear.solver = LinearSolver::Mumps;
    }
    spent.iterations = r.iterations;
    spent.seconds = r.solve_seconds;
    spent.analyses = r.analyses;
    spent.regularized_iterations = r.regularized_iterations;
    spent.reused_analyses = r.reused_analyses;
    spent.factorizations = r.factorizations;
    spent.attempts = std::move(r.attempts);
    if (k == plain_direct) spent.direct_status = r.solver_status;
  }
}

SolveResult solve_with_ipopt(const Transcription& t, const IpoptOptions& o, const PrimalDualPoint& start,
                             const WarmStartOptions& warm) {
  const auto n = static_cast<std::size_t>(t.variable_count()), m = static_cast<std::size_t>(t.constraint_count());
  if (start.variables.size() != n || start.lower_bound_multipliers.size() != n ||
      start.upper_bound_multipliers.size() != n || start.constraint_multipliers.size() != m)
    throw InvalidInput(
        "start",
        std::to_string(start.variables.size()) + " variables and " +
            std::to_string(start.constraint_multipliers.size()) + " multipliers",
        "must fit the NLP's " + std::to_string(n) + " variables and " + std::to_string(m) + " constraints");
  IpoptOptions direct = o;
  direct.start.strategy = StartStrategy::Direct;
  direct.max_restoration_iterations = 0;  // a start this close that needs restoration is a bad start
  return with_linear_solver(direct, [&](const IpoptOptions& attempt) {
    return solve_attempt(t, attempt, start.variables, &start, warm);
  });
}

SolveResult solve_with_ipopt(const Transcription& t, const IpoptOptions& o, const TrajectoryGuess& trajectory) {
  return solve_with_ipopt(t, o, t.guess_from(trajectory));
}

namespace {

// One solve per start, in order, keeping kept_attempt's.
MultiStartResult solve_each(const Transcription& t, std::vector<std::vector<double>> starts,
                            std::vector<double> final_time_guesses, const IpoptOptions& options) {
  MultiStartResult out;
  out.final_time_guesses = std::move(final_time_guesses);
  for (std::vector<double>& start : starts) out.attempts.push_back(solve_with_ipopt(t, options, std::move(start)));
  out.best = kept_attempt(out.attempts);
  return out;
}

}  // namespace

int kept_attempt(const std::vector<SolveResult>& attempts) {
  int best = -1;
  for (std::size_t k = 0; k < attempts.size(); ++k) {
    if (!attempts[k].converged()) continue;
    if (best >= 0) {
      const double kept = attempts[static_cast<std::size_t>(best)].objective;
      if (!(attempts[k].objective < kept - multistart_tie * std::max(1.0, std::abs(kept)))) continue;
    }
    best = static_cast<int>(k);
  }
  return best;
}

MultiStartResult solve_multistart(const Transcription& t, std::span<const TrajectoryGuess> trajectories,
                                  const IpoptOptions& options) {
  if (trajectories.empty()) throw InvalidInput("trajectories", "[]", "needs at least one guess");
  validate(options);
  std::vector<std::vector<double>> starts;  // all checked before any solve
  std::vector<double> final_times;
  for (std::size_t k = 0; k < trajectories.size(); ++k) {
    try {
      starts.push_back(t.guess_from(trajectories[k]));
    } catch (const InvalidInput& e) {
      throw InvalidInput("trajectories[" + std::to_string(k) + "]." + e.field(), e.value(), e.requirement());
    }
    final_times.push_back(trajectories[k].final_time);
  }
  return solve_each(t, std::move(starts), std::move(final_times), options);
}

MultiStartResult solve_multistart(const Transcription& t, const std::vector<double>& guesses,
                                  const IpoptOptions& options) {
  if (guesses.empty()) throw InvalidInput("final_time_guesses", "[]", "needs at least one guess");
  validate(options);
  for (std::size_t k = 0; k < guesses.size(); ++k)
    validate_final_time_guess("final_time_guesses[" + std::to_string(k) + "]", guesses[k], t.problem().bounds);
  std::vector<std::vector<double>> starts;
  for (const double guess : guesses) starts.push_back(t.default_guess(guess));
  return solve_each(t, std::move(starts), guesses, options);
}

}  // namespace mintime
