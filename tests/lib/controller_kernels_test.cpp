// The fast paths the controller and the sweeps use, against the generic code they replace.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "mintime/batched_laws.hpp"
#include "mintime/feedback_linearization.hpp"
#include "mintime/random.hpp"

namespace mintime {
namespace {

TEST(ControllerKernels, SharedTrigTorqueMatchesTheGenericTorqueTo1e14) {
  // The angle-sum identity and shared sin/cos reorder a few roundings: agreement to 1e-14
  // relative to the torque's scale (the requirement).
  RandomEngine engine(61);
  for (const CoriolisModel model : {CoriolisModel::EulerLagrange, CoriolisModel::PaperPrinted}) {
    for (int n = 0; n < 100000; ++n) {
      const ArmParameters p{uniform(engine, 0.2, 5.0), uniform(engine, 0.2, 5.0), uniform(engine, 0.3, 2.0),
                            uniform(engine, 0.3, 2.0), uniform(engine, 0.0, 15.0)};
      const Eigen::Vector2d q{uniform(engine, -std::numbers::pi, std::numbers::pi), uniform(engine, -std::numbers::pi, std::numbers::pi)};
      const Eigen::Vector2d qd{uniform(engine, -5.0, 5.0), uniform(engine, -5.0, 5.0)};
      const Eigen::Vector2d v{uniform(engine, -1.0, 1.0), uniform(engine, -1.0, 1.0)};
      const Eigen::Vector2d slow = feedback_linearization_torque<double>(p, q, qd, v, model);
      const Eigen::Vector2d fast = feedback_linearization_torque_fast(p, q, qd, v, model);
      // Scale: the largest term of (4), so that cancellation to a small torque is not held to
      // a relative bound its terms cannot meet.
      const double scale = 1.0 + inertia_matrix<double>(p, q).cwiseAbs().maxCoeff() +
                           coriolis_vector<double>(p, q, qd, model).cwiseAbs().maxCoeff() +
                           gravity_vector<double>(p, q).cwiseAbs().maxCoeff();
      ASSERT_LE((fast - slow).cwiseAbs().maxCoeff(), 1e-14 * scale) << q.transpose();
    }
  }
}

TEST(ControllerKernels, BatchedLawAndTimeToGoMatchTheScalarOnes) {
  RandomEngine engine(62);
  const std::size_t count = 100000;
  std::vector<double> x1(count), x2(count), v(count), t(count);
  const ControlBounds b{-1.7, 0.6};
  for (std::size_t i = 0; i < count; ++i) {
    x1[i] = uniform(engine, -4.0, 4.0);
    x2[i] = uniform(engine, -3.0, 3.0);
  }
  // Points on the curve and the origin, where the law's special cases live.
  x1[0] = 0.0; x2[0] = 0.0;
  x1[1] = -0.5 * 1.0 / 1.7; x2[1] = 1.0;
  switching_curve_law_batch(x1.data(), x2.data(), v.data(), count, b);
  time_to_go_batch(x1.data(), x2.data(), t.data(), count, b);
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector2d x(x1[i], x2[i]);
    ASSERT_EQ(v[i], switching_curve_law(x, b)) << x.transpose();
    ASSERT_NEAR(t[i], time_to_go(x, b), 1e-14 * (1.0 + t[i])) << x.transpose();
  }
}

}  // namespace
}  // namespace mintime
