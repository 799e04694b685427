#pragma once
// Ipopt's MA27 interface served by MultifrontalLdlt (private to solvers/).

#include <memory>
#include <vector>

#include "mintime/multifrontal_ldlt.hpp"

namespace mintime::detail {

/// While a bridge is alive, Ipopt's linear_solver "ma27" on this thread factorizes with
/// MultifrontalLdlt. Debian's Ipopt 3.11 reaches MA27 through its HSL loader, whose LSL_setMA27
/// takes the four entry points; the bridge installs its own once per process and owns the
/// factorizations Ipopt starts on this thread until it is destroyed. Once a bridge has existed,
/// Ipopt's MA27 in this process is mintime's: outside a bridge its entry points report an error,
/// which Ipopt returns as a failed solve (an HSL library is then not loaded instead).
/// The analyses of the last few patterns are kept per thread and copied when Ipopt analyses the
/// same pattern again (the next start, mesh or sweep state of the same size): the analysis
/// depends on the pattern and the options alone, so the copy factorizes bit for bit alike.
class Ma27Bridge {
 public:
  Ma27Bridge(const MultifrontalAnalysisOptions& analysis, double max_growth);
  ~Ma27Bridge();
  Ma27Bridge(const Ma27Bridge&) = delete;
  Ma27Bridge& operator=(const Ma27Bridge&) = delete;

  MultifrontalAnalysisOptions analysis;                    ///< used by every analysis
  double max_growth;                                       ///< MultifrontalLdltOptions::max_growth
  /// Set when a factorization stopped as TooLarge (then reported to Ipopt as an error).
  bool fronts_grew = false;
  std::vector<std::unique_ptr<MultifrontalLdlt>> solvers;  ///< one per MA27 analysis
  int analyses = 0;          ///< MA27 analyses Ipopt asked for while this bridge was current
  int reused_analyses = 0;   ///< of them, copies of a cached analysis of the same pattern
  int factorizations = 0;    ///< numeric factorizations (MA27BD calls) while this bridge was current

 private:
  Ma27Bridge* outer_;
};

}  // namespace mintime::detail
