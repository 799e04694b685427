#pragma once
// Reads a KKT matrix as dump_kkt.c wrote it: its lower triangle as triplets (0-based), the number
// of negative pivots MUMPS reported, and where Ipopt's constraint rows start.

#include <Eigen/Sparse>

#include <algorithm>
#include <fstream>
#include <utility>
#include <vector>

struct DumpedKkt {
  int rows = 0;
  int mumps_negative = 0;
  std::vector<Eigen::Triplet<double>> lower;  ///< in file order; duplicates are to be summed
  /// Constraint rows are constraint_start..rows−1: the longest trailing block with no
  /// off-diagonal entry inside it (the rows after the highest column of an off-diagonal entry).
  int constraint_start = 0;
};

inline DumpedKkt read_dumped_kkt(const char* path) {
  std::ifstream in(path);
  DumpedKkt kkt;
  long nz = 0;
  int info = 0;
  in >> kkt.rows >> nz >> kkt.mumps_negative >> info;
  for (long k = 0; k < nz; ++k) {
    int i = 0, j = 0;
    double v = 0;
    in >> i >> j >> v;
    if (i < j) std::swap(i, j);
    kkt.lower.emplace_back(i - 1, j - 1, v);
    if (i != j) kkt.constraint_start = std::max(kkt.constraint_start, j);  // column j − 1, block from j
  }
  return kkt;
}
