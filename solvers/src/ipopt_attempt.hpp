#pragma once
// One Ipopt solve of a Transcription (private to solvers/): the options handed to Ipopt, the
// feasibility phase of FeasibleFirst, the wall-clock budget, and the linear solver's bridge.
// The order of attempts (the start strategy) is ipopt_solver.cpp's.

#include <optional>
#include <vector>

#include "ma27_bridge.hpp"
#include "mintime/ipopt_solver.hpp"

namespace mintime::detail {

/// One attempt as `o.start.strategy` says (Direct or FeasibleFirst) from `guess` (the default guess when
/// empty), or from `dual_start` with Ipopt's warm start. With LinearSolver::Multifrontal the
/// caller holds the Ma27Bridge that serves Ipopt's linear solver (with_linear_solver).
SolveResult solve_attempt(const Transcription& t, const IpoptOptions& o, std::vector<double> guess,
                          const PrimalDualPoint* dual_start = nullptr, const WarmStartOptions& warm = {});

// attempt(o) with the multifrontal solver's bridge alive when o asks for that solver (created
// before the attempt's Ipopt application, so that it outlives Ipopt's linear solver), its
// analyses counted; redone with MUMPS when its fronts grew past o.linear.max_factor_growth.
template <class Attempt>
SolveResult with_linear_solver(IpoptOptions o, const Attempt& attempt) {
  SolveResult result;
  {
    std::optional<detail::Ma27Bridge> bridge;
    if (o.linear.solver == LinearSolver::Multifrontal)
      bridge.emplace(MultifrontalAnalysisOptions{o.linear.amalgamation}, o.linear.max_factor_growth);
    result = attempt(o);
    if (!bridge) return result;
    result.analyses = bridge->analyses;
    result.reused_analyses = bridge->reused_analyses;
    result.factorizations = bridge->factorizations;
    if (!bridge->fronts_grew) return result;
  }
  o.linear.solver = LinearSolver::Mumps;
  SolveResult again = attempt(o);
  again.iterations += result.iterations;
  again.regularized_iterations += result.regularized_iterations;
  again.analyses += result.analyses;
  again.reused_analyses += result.reused_analyses;
  again.factorizations += result.factorizations;
  again.solve_seconds += result.solve_seconds;
  again.linear_solver_fallback = true;
  again.attempts.insert(again.attempts.begin(), result.attempts.begin(), result.attempts.end());
  return again;
}

}  // namespace mintime::detail
