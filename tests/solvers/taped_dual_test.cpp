// TapedDual (second-order adjoints, reverse over forward) against Eigen's AutoDiff nested in
// itself (forward over forward), an independent implementation of the same derivatives: every
// operator and function, at random points, value, gradient and Hessian equal to rounding; and the
// weighted Hessian of the built-in problems' points equal to SecondOrderDual's.

#include "mintime/taped_dual.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "mintime/arm_problems.hpp"
#include "mintime/autodiff_point_functions.hpp"
#include "mintime/random.hpp"
#include "mintime/second_order_dual.hpp"
#include "scalar_functions.hpp"

namespace mintime {
namespace {

using testing::functions;
using testing::N;
using testing::Nested;
using Taped = TapedDual<N>;

TEST(TapedDual, MatchesNestedAutoDiffForEveryOperation) {
  RandomEngine rng(20261219);  // seeded: the same 200 points every run
  Tape<N>& tape = Tape<N>::current();
  for (int trial = 0; trial < 200; ++trial) {
    const double z[N] = {uniform(rng, 0.2, 0.8), uniform(rng, 0.5, 2.0), uniform(rng, 0.5, 2.0)};
    tape.clear();
    Taped d[N];
    Nested e[N];
    for (int i = 0; i < N; ++i) {
      d[i] = Taped::variable(z[i], i);
      e[i] = testing::nested_variable(z[i], i);
    }
    const auto ours = functions<Taped>(d[0], d[1], d[2]);
    const auto theirs = functions<Nested>(e[0], e[1], e[2]);
    ASSERT_EQ(ours.size(), theirs.size());
    for (std::size_t f = 0; f < ours.size(); ++f) {
      // One sweep per function, seeded with its adjoint 1: its gradient and Hessian.
      tape.begin_sweep();
      tape.seed(ours[f].second, 1.0);
      tape.sweep();
      const Nested& y = theirs[f].second;
      const double scale = 1.0 + std::abs(y.value().value());
      EXPECT_NEAR(ours[f].second.value(), y.value().value(), 1e-13 * scale) << ours[f].first;
      for (int r = 0; r < N; ++r) {
        EXPECT_NEAR(ours[f].second.gradient()(r), y.value().derivatives()(r), 1e-12 * scale)
            << ours[f].first << " forward d/dz" << r;
        EXPECT_NEAR(tape.gradient(r), y.value().derivatives()(r), 1e-12 * scale)
            << ours[f].first << " adjoint d/dz" << r;
        for (int c = 0; c < N; ++c)
          EXPECT_NEAR(tape.hessian(r, c), y.derivatives()(r).derivatives()(c), 1e-11 * scale)
              << ours[f].first << " d2/dz" << r << "dz" << c;
      }
    }
  }
}

TEST(TapedDual, KnownDerivativesWeightedSumsAndConstants) {
  // f = x0² x1 at (3, 2): ∇f = (12, 9), ∇²f = [[2 x1, 2 x0], [2 x0, 0]] = [[4, 6], [6, 0]];
  // g = 5 x1 + 7 (linear): with weights 2 and 3, ∇(2f + 3g) = (24, 33), ∇² = 2∇²f.
  using T2 = TapedDual<2>;
  Tape<2>& tape = Tape<2>::current();
  tape.clear();
  Eigen::Matrix<T2, 2, 1> v;
  v << T2::variable(3.0, 0), T2::variable(2.0, 1);
  const T2 f = v(0) * v(0) * v(1);
  const T2 g = 5.0 * v(1) + 7.0;
  const T2 constant = T2(4.0) * T2(2.0) + 1.0;  // no node: constants are not recorded
  EXPECT_EQ(constant.index(), -1);
  EXPECT_DOUBLE_EQ(constant.value(), 9.0);
  tape.begin_sweep();
  tape.seed(f, 2.0);
  tape.seed(g, 3.0);
  tape.seed(constant, 100.0);  // ignored
  tape.sweep();
  EXPECT_DOUBLE_EQ(tape.gradient(0), 24.0);
  EXPECT_DOUBLE_EQ(tape.gradient(1), 33.0);
  EXPECT_DOUBLE_EQ(tape.hessian(0, 0), 8.0);
  EXPECT_DOUBLE_EQ(tape.hessian(1, 0), 12.0);
  EXPECT_DOUBLE_EQ(tape.hessian(0, 1), 12.0);
  EXPECT_DOUBLE_EQ(tape.hessian(1, 1), 0.0);
  // A variable seeded directly (an output that is an input, as ẋ1 = x2).
  tape.begin_sweep();
  tape.seed(v(1), 1.0);
  tape.sweep();
  EXPECT_DOUBLE_EQ(tape.gradient(1), 1.0);
  EXPECT_DOUBLE_EQ(tape.hessian(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(max(v(0), v(1)).gradient()(0), 1.0);
  EXPECT_DOUBLE_EQ(abs(-v(0)).gradient()(0), 1.0);
}

}  // namespace
}  // namespace mintime

namespace mintime {
namespace {

// The weighted Hessian Σ wf_i ∇²f_i + Σ wc_i ∇²c_i by one SecondOrderDual pass (the shipped
// method before TapedDual, itself tested against nested AutoDiff): the reference.
template <class M>
std::vector<double> second_order_dual_hessian(const M& model, const double* z, const double* wf, const double* wc) {
  constexpr int n = M::state_count, m = M::control_count, nz = n + m;
  using Dual = SecondOrderDual<nz>;
  Eigen::Matrix<Dual, n, 1> x;
  Eigen::Matrix<Dual, m, 1> u;
  for (int i = 0; i < n; ++i) x(i) = Dual::variable(z[i], i);
  for (int j = 0; j < m; ++j) u(j) = Dual::variable(z[n + j], n + j);
  const Eigen::Matrix<Dual, n, 1> f = model.template dynamics<Dual>(x, u);
  Dual sum = f(0) * wf[0];
  for (int i = 1; i < n; ++i) sum += f(i) * wf[i];
  if constexpr (requires { M::path_count; }) {
    const auto c = model.template path<Dual>(x, u);
    for (int i = 0; i < M::path_count; ++i) sum += c(i) * wc[i];
  }
  return {sum.packed_hessian().data(), sum.packed_hessian().data() + Dual::packed_size};
}

TEST(TapedDual, TheArmsPointHessiansEqualSecondOrderDualsAtRandomPoints) {
  // Both arms' models (the acceleration-bounded one with its path constraints θ̈), at seeded
  // random points and weights: the shipped AutoDiffPointFunctions against the reference, to
  // rounding of the same products in another order (1e-13 relative to the largest entry).
  RandomEngine rng(20261219);
  const ArmModel torque{ArmCase{}.arm, ArmCase{}.coriolis};
  const ArmAccelerationModel acceleration{torque};
  const Problem torque_problem = make_problem("arm-torque", torque, {});
  const Problem acceleration_problem = make_problem("arm-acceleration", acceleration, {});
  for (int trial = 0; trial < 100; ++trial) {
    double z[6], wf[4], wc[2];
    for (double& v : z) v = uniform(rng, -3.0, 3.0);
    for (double& v : wf) v = uniform(rng, -2.0, 2.0);
    for (double& v : wc) v = uniform(rng, -2.0, 2.0);
    for (const bool with_path : {false, true}) {
      const Problem& p = with_path ? acceleration_problem : torque_problem;
      const std::vector<double> reference =
          with_path ? second_order_dual_hessian(acceleration, z, wf, wc) : second_order_dual_hessian(torque, z, wf, wc);
      std::vector<double> h(21), jf(24), gcost(6);
      p.functions->weighted_hessian(z, wf, wc, 0.0, h.data(), jf.data(), gcost.data());
      double scale = 1.0;
      for (const double v : reference) scale = std::max(scale, std::abs(v));
      for (std::size_t k = 0; k < h.size(); ++k)
        EXPECT_NEAR(h[k], reference[k], 1e-13 * scale) << (with_path ? "acceleration" : "torque") << " entry " << k;
    }
  }
}

}  // namespace
}  // namespace mintime
