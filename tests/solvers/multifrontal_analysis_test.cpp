// The symbolic analysis of MultifrontalLdlt phase by phase (multifrontal_analysis.hpp), each on
// small patterns whose answer is worked out by hand in the comment, as QDLDL's tests do.
//   path  (tridiagonal):        x x . .      arrow-last (dense last row):  x . . x
//                               x x x .                                   . x . x
//                               . x x x                                   . . x x
//                               . . x x                                   x x x x
//   arrow-first (dense first row) is arrow-last reversed: eliminated in the identity order it
//   fills L completely.

#include "mintime/multifrontal_analysis.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

namespace mintime::multifrontal {
namespace {

struct Triplets {
  int n;
  std::vector<int> rows, cols;
};

// Off-diagonal entries given once (lower triangle), plus the diagonal.
Triplets with_diagonal(int n, std::vector<std::pair<int, int>> lower) {
  Triplets t{n, {}, {}};
  for (int i = 0; i < n; ++i) t.rows.push_back(i), t.cols.push_back(i);
  for (const auto& [i, j] : lower) t.rows.push_back(i), t.cols.push_back(j);
  return t;
}

Triplets path(int n) {
  std::vector<std::pair<int, int>> lower;
  for (int i = 1; i < n; ++i) lower.emplace_back(i, i - 1);
  return with_diagonal(n, lower);
}

Triplets arrow_last(int n) {
  std::vector<std::pair<int, int>> lower;
  for (int j = 0; j < n - 1; ++j) lower.emplace_back(n - 1, j);
  return with_diagonal(n, lower);
}

Triplets arrow_first(int n) {
  std::vector<std::pair<int, int>> lower;
  for (int i = 1; i < n; ++i) lower.emplace_back(i, 0);
  return with_diagonal(n, lower);
}

std::vector<int> identity(int n) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  return p;
}

Pattern identity_pattern(const Triplets& t) { return permuted_pattern(t.n, t.rows, t.cols, identity(t.n)); }

std::vector<int> structure(const ColumnStructures& s, int j) {
  const auto rows = s.of(j);
  std::vector<int> sorted(rows.begin(), rows.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

std::size_t factor_entries(const ColumnStructures& s) { return s.entries.size(); }

TEST(MultifrontalAnalysis, PermutedPatternKeepsTheStrictLowerTriangleByColumnsAndRows) {
  // Entries (1,0) and (2,1) given in both triangles, one of them twice: duplicates are kept.
  const std::vector<int> rows = {0, 1, 0, 2, 1, 2, 2}, cols = {0, 0, 1, 1, 2, 1, 2};
  const Pattern p = permuted_pattern(3, rows, cols, identity(3));
  EXPECT_EQ(p.lower_start, (std::vector<int>{0, 2, 5, 5}));
  EXPECT_EQ(p.lower, (std::vector<int>{1, 1, 2, 2, 2}));
  EXPECT_EQ(p.upper_start, (std::vector<int>{0, 0, 2, 5}));
  EXPECT_EQ(p.upper, (std::vector<int>{0, 0, 1, 1, 1}));
  // Reversed (position[i] = 2 − i): (1,0) becomes (1,2), i.e. column 1 row 2; (2,1) becomes (0,1).
  const Pattern r = permuted_pattern(3, rows, cols, {2, 1, 0});
  EXPECT_EQ(r.lower_start, (std::vector<int>{0, 3, 5, 5}));
  EXPECT_EQ(r.lower, (std::vector<int>{1, 1, 1, 2, 2}));
}

TEST(MultifrontalAnalysis, EliminationTreesOfPathArrowAndDiagonal) {
  // parent[j] = the first row below j in column j of L.
  EXPECT_EQ(elimination_tree(identity_pattern(path(4))), (std::vector<int>{1, 2, 3, -1}));
  EXPECT_EQ(elimination_tree(identity_pattern(arrow_last(4))), (std::vector<int>{3, 3, 3, -1}));
  // Column 0 couples to every row; eliminating it fills the rest, so the tree is a chain.
  EXPECT_EQ(elimination_tree(identity_pattern(arrow_first(4))), (std::vector<int>{1, 2, 3, -1}));
  EXPECT_EQ(elimination_tree(identity_pattern(with_diagonal(3, {}))), (std::vector<int>{-1, -1, -1}));
}

TEST(MultifrontalAnalysis, ColumnStructuresIncludeTheFill) {
  const Pattern first = identity_pattern(arrow_first(4));
  const ColumnStructures s = column_structures(first, elimination_tree(first));
  EXPECT_EQ(structure(s, 0), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(structure(s, 1), (std::vector<int>{2, 3}));  // (2,1) and (3,1) are fill
  EXPECT_EQ(structure(s, 2), (std::vector<int>{3}));
  EXPECT_TRUE(structure(s, 3).empty());
  EXPECT_EQ(factor_entries(s), 6u);  // n(n − 1)/2: L is full
  const Pattern last = identity_pattern(arrow_last(4));
  const ColumnStructures t = column_structures(last, elimination_tree(last));
  for (int j = 0; j < 3; ++j) EXPECT_EQ(structure(t, j), (std::vector<int>{3})) << j;
  EXPECT_EQ(factor_entries(t), 3u);  // no fill
}

TEST(MultifrontalAnalysis, MinimumDegreeEliminatesTheArrowWithoutFill) {
  // The star's centre has the largest degree until the end, so AMD leaves it to (one of) the last
  // two places: no fill, 4 entries in L, against the full 10 of the identity order.
  const Triplets star = arrow_first(5);
  const Ordering o = minimum_degree_ordering(star.n, star.rows, star.cols);
  ASSERT_EQ(o.order.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(o.position[o.order[k]], k);  // inverse permutations
  EXPECT_GE(o.position[0], 3);
  const Pattern p = permuted_pattern(star.n, star.rows, star.cols, o.position);
  EXPECT_EQ(factor_entries(column_structures(p, elimination_tree(p))), 4u);
  const Pattern natural = identity_pattern(star);
  EXPECT_EQ(factor_entries(column_structures(natural, elimination_tree(natural))), 10u);
}

TEST(MultifrontalAnalysis, FundamentalSupernodesJoinChainsWhoseStructuresNest) {
  // Path: |struct| = 1, 1, 1, 0, so only columns 2 and 3 nest: {0}, {1}, {2, 3}.
  const Pattern p = identity_pattern(path(4));
  const std::vector<int> parent = elimination_tree(p);
  const Supernodes s = fundamental_supernodes(parent, column_structures(p, parent));
  EXPECT_EQ(s.columns, (std::vector<std::vector<int>>{{0}, {1}, {2, 3}}));
  EXPECT_EQ(s.of_column, (std::vector<int>{0, 1, 2, 2}));
  EXPECT_EQ(s.parent, (std::vector<int>{1, 2, -1}));
  // Arrow-first fills L completely: one dense front of all four columns.
  const Pattern f = identity_pattern(arrow_first(4));
  const std::vector<int> chain = elimination_tree(f);
  EXPECT_EQ(fundamental_supernodes(chain, column_structures(f, chain)).columns,
            (std::vector<std::vector<int>>{{0, 1, 2, 3}}));
}

TEST(MultifrontalAnalysis, AmalgamationMergesSmallChildrenIntoSmallParents) {
  const Pattern p = identity_pattern(path(4));
  const std::vector<int> parent = elimination_tree(p);
  const ColumnStructures c = column_structures(p, parent);
  // nemin 4: {0} into {1} (both 1 column), then {0, 1} into {2, 3} (2 and 2 < 4): one front.
  Supernodes all = fundamental_supernodes(parent, c);
  EXPECT_EQ(amalgamate(all, 4), (std::vector<int>{1, 2, -1}));
  EXPECT_EQ(all.columns[2], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(all.columns[0].empty() && all.columns[1].empty());
  EXPECT_EQ(representative({1, 2, -1}, 0), 2);
  // nemin 2: {0} into {1}; {0, 1} has 2 columns, not fewer than 2, so it stays.
  Supernodes some = fundamental_supernodes(parent, c);
  EXPECT_EQ(amalgamate(some, 2), (std::vector<int>{1, -1, -1}));
  EXPECT_EQ(some.columns[1], (std::vector<int>{0, 1}));
  // nemin 1: nothing has fewer than one column.
  Supernodes none = fundamental_supernodes(parent, c);
  EXPECT_EQ(amalgamate(none, 1), (std::vector<int>{-1, -1, -1}));
}

TEST(MultifrontalAnalysis, PostorderPutsChildrenBeforeTheirParent) {
  // Arrow-last: supernodes {0}, {1}, {2, 3}; {0} and {1} are children of {2, 3}.
  const Pattern p = identity_pattern(arrow_last(4));
  const std::vector<int> parent = elimination_tree(p);
  Supernodes s = fundamental_supernodes(parent, column_structures(p, parent));
  ASSERT_EQ(s.parent, (std::vector<int>{2, 2, -1}));
  const AssemblyTree tree = postorder(s, amalgamate(s, 1));
  EXPECT_EQ(tree.fronts, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(tree.children, (std::vector<int>{0, 0, 2}));
  EXPECT_EQ(tree.front_of, (std::vector<int>{0, 1, 2}));
  // Two independent blocks (a forest): each root's subtree is contiguous, in root order.
  const Triplets forest = with_diagonal(4, {{1, 0}, {3, 2}});
  const Pattern q = identity_pattern(forest);
  const std::vector<int> forest_parent = elimination_tree(q);
  EXPECT_EQ(forest_parent, (std::vector<int>{1, -1, 3, -1}));
  Supernodes fs = fundamental_supernodes(forest_parent, column_structures(q, forest_parent));
  EXPECT_EQ(fs.columns, (std::vector<std::vector<int>>{{0, 1}, {2, 3}}));
  const AssemblyTree ft = postorder(fs, amalgamate(fs, 1));
  EXPECT_EQ(ft.fronts, (std::vector<int>{0, 1}));
  EXPECT_EQ(ft.children, (std::vector<int>{0, 0}));
}

}  // namespace
}  // namespace mintime::multifrontal
