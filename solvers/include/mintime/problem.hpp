#pragma once
// A typed description of an optimal-control problem, minimum time by default:
//   minimize w_t tf + w_L ∫ L(x, u, p, t) dt + Φ(x(0), x(tf), tf, p)  subject to  ẋ = f(x, u, p, t),
//   box bounds on x, u and the static parameters p,  c_lo ≤ c(x, u, p, t) ≤ c_hi,  initial and
//   final conditions,  ψ_lo ≤ ψ(x(0), x(tf), tf, p) ≤ ψ_hi,  tf_min ≤ tf ≤ tf_max (equal: a fixed
//   final time), with t from 0 to tf. A model uses p and t only when it declares them.
//
// A user writes the dynamics once, as a template on the scalar type, in a small struct (see
// docs/examples/); make_problem() wraps it with its bounds into a Problem, which the
// transcriptions use through exact first and second derivatives from automatic differentiation.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mintime/endpoint_functions.hpp"

namespace mintime {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

/// lower ≤ value ≤ upper; either side may be infinite.
struct Bound {
  double lower = -infinity;
  double upper = infinity;
};

/// A boundary condition on one state component: fixed to a value, or free within bounds.
struct BoundaryCondition {
  double lower = -infinity;
  double upper = infinity;
  /// The component is fixed to `value`.
  static BoundaryCondition fixed(double value) { return {value, value}; }
  /// The component is free within [lower, upper].
  static BoundaryCondition free(double lower = -infinity, double upper = infinity) {
    return {lower, upper};
  }
  /// True when lower == upper.
  [[nodiscard]] bool is_fixed() const { return lower == upper; }
};

/// Everything but the dynamics and the start: bounds, boundary conditions, the final time's
/// bounds and the objective's weights.
struct ProblemBounds {
  std::vector<Bound> states;            ///< n: box bounds on x(t)
  std::vector<Bound> controls;          ///< m: box bounds on u(t)
  std::vector<Bound> path;              ///< nc: c_lo ≤ c(x, u, p, t) ≤ c_hi
  std::vector<BoundaryCondition> initial;  ///< n: x(0)
  std::vector<BoundaryCondition> final;    ///< n: x(tf)
  std::vector<Bound> endpoint;             ///< one per endpoint constraint: ψ_lo ≤ ψ(x(0), x(tf), tf, p) ≤ ψ_hi
  std::vector<Bound> parameters;           ///< one per static parameter: p_lo ≤ p ≤ p_hi
  double final_time_min = 0.0;
  double final_time_max = 100.0;     ///< equal to final_time_min: the final time is fixed
  double final_time_weight = 1.0;    ///< w_t, multiplies tf in the objective (0: no time term)
  double running_cost_weight = 1.0;  ///< w_L, multiplies ∫ L dt when the model has a running cost
};

/// Where the default guess starts (Transcription::default_guess): a start, not a bound, so it
/// stands beside a problem's ProblemBounds; a multi-start passes its own final times instead.
struct InitialGuess {
  double final_time = 1.0;  ///< within [final_time_min, final_time_max]
  /// One per static parameter, within its bounds (empty: the bound_middle of each).
  std::vector<double> parameters = {};
};

/// Pointwise functions of z = (x, u, p, t) and their exact derivatives: what a transcription
/// needs. z has n + m + np components, and one more, t, when the functions are time dependent.
/// Matrices are row-major; `hessian` fills the lower triangle packed row by row.
class PointFunctions {
 public:
  virtual ~PointFunctions() = default;
  /// n, m, nc, and whether there is a running cost L.
  [[nodiscard]] virtual int state_count() const = 0;
  [[nodiscard]] virtual int control_count() const = 0;
  [[nodiscard]] virtual int path_count() const = 0;
  [[nodiscard]] virtual bool has_running_cost() const = 0;
  /// np, the static parameters z carries after u (none unless the model declares them).
  [[nodiscard]] virtual int parameter_count() const { return 0; }
  /// True when f, c or L depend on t, which z then carries last.
  [[nodiscard]] virtual bool time_dependent() const { return false; }
  /// The size of z: n + m + np (+ 1 for t).
  [[nodiscard]] int input_count() const {
    return state_count() + control_count() + parameter_count() + (time_dependent() ? 1 : 0);
  }
  /// f(z) (n), c(z) (nc), L(z) (1).
  virtual void values(const double* z, double* f, double* c, double* cost) const = 0;
  /// Values and first derivatives: jf (n × nz), jc (nc × nz), gcost (nz), nz = input_count().
  virtual void first_derivatives(const double* z, double* f, double* jf, double* c, double* jc,
                                 double* cost, double* gcost) const = 0;
  /// Lower triangle of Σ wf_i ∇²f_i + Σ wc_j ∇²c_j + wcost ∇²L at z; also jf (n × nz) and gcost
  /// (nz), which second-order automatic differentiation computes on the way (the transcription's
  /// Hessian needs them for its tf cross terms).
  virtual void weighted_hessian(const double* z, const double* wf, const double* wc, double wcost,
                                double* hessian, double* jf, double* gcost) const = 0;
};

/// A trajectory to start from: states and controls at increasing times from 0 to final_time,
/// interpolated linearly onto the collocation points, and the static parameters.
struct TrajectoryGuess {
  double final_time;
  Eigen::VectorXd times;            ///< increasing, from 0 to final_time
  Eigen::MatrixXd states;           ///< one row per time
  Eigen::MatrixXd controls;         ///< one row per time
  Eigen::VectorXd parameters = {};  ///< np values; empty: the default guess's (InitialGuess::parameters)
};

/// A problem ready to transcribe: the pointwise functions, the bounds, where to start and a name.
struct Problem {
  std::string name;
  std::shared_ptr<const PointFunctions> functions;
  ProblemBounds bounds;
  InitialGuess initial_guess;
  /// Optional: the problem's own starting trajectory for a given tf, used by the default guess
  /// instead of plain linear interpolation (e.g. the arm's torques from inverse dynamics).
  std::function<TrajectoryGuess(double final_time)> guess;
  /// True when f(x, u) is linear in (x, u) and there are no path constraints, so that the NLP's
  /// only nonlinearity is tf·f: the solver may then try Mehrotra's predictor–corrector first
  /// (IpoptOptions::mehrotra_iterations).
  bool linear_dynamics = false;
  /// Optional: ψ and Φ of the endpoints (null: neither); make_problem sets it from the model.
  std::shared_ptr<const EndpointFunctions> endpoints;
  /// n, m, nc, np, and the number of endpoint constraints.
  [[nodiscard]] int state_count() const { return functions->state_count(); }
  [[nodiscard]] int control_count() const { return functions->control_count(); }
  [[nodiscard]] int path_count() const { return functions->path_count(); }
  [[nodiscard]] int parameter_count() const { return functions->parameter_count(); }
  [[nodiscard]] int endpoint_count() const { return endpoints ? endpoints->constraint_count() : 0; }
  /// True when f, c or L depend on t.
  [[nodiscard]] bool time_dependent() const { return functions->time_dependent(); }
  /// True when the objective has a running cost: the model's L with a nonzero weight.
  [[nodiscard]] bool has_running_cost() const {
    return bounds.running_cost_weight != 0.0 && functions->has_running_cost();
  }
  /// True when the objective has a Mayer cost Φ (the model defines mayer_cost).
  [[nodiscard]] bool has_mayer_cost() const { return endpoints && endpoints->has_mayer_cost(); }
};

/// Throws InvalidInput naming the first inconsistent field: sizes that disagree with the model,
/// NaN, lower above upper, tf_min < 0, tf_max < tf_min, an initial guess outside its bounds, a
/// negative or non-finite weight, an objective with nothing in it.
void validate(const Problem& problem);

/// Why the problem is not plain autonomous minimum time (empty when it is): an objective other
/// than tf alone (w_t ≠ 1, a running cost, a Mayer cost), a fixed final time, endpoint
/// constraints, static parameters, time-dependent functions. The verifier, the switching-time
/// refinement and Pontryagin's certificate assume tf alone and f(x, u).
std::string not_minimum_time(const Problem& problem);

/// A value inside `bound` to start from: its middle when both sides are finite, else the finite
/// side's value nearest 0 (0 itself when inside), else 0.
double bound_middle(const Bound& bound);

/// Where a default guess starts parameter k: initial_guess.parameters[k], or without them the
/// bound_middle of bounds.parameters[k].
double parameter_guess(const Problem& problem, int k);

/// Throws InvalidInput naming `field` (`field.lower` or `field.upper` for a NaN side) unless
/// lower ≤ upper: the rule every Bound of a problem follows.
void validate_bound(const std::string& field, const Bound& bound);

/// Throws InvalidInput naming `field` when `functions` take static parameters or t: for the
/// integrators and checks that evaluate f(x, u) alone (arcs, certificates, closed loops).
void require_autonomous(const PointFunctions& functions, const std::string& field);

/// Throws InvalidInput naming `field` unless `guess` is a positive final time within the bounds'
/// [final_time_min, final_time_max]: the rule for InitialGuess::final_time and for every guess
/// of a multi-start.
void validate_final_time_guess(const std::string& field, double guess, const ProblemBounds& bounds);

}  // namespace mintime
