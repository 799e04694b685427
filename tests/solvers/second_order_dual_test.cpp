// SecondOrderDual against Eigen's AutoDiff nested in itself (forward over forward), an
// independent implementation of the same derivatives: every operator and function, at random
// points, value, gradient and Hessian equal to rounding.

#include "mintime/second_order_dual.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <string>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/random.hpp"
#include "scalar_functions.hpp"

namespace mintime {
namespace {

using testing::functions;
using testing::N;
using testing::Nested;
using Dual = SecondOrderDual<N>;

TEST(SecondOrderDual, MatchesNestedAutoDiffForEveryOperation) {
  RandomEngine rng(20261214);  // seeded: the same 200 points every run
  for (int trial = 0; trial < 200; ++trial) {
    const double z[N] = {uniform(rng, 0.2, 0.8), uniform(rng, 0.5, 2.0), uniform(rng, 0.5, 2.0)};
    Dual d[N];
    Nested e[N];
    for (int i = 0; i < N; ++i) {
      d[i] = Dual::variable(z[i], i);
      e[i] = testing::nested_variable(z[i], i);
    }
    const auto ours = functions<Dual>(d[0], d[1], d[2]);
    const auto theirs = functions<Nested>(e[0], e[1], e[2]);
    ASSERT_EQ(ours.size(), theirs.size());
    for (std::size_t f = 0; f < ours.size(); ++f) {
      const Dual& x = ours[f].second;
      const Nested& y = theirs[f].second;
      const double scale = 1.0 + std::abs(y.value().value());
      EXPECT_NEAR(x.value(), y.value().value(), 1e-13 * scale) << ours[f].first;
      for (int r = 0; r < N; ++r) {
        EXPECT_NEAR(x.gradient()(r), y.value().derivatives()(r), 1e-12 * scale) << ours[f].first << " d/dz" << r;
        for (int c = 0; c < N; ++c)
          EXPECT_NEAR(x.hessian(r, c), y.derivatives()(r).derivatives()(c), 1e-11 * scale)
              << ours[f].first << " d2/dz" << r << "dz" << c;
      }
    }
  }
}

TEST(SecondOrderDual, KnownDerivativesAndEigenMatrices) {
  // f = x0² x1 at (3, 2): ∇f = (2 x0 x1, x0²) = (12, 9), ∇²f = [[2 x1, 2 x0], [2 x0, 0]] = [[4, 6], [6, 0]];
  // through an Eigen 2-vector dot product, which needs NumTraits and the mixed double products.
  using D2 = SecondOrderDual<2>;
  Eigen::Matrix<D2, 2, 1> v;
  v << D2::variable(3.0, 0), D2::variable(2.0, 1);
  const Eigen::Matrix<double, 2, 1> w(1.0, 0.0);
  const D2 f = v(0) * v(0) * v(1) * w.cast<D2>().dot(Eigen::Matrix<D2, 2, 1>(D2(1.0), D2(0.0)));
  EXPECT_DOUBLE_EQ(f.value(), 18.0);
  EXPECT_DOUBLE_EQ(f.gradient()(0), 12.0);
  EXPECT_DOUBLE_EQ(f.gradient()(1), 9.0);
  EXPECT_DOUBLE_EQ(f.hessian(0, 0), 4.0);
  EXPECT_DOUBLE_EQ(f.hessian(1, 0), 6.0);
  EXPECT_DOUBLE_EQ(f.hessian(0, 1), 6.0);
  EXPECT_DOUBLE_EQ(f.hessian(1, 1), 0.0);
  const Eigen::Matrix<D2, 2, 1> scaled = 2.0 * v;  // double ⊙ dual inside an Eigen expression
  EXPECT_DOUBLE_EQ(scaled(1).gradient()(1), 2.0);
  EXPECT_DOUBLE_EQ(min(v(0), v(1)).value(), 2.0);
  EXPECT_DOUBLE_EQ(max(v(0), v(1)).gradient()(0), 1.0);
  EXPECT_DOUBLE_EQ(abs(-v(0)).gradient()(0), 1.0);
  // atan, which Eigen's AutoDiff lacks: at 2, atan' = 1/(1 + x²) = 1/5, atan'' = −2x/(1 + x²)² = −4/25.
  const D2 t = atan(v(1));
  EXPECT_DOUBLE_EQ(t.value(), std::atan(2.0));
  EXPECT_DOUBLE_EQ(t.gradient()(1), 0.2);
  EXPECT_DOUBLE_EQ(t.hessian(1, 1), -0.16);
  EXPECT_DOUBLE_EQ(t.hessian(0, 0), 0.0);
  // pow at 0, where x^(p−2) is infinite for p < 2: x^1.5 is 0 with slope 0 there (not 0·∞ = NaN),
  // and its second derivative 0.75 x^−0.5 is infinite, as it is.
  const D2 root = pow(D2::variable(0.0, 0), 1.5);
  EXPECT_DOUBLE_EQ(root.value(), 0.0);
  EXPECT_DOUBLE_EQ(root.gradient()(0), 0.0);
  EXPECT_TRUE(std::isinf(root.hessian(0, 0)));
  const D2 square = pow(D2::variable(0.0, 0), 2.0);
  EXPECT_DOUBLE_EQ(square.hessian(0, 0), 2.0);
}

// A model's powers: `using std::pow;` then `pow(…)`, which finds the AD scalars' overloads by
// argument-dependent lookup (std::pow names only the arithmetic types' overloads, and adding
// overloads to std is not allowed). Integer and fractional exponents, through all three scalars.
struct PowerModel {
  static constexpr int state_count = 2;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 2, 1> dynamics(const Eigen::Matrix<S, 2, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    using std::pow;
    return {pow(x(1), 3), pow(x(0), 0.5) * u(0)};
  }
};

TEST(SecondOrderDual, AModelWritesPowersByArgumentDependentLookup) {
  // z = (x1, x2, u) = (4, 2, 3): f = (x2³, √x1·u) = (8, 6); ∂f1/∂x2 = 3x2² = 12; ∂f2/∂x1 =
  // u/(2√x1) = 0.75, ∂f2/∂u = √x1 = 2; with weights (1, 1) the Hessian's lower triangle has
  // ∂²/∂x1² = −u/(4 x1^1.5) = −0.09375, ∂²/∂x2² = 6x2 = 12, ∂²/∂u∂x1 = 1/(2√x1) = 0.25.
  const Problem p = make_problem("powers", PowerModel{}, {});
  const double z[3] = {4.0, 2.0, 3.0};
  double f[2], jf[6], c[1], jc[3], cost, gcost[3];
  p.functions->first_derivatives(z, f, jf, c, jc, &cost, gcost);
  EXPECT_DOUBLE_EQ(f[0], 8.0);
  EXPECT_DOUBLE_EQ(f[1], 6.0);
  const double expected_jf[6] = {0.0, 12.0, 0.0, 0.75, 0.0, 2.0};
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(jf[k], expected_jf[k]) << k;
  const double w[2] = {1.0, 1.0};
  double hessian[6], jf2[6], gcost2[3];
  p.functions->weighted_hessian(z, w, nullptr, 0.0, hessian, jf2, gcost2);
  const double expected_hessian[6] = {-0.09375, 0.0, 12.0, 0.25, 0.0, 0.0};  // (0,0) (1,0) (1,1) (2,0) (2,1) (2,2)
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(hessian[k], expected_hessian[k]) << k;
}

}  // namespace
}  // namespace mintime
