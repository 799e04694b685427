// MultifrontalLdlt against dense Eigen: the solution of A x = b to rounding (residual relative to
// ‖A‖‖x‖) and the inertia (negative eigenvalues from SelfAdjointEigenSolver), on seeded random
// sparse symmetric indefinite matrices and on KKT matrices of known inertia.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "mintime/multifrontal_ldlt.hpp"
#include "mintime/random.hpp"

namespace mintime {
namespace {

struct Triplets {
  int n = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;
  void add(int r, int c, double v) {
    rows.push_back(r);
    cols.push_back(c);
    values.push_back(v);
  }
  Eigen::MatrixXd dense() const {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      a(rows[k], cols[k]) += values[k];
      if (rows[k] != cols[k]) a(cols[k], rows[k]) += values[k];
    }
    return a;
  }
};

// Random symmetric pattern with about `per_row` off-diagonal entries a row, some diagonals left
// structurally zero (as the constraint rows of a KKT matrix), entries listed in either triangle.
Triplets random_symmetric(RandomEngine& rng, int n, double per_row, double zero_diagonal_fraction) {
  Triplets t;
  t.n = n;
  for (int i = 0; i < n; ++i) {
    if (uniform(rng, 0, 1) >= zero_diagonal_fraction) t.add(i, i, uniform(rng, -2, 2));
    for (int j = 0; j < i; ++j) {
      if (uniform(rng, 0, 1) < per_row / n) {
        const double v = uniform(rng, -1, 1);
        if (uniform(rng, 0, 1) < 0.5) t.add(i, j, v); else t.add(j, i, v);
      }
    }
  }
  return t;
}

// [H Jᵀ; J −δI] with H positive definite (n × n) and J (m × n) of full row rank: exactly m
// negative eigenvalues (Sylvester; Gould 1985), whatever δ ≥ 0.
Triplets kkt(RandomEngine& rng, int n, int m, double delta) {
  Triplets t;
  t.n = n + m;
  for (int i = 0; i < n; ++i) {
    t.add(i, i, uniform(rng, 2.5, 4.0));  // diagonally dominant: |off-diagonal row sum| ≤ 2
    if (i > 0) t.add(i, i - 1, uniform(rng, -1, 1));
  }
  for (int r = 0; r < m; ++r) {
    // Row r couples variables r and r + 1 (a banded, full-rank J, like a defect).
    t.add(n + r, r, uniform(rng, 0.5, 1.5));
    t.add(n + r, r + 1, uniform(rng, -1.5, -0.5));
    if (delta > 0) t.add(n + r, n + r, -delta);
  }
  return t;
}

MultifrontalLdlt analysed(const Triplets& t, const MultifrontalAnalysisOptions& options = {}) {
  MultifrontalLdlt ldlt;
  ldlt.analyze(t.n, t.rows, t.cols, options);
  return ldlt;
}

double relative_residual(const Eigen::MatrixXd& a, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  return (a * x - b).norm() / (a.norm() * x.norm() + b.norm());
}

int negative_eigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  return static_cast<int>((lambda.array() < 0).count());
}

double smallest_eigenvalue_magnitude(const Eigen::MatrixXd& a) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().cwiseAbs().minCoeff();
}

void expect_solves(const Triplets& t, RandomEngine& rng, const MultifrontalLdltOptions& o,
                   const MultifrontalAnalysisOptions& analysis = {}) {
  MultifrontalLdlt ldlt = analysed(t, analysis);
  ASSERT_EQ(ldlt.factorize(t.values, o), FactorizationStatus::Success);
  const Eigen::MatrixXd a = t.dense();
  Eigen::VectorXd b(t.n);
  for (int i = 0; i < t.n; ++i) b[i] = uniform(rng, -1, 1);
  Eigen::VectorXd x = b;
  ldlt.solve(std::span<double>(x.data(), t.n));
  // Backward stable elimination with bounded growth: residual ~ n ε ‖A‖‖x‖; 1e-9 leaves room
  // for growth up to 1e4 (the threshold bounds it by (1 + 1/u) per step).
  EXPECT_LT(relative_residual(a, x, b), 1e-9);
  EXPECT_EQ(ldlt.negative_eigenvalues(), negative_eigenvalues(a));
  EXPECT_EQ(ldlt.rank(), t.n);
}

TEST(MultifrontalLdlt, SolvesRandomIndefiniteMatricesWithTheirInertia) {
  RandomEngine rng(20261215);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(uniform(rng, 0, 60));
    const Triplets t = random_symmetric(rng, n, uniform(rng, 0.5, 6), uniform(rng, 0, 0.5));
    const Eigen::MatrixXd a = t.dense();
    // Inertia is only defined away from zero eigenvalues; keep well-conditioned draws.
    if (smallest_eigenvalue_magnitude(a) < 1e-6 * a.norm()) continue;
    ++checked;
    SCOPED_TRACE(testing::Message() << "trial " << trial << ", n = " << n);
    for (double u : {1e-8, 0.1, 0.5}) {
      for (int nemin : {1, 4, 16}) expect_solves(t, rng, {.pivot_threshold = u}, {.amalgamation = nemin});
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(MultifrontalLdlt, KktMatricesHaveOneNegativeEigenvaluePerConstraint) {
  RandomEngine rng(7);
  for (int n : {2, 5, 40, 300}) {
    for (double delta : {0.0, 1e-8}) {
      const int m = n - 1;
      const Triplets t = kkt(rng, n, m, delta);
      MultifrontalLdlt ldlt = analysed(t);
      ASSERT_EQ(ldlt.factorize(t.values), FactorizationStatus::Success);
      EXPECT_EQ(ldlt.negative_eigenvalues(), m) << "n = " << n;
      expect_solves(t, rng, {});
    }
  }
}

TEST(MultifrontalLdlt, ConstraintRowsWithZeroDiagonalNeedTwoByTwoOrDelayedPivots) {
  // [0 1; 1 0] has no acceptable 1×1 pivot at all; its eigenvalues are ±1.
  Triplets t;
  t.n = 2;
  t.add(1, 0, 1.0);
  MultifrontalLdlt ldlt = analysed(t);
  ASSERT_EQ(ldlt.factorize(t.values), FactorizationStatus::Success);
  EXPECT_EQ(ldlt.negative_eigenvalues(), 1);
  std::vector<double> x{3.0, 5.0};  // the solution swaps the entries
  ldlt.solve(x);
  EXPECT_DOUBLE_EQ(x[0], 5.0);
  EXPECT_DOUBLE_EQ(x[1], 3.0);
}

TEST(MultifrontalLdlt, SumsDuplicatesFromEitherTriangle) {
  // 2·I entered as 1 + 1 on the diagonal, and a coupling 0.5 entered as 0.25 in each triangle.
  Triplets t;
  t.n = 2;
  t.add(0, 0, 1.0);
  t.add(0, 0, 1.0);
  t.add(1, 1, 2.0);
  t.add(0, 1, 0.25);
  t.add(1, 0, 0.25);
  MultifrontalLdlt ldlt = analysed(t);
  ASSERT_EQ(ldlt.factorize(t.values), FactorizationStatus::Success);
  std::vector<double> x{2.5, 2.5};  // [2 0.5; 0.5 2] (1, 1) = (2.5, 2.5)
  ldlt.solve(x);
  EXPECT_NEAR(x[0], 1.0, 1e-15);
  EXPECT_NEAR(x[1], 1.0, 1e-15);
}

TEST(MultifrontalLdlt, ReportsSingularMatrices) {
  // A KKT matrix with two equal constraint rows (a rank-deficient J, δ = 0) is singular.
  Triplets t;
  t.n = 4;
  t.add(0, 0, 1.0);
  t.add(1, 1, 1.0);
  t.add(2, 0, 1.0);
  t.add(3, 0, 1.0);
  MultifrontalLdlt ldlt = analysed(t);
  EXPECT_EQ(ldlt.factorize(t.values), FactorizationStatus::Singular);
  EXPECT_LT(ldlt.rank(), 4);
  std::vector<double> b(4, 1.0);
  EXPECT_THROW(ldlt.solve(b), std::logic_error);
}

TEST(MultifrontalLdlt, OrdersADenseVariableLast) {
  // An arrow matrix whose first variable couples to all others: eliminated first it makes one
  // dense front of order n; a minimum-degree order eliminates it last, and no front holds more
  // than a leaf and the hub. (Eigen's AMD returned the identity when the pattern had no diagonal.)
  const int n = 200;
  Triplets t;
  t.n = n;
  t.add(0, 0, 1.0);
  for (int i = 1; i < n; ++i) {
    t.add(i, i, 4.0);
    t.add(i, 0, 1.0);
  }
  MultifrontalLdlt ldlt = analysed(t, {.amalgamation = 1});
  ASSERT_EQ(ldlt.factorize(t.values), FactorizationStatus::Success);
  EXPECT_LE(ldlt.max_front_size(), 2);
  RandomEngine rng(3);
  expect_solves(t, rng, {});
}

// The KKT matrix of a collocation-like problem: per node two states with a tiny Hessian diagonal
// (1e-6) and a control with 1, per interval two defect rows, and a final-time column coupling to
// every defect. A large threshold u rejects the states' 1×1 pivots, which then wait for their
// defect rows in a parent front.
Triplets collocation_kkt(int intervals) {
  Triplets t;
  const int variables = 3 * (intervals + 1) + 1, rows = variables + 2 * intervals;
  t.n = rows;
  for (int i = 0; i < variables; ++i) t.add(i, i, i % 3 == 2 ? 1.0 : 1e-6);
  for (int k = 0; k < intervals; ++k) {
    for (int d = 0; d < 2; ++d) {
      const int row = variables + 2 * k + d;
      t.add(row, 3 * k + d, -1.0);
      t.add(row, 3 * (k + 1) + d, 1.0);
      t.add(row, 3 * k + 2, -0.01);
      t.add(row, 3 * (k + 1) + 2, -0.01);
      t.add(row, variables - 1, 0.3);
    }
  }
  return t;
}

TEST(MultifrontalLdlt, DelayedPivotsGrowTheFactorAndMaxGrowthStopsIt) {
  const Triplets t = collocation_kkt(100);
  MultifrontalLdlt ldlt = analysed(t);
  // u = 1e-8: every pivot where the analysis put it, the factor exactly its analysed size.
  ASSERT_EQ(ldlt.factorize(t.values), FactorizationStatus::Success);
  EXPECT_EQ(ldlt.delayed_pivots(), 0);
  EXPECT_EQ(ldlt.factor_entries(), ldlt.analysed_entries());
  // u = 0.1: delays, a larger factor, the same inertia (one negative eigenvalue per defect row).
  RandomEngine rng(11);
  expect_solves(t, rng, {.pivot_threshold = 0.1});
  ASSERT_EQ(ldlt.factorize(t.values, {.pivot_threshold = 0.1}), FactorizationStatus::Success);
  EXPECT_GT(ldlt.delayed_pivots(), 0);
  EXPECT_GT(ldlt.factor_entries(), ldlt.analysed_entries());
  EXPECT_EQ(ldlt.negative_eigenvalues(), 200);
  // A limit below what the delays need stops the factorization; a limit above it does not.
  const double growth = static_cast<double>(ldlt.factor_entries()) / static_cast<double>(ldlt.analysed_entries());
  EXPECT_EQ(ldlt.factorize(t.values, {.pivot_threshold = 0.1, .max_growth = 0.99 * growth}),
            FactorizationStatus::TooLarge);
  EXPECT_EQ(ldlt.factorize(t.values, {.pivot_threshold = 0.1, .max_growth = 1.01 * growth}),
            FactorizationStatus::Success);
}

TEST(MultifrontalLdlt, RejectsBadInput) {
  MultifrontalLdlt ldlt;
  const std::vector<int> rows{0, 2}, cols{0, 0};
  EXPECT_THROW(ldlt.analyze(2, rows, cols), std::invalid_argument);  // row 2 of a 2 × 2 matrix
  ldlt.analyze(3, rows, cols);
  EXPECT_THROW((void)ldlt.factorize(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_EQ(ldlt.factorize(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}),
            FactorizationStatus::NotFinite);
}

}  // namespace
}  // namespace mintime
