#pragma once
// The Ipopt adapter (private to solvers/): a Transcription as Ipopt's TNLP, and the SolveResult
// built from the final iterate.

#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cstring>
#include <vector>

#include "mintime/call_control.hpp"
#include "mintime/solve_result.hpp"
#include "mintime/transcription.hpp"
#include "mintime/warm_start.hpp"

namespace mintime::detail {

using Ipopt::Index;
using Ipopt::Number;

/// What the NLP asks: the problem itself, or FeasibleFirst's phase 1, any point meeting the
/// constraints at the start's tf held fixed (the objective a small proximal term, ½ρ‖z − start‖²
/// without tf, which keeps the KKT matrix regular).
enum class NlpPhase { Minimize, Feasibility };

// The Ipopt view of a Transcription; keeps the final iterate and multipliers.
class TranscriptionNlp final : public Ipopt::TNLP {
 public:
  TranscriptionNlp(const Transcription& t, std::vector<double> start, NlpPhase phase = NlpPhase::Minimize,
                   const PrimalDualPoint* dual_start = nullptr,
                   std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max())
      : t_(t), start_(std::move(start)), phase_(phase), dual_start_(dual_start), deadline_(deadline) {}

  // The wall-clock budget and the caller's interrupt (call_control.hpp): asking Ipopt to stop is
  // the only way in at every iteration, which is reported as the call's progress; and the
  // iterations whose KKT matrix Ipopt regularized (δ_w > 0) are counted.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iteration, Number, Number, Number, Number, Number,
                             Number regularization_size, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (regularization_size > 0.0) ++regularized_iterations_;
    report_iteration(static_cast<std::size_t>(iteration), 0);
    if (interrupt_requested()) return false;  // the caller throws Interrupted once Ipopt returns
    if (std::chrono::steady_clock::now() < deadline_) return true;
    out_of_time_ = true;
    return false;
  }
  /// True when the solve was stopped by the wall-clock budget.
  bool out_of_time() const { return out_of_time_; }
  /// Iterations Ipopt reported with a regularized KKT matrix.
  int regularized_iterations() const { return regularized_iterations_; }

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
    if (phase_ == NlpPhase::Feasibility) {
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

  // The feasibility phase minimizes ½ρ‖z − z_start‖² instead of nothing: with no
  // objective at all the KKT matrix is nearly singular and MUMPS's pivoting blew a 400-interval
  // phase 1 up to seconds per iteration; ρ small keeps it a feasibility problem.
  static constexpr double proximal = 1e-4;

  bool eval_f(Index n, const Number* x, bool, Number& value) override {
    if (phase_ == NlpPhase::Feasibility) {  // tf, held fixed, is left out (the Hessian has no tf-tf entry)
      value = 0.0;
      for (Index i = 0; i < n; ++i) {
        if (i == t_.final_time_index()) continue;
        const double d = x[i] - start_[static_cast<std::size_t>(i)];
        value += 0.5 * proximal * d * d;
      }
      return true;
    }
    value = t_.objective(x);
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    if (phase_ == NlpPhase::Feasibility) {
      for (Index i = 0; i < n; ++i)
        grad[i] = i == t_.final_time_index() ? 0.0 : proximal * (x[i] - start_[static_cast<std::size_t>(i)]);
      return true;
    }
    t_.objective_gradient(x, grad);
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    t_.constraints(x, g);
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      t_.jacobian_structure(rows, cols);
    } else {
      t_.jacobian_values(x, values);
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index, Index* rows,
              Index* cols, Number* values) override {
    if (values == nullptr) {
      t_.hessian_structure(rows, cols);
      // One entry per variable but tf (held fixed, outside the proximal term), though the
      // endpoint functions' entries may repeat a point's diagonal.
      diagonal_.clear();
      std::vector<bool> seen(static_cast<std::size_t>(t_.variable_count()), false);
      for (Index k = 0; k < t_.hessian_nonzeros(); ++k)
        if (rows[k] == cols[k] && rows[k] != t_.final_time_index() && !seen[static_cast<std::size_t>(rows[k])]) {
          seen[static_cast<std::size_t>(rows[k])] = true;
          diagonal_.push_back(k);
        }
    } else {
      const bool feasibility = phase_ == NlpPhase::Feasibility;
      t_.hessian_values(x, feasibility ? 0.0 : obj_factor, lambda, values);
      if (feasibility)
        for (const Index k : diagonal_) values[k] += obj_factor * proximal;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_l, const Number* z_u, Index m,
                         const Number*, const Number* lambda, Number objective, const Ipopt::IpoptData*,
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
  NlpPhase phase_;
  std::vector<Index> diagonal_;  // positions of the Hessian's diagonal entries
  const PrimalDualPoint* dual_start_;
  std::chrono::steady_clock::time_point deadline_;
  int regularized_iterations_ = 0;
  bool out_of_time_ = false;
  std::vector<double> solution_;
  std::vector<double> lower_multipliers_, upper_multipliers_;
  std::vector<double> multipliers_;
  double objective_ = 0.0;
};

/// The trajectory, path values and costates of SolveResult from the NLP's solution z and its
/// constraint multipliers λ (costates 0 when λ is empty).
void fill_trajectory(const Transcription& t, const std::vector<double>& z, const std::vector<double>& lambda,
                     SolveResult& r);

}  // namespace mintime::detail
