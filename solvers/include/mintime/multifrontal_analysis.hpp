#pragma once
// The phases of MultifrontalLdlt's symbolic analysis, each a function of the one before, so that
// each can be read and tested on its own (Liu, "The role of elimination trees in sparse
// factorization", SIAM J. Matrix Anal. Appl. 11, 1990; Duff and Reid 1983 for amalgamation):
//   1. fill-reducing ordering       minimum_degree_ordering
//   2. permuted pattern             permuted_pattern
//   3. elimination tree             elimination_tree
//   4. column structures of L       column_structures
//   5. fundamental supernodes       fundamental_supernodes
//   6. amalgamation                 amalgamate
//   7. postorder of the fronts      postorder
// Patterns are triplets (0-based, either triangle, duplicates allowed) of an n × n symmetric matrix.

#include <cstddef>
#include <span>
#include <vector>

namespace mintime::multifrontal {

/// A symmetric ordering: order[k] is the variable eliminated k-th, position its inverse.
struct Ordering {
  std::vector<int> order;
  std::vector<int> position;
};

/// 1. Approximate minimum degree (Amestoy, Davis and Duff 1996, Eigen's AMDOrdering) of the
/// pattern with its diagonal added, which Eigen's AMD needs (without it returned the identity).
Ordering minimum_degree_ordering(int n, std::span<const int> rows, std::span<const int> cols);

/// The strictly lower triangle of a permuted pattern, by columns and by rows, in compressed form;
/// duplicates are kept, the diagonal dropped.
struct Pattern {
  int n = 0;
  std::vector<int> lower_start, lower;  ///< column j: rows i > j in lower[lower_start[j] …]
  std::vector<int> upper_start, upper;  ///< row i: columns j < i in upper[upper_start[i] …]
};

/// 2. The pattern of P A Pᵀ for the ordering's positions.
Pattern permuted_pattern(int n, std::span<const int> rows, std::span<const int> cols, const std::vector<int>& position);

/// 3. The elimination tree: parent[j] = min{i > j : l_ij ≠ 0}, −1 for a root (Liu 1986, with
/// path compression).
std::vector<int> elimination_tree(const Pattern& pattern);

/// The row structure below the diagonal of each column of L, one after another.
struct ColumnStructures {
  std::vector<std::size_t> start;  ///< column j: entries[start[j] … start[j + 1])
  std::vector<int> entries;
  /// The rows of column j's structure (in the order found).
  [[nodiscard]] std::span<const int> of(int j) const {
    return {entries.data() + start[static_cast<std::size_t>(j)],
            entries.data() + start[static_cast<std::size_t>(j) + 1]};
  }
  /// |struct(j)|.
  [[nodiscard]] std::size_t size(int j) const {
    return start[static_cast<std::size_t>(j) + 1] - start[static_cast<std::size_t>(j)];
  }
};

/// 4. struct(j) = (pattern below j) ∪ (the children's structures) \ {j}: the symbolic
/// factorization, children before parents since parent[j] > j.
ColumnStructures column_structures(const Pattern& pattern, const std::vector<int>& parent);

/// Fronts as sets of consecutive columns of the permuted matrix.
struct Supernodes {
  std::vector<int> of_column;             ///< the supernode of each column
  std::vector<std::vector<int>> columns;  ///< each supernode's columns, in elimination order
  std::vector<int> parent;                ///< the supernode of the parent of its last column; −1: root
};

/// 5. Fundamental supernodes: column j joins column j − 1's supernode when it is that column's
/// parent and their structures nest exactly (|struct(j − 1)| = |struct(j)| + 1).
Supernodes fundamental_supernodes(const std::vector<int>& parent, const ColumnStructures& structures);

/// 6. Node amalgamation (as MA57's nemin): visiting children before parents, a supernode merges
/// into its (representative) parent while both eliminate fewer than `amalgamation` columns; its
/// columns are prepended to the parent's and its own left empty. Returns merged_into[s], the
/// supernode s merged into or −1.
std::vector<int> amalgamate(Supernodes& supernodes, int amalgamation);

/// The supernode s stands for after amalgamation: merged_into followed to its end.
int representative(const std::vector<int>& merged_into, int s);

/// The assembly tree after amalgamation, its fronts in postorder.
struct AssemblyTree {
  std::vector<int> fronts;    ///< supernodes that remain, children before parents, subtrees contiguous
  std::vector<int> children;  ///< children[k]: how many children fronts[k] has
  std::vector<int> front_of;  ///< front_of[s]: s's position in fronts, −1 for a merged supernode
};

/// 7. Postorder by depth-first search from each root in order, children in increasing order.
AssemblyTree postorder(const Supernodes& supernodes, const std::vector<int>& merged_into);

}  // namespace mintime::multifrontal
