#pragma once
// The per-state watchdog of both sweeps (private to verify/): its budget and what a state that
// ran out of it reports.

#include <vector>

#include "mintime/check.hpp"
#include "mintime/check_catalog.hpp"

namespace mintime::detail {

/// Throws InvalidInput (field state_seconds) unless 0 <= seconds <= 1e6.
void validate_state_seconds(double seconds);

/// Every check `verifier`'s sweep reports per state, unverified: the state had no result within
/// `seconds` (its worker was stopped or hung, and was killed).
std::vector<Check> timed_out_checks(Verifier verifier, double seconds);

}  // namespace mintime::detail
