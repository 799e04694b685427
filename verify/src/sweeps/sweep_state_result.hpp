#pragma once
// What a sweep's worker process sends its parent for one state, and the one pair of functions
// that write and read it (process_pool.hpp carries the text): the paper's sweep and a problem's.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mintime/check.hpp"

namespace mintime::detail {

/// One state's outcome as a worker found it.
struct StateResult {
  bool skipped = false;      ///< the target itself: nothing to check
  std::vector<Check> checks{};
  /// A problem's sweep only: the optimum's time, the law's and the optimum's arrival, the gap's
  /// tolerance (NaN / nullopt: none).
  double optimum_time = std::numeric_limits<double>::quiet_NaN();
  std::optional<double> law_arrival{}, optimum_arrival{};
  double gap_tolerance = std::numeric_limits<double>::quiet_NaN();
};

/// The result as the worker writes it.
std::string encode_state_result(const StateResult& result);

/// The result encode_state_result wrote; NumericalFailure for any other text (a worker that
/// wrote something else is not to be trusted).
StateResult decode_state_result(const std::string& text);

}  // namespace mintime::detail
