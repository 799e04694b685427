#include "mintime/multifrontal_analysis.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <algorithm>
#include <utility>

namespace mintime::multifrontal {

Ordering minimum_degree_ordering(int n, std::span<const int> rows, std::span<const int> cols) {
  // The lower triangle with the diagonal: the self-adjoint view saves forming A + Aᵀ.
  std::vector<Eigen::Triplet<double, int>> entries;
  entries.reserve(rows.size() + static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, 1.0);
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (rows[k] != cols[k]) entries.emplace_back(std::max(rows[k], cols[k]), std::min(rows[k], cols[k]), 1.0);
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> pattern(n, n);
  pattern.setFromTriplets(entries.begin(), entries.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> permutation;
  Eigen::AMDOrdering<int>()(pattern.selfadjointView<Eigen::Lower>(), permutation);
  Ordering o{std::vector<int>(permutation.indices().data(), permutation.indices().data() + n), std::vector<int>(n)};
  for (int k = 0; k < n; ++k) o.position[o.order[k]] = k;
  return o;
}

Pattern permuted_pattern(int n, std::span<const int> rows, std::span<const int> cols,
                         const std::vector<int>& position) {
  Pattern p{n, std::vector<int>(n + 1, 0), {}, std::vector<int>(n + 1, 0), {}};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int a = position[rows[k]], b = position[cols[k]];
    if (a == b) continue;
    ++p.lower_start[std::min(a, b) + 1];
    ++p.upper_start[std::max(a, b) + 1];
  }
  for (int j = 0; j < n; ++j) {
    p.lower_start[j + 1] += p.lower_start[j];
    p.upper_start[j + 1] += p.upper_start[j];
  }
  p.lower.resize(p.lower_start[n]);
  p.upper.resize(p.upper_start[n]);
  std::vector<int> lower_next(p.lower_start.begin(), p.lower_start.end() - 1);
  std::vector<int> upper_next(p.upper_start.begin(), p.upper_start.end() - 1);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int a = position[rows[k]], b = position[cols[k]];
    if (a == b) continue;
    const int lo = std::min(a, b), hi = std::max(a, b);
    p.lower[lower_next[lo]++] = hi;
    p.upper[upper_next[hi]++] = lo;
  }
  return p;
}

std::vector<int> elimination_tree(const Pattern& pattern) {
  const int n = pattern.n;
  std::vector<int> parent(n, -1), ancestor(n, -1);
  for (int k = 0; k < n; ++k) {
    for (int e = pattern.upper_start[k]; e < pattern.upper_start[k + 1]; ++e) {
      for (int i = pattern.upper[e]; i != -1 && i < k;) {
        const int next = ancestor[i];
        ancestor[i] = k;
        if (next == -1) parent[i] = k;
        i = next;
      }
    }
  }
  return parent;
}

ColumnStructures column_structures(const Pattern& pattern, const std::vector<int>& parent) {
  const int n = pattern.n;
  std::vector<int> child_start(n + 1, 0), child_list(n);
  for (int j = 0; j < n; ++j)
    if (parent[j] >= 0) ++child_start[parent[j] + 1];
  for (int j = 0; j < n; ++j) child_start[j + 1] += child_start[j];
  {
    std::vector<int> next(child_start.begin(), child_start.end() - 1);
    for (int j = 0; j < n; ++j)
      if (parent[j] >= 0) child_list[next[parent[j]]++] = j;
  }
  ColumnStructures s{std::vector<std::size_t>(n + 1, 0), {}};
  s.entries.reserve(pattern.lower.size() * 2);
  std::vector<int> marker(n, -1);
  for (int j = 0; j < n; ++j) {
    marker[j] = j;
    auto add = [&](int i) {
      if (marker[i] != j) {
        marker[i] = j;
        s.entries.push_back(i);
      }
    };
    for (int e = pattern.lower_start[j]; e < pattern.lower_start[j + 1]; ++e) add(pattern.lower[e]);
    for (int e = child_start[j]; e < child_start[j + 1]; ++e) {
      const int c = child_list[e];
      for (std::size_t k = s.start[c]; k < s.start[c + 1]; ++k) add(s.entries[k]);  // by value: add may reallocate
    }
    s.start[j + 1] = s.entries.size();
  }
  return s;
}

Supernodes fundamental_supernodes(const std::vector<int>& parent, const ColumnStructures& structures) {
  const int n = static_cast<int>(parent.size());
  Supernodes s{std::vector<int>(n), {}, {}};
  for (int j = 0; j < n; ++j) {
    if (j > 0 && parent[j - 1] == j && structures.size(j - 1) == structures.size(j) + 1) {
      s.of_column[j] = s.of_column[j - 1];
    } else {
      s.of_column[j] = static_cast<int>(s.columns.size());
      s.columns.emplace_back();
    }
    s.columns[s.of_column[j]].push_back(j);
  }
  s.parent.assign(s.columns.size(), -1);
  for (std::size_t k = 0; k < s.columns.size(); ++k) {
    const int last = s.columns[k].back();
    if (parent[last] >= 0) s.parent[k] = s.of_column[parent[last]];
  }
  return s;
}

int representative(const std::vector<int>& merged_into, int s) {
  while (merged_into[s] >= 0) s = merged_into[s];
  return s;
}

std::vector<int> amalgamate(Supernodes& supernodes, int amalgamation) {
  const int count = static_cast<int>(supernodes.columns.size());
  std::vector<int> merged_into(count, -1);
  for (int s = 0; s < count; ++s) {
    if (supernodes.parent[s] < 0) continue;
    const int p = representative(merged_into, supernodes.parent[s]);
    std::vector<int>& child = supernodes.columns[s];
    std::vector<int>& into = supernodes.columns[p];
    // The merged front's structure is the parent's, since a child's lies in its parent's front.
    if (static_cast<int>(child.size()) < amalgamation && static_cast<int>(into.size()) < amalgamation) {
      into.insert(into.begin(), child.begin(), child.end());
      child.clear();
      merged_into[s] = p;
    }
  }
  return merged_into;
}

AssemblyTree postorder(const Supernodes& supernodes, const std::vector<int>& merged_into) {
  const int count = static_cast<int>(supernodes.columns.size());
  std::vector<std::vector<int>> tree_children(count);
  std::vector<int> roots;
  for (int s = 0; s < count; ++s) {
    if (merged_into[s] >= 0) continue;
    if (supernodes.parent[s] < 0) {
      roots.push_back(s);
    } else {
      tree_children[representative(merged_into, supernodes.parent[s])].push_back(s);
    }
  }
  AssemblyTree tree{{}, {}, std::vector<int>(count, -1)};
  std::vector<std::pair<int, std::size_t>> dfs;
  for (const int root : roots) {
    dfs.emplace_back(root, 0);
    while (!dfs.empty()) {
      auto& [s, next] = dfs.back();
      if (next < tree_children[s].size()) {
        const int c = tree_children[s][next++];
        dfs.emplace_back(c, 0);
        continue;
      }
      tree.front_of[s] = static_cast<int>(tree.fronts.size());
      tree.fronts.push_back(s);
      tree.children.push_back(static_cast<int>(tree_children[s].size()));
      dfs.pop_back();
    }
  }
  return tree;
}

}  // namespace mintime::multifrontal
