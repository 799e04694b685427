#include "ma27_bridge.hpp"

#include <IpTypes.hpp>

#include <HSLLoader.h>

#include <algorithm>
#include <deque>
#include <exception>
#include <mutex>
#include <span>
#include <stdexcept>

namespace mintime::detail {
namespace {

// MA27 keeps its state in the caller's arrays: the analysis in IKEEP, the factors in IW and A.
// Here IKEEP (3n entries) and IW (at least the 2 asked for) carry a handle instead: the index of
// the bridge's factorization and a tag against reading a stranger's array.
constexpr ipfint kTag = 0x6d464c44;  // "mFLD"
thread_local Ma27Bridge* current = nullptr;

// The analyses of the most recently analysed patterns on this thread, newest first.
struct CachedAnalysis {
  int n;
  int amalgamation;
  std::vector<int> rows, cols;
  MultifrontalLdlt analysed;
};
constexpr std::size_t kCachedPatterns = 32;
thread_local std::deque<CachedAnalysis> cache;

// An analysed solver for the pattern: a copy of the cached one, or a new analysis (then cached).
std::unique_ptr<MultifrontalLdlt> analysed_solver(int n, std::vector<int> rows, std::vector<int> cols,
                                                  const MultifrontalAnalysisOptions& options, bool& reused) {
  for (auto it = cache.begin(); it != cache.end(); ++it) {
    if (it->n != n || it->amalgamation != options.amalgamation || it->rows != rows || it->cols != cols) continue;
    auto solver = std::make_unique<MultifrontalLdlt>(it->analysed);
    if (it != cache.begin()) {
      CachedAnalysis hit = std::move(*it);
      cache.erase(it);
      cache.push_front(std::move(hit));
    }
    reused = true;
    return solver;
  }
  auto solver = std::make_unique<MultifrontalLdlt>();
  solver->analyze(n, rows, cols, options);
  cache.push_front(CachedAnalysis{n, options.amalgamation, std::move(rows), std::move(cols), *solver});
  if (cache.size() > kCachedPatterns) cache.pop_back();
  reused = false;
  return solver;
}

MultifrontalLdlt* lookup(const ipfint* handle) {
  if (current == nullptr || handle[1] != kTag || handle[0] < 0 ||
      static_cast<std::size_t>(handle[0]) >= current->solvers.size())
    return nullptr;
  return current->solvers[static_cast<std::size_t>(handle[0])].get();
}

// INFO(1) values of MA27 that Ipopt's Ma27TSolverInterface acts on.
constexpr ipfint kOk = 0, kError = -1, kRankDeficient = 3;

void ma27id(ipfint* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  cntl[0] = 0.1;  // MA27's default pivot threshold u; Ipopt sets its ma27_pivtol over it
}

void ma27ad(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, ipfint* /*iw*/, ipfint* /*liw*/,
            ipfint* ikeep, ipfint* /*iw1*/, ipfint* nsteps, ipfint* /*iflag*/, ipfint* /*icntl*/,
            double* /*cntl*/, ipfint* info, double* ops) {
  std::fill(info, info + 20, 0);
  *ops = 0.0;
  if (current == nullptr || *n < 1 || *nz < 0) {
    info[0] = kError;
    return;
  }
  try {
    const auto count = static_cast<std::size_t>(*nz);
    std::vector<int> rows(count), cols(count);
    for (std::size_t k = 0; k < count; ++k) {  // Fortran's 1-based indices
      rows[k] = irn[k] - 1;
      cols[k] = icn[k] - 1;
    }
    bool reused = false;
    auto solver = analysed_solver(*n, std::move(rows), std::move(cols), current->analysis, reused);
    ++current->analyses;
    if (reused) ++current->reused_analyses;
    *nsteps = std::max(1, solver->front_count());
    ikeep[0] = static_cast<ipfint>(current->solvers.size());
    ikeep[1] = kTag;
    current->solvers.push_back(std::move(solver));
    info[4] = *nz;  // NRLNEC: Ipopt sizes A from it and needs nz for the values
    info[5] = 2;    // NIRNEC: IW carries only the handle
  } catch (const std::exception&) {
    info[0] = kError;
  }
}

void ma27bd(ipfint* /*n*/, ipfint* nz, const ipfint* /*irn*/, const ipfint* /*icn*/, double* a,
            ipfint* /*la*/, ipfint* iw, ipfint* liw, ipfint* ikeep, ipfint* /*nsteps*/, ipfint* maxfrt,
            ipfint* /*iw1*/, ipfint* /*icntl*/, double* cntl, ipfint* info) {
  std::fill(info, info + 20, 0);
  MultifrontalLdlt* solver = lookup(ikeep);
  if (solver == nullptr || *liw < 2) {
    info[0] = kError;
    return;
  }
  ++current->factorizations;
  try {
    MultifrontalLdltOptions options;
    options.pivot_threshold = std::clamp(cntl[0], 0.0, 0.5);  // MA27 caps u at 0.5
    options.zero_pivot = std::max(cntl[2], 0.0);
    options.max_growth = current->max_growth;
    const FactorizationStatus status =
        solver->factorize(std::span<const double>(a, static_cast<std::size_t>(*nz)), options);
    iw[0] = ikeep[0];
    iw[1] = kTag;
    *maxfrt = std::max(1, solver->max_front_size());
    info[14] = solver->negative_eigenvalues();
    if (status == FactorizationStatus::Success) {
      info[0] = kOk;
    } else if (status == FactorizationStatus::Singular) {
      info[0] = kRankDeficient;
      info[1] = solver->rank();
    } else {
      // NaN or infinity in the matrix, which no perturbation helps, or fronts grown too large: the
      // caller redoes the solve with MUMPS.
      if (status == FactorizationStatus::TooLarge) current->fronts_grew = true;
      info[0] = kError;
    }
  } catch (const std::exception&) {
    info[0] = kError;
  }
}

// Ipopt catches what this throws and ends the solve with NonIpopt_Exception_Thrown.
void ma27cd(ipfint* n, double* /*a*/, ipfint* /*la*/, ipfint* iw, ipfint* /*liw*/, double* /*w*/,
            ipfint* /*maxfrt*/, double* rhs, ipfint* /*iw1*/, ipfint* /*nsteps*/, ipfint* /*icntl*/,
            double* /*cntl*/) {
  const MultifrontalLdlt* solver = lookup(iw);
  if (solver == nullptr) throw std::logic_error("MA27 bridge: back-solve without a factorization");
  solver->solve(std::span<double>(rhs, static_cast<std::size_t>(*n)));
}

}  // namespace

Ma27Bridge::Ma27Bridge(const MultifrontalAnalysisOptions& options, double growth)
    : analysis(options), max_growth(growth), outer_(current) {
  static std::once_flag installed;
  std::call_once(installed, [] { LSL_setMA27(ma27ad, ma27bd, ma27cd, ma27id); });
  current = this;
}

Ma27Bridge::~Ma27Bridge() { current = outer_; }

}  // namespace mintime::detail
