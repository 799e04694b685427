// Dense simulation of a static-pivot block LDL^T on dumped KKT matrices (dump_kkt.c): symmetric
// Ruiz scaling (20 sweeps), each constraint row paired greedily with its largest primal neighbour
// into a 2x2 pivot (Duff and Pralet 2005 pair by matching), AMD on the graph of the pairs, 1x1
// pivots below tau * max|K| replaced by +-tau * max|K| (the row's side's sign). Prints the inertia
// against MUMPS's, the largest |L|, and the relative residual of one solve and after iterative
// refinement (at most 10 steps). Dense O(n^3): meant for small N. Usage: static_pivot_ldlt TAU FILE...
#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "dumped_kkt.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s TAU FILE...\n", argv[0]);
    return 2;
  }
  const double tau = std::atof(argv[1]);
  for (int a = 2; a < argc; ++a) {
    const DumpedKkt kkt = read_dumped_kkt(argv[a]);
    const int n = kkt.rows, split = kkt.constraint_start;
    Eigen::MatrixXd k0 = Eigen::MatrixXd::Zero(n, n);
    for (const auto& t : kkt.lower) {
      k0(t.row(), t.col()) += t.value();
      if (t.row() != t.col()) k0(t.col(), t.row()) += t.value();
    }
    Eigen::VectorXd s = Eigen::VectorXd::Ones(n);
    for (int sweep = 0; sweep < 20; ++sweep) {
      const Eigen::VectorXd r = (s.asDiagonal() * k0 * s.asDiagonal()).cwiseAbs().rowwise().maxCoeff();
      for (int i = 0; i < n; ++i) s(i) /= r(i) > 0 ? std::sqrt(r(i)) : 1.0;
    }
    const Eigen::MatrixXd k = s.asDiagonal() * k0 * s.asDiagonal();
    std::vector<int> mate(static_cast<std::size_t>(n), -1);
    for (int r = split; r < n; ++r) {
      int best = -1;
      for (int p = 0; p < split; ++p)
        if (mate[p] < 0 && k(r, p) != 0 && (best < 0 || std::abs(k(r, p)) > std::abs(k(r, best)))) best = p;
      if (best >= 0) mate[r] = best, mate[best] = r;
    }
    std::vector<int> node(static_cast<std::size_t>(n), -1);
    std::vector<std::vector<int>> members;
    for (int i = 0; i < n; ++i) {
      if (node[i] >= 0) continue;
      node[i] = static_cast<int>(members.size());
      members.push_back({i});
      if (mate[i] >= 0) node[mate[i]] = node[i], members.back().push_back(mate[i]);
    }
    const int c = static_cast<int>(members.size());
    std::vector<Eigen::Triplet<double>> pattern;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (k(i, j) != 0 || i == j) pattern.emplace_back(node[i], node[j], 1.0);
    Eigen::SparseMatrix<double> graph(c, c);
    graph.setFromTriplets(pattern.begin(), pattern.end());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> amd;
    Eigen::AMDOrdering<int>()(graph, amd);
    std::vector<int> order(static_cast<std::size_t>(c));
    for (int i = 0; i < c; ++i) order[amd.indices()[i]] = i;
    std::vector<int> perm, block;
    for (const int b : order) {
      for (const int r : members[b]) perm.push_back(r);
      block.push_back(static_cast<int>(members[b].size()));
    }
    Eigen::MatrixXd w(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) w(i, j) = k(perm[i], perm[j]);
    Eigen::MatrixXd l = Eigen::MatrixXd::Identity(n, n);
    std::vector<Eigen::Matrix2d> d(static_cast<std::size_t>(n), Eigen::Matrix2d::Zero());
    const double scale = k.cwiseAbs().maxCoeff();
    int negative = 0, perturbed = 0;
    for (int p = 0, b = 0; p < n; p += block[b], ++b) {
      const int size = block[b], rest = n - p - size;
      Eigen::Matrix2d pivot = Eigen::Matrix2d::Identity();
      pivot.topLeftCorner(size, size) = w.block(p, p, size, size);
      if (size == 1 && std::abs(pivot(0, 0)) < tau * scale) {
        pivot(0, 0) = (perm[p] < split ? 1.0 : -1.0) * tau * scale;
        ++perturbed;
      }
      if (size == 1) negative += pivot(0, 0) < 0;
      else negative += pivot.determinant() < 0 ? 1 : pivot.trace() < 0 ? 2 : 0;
      d[p] = pivot;
      if (rest == 0) continue;
      const Eigen::MatrixXd inverse = pivot.topLeftCorner(size, size).inverse();
      const Eigen::MatrixXd lp = w.block(p + size, p, rest, size) * inverse;
      l.block(p + size, p, rest, size) = lp;
      w.bottomRightCorner(rest, rest).noalias() -= lp * pivot.topLeftCorner(size, size) * lp.transpose();
    }
    const auto solve = [&](const Eigen::VectorXd& rhs) {
      Eigen::VectorXd y(n);
      for (int i = 0; i < n; ++i) y(i) = s(perm[i]) * rhs(perm[i]);
      y = l.triangularView<Eigen::UnitLower>().solve(y);
      for (int p = 0, b = 0; p < n; p += block[b], ++b)
        y.segment(p, block[b]) = d[p].topLeftCorner(block[b], block[b]).inverse() * y.segment(p, block[b]);
      y = l.transpose().triangularView<Eigen::UnitUpper>().solve(y);
      Eigen::VectorXd x(n);
      for (int i = 0; i < n; ++i) x(perm[i]) = s(perm[i]) * y(i);
      return x;
    };
    const Eigen::VectorXd rhs = Eigen::VectorXd::Random(n);
    Eigen::VectorXd x = solve(rhs);
    const double first = (k0 * x - rhs).norm() / rhs.norm();
    double residual = first;
    int steps = 0;
    for (; residual > 1e-14 && steps < 10; ++steps) {
      x += solve(rhs - k0 * x);
      residual = (k0 * x - rhs).norm() / rhs.norm();
    }
    std::printf("%s rows=%d negative=%d mumps=%d perturbed=%d max|L|=%.1e first=%.1e after %d steps %.1e\n", argv[a], n,
                negative, kkt.mumps_negative, perturbed, l.cwiseAbs().maxCoeff(), first, steps, residual);
  }
  return 0;
}
