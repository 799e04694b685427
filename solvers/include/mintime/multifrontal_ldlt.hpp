#pragma once
// Sparse symmetric indefinite LDLᵀ by the multifrontal method with threshold pivoting.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace mintime {

/// Outcome of MultifrontalLdlt::factorize.
enum class FactorizationStatus {
  Success,
  Singular,  ///< a zero pivot (|d| ≤ zero_pivot) left the matrix unfactorized; rank() says how far
  NotFinite,  ///< a value or a pivot was NaN or infinite
  TooLarge    ///< delayed pivots grew the factor past max_growth times its analysed size
};

/// Options of the numerical factorization.
struct MultifrontalLdltOptions {
  /// u of the threshold test (Duff and Reid 1983): a 1×1 pivot a_jj is taken only if
  /// |a_jj| ≥ u·max_i≠j |a_ij| over its front column, a 2×2 pivot only if |D⁻¹| times the column
  /// maxima is at most 1/u; candidates failing both wait for the parent front (delayed pivots).
  /// Small u keeps the elimination order of the analysis, large u (≤ 0.5) is safer.
  double pivot_threshold = 1e-8;
  /// Pivots with |d| ≤ zero_pivot count as zero (the matrix is then reported Singular).
  double zero_pivot = 0.0;
  /// Stop with TooLarge before the factor exceeds this multiple of analysed_entries() (0: no
  /// limit). Delayed pivots that travel up a chain-like tree can make the root front dense.
  double max_growth = 0.0;
};

/// Options of the symbolic analysis.
struct MultifrontalAnalysisOptions {
  /// A child front is merged into its parent while both eliminate fewer than this many variables
  /// (node amalgamation, as MA57's nemin): fewer, larger fronts, with some explicit zeros.
  int amalgamation = 4;
};

/// Factorizes a sparse symmetric matrix A = P L D Lᵀ Pᵀ, L unit lower triangular and D block
/// diagonal with 1×1 and 2×2 blocks, and reports its inertia. The method is Duff and Reid's
/// multifrontal LDLᵀ ("The multifrontal solution of indefinite sparse symmetric linear
/// equations", ACM TOMS 9, 1983; HSL's MA27): an approximate minimum degree ordering (Amestoy,
/// Davis and Duff 1996, Eigen's implementation), the elimination tree in supernodes with
/// amalgamation, and dense frontal matrices in which pivots are chosen by the threshold test,
/// delayed to the parent front when none passes, and by Bunch and Kaufman's rule (1977) in the
/// root fronts, which have no parent to delay to. Ipopt's MA27 interface calls it (ma27_bridge).
class MultifrontalLdlt {
 public:
  /// Analyses the pattern of an n × n symmetric matrix given as triplets (0-based, entries of
  /// either triangle, duplicates summed); throws std::invalid_argument on an index out of range.
  void analyze(int n, std::span<const int> rows, std::span<const int> cols,
               const MultifrontalAnalysisOptions& options = {});

  /// Factorizes the analysed matrix with one value per triplet of analyze().
  FactorizationStatus factorize(std::span<const double> values,
                                const MultifrontalLdltOptions& options = {});

  /// Overwrites b with the solution of A x = b (after a Success factorization).
  void solve(std::span<double> b) const;

  int size() const { return n_; }  ///< the matrix order n
  /// Number of negative eigenvalues (from D, by Sylvester's law of inertia).
  int negative_eigenvalues() const { return negative_eigenvalues_; }
  /// Number of pivots eliminated: n after a Success factorization.
  int rank() const { return rank_; }
  int front_count() const { return static_cast<int>(nodes_.size()); }  ///< assembly tree nodes
  int max_front_size() const { return max_front_; }  ///< largest dense front, delays included
  int delayed_pivots() const { return delayed_; }  ///< pivots passed to a parent front, summed
  std::size_t factor_entries() const { return factor_values_.size(); }  ///< stored L entries
  /// The L entries the analysis predicts when no pivot is delayed.
  std::size_t analysed_entries() const { return analysed_entries_; }

 private:
  struct Node {
    std::vector<int> pivots;     // original indices this front eliminates, in order
    std::vector<int> structure;  // original indices of its contribution rows
    std::vector<int> entries;    // triplets assembled here
    int children = 0;            // its children precede it in nodes_ (postorder)
    bool root = false;           // no parent: every pivot must be taken here
  };
  struct NodeFactor {
    std::size_t rows = 0;    // offset into factor_rows_ (front_size indices, final order)
    std::size_t values = 0;  // offset into factor_values_ (front_size × eliminated, column-major)
    std::size_t pivots = 0;  // offset into pivot_inverse_ / pivot_kind_
    int front_size = 0;
    int eliminated = 0;
  };
  struct ContributionBlock {
    std::size_t values = 0;  // offset into stack_values_ (size × size, column-major)
    std::size_t indices = 0;  // offset into stack_indices_
    int size = 0;
    int delayed = 0;  // its first `delayed` indices are uneliminated pivots of the child
  };

  // One front of factorize: its indices (pivots, children's delayed pivots, structure; returns
  // how many are pivot candidates), its values (triplets and children's contribution blocks,
  // which leave the stack), the partial factorization, and its own contribution block pushed.
  int gather_front(const Node& node, std::size_t first_child);
  void assemble_front(const Node& node, std::span<const double> values, std::size_t first_child);
  void push_contribution(int eliminated, int candidates);
  int partial_factorize(int front_size, int candidates, bool root, const MultifrontalLdltOptions& o,
                        std::size_t pivot_offset, FactorizationStatus& status);

  int n_ = 0;
  std::vector<int> rows_, cols_;  // the analysed triplets
  std::size_t analysed_entries_ = 0;
  std::vector<Node> nodes_;       // postorder
  // Factor.
  std::vector<NodeFactor> node_factors_;
  std::vector<int> factor_rows_;
  std::vector<double> factor_values_;
  // Two slots per pivot: 1/d and 0, or for a 2×2 pair (D⁻¹)₁₁, (D⁻¹)₂₁ then (D⁻¹)₂₂, 0.
  std::vector<double> pivot_inverse_;
  std::vector<std::int8_t> pivot_kind_;  // 1: 1×1; 2: first of a 2×2 pair; 0: its second
  int negative_eigenvalues_ = 0, rank_ = 0, max_front_ = 0, delayed_ = 0;
  // Workspace reused between factorizations.
  std::vector<double> front_;
  std::vector<int> front_index_;
  std::vector<int> local_;  // original index → row in the current front, −1 elsewhere
  std::vector<ContributionBlock> stack_;
  std::vector<double> stack_values_;
  std::vector<int> stack_indices_;
  mutable std::vector<double> solve_work_;
};

}  // namespace mintime
