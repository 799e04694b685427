// Observers of (e, ė): pole placement, the Kalman gain against its defining Riccati equation and
// against the error covariance a seeded noisy simulation actually shows.

#include "mintime/joint_observer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mintime/error.hpp"
#include "mintime/random.hpp"

namespace mintime {
namespace {

Eigen::Matrix2d error_dynamics(const ObserverGain& l, double ts) {
  Eigen::Matrix2d a;
  a << 1.0, ts, 0.0, 1.0;
  Eigen::Matrix2d i_lc = Eigen::Matrix2d::Identity();
  i_lc(0, 0) -= l(0);
  i_lc(1, 0) -= l(1);
  return i_lc * a;
}

TEST(JointObserver, LuenbergerGainPlacesThePoles) {
  const double ts = 1e-3;
  for (const auto& [z1, z2] : {std::pair<std::complex<double>, std::complex<double>>{0.9, 0.95},
                               {{0.97, 0.02}, {0.97, -0.02}},
                               {0.5, 0.5}}) {
    const Eigen::Matrix2d e = error_dynamics(luenberger_gain(ts, z1, z2), ts);
    const Eigen::Vector2cd poles = e.eigenvalues();
    // Both orders: compare the symmetric functions, sum and product.
    EXPECT_NEAR((poles(0) + poles(1)).real(), (z1 + z2).real(), 1e-9);
    EXPECT_NEAR((poles(0) * poles(1)).real(), (z1 * z2).real(), 1e-12);
  }
  EXPECT_THROW(luenberger_gain(ts, {0.9, 0.1}, {0.8, 0.1}), InvalidInput);
}

TEST(JointObserver, KalmanGainSolvesTheRiccatiEquationAndStabilizes) {
  // R: the variance of uniform noise on ±0.03 rad is 0.03²/3.
  const double ts = 1e-3, r = 0.03 * 0.03 / 3.0;
  for (const double q : {1e-4, 1.0, 100.0}) {
    const KalmanDesign k = kalman_design(ts, r, q);
    EXPECT_LT(riccati_residual(k.prior_covariance, ts, r, q).cwiseAbs().maxCoeff(),
              1e-12 * k.prior_covariance.cwiseAbs().maxCoeff());
    EXPECT_GT(k.prior_covariance.determinant(), 0.0);
    EXPECT_GT(k.prior_covariance(0, 0), 0.0);
    const Eigen::Vector2cd poles = error_dynamics(k.gain, ts).eigenvalues();
    EXPECT_LT(std::abs(poles(0)), 1.0);
    EXPECT_LT(std::abs(poles(1)), 1.0);
  }
}

TEST(JointObserver, KalmanCovarianceIsWhatASeededSimulationShows) {
  // A double integrator driven by white acceleration noise of intensity q (discretized exactly
  // as Q) and measured with Gaussian noise of variance R: after the transient the estimation
  // error's covariance is the posterior covariance. 2e5 samples, correlated over ~1/(1 − |z|)
  // steps: the sample variance is good to a few percent; 10% allowed.
  const double ts = 1e-3, r = 3e-4, q = 1.0;
  const KalmanDesign k = kalman_design(ts, r, q);
  RandomEngine engine(81);
  const auto gaussian = [&] {  // Box–Muller on the portable uniform draw
    const double u1 = uniform(engine, 1e-300, 1.0), u2 = uniform(engine, 0.0, 1.0);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.141592653589793 * u2);
  };
  const Eigen::LLT<Eigen::Matrix2d> chol(
      (Eigen::Matrix2d() << ts * ts * ts / 3.0, ts * ts / 2.0, ts * ts / 2.0, ts).finished() * q);
  const Eigen::Matrix2d lower = chol.matrixL();
  Eigen::Vector2d x(0.0, 0.0);
  JointObserver observer(k.gain, ts);
  Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
  const int warmup = 20000, samples = 200000;
  for (int i = 0; i < warmup + samples; ++i) {
    const Eigen::Vector2d w = lower * Eigen::Vector2d(gaussian(), gaussian());
    x = Eigen::Vector2d(x(0) + ts * x(1), x(1)) + w;  // v = 0
    const Eigen::Vector2d error = x - observer.update(x(0) + std::sqrt(r) * gaussian(), 0.0);
    if (i >= warmup) sum += error * error.transpose();
  }
  const Eigen::Matrix2d empirical = sum / samples;
  EXPECT_NEAR(empirical(0, 0), k.posterior_covariance(0, 0), 0.1 * k.posterior_covariance(0, 0));
  EXPECT_NEAR(empirical(1, 1), k.posterior_covariance(1, 1), 0.1 * k.posterior_covariance(1, 1));
}

TEST(JointObserver, NoiseFreeEstimateConvergesToTheTrueState) {
  const double ts = 1e-3;
  JointObserver observer(luenberger_gain_for_bandwidth(ts, 50.0), ts);
  Eigen::Vector2d x(0.3, -0.2);
  for (int i = 0; i < 2000; ++i) {  // 2 s at 50 rad/s: e^(−100) of the initial error
    const double v = std::sin(0.01 * i);
    x = Eigen::Vector2d(x(0) + ts * x(1) + 0.5 * ts * ts * v, x(1) + ts * v);
    observer.update(x(0), v);
  }
  EXPECT_LT((observer.estimate() - x).norm(), 1e-10);
}

TEST(JointObserver, BadDesignInputsNameTheField) {
  try {
    kalman_design(1e-3, -1.0, 1.0);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "measurement_variance");
  }
}

TEST(JointObserver, ARecursionThatCannotConvergeSaysForWhichInputs) {
  // q = 1e-20 against r = 3e-4: the steady state is below what double precision resolves.
  try {
    kalman_design(1e-3, 3e-4, 1e-20);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("acceleration_intensity = 1e-20"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mintime
