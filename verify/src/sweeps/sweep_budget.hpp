#pragma once
// The per-state watchdog of both sweeps (private to verify/): its budget and what a state that
// ran out of it reports.

#include <string>
#include <vector>

#include "mintime/check.hpp"
#include "mintime/check_catalog.hpp"
#include "process_pool.hpp"

namespace mintime::detail {

/// Throws InvalidInput (field state_seconds) unless 0 <= seconds <= 1e6.
void validate_state_seconds(double seconds);

/// Every check `verifier`'s sweep reports per state, unverified: the state had no result within
/// `seconds` (its worker was stopped or hung, and was killed).
std::vector<Check> timed_out_checks(Verifier verifier, double seconds);

/// Every check `verifier`'s sweep reports per state, unverified: the state's worker process ended
/// before its result, as `how` says (a signal, an exit, a hung call: process_pool.hpp's JobBudget::lost).
std::vector<Check> lost_checks(Verifier verifier, const std::string& how);

/// Why a state has no result where every check of it says so (timed_out_checks, lost_checks),
/// else "".
std::string lost_state_note(const std::vector<Check>& checks);

/// The worker budget of a sweep's states: `seconds` each (timed_out_checks past it), and a
/// state whose worker dies is that state's row, unverified with how it died (lost_checks).
JobBudget state_budget(Verifier verifier, double seconds);

}  // namespace mintime::detail
