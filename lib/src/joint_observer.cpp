#include "mintime/joint_observer.hpp"

#include <cmath>
#include <stdexcept>

#include "mintime/error.hpp"

namespace mintime {
namespace {

Eigen::Matrix2d transition(double ts) {
  Eigen::Matrix2d a;
  a << 1.0, ts, 0.0, 1.0;
  return a;
}

Eigen::Matrix2d process_noise(double ts, double q) {
  Eigen::Matrix2d m;
  m << ts * ts * ts / 3.0, ts * ts / 2.0, ts * ts / 2.0, ts;
  return q * m;
}

}  // namespace

ObserverGain luenberger_gain(double ts, std::complex<double> z1, std::complex<double> z2) {
  require_positive("sample_period", ts);
  const bool conjugate_pair = std::abs(z1 - std::conj(z2)) <= 1e-12 * (1.0 + std::abs(z1));
  const bool real_pair = std::abs(z1.imag()) <= 1e-15 && std::abs(z2.imag()) <= 1e-15;
  if (!conjugate_pair && !real_pair)
    throw InvalidInput("poles", "complex", "must be real or a complex-conjugate pair");
  // (I − LC)A = [1 − l1, Ts(1 − l1); −l2, 1 − l2 Ts]: trace 2 − l1 − l2 Ts, determinant 1 − l1.
  const double sum = (z1 + z2).real(), product = (z1 * z2).real();
  const double l1 = 1.0 - product;
  const double l2 = (2.0 - l1 - sum) / ts;
  return {l1, l2};
}

ObserverGain luenberger_gain_for_bandwidth(double ts, double bandwidth) {
  require_positive("bandwidth", bandwidth);
  const double z = std::exp(-bandwidth * ts);
  return luenberger_gain(ts, z, z);
}

Eigen::Matrix2d riccati_residual(const Eigen::Matrix2d& p, double ts, double r, double q) {
  const Eigen::Matrix2d a = transition(ts);
  const Eigen::RowVector2d c(1.0, 0.0);
  const Eigen::Vector2d apc = a * p * c.transpose();
  const double s = (c * p * c.transpose())(0, 0) + r;
  return p - (a * p * a.transpose() - apc * apc.transpose() / s + process_noise(ts, q));
}

KalmanDesign kalman_design(double ts, double r, double q) {
  require_positive("sample_period", ts);
  require_positive("measurement_variance", r);
  require_positive("acceleration_intensity", q);
  const Eigen::Matrix2d a = transition(ts), qd = process_noise(ts, q);
  const Eigen::RowVector2d c(1.0, 0.0);
  // The Riccati recursion from P = Q converges monotonically for this observable, stabilizable
  // pair (Anderson & Moore, "Optimal Filtering", 1979, §4.4); iterate to a fixed point.
  Eigen::Matrix2d p = qd;
  int k = 0;
  for (; k < 10000000; ++k) {
    const Eigen::Vector2d apc = a * p * c.transpose();
    const double s = (c * p * c.transpose())(0, 0) + r;
    const Eigen::Matrix2d next = a * p * a.transpose() - apc * apc.transpose() / s + qd;
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = 0.5 * (next + next.transpose());
    if (change <= 1e-15 * p.cwiseAbs().maxCoeff()) break;
  }
  const double residual = riccati_residual(p, ts, r, q).cwiseAbs().maxCoeff() / p.cwiseAbs().maxCoeff();
  if (!(residual <= 1e-10))
    throw NumericalFailure("the Riccati recursion of the Kalman design did not converge (relative residual " +
                           format_value(residual) + ") for acceleration_intensity = " + format_value(q) +
                           ", measurement_variance = " + format_value(r) + ", sample_period = " + format_value(ts));
  const double s = p(0, 0) + r;
  const ObserverGain l = p.col(0) / s;
  const Eigen::Matrix2d posterior = (Eigen::Matrix2d::Identity() - l * c) * p;
  return {p, posterior, l, k, residual};
}

ObserverGain observer_gain(const ObserverDesign& d, double ts, double r) {
  if (d.kind == ObserverKind::Luenberger) return luenberger_gain_for_bandwidth(ts, d.bandwidth);
  if (!(r > 0.0))
    throw InvalidInput("measurement_variance", format_value(r),
                       "must be positive for the Kalman observer (measurements without noise "
                       "need the Luenberger observer)");
  return kalman_design(ts, r, d.acceleration_intensity).gain;
}

JointObserver::JointObserver(ObserverGain gain, double ts, Eigen::Vector2d initial)
    : gain_(std::move(gain)), estimate_(std::move(initial)) {
  require_positive("sample_period", ts);
  // F = (I − LC)A and G = (I − LC)B for A = [1 Ts; 0 1], B = (Ts²/2, Ts), C = (1, 0).
  const double l1 = gain_(0), l2 = gain_(1);
  f00_ = 1.0 - l1;
  f01_ = ts * (1.0 - l1);
  f10_ = -l2;
  f11_ = 1.0 - l2 * ts;
  g0_ = (1.0 - l1) * 0.5 * ts * ts;
  g1_ = ts - l2 * 0.5 * ts * ts;
}

}  // namespace mintime
