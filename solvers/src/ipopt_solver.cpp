#include "mintime/ipopt_solver.hpp"

#include "ipopt_application.hpp"
#include "ipopt_status.hpp"
#include "ma27_bridge.hpp"
#include "mintime/error.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace mintime {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// The Ipopt view of a Transcription; keeps the final iterate and multipliers.
class TranscriptionNlp final : public Ipopt::TNLP {
 public:
  /// objective_weight 0 turns the solve into a feasibility problem (any point meeting the
  /// constraints); 1 is the problem itself.
  TranscriptionNlp(const Transcription& t, std::vector<double> start, double objective_weight = 1.0,
                   bool fix_final_time = false, const PrimalDualPoint* dual_start = nullptr,
                   std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max())
      : t_(t), start_(std::move(start)), weight_(objective_weight), fix_final_time_(fix_final_time),
        dual_start_(dual_start), deadline_(deadline) {}

  // The wall-clock budget: asking Ipopt to stop is the only way in at every iteration.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (std::chrono::steady_clock::now() < deadline_) return true;
    out_of_time_ = true;
    return false;
  }
  /// True when the solve was stopped by the wall-clock budget.
  bool out_of_time() const { return out_of_time_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = t_.variable_count();
    m = t_.constraint_count();
    nnz_jac = t_.jacobian_nonzeros();
    nnz_h = t_.hessian_nonzeros();
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    t_.variable_bounds(x_l, x_u);
    t_.constraint_bounds(g_l, g_u);
    if (fix_final_time_) {
      const auto tf = static_cast<std::size_t>(t_.final_time_index());
      x_l[tf] = x_u[tf] = start_[tf];
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_l, Number* z_u, Index m,
                          bool init_lambda, Number* lambda) override {
    if ((init_z || init_lambda) && dual_start_ == nullptr) return false;  // a primal start only
    if (init_x) std::copy(start_.begin(), start_.begin() + n, x);
    if (init_z) {
      std::copy_n(dual_start_->lower_bound_multipliers.begin(), n, z_l);
      std::copy_n(dual_start_->upper_bound_multipliers.begin(), n, z_u);
    }
    if (init_lambda) std::copy_n(dual_start_->constraint_multipliers.begin(), m, lambda);
    return true;
  }

  // The feasibility phase (weight 0) minimizes ½ρ‖z − z_start‖² instead of nothing: with no
  // objective at all the KKT matrix is nearly singular and MUMPS's pivoting blew a 400-interval
  // phase 1 up to seconds per iteration; ρ small keeps it a feasibility problem.
  static constexpr double proximal = 1e-4;

  bool eval_f(Index n, const Number* x, bool, Number& value) override {
    if (weight_ == 0.0) {  // tf, held fixed in this phase, is left out (the Hessian has no tf-tf entry)
      value = 0.0;
      for (Index i = 0; i < n; ++i) {
        if (i == t_.final_time_index()) continue;
        const double d = x[i] - start_[static_cast<std::size_t>(i)];
        value += 0.5 * proximal * d * d;
      }
      return true;
    }
    value = weight_ * t_.objective(x);
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    if (weight_ == 0.0) {
      for (Index i = 0; i < n; ++i)
        grad[i] = i == t_.final_time_index() ? 0.0 : proximal * (x[i] - start_[static_cast<std::size_t>(i)]);
      return true;
    }
    t_.objective_gradient(x, grad);
    for (Index i = 0; i < t_.variable_count(); ++i) grad[i] *= weight_;
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    t_.constraints(x, g);
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      t_.jacobian_structure(rows, cols);
    } else {
      t_.jacobian_values(x, values);
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      t_.hessian_structure(rows, cols);
      diagonal_.clear();
      for (Index k = 0; k < t_.hessian_nonzeros(); ++k)
        if (rows[k] == cols[k]) diagonal_.push_back(k);
    } else {
      t_.hessian_values(x, weight_ * obj_factor, lambda, values);
      if (weight_ == 0.0)
        for (const Index k : diagonal_) values[k] += obj_factor * proximal;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_l,
                         const Number* z_u, Index m, const Number*, const Number* lambda,
                         Number objective, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution_.assign(x, x + n);
    lower_multipliers_.assign(z_l, z_l + n);
    upper_multipliers_.assign(z_u, z_u + n);
    multipliers_.assign(lambda, lambda + m);
    objective_ = objective;
  }

  const std::vector<double>& solution() const { return solution_; }
  const std::vector<double>& multipliers() const { return multipliers_; }
  /// The final iterate with every multiplier.
  PrimalDualPoint final_point() const { return {solution_, lower_multipliers_, upper_multipliers_, multipliers_}; }
  double objective() const { return objective_; }

 private:
  const Transcription& t_;
  std::vector<double> start_;
  double weight_;
  bool fix_final_time_;
  std::vector<Index> diagonal_;  // positions of the Hessian's diagonal entries
  const PrimalDualPoint* dual_start_;
  std::chrono::steady_clock::time_point deadline_;
  bool out_of_time_ = false;
  std::vector<double> solution_;
  std::vector<double> lower_multipliers_, upper_multipliers_;
  std::vector<double> multipliers_;
  double objective_ = 0.0;
};

SolveStatus classify(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return SolveStatus::Converged;
    case Ipopt::Solved_To_Acceptable_Level: return SolveStatus::Acceptable;
    case Ipopt::Infeasible_Problem_Detected: return SolveStatus::Infeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: return SolveStatus::IterationLimit;
    default: return SolveStatus::Failed;
  }
}

void fill_trajectory(const Transcription& t, const std::vector<double>& z,
                     const std::vector<double>& lambda, SolveResult& r) {
  const int points = t.point_count();
  const int n = t.problem().state_count(), m = t.problem().control_count();
  r.final_time = z[static_cast<std::size_t>(t.final_time_index())];
  r.times.resize(points);
  r.states.resize(points, n);
  r.controls.resize(points, m);
  r.is_node.resize(static_cast<std::size_t>(points));
  for (int p = 0; p < points; ++p) {
    r.times(p) = t.point_fraction(p) * r.final_time;
    r.is_node[static_cast<std::size_t>(p)] = t.is_node(p);
    for (int i = 0; i < n; ++i) r.states(p, i) = z[static_cast<std::size_t>(t.state_index(p, i))];
    for (int j = 0; j < m; ++j) r.controls(p, j) = z[static_cast<std::size_t>(t.control_index(p, j))];
  }
  const int nc = t.problem().path_count();
  r.path_values.resize(points, nc);
  std::vector<double> f(static_cast<std::size_t>(n)), c(static_cast<std::size_t>(std::max(1, nc)));
  for (int p = 0; p < points && nc > 0; ++p) {
    double cost = 0.0;
    t.problem().functions->values(z.data() + t.state_index(p, 0), f.data(), c.data(), &cost);
    for (int i = 0; i < nc; ++i) r.path_values(p, i) = c[static_cast<std::size_t>(i)];
  }
  r.costate_times.resize(t.intervals());
  r.costates.resize(t.intervals(), n);
  double start = 0.0;
  for (int k = 0; k < t.intervals(); ++k) {
    const double tau = t.fractions()[static_cast<std::size_t>(k)];
    r.costate_times(k) = (start + 0.5 * tau) * r.final_time;
    start += tau;
    for (int i = 0; i < n; ++i)
      r.costates(k, i) = lambda.empty() ? 0.0
                                        : -t.defect_scale(k) * lambda[static_cast<std::size_t>(t.defect_row(k) + i)];
  }
}

}  // namespace

std::vector<double> sign_change_times(const Eigen::VectorXd& times, const Eigen::VectorXd& values,
                                      double threshold) {
  std::vector<double> switches;
  int last_sign = 0;
  double last_t = 0.0, last_u = 0.0;
  for (Eigen::Index p = 0; p < values.size(); ++p) {
    const double u = values(p);
    const int s = u > threshold ? 1 : (u < -threshold ? -1 : 0);
    if (s == 0) continue;
    if (last_sign != 0 && s != last_sign)
      switches.push_back(last_t + (times(p) - last_t) * last_u / (last_u - u));
    last_sign = s;
    last_t = times(p);
    last_u = u;
  }
  return switches;
}

std::vector<double> control_switch_times(const SolveResult& r, int component, double threshold) {
  return sign_change_times(r.times, r.controls.col(component), threshold);
}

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
  if (o.linear_solver == LinearSolver::Mumps) {
    opts.SetStringValue("linear_solver", "mumps");
    opts.SetIntegerValue("mumps_pivot_order", static_cast<int>(o.mumps_ordering));
  } else {
    opts.SetStringValue("linear_solver", "ma27");  // served by Ma27Bridge
    opts.SetStringValue("linear_system_scaling", "none");  // MC19 would need HSL
    opts.SetNumericValue("ma27_pivtol", o.pivot_tolerance);
    opts.SetNumericValue("ma27_pivtolmax", o.pivot_tolerance_max);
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

// One attempt as `o.start` says (Direct or FeasibleFirst). With LinearSolver::Multifrontal the
// caller holds the Ma27Bridge that serves Ipopt's linear solver.
SolveResult solve_attempt(const Transcription& t, const IpoptOptions& o, std::vector<double> guess,
                          const PrimalDualPoint* dual_start = nullptr, const WarmStartOptions& warm = {}) {
  validate(o);
  if (guess.empty()) guess = t.default_guess();
  if (guess.size() != static_cast<std::size_t>(t.variable_count()))
    throw InvalidInput("guess", std::to_string(guess.size()) + " values",
                       "must have one per NLP variable (" + std::to_string(t.variable_count()) + ")");
  SolveResult result;
  result.method = t.method();
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = make_application(o, t.problem().linear_dynamics);
  if (dual_start != nullptr) set_warm_start_options(*app->Options(), warm);
  // An empty name reads no file: Ipopt's default would read ./ipopt.opt.
  const Ipopt::ApplicationReturnStatus init = app->Initialize(o.options_file);
  // The typed options are valid by construction, so a refusal is the options file's.
  if (init != Ipopt::Solve_Succeeded && !o.options_file.empty())
    throw InvalidInput("options_file", "'" + o.options_file + "'",
                       "Ipopt refused it (" + detail::ipopt_status_name(init) + "; its message is above on stderr)");
  if (init != Ipopt::Solve_Succeeded) {
    result.solver_status = detail::ipopt_status_name(init);
    return result;
  }
  const auto begin = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  const auto tf = static_cast<std::size_t>(t.final_time_index());
  const double tf_max = t.problem().bounds.final_time_max;
  const auto deadline = o.max_wall_seconds > 0.0
                            ? begin + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                          std::chrono::duration<double>(o.max_wall_seconds))
                            : std::chrono::steady_clock::time_point::max();
  // Ipopt's status, or the budget's when it was the budget that stopped the solve.
  const auto stopped = [&](const TranscriptionNlp& nlp, Ipopt::ApplicationReturnStatus s) {
    if (nlp.out_of_time()) {
      result.solver_status = wall_time_exceeded_status;
      result.status = SolveStatus::IterationLimit;
    } else {
      result.solver_status = detail::ipopt_status_name(s);
      result.status = classify(s);
    }
  };
  if (o.start == StartStrategy::FeasibleFirst) {
    // Phase 1: a feasible trajectory at fixed tf, growing tf until one exists.
    for (int step = 0;; ++step) {
      Ipopt::SmartPtr<TranscriptionNlp> phase1 = new TranscriptionNlp(t, guess, 0.0, true, nullptr, deadline);
      const Ipopt::ApplicationReturnStatus s1 = app->OptimizeTNLP(Ipopt::GetRawPtr(phase1));
      result.feasibility_iterations += iteration_count(*app);
      if (s1 == Ipopt::Solve_Succeeded) {
        guess = phase1->solution();
        result.feasible_final_time = guess[tf];
        break;
      }
      const bool grow = s1 == Ipopt::Infeasible_Problem_Detected && step < o.final_time_growth_steps &&
                        guess[tf] < tf_max;
      if (!grow) {
        stopped(*phase1, s1);
        if (result.status == SolveStatus::Converged) result.status = SolveStatus::Failed;
        result.iterations = result.feasibility_iterations;
        result.solve_seconds = seconds();
        return result;
      }
      guess[tf] = std::min(tf_max, guess[tf] * o.final_time_growth);
    }
  }
  Ipopt::SmartPtr<TranscriptionNlp> nlp = new TranscriptionNlp(t, std::move(guess), 1.0, false, dual_start, deadline);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  result.solve_seconds = seconds();
  stopped(*nlp, status);
  result.iterations = result.feasibility_iterations + iteration_count(*app);
  if (!nlp->solution().empty()) {
    fill_trajectory(t, nlp->solution(), nlp->multipliers(), result);
    result.objective = nlp->objective();
    result.max_violation = t.max_violation(nlp->solution().data());
    result.final_point = nlp->final_point();
  }
  return result;
}

// attempt(o) with the multifrontal solver's bridge alive when o asks for that solver (created
// before the attempt's Ipopt application, so that it outlives Ipopt's linear solver), its
// analyses counted; redone with MUMPS when its fronts grew past o.max_factor_growth.
template <class Attempt>
SolveResult with_linear_solver(IpoptOptions o, const Attempt& attempt) {
  SolveResult result;
  {
    std::optional<detail::Ma27Bridge> bridge;
    if (o.linear_solver == LinearSolver::Multifrontal)
      bridge.emplace(MultifrontalAnalysisOptions{o.amalgamation}, o.max_factor_growth);
    result = attempt(o);
    if (!bridge) return result;
    result.analyses = bridge->analyses;
    result.reused_analyses = bridge->reused_analyses;
    if (!bridge->fronts_grew) return result;
  }
  o.linear_solver = LinearSolver::Mumps;
  SolveResult again = attempt(o);
  again.iterations += result.iterations;
  again.analyses += result.analyses;
  again.reused_analyses += result.reused_analyses;
  again.solve_seconds += result.solve_seconds;
  again.linear_solver_fallback = true;
  return again;
}

}  // namespace

SolveResult solve_with_ipopt(const Transcription& t, const IpoptOptions& o, std::vector<double> guess) {
  if (o.start == StartStrategy::DirectThenFeasibleFirst) {
    // The attempts in order, each only when none before it converged; iterations and seconds add
    // up, and a failed plain direct attempt's status is kept in direct_attempt_status.
    IpoptOptions direct = o;
    direct.start = StartStrategy::Direct;
    direct.max_restoration_iterations = 0;
    std::vector<IpoptOptions> attempts;
    if (t.problem().linear_dynamics && o.mehrotra_iterations > 0 && !o.mehrotra) {
      IpoptOptions mehrotra = direct;
      mehrotra.mehrotra = true;
      mehrotra.max_iterations = std::min(o.max_iterations, o.mehrotra_iterations);
      attempts.push_back(mehrotra);
    }
    const std::size_t plain_direct = attempts.size();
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
    feasible.start = StartStrategy::FeasibleFirst;
    attempts.push_back(feasible);
    int spent_iterations = 0, spent_analyses = 0, spent_reused = 0;
    double spent_seconds = 0.0;
    bool fell_back = false;
    std::string direct_status;
    for (std::size_t k = 0;; ++k) {
      // The attempts share the solve's wall-clock budget.
      if (o.max_wall_seconds > 0.0) attempts[k].max_wall_seconds = std::max(1e-3, o.max_wall_seconds - spent_seconds);
      SolveResult r = solve_with_ipopt(t, attempts[k], guess);
      r.iterations += spent_iterations;
      r.solve_seconds += spent_seconds;
      r.analyses += spent_analyses;
      r.reused_analyses += spent_reused;
      r.direct_attempt_status = direct_status;
      r.linear_solver_fallback = r.linear_solver_fallback || fell_back;
      if (r.converged() || k + 1 == attempts.size() || r.solver_status == wall_time_exceeded_status) return r;
      if (r.linear_solver_fallback && !fell_back) {  // the later attempts go straight to MUMPS
        fell_back = true;
        for (IpoptOptions& a : attempts) a.linear_solver = LinearSolver::Mumps;
      }
      spent_iterations = r.iterations;
      spent_seconds = r.solve_seconds;
      spent_analyses = r.analyses;
      spent_reused = r.reused_analyses;
      if (k == plain_direct) direct_status = r.solver_status;
    }
  }
  return with_linear_solver(o, [&](const IpoptOptions& attempt) { return solve_attempt(t, attempt, guess); });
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
  direct.start = StartStrategy::Direct;
  direct.max_restoration_iterations = 0;  // a start this close that needs restoration is a bad start
  return with_linear_solver(direct, [&](const IpoptOptions& attempt) {
    return solve_attempt(t, attempt, start.variables, &start, warm);
  });
}

void validate(const IpoptOptions& o) {
  require_positive("tolerance", o.tolerance);
  require_positive("constraint_tolerance", o.constraint_tolerance);
  if (o.max_iterations < 0)
    throw InvalidInput("max_iterations", std::to_string(o.max_iterations), "must not be negative");
  require_non_negative("max_cpu_seconds", o.max_cpu_seconds);
  if (!(o.max_wall_seconds >= 0.0 && o.max_wall_seconds <= 1e6))
    throw InvalidInput("max_wall_seconds", format_value(o.max_wall_seconds), "must be between 0 (none) and 1e6 s");
  if (o.print_level < 0 || o.print_level > 12)
    throw InvalidInput("print_level", std::to_string(o.print_level), "must be between 0 and 12");
  if (!(o.pivot_tolerance > 0.0 && o.pivot_tolerance < 1.0))
    throw InvalidInput("pivot_tolerance", format_value(o.pivot_tolerance), "must lie in (0, 1)");
  if (!(o.pivot_tolerance_max >= o.pivot_tolerance && o.pivot_tolerance_max < 1.0))
    throw InvalidInput("pivot_tolerance_max", format_value(o.pivot_tolerance_max), "must lie in [pivot_tolerance, 1)");
  if (o.amalgamation < 1) throw InvalidInput("amalgamation", std::to_string(o.amalgamation), "must be at least 1");
  require_non_negative("max_factor_growth", o.max_factor_growth);
  if (o.min_refinement_steps < 0)
    throw InvalidInput("min_refinement_steps", std::to_string(o.min_refinement_steps), "must not be negative");
  if (!(o.residual_ratio_max > 0.0 && o.residual_ratio_max < 1.0))
    throw InvalidInput("residual_ratio_max", format_value(o.residual_ratio_max), "must lie in (0, 1)");
  if (!(o.bound_relax_factor >= 0.0 && o.bound_relax_factor < 1.0))
    throw InvalidInput("bound_relax_factor", format_value(o.bound_relax_factor), "must lie in [0, 1)");
  require_positive("derivative_test_tolerance", o.derivative_test_tolerance);
  if (o.mehrotra_iterations < 0)
    throw InvalidInput("mehrotra_iterations", std::to_string(o.mehrotra_iterations), "must not be negative");
  if (!(o.final_time_growth > 1.0) || !std::isfinite(o.final_time_growth))
    throw InvalidInput("final_time_growth", format_value(o.final_time_growth), "must be finite and above 1");
  if (o.final_time_growth_steps < 0)
    throw InvalidInput("final_time_growth_steps", std::to_string(o.final_time_growth_steps), "must not be negative");
  if (!o.options_file.empty() && !std::ifstream(o.options_file))
    throw InvalidInput("options_file", "'" + o.options_file + "'", "cannot be read");
}

MultiStartResult solve_multistart(const Transcription& t, const std::vector<double>& guesses,
                                  const IpoptOptions& options) {
  if (guesses.empty()) throw InvalidInput("final_time_guesses", "[]", "needs at least one guess");
  validate(options);
  for (std::size_t k = 0; k < guesses.size(); ++k) {
    const std::string field = "final_time_guesses[" + std::to_string(k) + "]";
    require_positive(field, guesses[k]);
    if (guesses[k] < t.problem().bounds.final_time_min || guesses[k] > t.problem().bounds.final_time_max)
      throw InvalidInput(field, format_value(guesses[k]),
                         "must lie within [final_time_min, final_time_max] = [" +
                             format_value(t.problem().bounds.final_time_min) + ", " +
                             format_value(t.problem().bounds.final_time_max) + "]");
  }
  MultiStartResult out;
  out.final_time_guesses = guesses;
  for (const double guess : guesses) {
    Problem p = t.problem();
    p.bounds.final_time_guess = guess;
    const Transcription attempt(std::move(p), MeshOptions{t.method(), t.intervals(), t.fractions()});
    out.attempts.push_back(solve_with_ipopt(attempt, options));
    const SolveResult& r = out.attempts.back();
    if (r.converged() && (out.best < 0 || r.objective < out.attempts[static_cast<std::size_t>(out.best)].objective))
      out.best = static_cast<int>(out.attempts.size()) - 1;
  }
  return out;
}

}  // namespace mintime
