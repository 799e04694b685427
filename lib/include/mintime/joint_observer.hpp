#pragma once
// Discrete-time observers of one joint's (e, ė) from noisy angle measurements, at the controller's
// sample period Ts, predicting with the applied synthetic control v (the paper's Section 4).
//
// Model: x = (e, ė), x_{k+1} = A x_k + B v_k, y_k = C x_k + n_k with A = [1 Ts; 0 1],
// B = (Ts²/2, Ts), C = (1, 0). The estimator is the "current" form (Franklin, Powell & Workman,
// "Digital Control of Dynamic Systems", 3rd ed., 1998, §8.2):
//   predict  x̄_k = A x̂_{k−1} + B v_{k−1},   correct  x̂_k = x̄_k + L (y_k − C x̄_k),
// with error dynamics x̃_k = (I − L C) A x̃_{k−1}. The paper's continuous form (23)–(24),
// X̂̇ = AX̂ + Bv − K(Y − Ŷ), uses K = −L in this sign convention (docs/errata.md).

#include <Eigen/Core>
#include <array>
#include <complex>
#include <string_view>

#include "mintime/enum_names.hpp"

namespace mintime {

/// The observer's gain L = (l1, l2).
using ObserverGain = Eigen::Vector2d;

/// Gain that places the eigenvalues of (I − LC)A at the discrete poles z1, z2 (a real pair, or
/// a complex-conjugate pair given as z1 = conj(z2)); |z| < 1 for a stable observer.
ObserverGain luenberger_gain(double sample_period, std::complex<double> z1, std::complex<double> z2);

/// Gain for a continuous bandwidth ω (both poles at exp(−ωTs)): a critically damped observer.
ObserverGain luenberger_gain_for_bandwidth(double sample_period, double bandwidth);

/// The steady-state Kalman filter of the model above.
struct KalmanDesign {
  Eigen::Matrix2d prior_covariance;      ///< P, the a-priori error covariance: the DARE's solution
  Eigen::Matrix2d posterior_covariance;  ///< (I − LC) P
  ObserverGain gain;                     ///< L = P Cᵀ (C P Cᵀ + R)⁻¹
  int iterations;                        ///< of the Riccati recursion until it converged
  double residual;                       ///< ‖DARE(P)‖ / ‖P‖ at the solution
};

/// Solves the discrete algebraic Riccati equation P = A P Aᵀ − A P Cᵀ (C P Cᵀ + R)⁻¹ C P Aᵀ + Q
/// for R = measurement_variance and Q = q [Ts³/3 Ts²/2; Ts²/2 Ts], the discretization of white
/// acceleration noise of intensity q (rad²/s³). Throws InvalidInput for non-positive inputs and
/// std::runtime_error if the recursion does not converge.
KalmanDesign kalman_design(double sample_period, double measurement_variance, double acceleration_intensity);

/// The DARE's left side minus its right side at P, for testing a solution against its definition.
Eigen::Matrix2d riccati_residual(const Eigen::Matrix2d& p, double sample_period, double measurement_variance,
                                 double acceleration_intensity);

/// Which observer the closed loop runs on each joint, and its tuning.
enum class ObserverKind { Kalman, Luenberger };

/// The names of ObserverKind (enum_names.hpp), the default first.
constexpr std::array<EnumName<ObserverKind>, 2> enum_names(ObserverKind) {
  return {{{ObserverKind::Kalman, "kalman"}, {ObserverKind::Luenberger, "luenberger"}}};
}

/// "kalman" or "luenberger".
inline std::string_view to_string(ObserverKind kind) { return enum_name(kind); }

/// The observer design the simulation uses for both joints.
struct ObserverDesign {
  ObserverKind kind = ObserverKind::Kalman;
  /// q of the Kalman design, rad²/s³. The plant follows v up to the linearization's O(Ts²)
  /// residual, so q only sets how fast the filter forgets: 1e-3 gives a filter bandwidth of about
  /// (q/(R·Ts))^¼ ≈ 8 rad/s at the paper's noise (docs/math.md).
  double acceleration_intensity = 1e-3;
  double bandwidth = 10.0;  ///< ω of the Luenberger design (both poles at exp(−ωTs)), rad/s
};

/// The gain of `design` at sample period Ts for measurements of variance R (rad²); the Kalman
/// design needs R > 0. Throws InvalidInput naming the field.
ObserverGain observer_gain(const ObserverDesign& design, double sample_period,
                           double measurement_variance);

/// One joint's observer state.
class JointObserver {
 public:
  /// Starts at `initial` with gain L for sample period Ts.
  JointObserver(ObserverGain gain, double sample_period, Eigen::Vector2d initial = Eigen::Vector2d::Zero());
  /// Predicts with the control applied over the last sample, then corrects with measurement y;
  /// returns the new estimate (ê, ê̇). Computed as x̂ ← F x̂ + (G v + L y) with F = (I − LC)A and
  /// G = (I − LC)B precomputed: the same map, with only F x̂ on the step-to-step dependency chain.
  const Eigen::Vector2d& update(double measured_error, double applied_control) {
    const double x0 = estimate_(0), x1 = estimate_(1);
    const double u0 = g0_ * applied_control + gain_(0) * measured_error;
    const double u1 = g1_ * applied_control + gain_(1) * measured_error;
    estimate_ = Eigen::Vector2d(f00_ * x0 + f01_ * x1 + u0, f10_ * x0 + f11_ * x1 + u1);
    return estimate_;
  }
  /// The current estimate.
  [[nodiscard]] const Eigen::Vector2d& estimate() const { return estimate_; }

 private:
  ObserverGain gain_;
  double f00_, f01_, f10_, f11_, g0_, g1_;
  Eigen::Vector2d estimate_;
};

}  // namespace mintime
