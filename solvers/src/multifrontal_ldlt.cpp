#include "mintime/multifrontal_ldlt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "mintime/multifrontal_analysis.hpp"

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

// A pivot: none (kind 0: the rest waits for the parent front), 1×1 at p, or 2×2 at (p, q).
struct Pivot {
  int kind = 0, p = -1, q = -1;
};

// Bunch and Kaufman (1977) at step k of a root front: growth bounded by (1 + 1/α) per step,
// α = (1 + √17)/8. nullopt when column k is zero to zero_pivot (the matrix is singular).
std::optional<Pivot> bunch_kaufman_pivot(const Front& f, int k, double zero_pivot) {
  const double alpha = (1.0 + std::sqrt(17.0)) / 8.0;
  const double* ck = f.column(k);
  double lambda = 0.0;
  int r = -1;
  for (int i = k + 1; i < f.n; ++i) {
    if (std::abs(ck[i]) > lambda) {
      lambda = std::abs(ck[i]);
      r = i;
    }
  }
  const double akk = std::abs(ck[k]);
  if (std::max(akk, lambda) <= zero_pivot) return std::nullopt;
  if (akk >= alpha * lambda) return Pivot{1, k, -1};
  const double* cr = f.column(r);
  double sigma = 0.0;
  for (int i = k; i < f.n; ++i)
    if (i != r) sigma = std::max(sigma, std::abs(cr[i]));
  if (akk * sigma >= alpha * lambda * lambda) return Pivot{1, k, -1};
  if (std::abs(cr[r]) >= alpha * sigma) return Pivot{1, r, -1};
  return Pivot{2, k, r};
}

// The threshold test (Duff and Reid 1983) over the candidate columns k … candidates − 1: the
// first 1×1 pivot that passes, else a 2×2 one with the candidate row of largest magnitude.
Pivot threshold_pivot(const Front& f, int k, int candidates, double u, double zero_pivot) {
  const double eps = std::numeric_limits<double>::epsilon();
  for (int j = k; j < candidates; ++j) {
    const double* cj = f.column(j);
    double column_max = 0.0, partner_max = 0.0;
    int r = -1;
    for (int i = k; i < f.n; ++i) {
      if (i == j) continue;
      const double v = std::abs(cj[i]);
      column_max = std::max(column_max, v);
      if (i < candidates && v > partner_max) partner_max = v, r = i;
    }
    const double ajj = std::abs(cj[j]);
    if (ajj > zero_pivot && ajj >= u * column_max) return {1, j, -1};
    if (r < 0) continue;
    const double* cr = f.column(r);
    const double a = cj[j], b = cj[r], c = cr[r];
    const double det = a * c - b * b;
    // Cancellation in det would make D⁻¹ noise.
    if (!(std::abs(det) > 4.0 * eps * (std::abs(a * c) + b * b))) continue;
    double max_j = 0.0, max_r = 0.0;
    for (int i = k; i < f.n; ++i) {
      if (i == j || i == r) continue;
      max_j = std::max(max_j, std::abs(cj[i]));
      max_r = std::max(max_r, std::abs(cr[i]));
    }
    const double bound = std::abs(det) / u;
    if (std::abs(c) * max_j + std::abs(b) * max_r <= bound && std::abs(b) * max_j + std::abs(a) * max_r <= bound)
      return {2, j, r};
  }
  return {};
}

// Eliminates the 1×1 pivot at (k, k): L's column k scaled, the trailing block updated, 1/d
// stored; `negatives` counts d < 0.
FactorizationStatus eliminate_1x1(const Front& f, int k, double zero_pivot, double* inverse, std::int8_t* pivot_kind,
                                  int& negatives) {
  double* ck = f.column(k);
  const double d = ck[k];
  if (!std::isfinite(d)) return FactorizationStatus::NotFinite;
  if (std::abs(d) <= zero_pivot) return FactorizationStatus::Singular;
  const double inv = 1.0 / d;
  for (int j = k + 1; j < f.n; ++j) {
    const double lj = ck[j] * inv;
    if (lj == 0.0) continue;
    double* cj = f.column(j);
    for (int i = k + 1; i < f.n; ++i) cj[i] -= ck[i] * lj;
  }
  for (int i = k + 1; i < f.n; ++i) ck[i] *= inv;
  inverse[0] = inv;
  inverse[1] = 0.0;
  pivot_kind[0] = 1;
  if (d < 0) ++negatives;
  return FactorizationStatus::Success;
}

// Eliminates the 2×2 pivot at rows k, k + 1: D⁻¹ of the pair stored, L's two columns and the
// trailing block updated; `negatives` counts the pair's negative eigenvalues.
FactorizationStatus eliminate_2x2(const Front& f, int k, double* inverse, std::int8_t* pivot_kind, int& negatives) {
  double* ck = f.column(k);
  double* ck1 = f.column(k + 1);
  const double a = ck[k], b = ck[k + 1], c = ck1[k + 1];
  const double det = a * c - b * b;
  if (!std::isfinite(det)) return FactorizationStatus::NotFinite;
  if (det == 0.0) return FactorizationStatus::Singular;
  const double ia = c / det, ib = -b / det, ic = a / det;
  for (int j = k + 2; j < f.n; ++j) {
    const double l1 = ck[j] * ia + ck1[j] * ib;
    const double l2 = ck[j] * ib + ck1[j] * ic;
    if (l1 == 0.0 && l2 == 0.0) continue;
    double* cj = f.column(j);
    for (int i = k + 2; i < f.n; ++i) cj[i] -= ck[i] * l1 + ck1[i] * l2;
  }
  for (int i = k + 2; i < f.n; ++i) {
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
  negatives += det < 0 ? 1 : (a < 0 ? 2 : 0);
  return FactorizationStatus::Success;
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

  // The phases of multifrontal_analysis.hpp, then one Node per front in postorder.
  const multifrontal::Ordering ordering = multifrontal::minimum_degree_ordering(n, rows, cols);
  const multifrontal::Pattern pattern = multifrontal::permuted_pattern(n, rows, cols, ordering.position);
  const std::vector<int> parent = multifrontal::elimination_tree(pattern);
  const multifrontal::ColumnStructures structures = multifrontal::column_structures(pattern, parent);
  multifrontal::Supernodes supernodes = multifrontal::fundamental_supernodes(parent, structures);
  const std::vector<int> merged_into = multifrontal::amalgamate(supernodes, options.amalgamation);
  const multifrontal::AssemblyTree tree = multifrontal::postorder(supernodes, merged_into);
  for (std::size_t k = 0; k < tree.fronts.size(); ++k) {
    const int s = tree.fronts[k];
    Node node;
    for (const int j : supernodes.columns[s]) node.pivots.push_back(ordering.order[j]);
    for (const int i : structures.of(supernodes.columns[s].back())) node.structure.push_back(ordering.order[i]);
    node.children = tree.children[k];
    node.root = supernodes.parent[s] < 0;
    analysed_entries_ += (node.pivots.size() + node.structure.size()) * node.pivots.size();
    nodes_.push_back(std::move(node));
  }
  // Each triplet is assembled in the front that eliminates the first of its two variables.
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int first = std::min(ordering.position[rows[k]], ordering.position[cols[k]]);
    const int s = multifrontal::representative(merged_into, supernodes.of_column[first]);
    nodes_[static_cast<std::size_t>(tree.front_of[s])].entries.push_back(static_cast<int>(k));
  }
}

int MultifrontalLdlt::partial_factorize(int front_size, int candidates, bool root,
                                        const MultifrontalLdltOptions& o, std::size_t pivot_offset,
                                        FactorizationStatus& status) {
  const Front f{front_.data(), front_size};
  int* index = front_index_.data();
  int k = 0;
  while (k < candidates) {
    Pivot pivot;
    if (root) {
      const std::optional<Pivot> chosen = bunch_kaufman_pivot(f, k, o.zero_pivot);
      if (!chosen) {
        status = FactorizationStatus::Singular;
        return k;
      }
      pivot = *chosen;
    } else {
      pivot = threshold_pivot(f, k, candidates, o.pivot_threshold, o.zero_pivot);
      if (pivot.kind == 0) return k;  // the rest waits for the parent front
    }
    double* inverse = pivot_inverse_.data() + 2 * (pivot_offset + k);
    std::int8_t* pivot_kind = pivot_kind_.data() + pivot_offset + k;
    swap_symmetric(f, index, pivot.p, k);
    if (pivot.kind == 2) {
      const int q = pivot.q == k ? pivot.p : pivot.q;  // the partner moved to p in the first swap
      swap_symmetric(f, index, q, k + 1);
    }
    status = pivot.kind == 1 ? eliminate_1x1(f, k, o.zero_pivot, inverse, pivot_kind, negative_eigenvalues_)
                             : eliminate_2x2(f, k, inverse, pivot_kind, negative_eigenvalues_);
    if (status != FactorizationStatus::Success) return k;
    k += pivot.kind;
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
    const int candidates = gather_front(node, first_child);
    const int front_size = static_cast<int>(front_index_.size());
    max_front_ = std::max(max_front_, front_size);
    if (o.max_growth > 0.0 && static_cast<double>(factor_values_.size()) + double(front_size) * candidates >
                                  o.max_growth * static_cast<double>(analysed_entries_)) {
      for (int g : front_index_) local_[g] = -1;
      return FactorizationStatus::TooLarge;
    }
    assemble_front(node, values, first_child);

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
    push_contribution(eliminated, candidates);
  }
  return rank_ == n_ ? FactorizationStatus::Success : FactorizationStatus::Singular;
}

int MultifrontalLdlt::gather_front(const Node& node, std::size_t first_child) {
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
  return candidates;
}

void MultifrontalLdlt::assemble_front(const Node& node, std::span<const double> values, std::size_t first_child) {
  const int front_size = static_cast<int>(front_index_.size());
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
}

void MultifrontalLdlt::push_contribution(int eliminated, int candidates) {
  const int front_size = static_cast<int>(front_index_.size());
  const Front f{front_.data(), front_size};
  stack_.push_back({stack_values_.size(), stack_indices_.size(), front_size - eliminated, candidates - eliminated});
  stack_indices_.insert(stack_indices_.end(), front_index_.begin() + eliminated, front_index_.end());
  for (int j = eliminated; j < front_size; ++j) {
    const double* column = f.column(j);
    stack_values_.insert(stack_values_.end(), column + eliminated, column + front_size);
  }
}

namespace {

// One front's part of L y = b and D z = y, on its gathered right-hand side x: the eliminated
// columns of L (front_size rows each, column-major), each pivot's kind (1: a 1×1, 2: the first of
// a 2×2 pair), and D⁻¹ in two slots per pivot (1/d for a 1×1; a pair's symmetric inverse a, b, c
// in its four).
void forward_front(int front_size, int eliminated, const double* l, const std::int8_t* kind, const double* inverse,
                   double* x) {
  for (int p = 0; p < eliminated; ++p) {
    const double* lp = l + static_cast<std::size_t>(p) * front_size;
    if (kind[p] == 1) {
      const double xp = x[p];
      if (xp != 0.0)
        for (int i = p + 1; i < front_size; ++i) x[i] -= lp[i] * xp;
    } else {
      const double* lq = lp + front_size;
      const double xp = x[p], xq = x[p + 1];
      for (int i = p + 2; i < front_size; ++i) x[i] -= lp[i] * xp + lq[i] * xq;
      ++p;
    }
  }
  for (int p = 0; p < eliminated; ++p) {
    if (kind[p] == 1) {
      x[p] *= inverse[2 * p];
    } else {
      const double xp = x[p], xq = x[p + 1];
      x[p] = inverse[2 * p] * xp + inverse[2 * p + 1] * xq;
      x[p + 1] = inverse[2 * p + 1] * xp + inverse[2 * p + 2] * xq;
      ++p;
    }
  }
}

// One front's part of Lᵀ x = z, its eliminated pivots last to first.
void backward_front(int front_size, int eliminated, const double* l, const std::int8_t* kind, double* x) {
  for (int p = eliminated - 1; p >= 0; --p) {
    const double* lp = l + static_cast<std::size_t>(p) * front_size;
    if (kind[p] == 1) {
      double s = 0.0;
      for (int i = p + 1; i < front_size; ++i) s += lp[i] * x[i];
      x[p] -= s;
    } else {  // the second of a pair; its first is p − 1
      const double* lo = lp - front_size;
      double s0 = 0.0, s1 = 0.0;
      for (int i = p + 1; i < front_size; ++i) {
        s0 += lo[i] * x[i];
        s1 += lp[i] * x[i];
      }
      x[p - 1] -= s0;
      x[p] -= s1;
      --p;
    }
  }
}

}  // namespace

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
    for (int r = 0; r < nf.front_size; ++r) x[r] = b[rows[r]];
    forward_front(nf.front_size, nf.eliminated, factor_values_.data() + nf.values, pivot_kind_.data() + nf.pivots,
                  pivot_inverse_.data() + 2 * nf.pivots, x);
    for (int r = 0; r < nf.front_size; ++r) b[rows[r]] = x[r];
  }
  // Lᵀ x = z, fronts in reverse.
  for (auto it = node_factors_.rbegin(); it != node_factors_.rend(); ++it) {
    const NodeFactor& nf = *it;
    const int* rows = factor_rows_.data() + nf.rows;
    for (int r = 0; r < nf.front_size; ++r) x[r] = b[rows[r]];
    backward_front(nf.front_size, nf.eliminated, factor_values_.data() + nf.values, pivot_kind_.data() + nf.pivots, x);
    for (int r = 0; r < nf.eliminated; ++r) b[rows[r]] = x[r];
  }
}

}  // namespace mintime
