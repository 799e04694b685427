// Factorizes dumped KKT matrices (dump_kkt.c) with Eigen's SimplicialLDLT (AMD, no pivoting)
// after making them quasidefinite: +delta on the primal rows, -delta on the constraint rows (the
// trailing diagonal block of Ipopt's augmented system). Prints, per matrix, the inertia against
// MUMPS's, the relative residual of one solve and after iterative refinement against the
// unregularized matrix (at most 10 steps), and the factorization time.
// Usage: regularized_ldlt DELTA FILE...
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "dumped_kkt.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DELTA FILE...\n", argv[0]);
    return 2;
  }
  const double delta = std::atof(argv[1]);
  for (int a = 2; a < argc; ++a) {
    const DumpedKkt kkt = read_dumped_kkt(argv[a]);
    const int n = kkt.rows, split = kkt.constraint_start;
    Eigen::SparseMatrix<double> k_matrix(n, n);
    k_matrix.setFromTriplets(kkt.lower.begin(), kkt.lower.end());
    Eigen::SparseMatrix<double> regularized = k_matrix;
    for (int i = 0; i < n; ++i) regularized.coeffRef(i, i) += i < split ? delta : -delta;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt;
    ldlt.analyzePattern(regularized);
    const auto t0 = std::chrono::steady_clock::now();
    ldlt.factorize(regularized);
    const auto t1 = std::chrono::steady_clock::now();
    int negative = 0;
    for (int i = 0; i < n; ++i) negative += ldlt.vectorD()(i) < 0;
    const Eigen::SparseMatrix<double> full = k_matrix.selfadjointView<Eigen::Lower>();
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    Eigen::VectorXd x = ldlt.solve(b);
    const double first = (full * x - b).norm() / b.norm();
    double residual = first;
    int steps = 0;
    for (; residual > 1e-14 && steps < 10; ++steps) {
      x += ldlt.solve(b - full * x);
      residual = (full * x - b).norm() / b.norm();
    }
    std::printf("%s rows=%d constraints=%d ok=%d negative=%d mumps=%d first=%.1e after %d steps %.1e factor %.0f us\n",
                argv[a], n, n - split, ldlt.info() == Eigen::Success, negative, kkt.mumps_negative, first, steps, residual,
                1e6 * std::chrono::duration<double>(t1 - t0).count());
  }
  return 0;
}
