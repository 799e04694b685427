#pragma once
// Direct collocation of a Problem on a mesh of N intervals with free final time, as a sparse NLP.
//
// Variables z = (x_p, u_p for each collocation point p in time order, the static parameters, tf),
// tf last. Points are the N + 1
// nodes (trapezoidal), or the nodes and the N interval midpoints (Hermite–Simpson, separated
// form: midpoint states and controls are variables). With h_k = τ_k tf (τ_k the mesh fractions):
//   trapezoidal     x_{k+1} − x_k − h_k (f_k + f_{k+1})/2 = 0
//   Simpson         x_{k+1} − x_k − h_k (f_k + 4 f_m + f_{k+1})/6 = 0
//   Hermite         x_m − (x_k + x_{k+1})/2 − h_k (f_k − f_{k+1})/8 = 0
// (Betts, "Practical Methods for Optimal Control Using Nonlinear Programming", 2nd ed., 2010,
// §4.6), each row divided by τ_k (defect_scale). The point functions see z_p = (x_p, u_p, p, t_p)
// with t_p = tf·(t/tf of point p). Each defect depends only on its own interval's points, the
// parameters and tf; path constraints only on their point, the parameters (and tf, when they
// depend on t); endpoint constraints ψ(x_0, x_last, tf, p) and a Mayer cost Φ only on the first
// and last points, p and tf. Derivatives are exact: the PointFunctions' and EndpointFunctions' AD
// Jacobians and Hessians, assembled with the chain rule through t_p.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "mintime/enum_names.hpp"
#include "mintime/problem.hpp"

namespace mintime {

/// The collocation scheme.
enum class CollocationMethod { Trapezoidal, HermiteSimpson };

/// The names of CollocationMethod (enum_names.hpp), the default first.
constexpr std::array<EnumName<CollocationMethod>, 2> enum_names(CollocationMethod) {
  return {{{CollocationMethod::Trapezoidal, "trapezoidal"}, {CollocationMethod::HermiteSimpson, "hermite-simpson"}}};
}

/// "trapezoidal" or "hermite-simpson".
inline std::string_view to_string(CollocationMethod method) { return enum_name(method); }

/// The mesh: N intervals, uniform unless fractions (positive, summing to 1) are given.
struct MeshOptions {
  CollocationMethod method = CollocationMethod::Trapezoidal;
  int intervals = 100;
  std::vector<double> fractions;  ///< τ_k; empty means uniform 1/N
};

/// The NLP of one problem on one mesh: sizes, bounds, sparsity, and exact evaluation.
class Transcription {
 public:
  /// Validates the problem and the mesh (InvalidInput naming the field).
  Transcription(Problem problem, MeshOptions mesh);

  [[nodiscard]] const Problem& problem() const { return problem_; }
  [[nodiscard]] CollocationMethod method() const { return mesh_.method; }
  [[nodiscard]] int intervals() const { return mesh_.intervals; }
  /// τ_k of each interval.
  [[nodiscard]] const std::vector<double>& fractions() const { return fractions_; }

  /// Collocation points: N + 1 (trapezoidal) or 2N + 1 (Hermite–Simpson), in time order.
  [[nodiscard]] int point_count() const { return static_cast<int>(point_fraction_.size()); }
  /// t/tf of point p.
  [[nodiscard]] double point_fraction(int p) const { return point_fraction_[static_cast<std::size_t>(p)]; }
  /// True for mesh nodes, false for Hermite–Simpson midpoints.
  [[nodiscard]] bool is_node(int p) const;
  /// Index of x_p[i], u_p[j], the static parameter k and tf (the last variable) in z.
  [[nodiscard]] int state_index(int p, int i) const { return p * nz_ + i; }
  [[nodiscard]] int control_index(int p, int j) const { return p * nz_ + n_ + j; }
  [[nodiscard]] int parameter_index(int k) const { return point_count() * nz_ + k; }
  [[nodiscard]] int final_time_index() const { return point_count() * nz_ + np_; }
  /// The point functions' input at point p, (x_p, u_p, parameters, t_p), from z
  /// (PointFunctions::input_count values).
  [[nodiscard]] std::vector<double> point_input(const double* z, int p) const;

  [[nodiscard]] int variable_count() const { return final_time_index() + 1; }
  /// Defect rows first (per interval: trapezoidal; or Simpson then Hermite), then path rows
  /// (per point), then the endpoint constraints.
  [[nodiscard]] int constraint_count() const;
  /// The first endpoint constraint's row.
  [[nodiscard]] int endpoint_row() const;
  /// The index in z of component a of the endpoints e = (x_0, x_last, p, tf), and e gathered from z.
  [[nodiscard]] int endpoint_variable(int a) const;
  [[nodiscard]] std::vector<double> endpoint_values(const double* z) const;
  /// Rows of the defects of interval k (n rows from this one; Hermite–Simpson: Simpson rows).
  [[nodiscard]] int defect_row(int interval) const;
  /// Each defect row of interval k is stored multiplied by 1/τ_k (a difference quotient rather
  /// than a difference), which keeps rows of every interval at the size of f and made Ipopt
  /// converge from far more starts; multipliers of the unscaled defect are this times Ipopt's.
  [[nodiscard]] double defect_scale(int interval) const;
  [[nodiscard]] int jacobian_nonzeros() const { return static_cast<int>(jac_rows_.size()); }
  [[nodiscard]] int hessian_nonzeros() const { return static_cast<int>(hess_rows_.size()); }

  void variable_bounds(double* lower, double* upper) const;
  void constraint_bounds(double* lower, double* upper) const;
  /// Row and column of every Jacobian / lower-triangle Hessian nonzero.
  void jacobian_structure(int* rows, int* cols) const;
  void hessian_structure(int* rows, int* cols) const;

  [[nodiscard]] double objective(const double* z) const;
  void objective_gradient(const double* z, double* gradient) const;
  void constraints(const double* z, double* values) const;
  void jacobian_values(const double* z, double* values) const;
  /// σ ∇²(objective) + Σ μ_r ∇²(constraint r), lower triangle, in hessian_structure order.
  void hessian_values(const double* z, double objective_factor, const double* multipliers,
                      double* values) const;

  /// The problem's own guess (Problem::guess) at `final_time` when it has one; otherwise
  /// controls at the middle of their bounds (0 when unbounded), states by linear interpolation
  /// between the boundary conditions (free ones: the middle of their bounds, or of the state
  /// bounds, or 0), except components whose final condition is free and unbounded, which follow
  /// the dynamics from x(0) under those controls (where a constant 0 can make a control's
  /// Jacobian column vanish); parameters at InitialGuess::parameters, or the middle of
  /// their bounds; tf = final_time; clipped
  /// into the bounds. A multi-start calls it once per guess on one transcription.
  [[nodiscard]] std::vector<double> default_guess(double final_time) const;
  /// default_guess at the problem's InitialGuess::final_time.
  [[nodiscard]] std::vector<double> default_guess() const { return default_guess(problem_.initial_guess.final_time); }
  /// A caller's trajectory on the points, clipped into the bounds.
  [[nodiscard]] std::vector<double> guess_from(const TrajectoryGuess& trajectory) const;

  /// Largest violation of the constraints (defects unscaled, in state units) and the variable
  /// bounds at z.
  [[nodiscard]] double max_violation(const double* z) const;

 private:
  struct Term {
    int point;
    double coefficient;
  };
  struct DefectBlock {
    int interval;
    int row;
    std::vector<Term> linear;  // Σ α x_p
    std::vector<Term> dynamics;  // − tf τ_k Σ β f(z_p)
    std::vector<int> points;   // distinct points, in Jacobian order
  };

  [[nodiscard]] double row_scale(const DefectBlock& block) const;
  void build_points();
  void build_blocks();
  void build_sparsity();
  // The default guess's free, unbounded final components replaced by a rollout of the dynamics.
  void roll_out_free_states(std::vector<double>& z) const;
  // z_p for the point functions: into `buffer` (input_count values), or z's own (x_p, u_p) when
  // the functions take neither parameters nor t.
  const double* input(const double* z, int p, std::vector<double>& buffer) const;

  Problem problem_;
  MeshOptions mesh_;
  std::vector<double> fractions_;
  std::vector<double> point_fraction_;
  std::vector<double> quadrature_;  // running-cost weight of each point (Σ = 1)
  std::vector<DefectBlock> blocks_;
  int n_, m_, nc_, nz_, ne_, nk_;  // nz_ = n + m, ne_ = 2n + np + 1 endpoint variables, nk_ endpoint constraints
  int np_, ny_;                    // parameters, and the point functions' input size (nz_ + np_ + 1 with t)
  bool timed_;
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<int> hess_rows_, hess_cols_;
};

}  // namespace mintime
