#include "mintime/multifrontal_ldlt.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mintime {
namespace {

// A dense square front, column-major, both triangles kept (pivot swaps then move whole rows and
// columns, and the threshold test reads a column in one stride).
struct Front {
  double* a;
  int n;
  double& operator()(int i, int j) const { return a[static_cast<std::size_t>(j) * n + i]; }
  double* column(int j) const { return a + static_cast<std::size_t>(j) * n; }
};

// Symmetric interchange of rows and columns p and q, and of their original indices.
void swap_symmetric(const Front& f, int* index, int p, int q) {
  if (p == q) return;
  std::swap_ranges(f.column(p), f.column(p) + f.n, f.column(q));
  for (int j = 0; j < f.n; ++j) std::swap(f(p, j), f(q, j));
  std::swap(index[p], index[q]);
}

// Elimination tree of the permuted pattern (Liu 1986, with path compression); upper[k] holds the
// columns i < k of row k.
std::vector<int> elimination_tree(int n, const std::vector<int>& upper_start,
                                  const std::vector<int>& upper) {
  std::vector<int> parent(n, -1), ancestor(n, -1);
  for (int k = 0; k < n; ++k) {
    for (int e = upper_start[k]; e < upper_start[k + 1]; ++e) {
      for (int i = upper[e]; i != -1 && i < k;) {
        const int next = ancestor[i];
        ancestor[i] = k;
        if (next == -1) parent[i] = k;
        i = next;
      }
    }
  }
  return parent;
}

}  // namespace

void MultifrontalLdlt::analyze(int n, std::span<const int> rows, std::span<const int> cols,
                               const MultifrontalAnalysisOptions& options) {
  if (n < 0) throw std::invalid_argument("MultifrontalLdlt: order n = " + std::to_string(n) + " < 0");
  if (rows.size() != cols.size())
    throw std::invalid_argument("MultifrontalLdlt: " + std::to_string(rows.size()) + " rows but " +
                                std::to_string(cols.size()) + " columns");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] < 0 || rows[k] >= n || cols[k] < 0 || cols[k] >= n)
      throw std::invalid_argument("MultifrontalLdlt: triplet " + std::to_string(k) + " at (" +
                                  std::to_string(rows[k]) + ", " + std::to_string(cols[k]) +
                                  ") lies outside a matrix of order " + std::to_string(n));
  }
  n_ = n;
  rows_.assign(rows.begin(), rows.end());
  cols_.assign(cols.begin(), cols.end());
  nodes_.clear();
  node_factors_.clear();
  local_.assign(n, -1);
  rank_ = negative_eigenvalues_ = max_front_ = delayed_ = 0;
  analysed_entries_ = 0;
  if (n == 0) return;

  // Approximate minimum degree on the symmetric pattern, given as its lower triangle (the
  // self-adjoint view saves forming A + Aᵀ); order[k] is the k-th variable. Eigen's AMD needs
  // every diagonal entry in the pattern (without them it returned the identity).
  std::vector<Eigen::Triplet<double, int>> pattern_entries;
  pattern_entries.reserve(rows.size() + static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) pattern_entries.emplace_back(i, i, 1.0);
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (rows[k] != cols[k])
      pattern_entries.emplace_back(std::max(rows[k], cols[k]), std::min(rows[k], cols[k]), 1.0);
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> pattern(n, n);
  pattern.setFromTriplets(pattern_entries.begin(), pattern_entries.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> permutation;
  Eigen::AMDOrdering<int>()(pattern.selfadjointView<Eigen::Lower>(), permutation);
  std::vector<int> order(permutation.indices().data(), permutation.indices().data() + n);
  std::vector<int> position(n);
  for (int k = 0; k < n; ++k) position[order[k]] = k;

  // The permuted lower pattern by columns (rows > j) and by rows (columns < i).
  std::vector<int> lower_start(n + 1, 0), upper_start(n + 1, 0);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int a = position[rows[k]], b = position[cols[k]];
    if (a == b) continue;
    ++lower_start[std::min(a, b) + 1];
    ++upper_start[std::max(a, b) + 1];
  }
  for (int j = 0; j < n; ++j) {
    lower_start[j + 1] += lower_start[j];
    upper_start[j + 1] += upper_start[j];
  }
  std::vector<int> lower(lower_start[n]), upper(upper_start[n]);
  {
    std::vector<int> lower_next(lower_start.begin(), lower_start.end() - 1);
    std::vector<int> upper_next(upper_start.begin(), upper_start.end() - 1);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const int a = position[rows[k]], b = position[cols[k]];
      if (a == b) continue;
      const int lo = std::min(a, b), hi = std::max(a, b);
      lower[lower_next[lo]++] = hi;
      upper[upper_next[hi]++] = lo;
    }
  }
  const std::vector<int> parent = elimination_tree(n, upper_start, upper);

  // Column structures of L: struct(j) = pattern below j ∪ the children's structures, less j,
  // one after another in one array (children precede their parent).
  std::vector<int> child_start(n + 1, 0), child_list(n);
  for (int j = 0; j < n; ++j)
    if (parent[j] >= 0) ++child_start[parent[j] + 1];
  for (int j = 0; j < n; ++j) child_start[j + 1] += child_start[j];
  {
    std::vector<int> next(child_start.begin(), child_start.end() - 1);
    for (int j = 0; j < n; ++j)
      if (parent[j] >= 0) child_list[next[parent[j]]++] = j;
  }
  std::vector<std::size_t> structure_start(n + 1, 0);
  std::vector<int> structure_entries;
  structure_entries.reserve(lower.size() * 2);
  std::vector<int> marker(n, -1);
  for (int j = 0; j < n; ++j) {
    marker[j] = j;
    auto add = [&](int i) {
      if (marker[i] != j) {
        marker[i] = j;
        structure_entries.push_back(i);
      }
    };
    for (int e = lower_start[j]; e < lower_start[j + 1]; ++e) add(lower[e]);
    for (int e = child_start[j]; e < child_start[j + 1]; ++e) {
      const int c = child_list[e];
      for (std::size_t k = structure_start[c]; k < structure_start[c + 1]; ++k)
        add(structure_entries[k]);  // by value: add may reallocate the array
    }
    structure_start[j + 1] = structure_entries.size();
  }
  const auto structure_size = [&](int j) { return structure_start[j + 1] - structure_start[j]; };

  // Supernodes: a column joins its predecessor's when it is that one's parent and their
  // structures nest exactly.
  std::vector<int> supernode_of(n);
  std::vector<std::vector<int>> supernode_columns;
  for (int j = 0; j < n; ++j) {
    if (j > 0 && parent[j - 1] == j && structure_size(j - 1) == structure_size(j) + 1) {
      supernode_of[j] = supernode_of[j - 1];
    } else {
      supernode_of[j] = static_cast<int>(supernode_columns.size());
      supernode_columns.emplace_back();
    }
    supernode_columns[supernode_of[j]].push_back(j);
  }
  const int supernodes = static_cast<int>(supernode_columns.size());
  std::vector<int> supernode_parent(supernodes, -1);
  for (int s = 0; s < supernodes; ++s) {
    const int last = supernode_columns[s].back();
    if (parent[last] >= 0) supernode_parent[s] = supernode_of[parent[last]];
  }

  // Amalgamation: a child merges into its parent while both eliminate fewer than nemin. The
  // merged front's structure is the parent's, since a child's lies in its parent's front.
  std::vector<int> merged_into(supernodes, -1);
  auto representative = [&](int s) {
    while (merged_into[s] >= 0) s = merged_into[s];
    return s;
  };
  for (int s = 0; s < supernodes; ++s) {
    if (supernode_parent[s] < 0) continue;
    const int p = representative(supernode_parent[s]);
    auto& child = supernode_columns[s];
    auto& into = supernode_columns[p];
    if (static_cast<int>(child.size()) < options.amalgamation &&
        static_cast<int>(into.size()) < options.amalgamation) {
      into.insert(into.begin(), child.begin(), child.end());
      child.clear();
      merged_into[s] = p;
    }
  }

  // Postorder of the remaining tree, so that each front's children sit on top of the stack.
  std::vector<std::vector<int>> tree_children(supernodes);
  std::vector<int> roots;
  for (int s = 0; s < supernodes; ++s) {
    if (merged_into[s] >= 0) continue;
    if (supernode_parent[s] < 0) {
      roots.push_back(s);
    } else {
      tree_children[representative(supernode_parent[s])].push_back(s);
    }
  }
  std::vector<int> node_of_supernode(supernodes, -1);
  std::vector<std::pair<int, std::size_t>> dfs;
  for (int root : roots) {
    dfs.emplace_back(root, 0);
    while (!dfs.empty()) {
      auto& [s, next] = dfs.back();
      if (next < tree_children[s].size()) {
        const int c = tree_children[s][next++];
        dfs.emplace_back(c, 0);
        continue;
      }
      node_of_supernode[s] = static_cast<int>(nodes_.size());
      Node node;
      for (int j : supernode_columns[s]) node.pivots.push_back(order[j]);
      const int last = supernode_columns[s].back();
      for (std::size_t k = structure_start[last]; k < structure_start[last + 1]; ++k)
        node.structure.push_back(order[structure_entries[k]]);
      node.children = static_cast<int>(tree_children[s].size());
      node.root = supernode_parent[s] < 0;
      analysed_entries_ += (node.pivots.size() + node.structure.size()) * node.pivots.size();
      nodes_.push_back(std::move(node));
      dfs.pop_back();
    }
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int first = std::min(position[rows[k]], position[cols[k]]);
    nodes_[node_of_supernode[representative(supernode_of[first])]].entries.push_back(
        static_cast<int>(k));
  }
}

int MultifrontalLdlt::partial_factorize(int front_size, int candidates, bool root,
                                        const MultifrontalLdltOptions& o, std::size_t pivot_offset,
                                        FactorizationStatus& status) {
  const Front f{front_.data(), front_size};
  int* index = front_index_.data();
  const double u = o.pivot_threshold;
  const double eps = std::numeric_limits<double>::epsilon();
  int k = 0;
  while (k < candidates) {
    int kind = 0, p = -1, q = -1;
    if (root) {
      // Bunch and Kaufman (1977): growth bounded by (1 + 1/α) per step, α = (1 + √17)/8.
      const double alpha = (1.0 + std::sqrt(17.0)) / 8.0;
      const double* ck = f.column(k);
      double lambda = 0.0;
      int r = -1;
      for (int i = k + 1; i < front_size; ++i) {
        if (std::abs(ck[i]) > lambda) {
          lambda = std::abs(ck[i]);
          r = i;
        }
      }
      const double akk = std::abs(ck[k]);
      if (std::max(akk, lambda) <= o.zero_pivot) {
        status = FactorizationStatus::Singular;
        return k;
      }
      if (akk >= alpha * lambda) {
        kind = 1, p = k;
      } else {
        const double* cr = f.column(r);
        double sigma = 0.0;
        for (int i = k; i < front_size; ++i)
          if (i != r) sigma = std::max(sigma, std::abs(cr[i]));
        if (akk * sigma >= alpha * lambda * lambda) {
          kind = 1, p = k;
        } else if (std::abs(cr[r]) >= alpha * sigma) {
          kind = 1, p = r;
        } else {
          kind = 2, p = k, q = r;
        }
      }
    } else {
      // Threshold test over every candidate column, 1×1 first, then 2×2 with the candidate row
      // of largest magnitude (Duff and Reid 1983).
      for (int j = k; j < candidates && kind == 0; ++j) {
        const double* cj = f.column(j);
        double column_max = 0.0, partner_max = 0.0;
        int r = -1;
        for (int i = k; i < front_size; ++i) {
          if (i == j) continue;
          const double v = std::abs(cj[i]);
          column_max = std::max(column_max, v);
          if (i < candidates && v > partner_max) partner_max = v, r = i;
        }
        const double ajj = std::abs(cj[j]);
        if (ajj > o.zero_pivot && ajj >= u * column_max) {
          kind = 1, p = j;
          break;
        }
        if (r < 0) continue;
        const double* cr = f.column(r);
        const double a = cj[j], b = cj[r], c = cr[r];
        const double det = a * c - b * b;
        // Cancellation in det would make D⁻¹ noise.
        if (!(std::abs(det) > 4.0 * eps * (std::abs(a * c) + b * b))) continue;
        double max_j = 0.0, max_r = 0.0;
        for (int i = k; i < front_size; ++i) {
          if (i == j || i == r) continue;
          max_j = std::max(max_j, std::abs(cj[i]));
          max_r = std::max(max_r, std::abs(cr[i]));
        }
        const double bound = std::abs(det) / u;
        if (std::abs(c) * max_j + std::abs(b) * max_r <= bound &&
            std::abs(b) * max_j + std::abs(a) * max_r <= bound)
          kind = 2, p = j, q = r;
      }
      if (kind == 0) return k;  // the rest waits for the parent front
    }

    double* inverse = pivot_inverse_.data() + 2 * (pivot_offset + k);
    std::int8_t* pivot_kind = pivot_kind_.data() + pivot_offset + k;
    swap_symmetric(f, index, p, k);
    double* ck = f.column(k);
    if (kind == 1) {
      const double d = ck[k];
      if (!std::isfinite(d)) {
        status = FactorizationStatus::NotFinite;
        return k;
      }
      if (std::abs(d) <= o.zero_pivot) {
        status = FactorizationStatus::Singular;
        return k;
      }
      const double inv = 1.0 / d;
      for (int j = k + 1; j < front_size; ++j) {
        const double lj = ck[j] * inv;
        if (lj == 0.0) continue;
        double* cj = f.column(j);
        for (int i = k + 1; i < front_size; ++i) cj[i] -= ck[i] * lj;
      }
      for (int i = k + 1; i < front_size; ++i) ck[i] *= inv;
      inverse[0] = inv;
      inverse[1] = 0.0;
      pivot_kind[0] = 1;
      if (d < 0) ++negative_eigenvalues_;
      k += 1;
    } else {
      if (q == k) q = p;  // the partner moved to p in the first swap
      swap_symmetric(f, index, q, k + 1);
      double* ck1 = f.column(k + 1);
      const double a = ck[k], b = ck[k + 1], c = ck1[k + 1];
      const double det = a * c - b * b;
      if (!std::isfinite(det)) {
        status = FactorizationStatus::NotFinite;
        return k;
      }
      if (det == 0.0) {
        status = FactorizationStatus::Singular;
        return k;
      }
      const double ia = c / det, ib = -b / det, ic = a / det;
      for (int j = k + 2; j < front_size; ++j) {
        const double l1 = ck[j] * ia + ck1[j] * ib;
        const double l2 = ck[j] * ib + ck1[j] * ic;
        if (l1 == 0.0 && l2 == 0.0) continue;
        double* cj = f.column(j);
        for (int i = k + 2; i < front_size; ++i) cj[i] -= ck[i] * l1 + ck1[i] * l2;
      }
      for (int i = k + 2; i < front_size; ++i) {
        const double x = ck[i], y = ck1[i];
        ck[i] = x * ia + y * ib;
        ck1[i] = x * ib + y * ic;
      }
      ck[k + 1] = 0.0;  // D holds the pair's coupling, L does not
      inverse[0] = ia;
      inverse[1] = ib;
      inverse[2] = ic;
      inverse[3] = 0.0;
      pivot_kind[0] = 2;
      pivot_kind[1] = 0;
      // det < 0: one eigenvalue of each sign; det > 0: both of the sign of a.
      negative_eigenvalues_ += det < 0 ? 1 : (a < 0 ? 2 : 0);
      k += 2;
    }
  }
  return k;
}

FactorizationStatus MultifrontalLdlt::factorize(std::span<const double> values,
                                                const MultifrontalLdltOptions& o) {
  if (values.size() != rows_.size())
    throw std::invalid_argument("MultifrontalLdlt::factorize: " + std::to_string(values.size()) +
                                " values for " + std::to_string(rows_.size()) + " analysed entries");
  if (!(o.pivot_threshold >= 0.0 && o.pivot_threshold <= 1.0))
    throw std::invalid_argument("MultifrontalLdlt::factorize: pivot_threshold = " +
                                std::to_string(o.pivot_threshold) + " outside [0, 1]");
  if (!(o.max_growth >= 0.0))
    throw std::invalid_argument("MultifrontalLdlt::factorize: max_growth = " + std::to_string(o.max_growth) +
                                " is negative or NaN");
  node_factors_.clear();
  factor_rows_.clear();
  factor_values_.clear();
  pivot_inverse_.assign(2 * static_cast<std::size_t>(n_), 0.0);
  pivot_kind_.assign(n_, 0);
  stack_.clear();
  stack_values_.clear();
  stack_indices_.clear();
  rank_ = negative_eigenvalues_ = max_front_ = delayed_ = 0;
  for (double v : values)
    if (!std::isfinite(v)) return FactorizationStatus::NotFinite;

  FactorizationStatus status = FactorizationStatus::Success;
  std::size_t pivot_offset = 0;
  for (const Node& node : nodes_) {
    const std::size_t first_child = stack_.size() - node.children;
    front_index_.assign(node.pivots.begin(), node.pivots.end());
    for (std::size_t c = first_child; c < stack_.size(); ++c)
      front_index_.insert(front_index_.end(), stack_indices_.begin() + stack_[c].indices,
                          stack_indices_.begin() + stack_[c].indices + stack_[c].delayed);
    const int candidates = static_cast<int>(front_index_.size());
    front_index_.insert(front_index_.end(), node.structure.begin(), node.structure.end());
    for (std::size_t r = 0; r < front_index_.size(); ++r) local_[front_index_[r]] = static_cast<int>(r);
    // A child's contribution rows lie in this front by the tree's construction; kept safe anyway.
    for (std::size_t c = first_child; c < stack_.size(); ++c) {
      for (int e = 0; e < stack_[c].size; ++e) {
        const int g = stack_indices_[stack_[c].indices + e];
        if (local_[g] < 0) {
          local_[g] = static_cast<int>(front_index_.size());
          front_index_.push_back(g);
        }
      }
    }
    const int front_size = static_cast<int>(front_index_.size());
    max_front_ = std::max(max_front_, front_size);
    if (o.max_growth > 0.0 && static_cast<double>(factor_values_.size()) + double(front_size) * candidates >
                                  o.max_growth * static_cast<double>(analysed_entries_)) {
      for (int g : front_index_) local_[g] = -1;
      return FactorizationStatus::TooLarge;
    }
    front_.assign(static_cast<std::size_t>(front_size) * front_size, 0.0);
    const Front f{front_.data(), front_size};
    for (int k : node.entries) {
      const int a = local_[rows_[k]], b = local_[cols_[k]];
      f(a, b) += values[k];
      if (a != b) f(b, a) += values[k];
    }
    for (std::size_t c = first_child; c < stack_.size(); ++c) {
      const ContributionBlock& cb = stack_[c];
      const int* cb_index = stack_indices_.data() + cb.indices;
      const double* cb_values = stack_values_.data() + cb.values;
      for (int j = 0; j < cb.size; ++j) {
        double* column = f.column(local_[cb_index[j]]);
        const double* source = cb_values + static_cast<std::size_t>(j) * cb.size;
        for (int i = 0; i < cb.size; ++i) column[local_[cb_index[i]]] += source[i];
      }
    }
    if (first_child < stack_.size()) {
      stack_values_.resize(stack_[first_child].values);
      stack_indices_.resize(stack_[first_child].indices);
      stack_.resize(first_child);
    }

    const int eliminated = partial_factorize(front_size, candidates, node.root, o, pivot_offset, status);
    node_factors_.push_back({factor_rows_.size(), factor_values_.size(), pivot_offset, front_size,
                             eliminated});
    factor_rows_.insert(factor_rows_.end(), front_index_.begin(), front_index_.end());
    factor_values_.insert(factor_values_.end(), front_.begin(),
                          front_.begin() + static_cast<std::size_t>(front_size) * eliminated);
    pivot_offset += eliminated;
    rank_ += eliminated;
    for (int g : front_index_) local_[g] = -1;
    if (status != FactorizationStatus::Success) return status;
    if (node.root) {
      if (eliminated < front_size) return FactorizationStatus::Singular;
      continue;
    }
    delayed_ += candidates - eliminated;
    const int size = front_size - eliminated;
    stack_.push_back({stack_values_.size(), stack_indices_.size(), size, candidates - eliminated});
    stack_indices_.insert(stack_indices_.end(), front_index_.begin() + eliminated, front_index_.end());
    for (int j = eliminated; j < front_size; ++j) {
      const double* column = f.column(j);
      stack_values_.insert(stack_values_.end(), column + eliminated, column + front_size);
    }
  }
  return rank_ == n_ ? FactorizationStatus::Success : FactorizationStatus::Singular;
}

void MultifrontalLdlt::solve(std::span<double> b) const {
  if (static_cast<int>(b.size()) != n_)
    throw std::invalid_argument("MultifrontalLdlt::solve: right-hand side of size " +
                                std::to_string(b.size()) + " for order " + std::to_string(n_));
  if (rank_ != n_) throw std::logic_error("MultifrontalLdlt::solve: no successful factorization");
  solve_work_.resize(max_front_);
  double* x = solve_work_.data();
  // L y = b and D z = y, front by front in elimination order.
  for (const NodeFactor& nf : node_factors_) {
    const int* rows = factor_rows_.data() + nf.rows;
    const double* l = factor_values_.data() + nf.values;
    const std::int8_t* kind = pivot_kind_.data() + nf.pivots;
    const double* inverse = pivot_inverse_.data() + 2 * nf.pivots;
    for (int r = 0; r < nf.front_size; ++r) x[r] = b[rows[r]];
    for (int p = 0; p < nf.eliminated; ++p) {
      const double* lp = l + static_cast<std::size_t>(p) * nf.front_size;
      if (kind[p] == 1) {
        const double xp = x[p];
        if (xp != 0.0)
          for (int i = p + 1; i < nf.front_size; ++i) x[i] -= lp[i] * xp;
      } else {
        const double* lq = lp + nf.front_size;
        const double xp = x[p], xq = x[p + 1];
        for (int i = p + 2; i < nf.front_size; ++i) x[i] -= lp[i] * xp + lq[i] * xq;
        ++p;
      }
    }
    for (int p = 0; p < nf.eliminated; ++p) {
      if (kind[p] == 1) {
        x[p] *= inverse[2 * p];
      } else {
        const double xp = x[p], xq = x[p + 1];
        x[p] = inverse[2 * p] * xp + inverse[2 * p + 1] * xq;
        x[p + 1] = inverse[2 * p + 1] * xp + inverse[2 * p + 2] * xq;
        ++p;
      }
    }
    for (int r = 0; r < nf.front_size; ++r) b[rows[r]] = x[r];
  }
  // Lᵀ x = z, fronts in reverse.
  for (auto it = node_factors_.rbegin(); it != node_factors_.rend(); ++it) {
    const NodeFactor& nf = *it;
    const int* rows = factor_rows_.data() + nf.rows;
    const double* l = factor_values_.data() + nf.values;
    const std::int8_t* kind = pivot_kind_.data() + nf.pivots;
    for (int r = 0; r < nf.front_size; ++r) x[r] = b[rows[r]];
    for (int p = nf.eliminated - 1; p >= 0; --p) {
      const double* lp = l + static_cast<std::size_t>(p) * nf.front_size;
      if (kind[p] == 1) {
        double s = 0.0;
        for (int i = p + 1; i < nf.front_size; ++i) s += lp[i] * x[i];
        x[p] -= s;
      } else {  // the second of a pair; its first is p − 1
        const double* lo = lp - nf.front_size;
        double s0 = 0.0, s1 = 0.0;
        for (int i = p + 1; i < nf.front_size; ++i) {
          s0 += lo[i] * x[i];
          s1 += lp[i] * x[i];
        }
        x[p - 1] -= s0;
        x[p] -= s1;
        --p;
      }
    }
    for (int r = 0; r < nf.eliminated; ++r) b[rows[r]] = x[r];
  }
}

}  // namespace mintime
