#pragma once
// ẋ = f(x, u) integrated across one arc with u held constant, by the Runge–Kutta–Fehlberg 7(8)
// pair (Fehlberg 1968; Boost.Odeint's runge_kutta_fehlberg78, used at its 8th order) at uniform
// steps, with the arc's exact sensitivities.
//
// The arc is integrated in normalized time s ∈ [0, 1], dx/ds = d·f(x, u), with the variational
// equations dΨ/ds = d·A·Ψ (A = ∂f/∂x, Ψ(0) = I) and dψ/ds = d·A·ψ + f (ψ(0) = 0) carried by the
// same steps. For an explicit Runge–Kutta method that is exactly the derivative of the discrete
// map (Hairer, Nørsett & Wanner, "Solving Ordinary Differential Equations I", 2nd ed., §II.6,
// internal differentiation), and uniform steps in s keep that map smooth in the duration d: an
// NLP on the durations sees values and derivatives that agree to rounding.

#include <Eigen/Core>
#include <vector>

#include "mintime/problem.hpp"

namespace mintime {

/// The end of one arc and, when asked for, its derivatives.
struct ArcEnd {
  Eigen::VectorXd state;                ///< x at the end of the arc
  Eigen::MatrixXd state_jacobian;       ///< ∂x_end/∂x_start (n × n); empty without sensitivities
  Eigen::VectorXd duration_derivative;  ///< ∂x_end/∂d (n); empty without sensitivities
};

/// An arc sampled at its step points: what the costate integration and the certificate need.
struct ArcPath {
  Eigen::VectorXd times;                     ///< steps + 1 times from the arc's start, 0 … d
  Eigen::MatrixXd states;                    ///< one row per time
  std::vector<Eigen::MatrixXd> step_jacobians;  ///< ∂x_{i+1}/∂x_i of each step (n × n)
};

/// Uniform-step Fehlberg 7(8) on one arc of a problem's dynamics.
class ArcIntegrator {
 public:
  /// Integrates `functions`' f (path constraints and running cost are not used); InvalidInput
  /// (field `functions`) when f takes parameters or t.
  explicit ArcIntegrator(const PointFunctions& functions) : functions_(functions) {
    require_autonomous(functions, "functions");
  }

  /// x at the end of an arc of `duration` under `control` from `start`, in `steps` uniform
  /// steps; with `sensitivities`, also ∂x_end/∂x_start and ∂x_end/∂d of the discrete map.
  [[nodiscard]] ArcEnd integrate(const Eigen::VectorXd& start, const Eigen::VectorXd& control,
                                 double duration, int steps, bool sensitivities) const;

  /// The same arc sampled at every step, with each step's state Jacobian.
  [[nodiscard]] ArcPath path(const Eigen::VectorXd& start, const Eigen::VectorXd& control,
                             double duration, int steps) const;

  /// ‖x_end(steps) − x_end(2·steps)‖∞: the error of the `steps` solution to within 1/255 of
  /// itself for an 8th-order method (step doubling).
  [[nodiscard]] double doubling_error(const Eigen::VectorXd& start, const Eigen::VectorXd& control,
                                      double duration, int steps) const;

 private:
  const PointFunctions& functions_;
};

}  // namespace mintime
