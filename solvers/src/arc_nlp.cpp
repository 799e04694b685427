#include "arc_nlp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <optional>

#include "ipopt_application.hpp"
#include "mintime/call_control.hpp"
#include "ipopt_status.hpp"
#include "ma27_bridge.hpp"

namespace mintime::detail {

Shot shoot(const ArcIntegrator& integrator, const BangBangTrajectory& shape, const Eigen::VectorXd& durations,
           bool sensitivities) {
  const std::size_t arcs = shape.arcs.size();
  const Eigen::Index n = shape.initial_state.size();
  std::vector<ArcEnd> ends;
  ends.reserve(arcs);
  Eigen::VectorXd x = shape.initial_state;
  for (std::size_t k = 0; k < arcs; ++k) {
    ends.push_back(integrator.integrate(x, shape.arcs[k].control, durations(static_cast<Eigen::Index>(k)),
                                        shape.arcs[k].steps, sensitivities));
    x = ends.back().state;
  }
  Shot shot{x, {}};
  if (!sensitivities) return shot;
  // ∂x(tf)/∂d_k = (∂x(tf)/∂x_{k+1}) ∂x_{k+1}/∂d_k, the first factor accumulated backward.
  shot.duration_jacobian.resize(n, static_cast<Eigen::Index>(arcs));
  Eigen::MatrixXd later = Eigen::MatrixXd::Identity(n, n);
  for (std::size_t k = arcs; k-- > 0;) {
    shot.duration_jacobian.col(static_cast<Eigen::Index>(k)) = later * ends[k].duration_derivative;
    later = later * ends[k].state_jacobian;
  }
  return shot;
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

class ArcNlp final : public Ipopt::TNLP {
 public:
  ArcNlp(const Problem& problem, const BangBangTrajectory& start, const std::vector<FinalCondition>& conditions)
      : problem_(problem), shape_(start), conditions_(conditions), integrator_(*problem.functions) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = arcs();
    m = static_cast<Index>(conditions_.size());
    nnz_jac = n * m;
    nnz_h = 0;  // limited-memory Hessian
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    std::fill(x_l, x_l + n, 0.0);
    std::fill(x_u, x_u + n, problem_.bounds.final_time_max);
    for (Index i = 0; i < m; ++i) {
      g_l[i] = conditions_[static_cast<std::size_t>(i)].lower;
      g_u[i] = conditions_[static_cast<std::size_t>(i)].upper;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x)
      for (Index k = 0; k < n; ++k) x[k] = shape_.arcs[static_cast<std::size_t>(k)].duration;
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& value) override {
    value = 0.0;
    for (Index k = 0; k < n; ++k) value += x[k];
    return true;
  }

  bool eval_grad_f(Index n, const Number*, bool, Number* grad) override {
    std::fill(grad, grad + n, 1.0);
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const Shot& s = shot(n, x);
    for (Index i = 0; i < m; ++i) g[i] = s.final_state(conditions_[static_cast<std::size_t>(i)].component);
    return s.final_state.allFinite();
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      for (Index i = 0, e = 0; i < m; ++i)
        for (Index k = 0; k < n; ++k, ++e) {
          rows[e] = i;
          cols[e] = k;
        }
      return true;
    }
    const Shot& s = shot(n, x);
    for (Index i = 0, e = 0; i < m; ++i)
      for (Index k = 0; k < n; ++k, ++e)
        values[e] = s.duration_jacobian(conditions_[static_cast<std::size_t>(i)].component, k);
    return s.duration_jacobian.allFinite();
  }

  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index, Index*, Index*,
              Number*) override {
    return false;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index m,
                         const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    durations_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    multipliers_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  }

  [[nodiscard]] const Eigen::VectorXd& durations() const { return durations_; }
  [[nodiscard]] const Eigen::VectorXd& multipliers() const { return multipliers_; }

 private:
  [[nodiscard]] Index arcs() const { return static_cast<Index>(shape_.arcs.size()); }

  // Values and Jacobian at x, computed once for Ipopt's eval_g and eval_jac_g at the same point.
  const Shot& shot(Index n, const Number* x) {
    const Eigen::Map<const Eigen::VectorXd> d(x, n);
    if (!cached_ || cached_at_ != d) {
      cached_ = shoot(integrator_, shape_, d, true);
      cached_at_ = d;
    }
    return *cached_;
  }

  const Problem& problem_;
  const BangBangTrajectory& shape_;
  const std::vector<FinalCondition>& conditions_;
  ArcIntegrator integrator_;
  std::optional<Shot> cached_;
  Eigen::VectorXd cached_at_;
  Eigen::VectorXd durations_, multipliers_;
};

ArcNlpSolution solve_with(const Problem& problem, const BangBangTrajectory& start,
                          const std::vector<FinalCondition>& conditions, double tolerance, double constraint_tolerance,
                          int max_iterations, bool mumps) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new_ipopt_application();
  Ipopt::OptionsList& o = *app->Options();
  o.SetNumericValue("tol", tolerance);
  o.SetNumericValue("constr_viol_tol", constraint_tolerance);
  o.SetIntegerValue("max_iter", max_iterations);
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");
  o.SetStringValue("hessian_approximation", "limited-memory");
  // Exact bounds: an active final-state bound relaxed by Ipopt's default 1e-8 would move tf by as
  // much, and the refinement is meant to 1e-10.
  o.SetNumericValue("bound_relax_factor", 0.0);
  if (mumps) {
    o.SetStringValue("linear_solver", "mumps");
  } else {
    o.SetStringValue("linear_solver", "ma27");  // served by the Ma27Bridge of the caller
    o.SetStringValue("linear_system_scaling", "none");
  }
  ArcNlpSolution out;
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    out.status = "Invalid_Option";
    return out;
  }
  Ipopt::SmartPtr<ArcNlp> nlp = new ArcNlp(problem, start, conditions);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  throw_if_interrupted();  // the caller asked to stop (call_control.hpp)
  out.status = ipopt_status_name(status);
  out.converged = status == Ipopt::Solve_Succeeded;
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  out.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
  out.durations = nlp->durations();
  out.multipliers = nlp->multipliers();
  return out;
}

// A solve that stopped because its L-BFGS step fell below machine precision, with a duration per arc.
bool restartable(const ArcNlpSolution& out, const BangBangTrajectory& start) {
  return !out.converged && out.status == "Search_Direction_Becomes_Too_Small" &&
         out.durations.size() == static_cast<Eigen::Index>(start.arcs.size());
}

// Ipopt stopped short of the tolerances rather than on an infeasible or invalid problem.
bool stopped_short(const std::string& status) {
  return status == "Search_Direction_Becomes_Too_Small" || status == "Restoration_Failed" ||
         status == "Error_In_Step_Computation" || status == "Maximum_Iterations_Exceeded";
}

// `start` with the durations of a solve.
BangBangTrajectory with_durations(const BangBangTrajectory& start, const Eigen::VectorXd& durations) {
  BangBangTrajectory from = start;
  for (std::size_t k = 0; k < from.arcs.size(); ++k) from.arcs[k].duration = durations(static_cast<Eigen::Index>(k));
  return from;
}

// One solve, through mintime's LDLᵀ, again through MUMPS where its fronts grew past the bound.
ArcNlpSolution solve_arc_nlp_once(const Problem& problem, const BangBangTrajectory& start,
                                  const std::vector<FinalCondition>& conditions, double tolerance,
                                  double constraint_tolerance, int max_iterations) {
  ArcNlpSolution out;
  {
    const Ma27Bridge bridge(MultifrontalAnalysisOptions{}, 4.0);
    out = solve_with(problem, start, conditions, tolerance, constraint_tolerance, max_iterations, false);
    if (!bridge.fronts_grew) return out;
  }
  const int spent = out.iterations;
  out = solve_with(problem, start, conditions, tolerance, constraint_tolerance, max_iterations, true);
  out.iterations += spent;
  return out;
}

}  // namespace

ArcNlpSolution solve_arc_nlp(const Problem& problem, const BangBangTrajectory& start,
                             const std::vector<FinalCondition>& conditions, double tolerance,
                             double constraint_tolerance, int max_iterations) {
  const auto once = [&](const BangBangTrajectory& from, double tol, double constraint_tol) {
    return solve_arc_nlp_once(problem, from, conditions, tol, constraint_tol, max_iterations);
  };
  ArcNlpSolution out = once(start, tolerance, constraint_tolerance);
  int spent = 0;
  if (restartable(out, start)) {
    spent += out.iterations;
    out = once(with_durations(start, out.durations), tolerance, constraint_tolerance);
  }
  if (restartable(out, start) || (!out.converged && stopped_short(out.status))) {
    spent += out.iterations;
    ArcNlpSolution loose = once(start, 1e3 * tolerance, 1e2 * constraint_tolerance);
    spent += loose.iterations;
    if (loose.converged) {
      ArcNlpSolution polished = once(with_durations(start, loose.durations), tolerance, constraint_tolerance);
      if (polished.converged) out = std::move(polished);
      else spent += polished.iterations;
    }
  }
  out.iterations += spent;
  return out;
}

}  // namespace mintime::detail
