// The arm's model: structure of M, inverse and forward dynamics, G and C derived again from the
// energies by automatic differentiation, energy conservation, kinematics, parameter validation.

#include "mintime/arm_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <Eigen/LU>
#include <unsupported/Eigen/AutoDiff>

#include "mintime/arm_kinematics.hpp"
#include "mintime/error.hpp"
#include "mintime/feedback_linearization.hpp"
#include "mintime/random.hpp"

namespace mintime {
namespace {

constexpr double pi = std::numbers::pi;
using AD2 = Eigen::AutoDiffScalar<Eigen::Vector2d>;

// Arms over a range of masses and lengths, so that no check passes only because m = l = 1.
ArmParameters random_arm(RandomEngine& engine) {
  return {uniform(engine, 0.2, 5.0), uniform(engine, 0.2, 5.0), uniform(engine, 0.3, 2.0),
          uniform(engine, 0.3, 2.0), uniform(engine, 0.0, 15.0)};
}

Eigen::Vector2d random_angles(RandomEngine& engine) {
  return {uniform(engine, -pi, pi), uniform(engine, -pi, pi)};
}

Eigen::Vector2d random_rates(RandomEngine& engine) {
  return {uniform(engine, -5.0, 5.0), uniform(engine, -5.0, 5.0)};
}

// θ as AD variables: ∂/∂θ1 and ∂/∂θ2.
Vector2<AD2> ad_angles(const Eigen::Vector2d& q) {
  return {AD2(q(0), 2, 0), AD2(q(1), 2, 1)};
}

TEST(ArmDynamics, InertiaMatrixIsSymmetricPositiveDefiniteWithKnownDeterminant) {
  // For point masses det M = m2 l1² l2² (m1 + m2 sin²θ2), positive for any θ.
  RandomEngine engine(21);
  for (int n = 0; n < 10000; ++n) {
    const ArmParameters p = random_arm(engine);
    const Eigen::Vector2d q = random_angles(engine);
    const Eigen::Matrix2d m = inertia_matrix<double>(p, q);
    ASSERT_EQ(m(0, 1), m(1, 0));
    const double s2 = std::sin(q(1));
    const double det = p.m2 * p.l1 * p.l1 * p.l2 * p.l2 * (p.m1 + p.m2 * s2 * s2);
    ASSERT_NEAR(m.determinant(), det, 1e-12 * det);
    ASSERT_GT(m(0, 0), 0.0);
    ASSERT_GT(det, 0.0);
  }
}

TEST(ArmDynamics, InverseOfForwardDynamicsIsIdentity) {
  RandomEngine engine(22);
  for (const CoriolisModel model : {CoriolisModel::EulerLagrange, CoriolisModel::PaperPrinted}) {
    for (int n = 0; n < 10000; ++n) {
      const ArmParameters p = random_arm(engine);
      const Eigen::Vector2d q = random_angles(engine), qd = random_rates(engine);
      const Eigen::Vector2d tau{uniform(engine, -50, 50), uniform(engine, -50, 50)};
      const Eigen::Vector2d qdd = forward_dynamics<double>(p, q, qd, tau, model);
      const Eigen::Vector2d back = inverse_dynamics<double>(p, q, qd, qdd, model);
      ASSERT_LT((back - tau).norm(), 1e-11 * (1.0 + tau.norm() + qdd.norm() * 50.0));
    }
  }
}

TEST(ArmDynamics, FeedbackLinearizationMakesEachJointADoubleIntegrator) {
  // Eq. (3)–(7): with τ from (4) and the same model, θ̈ = v.
  RandomEngine engine(23);
  for (int n = 0; n < 10000; ++n) {
    const ArmParameters p = random_arm(engine);
    const Eigen::Vector2d q = random_angles(engine), qd = random_rates(engine);
    const Eigen::Vector2d v{uniform(engine, -1, 1), uniform(engine, -1, 1)};
    const Eigen::Vector2d tau =
        feedback_linearization_torque<double>(p, q, qd, v, CoriolisModel::EulerLagrange);
    const Eigen::Vector2d qdd =
        forward_dynamics<double>(p, q, qd, tau, CoriolisModel::EulerLagrange);
    ASSERT_LT((qdd - v).norm(), 1e-10) << q.transpose();
  }
}

TEST(ArmDynamics, GravityIsTheGradientOfPotentialEnergy) {
  // G = ∂V/∂θ, with ∂V computed by automatic differentiation of potential_energy.
  RandomEngine engine(24);
  for (int n = 0; n < 1000; ++n) {
    const ArmParameters p = random_arm(engine);
    const Eigen::Vector2d q = random_angles(engine);
    const AD2 v = potential_energy<AD2>(p, ad_angles(q));
    const Eigen::Vector2d gvec = gravity_vector<double>(p, q);
    ASSERT_LT((v.derivatives() - gvec).norm(), 1e-11 * (1.0 + gvec.norm()));
  }
}

TEST(ArmDynamics, EulerLagrangeCoriolisFollowsFromKineticEnergy) {
  // Lagrange's equations give C = Ṁθ̇ − ∂KE/∂θ. ∂KE/∂θ by automatic differentiation; the
  // printed C of the paper differs from it (docs/errata.md, "The Coriolis vector").
  RandomEngine engine(25);
  double worst_printed = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const ArmParameters p = random_arm(engine);
    const Eigen::Vector2d q = random_angles(engine), qd = random_rates(engine);
    const Vector2<AD2> qd_ad(AD2(qd(0), Eigen::Vector2d::Zero()), AD2(qd(1), Eigen::Vector2d::Zero()));
    const Eigen::Vector2d dke_dq = kinetic_energy<AD2>(p, ad_angles(q), qd_ad).derivatives();
    const Eigen::Vector2d lagrange = inertia_matrix_rate<double>(p, q, qd) * qd - dke_dq;
    const Eigen::Vector2d el = coriolis_vector<double>(p, q, qd, CoriolisModel::EulerLagrange);
    const Eigen::Vector2d printed = coriolis_vector<double>(p, q, qd, CoriolisModel::PaperPrinted);
    ASSERT_LT((el - lagrange).norm(), 1e-11 * (1.0 + lagrange.norm()));
    worst_printed = std::max(worst_printed, (printed - lagrange).norm() / (1.0 + lagrange.norm()));
  }
  EXPECT_GT(worst_printed, 0.1);
}

TEST(ArmDynamics, ForwardDynamicsDerivativesFromAutoDiffMatchFiniteDifferences) {
  // The templates evaluate under AutoDiff; its Jacobian ∂θ̈/∂θ agrees with central differences to
  // their truncation error, O(h²) ≈ 1e-8 at h = 1e-5.
  RandomEngine engine(26);
  for (int n = 0; n < 200; ++n) {
    const ArmParameters p = random_arm(engine);
    const Eigen::Vector2d q = random_angles(engine), qd = random_rates(engine);
    const Eigen::Vector2d tau{uniform(engine, -20, 20), uniform(engine, -20, 20)};
    const auto constant = [](const Eigen::Vector2d& x) {
      return Vector2<AD2>(AD2(x(0), Eigen::Vector2d::Zero()), AD2(x(1), Eigen::Vector2d::Zero()));
    };
    const Vector2<AD2> qdd =
        forward_dynamics<AD2>(p, ad_angles(q), constant(qd), constant(tau), CoriolisModel::EulerLagrange);
    const double h = 1e-5;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d dq = Eigen::Vector2d::Zero();
      dq(j) = h;
      const Eigen::Vector2d fd =
          (forward_dynamics<double>(p, q + dq, qd, tau, CoriolisModel::EulerLagrange) -
           forward_dynamics<double>(p, q - dq, qd, tau, CoriolisModel::EulerLagrange)) / (2 * h);
      for (int i = 0; i < 2; ++i) {
        ASSERT_NEAR(qdd(i).value(), forward_dynamics<double>(p, q, qd, tau, CoriolisModel::EulerLagrange)(i), 1e-12 * (1 + std::abs(qdd(i).value())));
        ASSERT_NEAR(qdd(i).derivatives()(j), fd(i), 1e-5 * (1.0 + std::abs(fd(i))));
      }
    }
  }
}

// Total energy after integrating the unforced arm (τ = 0) for `duration` with RK4 at step h.
double energy_drift(const ArmParameters& p, CoriolisModel model, double duration) {
  Eigen::Vector2d q(0.3, -1.1), qd(1.5, -2.0);
  const auto energy = [&] { return kinetic_energy<double>(p, q, qd) + potential_energy<double>(p, q); };
  const double start = energy();
  const auto f = [&](const Eigen::Vector4d& x) {
    Eigen::Vector4d dx;
    dx << x.tail<2>(), forward_dynamics<double>(p, x.head<2>(), x.tail<2>(), Eigen::Vector2d::Zero(), model);
    return dx;
  };
  Eigen::Vector4d x;
  x << q, qd;
  const double h = 1e-4;
  for (int k = 0; k < static_cast<int>(duration / h); ++k) {
    const Eigen::Vector4d k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  q = x.head<2>();
  qd = x.tail<2>();
  return std::abs(energy() - start) / std::abs(start);
}

TEST(ArmDynamics, UnforcedArmConservesEnergyOnlyWithEulerLagrangeCoriolis) {
  // RK4 at h = 1e-4 over 2 s has a global error ~1e-13 relative here; the printed C, with
  // τ = 0 and g = 0, changes the kinetic energy by tens of percent (docs/errata.md, "The Coriolis vector").
  ArmParameters horizontal = ArmParameters{};
  horizontal.g = 0.0;
  EXPECT_LT(energy_drift(ArmParameters{}, CoriolisModel::EulerLagrange, 2.0), 1e-9);
  EXPECT_LT(energy_drift(horizontal, CoriolisModel::EulerLagrange, 2.0), 1e-9);
  EXPECT_GT(energy_drift(horizontal, CoriolisModel::PaperPrinted, 2.0), 1e-2);
}

TEST(ArmKinematics, ForwardKinematicsOfEquationOne) {
  // θ = 0 is straight up; θ1 = π/2 points along +x; θ2 = π folds link 2 back.
  const ArmParameters p{1.0, 1.0, 1.0, 0.5, 9.81};
  EXPECT_LT((end_effector_position<double>(p, Eigen::Vector2d(0, 0)) - Eigen::Vector2d(0, 1.5)).norm(), 1e-15);
  EXPECT_LT((end_effector_position<double>(p, Eigen::Vector2d(pi / 2, 0)) - Eigen::Vector2d(1.5, 0)).norm(), 1e-15);
  EXPECT_LT((end_effector_position<double>(p, Eigen::Vector2d(0, pi)) - Eigen::Vector2d(0, 0.5)).norm(), 1e-15);
  EXPECT_LT((elbow_position<double>(p, Eigen::Vector2d(pi, 0)) - Eigen::Vector2d(0, -1)).norm(), 1e-15);
}

TEST(ArmParameters, ValidationNamesTheField) {
  EXPECT_NO_THROW(validate(ArmParameters{}));
  const auto field_of = [](ArmParameters p, const char* prefix = "") -> std::string {
    try {
      validate(p, prefix);
    } catch (const InvalidInput& e) {
      return e.field();
    }
    return "";
  };
  ArmParameters p;
  p.m1 = -1.0;
  EXPECT_EQ(field_of(p), "m1");
  p = {};
  p.l2 = NAN;
  EXPECT_EQ(field_of(p, "plant."), "plant.l2");
  p = {};
  p.m2 = 0.0;
  EXPECT_EQ(field_of(p), "m2");
  p = {};
  p.g = -9.81;
  EXPECT_EQ(field_of(p), "g");
  p = {};
  p.l1 = INFINITY;
  EXPECT_EQ(field_of(p), "l1");
  p = {};
  p.g = 0.0;
  EXPECT_EQ(field_of(p), "");
}

}  // namespace
}  // namespace mintime
