#include "ipopt_attempt.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <algorithm>
#include <chrono>
#include <string>

#include "ipopt_application.hpp"
#include "ipopt_status.hpp"
#include "mintime/call_control.hpp"
#include "mintime/error.hpp"
#include "transcription_nlp.hpp"

namespace mintime::detail {
namespace {

// Ipopt's mu_oracle value: the table's name, Automatic resolved by the problem's dynamics.
std::string mu_oracle_name(MuOracle oracle, bool linear_dynamics) {
  if (oracle == MuOracle::Automatic) oracle = linear_dynamics ? MuOracle::Probing : MuOracle::QualityFunction;
  return std::string(enum_name(oracle));
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> make_application(const IpoptOptions& o, bool linear_dynamics) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = detail::new_ipopt_application();
  Ipopt::OptionsList& opts = *app->Options();
  opts.SetNumericValue("tol", o.tolerance);
  opts.SetNumericValue("constr_viol_tol", o.constraint_tolerance);
  opts.SetIntegerValue("max_iter", o.max_iterations);
  opts.SetNumericValue("max_cpu_time", o.max_cpu_seconds);
  opts.SetIntegerValue("print_level", o.print_level);
  opts.SetStringValue("sb", "yes");  // no banner
  if (o.linear.solver == LinearSolver::Mumps) {
    opts.SetStringValue("linear_solver", "mumps");
    opts.SetIntegerValue("mumps_pivot_order", static_cast<int>(o.linear.mumps_ordering));
  } else {
    opts.SetStringValue("linear_solver", "ma27");          // served by Ma27Bridge
    opts.SetStringValue("linear_system_scaling", "none");  // MC19 would need HSL
    opts.SetNumericValue("ma27_pivtol", o.linear.pivot_tolerance);
    opts.SetNumericValue("ma27_pivtolmax", o.linear.pivot_tolerance_max);
  }
  opts.SetStringValue("hessian_approximation", "exact");
  opts.SetStringValue("mu_strategy", std::string(enum_name(o.mu_strategy)));
  opts.SetStringValue("mu_oracle", mu_oracle_name(o.mu_oracle, linear_dynamics));
  opts.SetNumericValue("bound_relax_factor", o.bound_relax_factor);
  opts.SetIntegerValue("min_refinement_steps", o.min_refinement_steps);
  opts.SetNumericValue("residual_ratio_max", o.residual_ratio_max);
  if (o.max_restoration_iterations >= 0) opts.SetIntegerValue("max_resto_iter", o.max_restoration_iterations);
  if (o.mehrotra) opts.SetStringValue("mehrotra_algorithm", "yes");
  if (o.check_derivatives) {
    opts.SetStringValue("derivative_test", "second-order");
    opts.SetNumericValue("derivative_test_tol", o.derivative_test_tolerance);
  }
  if (!o.output_file.empty()) {
    opts.SetStringValue("output_file", o.output_file);
    opts.SetIntegerValue("file_print_level", o.file_print_level);
  }
  return app;
}

void set_warm_start_options(Ipopt::OptionsList& opts, const WarmStartOptions& w) {
  opts.SetStringValue("warm_start_init_point", "yes");
  opts.SetStringValue("mu_strategy", "monotone");
  opts.SetNumericValue("mu_init", w.barrier);
  opts.SetNumericValue("warm_start_bound_push", w.bound_push);
  opts.SetNumericValue("warm_start_slack_bound_push", w.bound_push);
  opts.SetNumericValue("warm_start_bound_frac", w.bound_fraction);
  opts.SetNumericValue("warm_start_slack_bound_frac", w.bound_fraction);
  opts.SetNumericValue("warm_start_mult_bound_push", w.multiplier_bound_push);
}

int iteration_count(Ipopt::IpoptApplication& app) {
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app.Statistics();
  return Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
}

}  // namespace

namespace {

// What an attempt with these options is, for SolveResult::attempts.
AttemptKind attempt_kind(const IpoptOptions& o, const PrimalDualPoint* dual_start) {
  if (dual_start != nullptr) return AttemptKind::WarmStart;
  if (o.start.strategy == StartStrategy::FeasibleFirst) return AttemptKind::FeasibleFirst;
  if (o.mehrotra) return AttemptKind::Mehrotra;
  return o.mu_strategy == MuStrategy::Monotone ? AttemptKind::DirectMonotone : AttemptKind::Direct;
}

// Ipopt's status in `result`, or the budget's when it was the budget that stopped the solve.
void record_stop(const TranscriptionNlp& nlp, Ipopt::ApplicationReturnStatus s, SolveResult& result) {
  if (nlp.out_of_time()) {
    result.solver_status = wall_time_exceeded_status;
    result.status = SolveStatus::IterationLimit;
  } else {
    result.solver_status = detail::ipopt_status_name(s);
    result.status = classify(s);
  }
}

// The application with mintime's options and the options file read; null (and the status in
// `result`) when Ipopt will not start; InvalidInput naming options_file when Ipopt refuses it.
Ipopt::SmartPtr<Ipopt::IpoptApplication> initialized_application(const Transcription& t, const IpoptOptions& o,
                                                                  bool warm_started, const WarmStartOptions& warm,
                                                                  SolveResult& result) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = make_application(o, t.problem().linear_dynamics);
  if (warm_started) set_warm_start_options(*app->Options(), warm);
  // An empty name reads no file: Ipopt's default would read ./ipopt.opt.
  const Ipopt::ApplicationReturnStatus init = app->Initialize(o.options_file);
  // The typed options are valid by construction, so a refusal is the options file's.
  if (init != Ipopt::Solve_Succeeded && !o.options_file.empty())
    throw InvalidInput("options_file", "'" + o.options_file + "'",
                       "Ipopt refused it (" + detail::ipopt_status_name(init) + "; its message is above on stderr)");
  if (init == Ipopt::Solve_Succeeded) return app;
  result.solver_status = detail::ipopt_status_name(init);
  return nullptr;
}

// Phase 1 of FeasibleFirst: a feasible trajectory at fixed tf, growing tf until one exists; its
// solution becomes `guess`. False (the attempt's status in `result`) when none was found.
bool feasibility_phase(Ipopt::IpoptApplication& app, const Transcription& t, const IpoptOptions& o,
                       std::chrono::steady_clock::time_point deadline, std::vector<double>& guess,
                       SolveResult& result) {
  const auto tf = static_cast<std::size_t>(t.final_time_index());
  const double tf_max = t.problem().bounds.final_time_max;
  for (int step = 0;; ++step) {
    Ipopt::SmartPtr<TranscriptionNlp> phase1 = new TranscriptionNlp(t, guess, NlpPhase::Feasibility, nullptr, deadline);
    const Ipopt::ApplicationReturnStatus s1 = app.OptimizeTNLP(Ipopt::GetRawPtr(phase1));
    throw_if_interrupted();  // the callback stopped Ipopt for the caller
    result.feasibility_iterations += iteration_count(app);
    result.regularized_iterations += phase1->regularized_iterations();
    if (s1 == Ipopt::Solve_Succeeded) {
      guess = phase1->solution();
      result.feasible_final_time = guess[tf];
      return true;
    }
    const bool grow =
        s1 == Ipopt::Infeasible_Problem_Detected && step < o.start.final_time_growth_steps && guess[tf] < tf_max;
    if (!grow) {
      record_stop(*phase1, s1, result);
      if (result.status == SolveStatus::Converged) result.status = SolveStatus::Failed;
      result.iterations = result.feasibility_iterations;
      return false;
    }
    guess[tf] = std::min(tf_max, guess[tf] * o.start.final_time_growth);
  }
}

SolveResult unrecorded_attempt(const Transcription& t, const IpoptOptions& o, std::vector<double> guess,
                               const PrimalDualPoint* dual_start, const WarmStartOptions& warm) {
  validate(o);
  if (guess.empty()) guess = t.default_guess();
  if (guess.size() != static_cast<std::size_t>(t.variable_count()))
    throw InvalidInput("guess", std::to_string(guess.size()) + " values",
                       "must have one per NLP variable (" + std::to_string(t.variable_count()) + ")");
  SolveResult result;
  result.method = t.method();
  const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = initialized_application(t, o, dual_start != nullptr, warm, result);
  if (!Ipopt::IsValid(app)) return result;
  const auto begin = std::chrono::steady_clock::now();
  const auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(); };
  const auto deadline = o.max_wall_seconds > 0.0
                            ? begin + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                          std::chrono::duration<double>(o.max_wall_seconds))
                            : std::chrono::steady_clock::time_point::max();
  if (o.start.strategy == StartStrategy::FeasibleFirst && !feasibility_phase(*app, t, o, deadline, guess, result)) {
    result.solve_seconds = seconds();
    return result;
  }
  Ipopt::SmartPtr<TranscriptionNlp> nlp =
      new TranscriptionNlp(t, std::move(guess), NlpPhase::Minimize, dual_start, deadline);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  throw_if_interrupted();  // the callback stopped Ipopt for the caller
  result.solve_seconds = seconds();
  record_stop(*nlp, status, result);
  result.iterations = result.feasibility_iterations + iteration_count(*app);
  result.regularized_iterations += nlp->regularized_iterations();
  if (!nlp->solution().empty()) {
    fill_trajectory(t, nlp->solution(), nlp->multipliers(), result);
    result.objective = nlp->objective();
    result.max_violation = t.max_violation(nlp->solution().data());
    result.final_point = nlp->final_point();
  }
  return result;
}

}  // namespace

SolveResult solve_attempt(const Transcription& t, const IpoptOptions& o, std::vector<double> guess,
                          const PrimalDualPoint* dual_start, const WarmStartOptions& warm) {
  SolveResult r = unrecorded_attempt(t, o, std::move(guess), dual_start, warm);
  r.attempts = {SolveAttempt{attempt_kind(o, dual_start), o.linear.solver == LinearSolver::Mumps, r.solver_status,
                             r.iterations, r.solve_seconds}};
  return r;
}

}  // namespace mintime::detail
