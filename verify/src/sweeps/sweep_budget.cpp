#include "sweep_budget.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "check_text.hpp"
#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"
#include "sweep_state_result.hpp"

namespace mintime::detail {

void validate_state_seconds(double seconds) {
  if (!(seconds >= 0.0 && seconds <= 1e6))
    throw InvalidInput("state_seconds", format_value(seconds), "must be between 0 (no watchdog) and 1e6 s");
}

namespace {

// Every check of the sweep, unverified for `why`.
std::vector<Check> unverified_checks(Verifier verifier, const std::string& why) {
  std::vector<Check> checks;
  for (const std::string& name : sweep_check_names(verifier))
    checks.push_back(unverified_check(verifier, name, std::numeric_limits<double>::quiet_NaN(), why));
  return checks;
}

}  // namespace

std::vector<Check> timed_out_checks(Verifier verifier, double seconds) {
  return unverified_checks(
      verifier, printf_string("no result within %g s: the state's worker was stopped or hung, and was killed", seconds));
}

std::vector<Check> lost_checks(Verifier verifier, const std::string& how) {
  return unverified_checks(verifier, "no result: the state's worker process " + how);
}

std::string lost_state_note(const std::vector<Check>& checks) {
  if (checks.empty() || checks.front().detail.rfind("no result", 0) != 0) return "";
  for (const Check& c : checks)
    if (c.status != CheckStatus::Unverified || c.detail != checks.front().detail) return "";
  return checks.front().detail;
}

JobBudget state_budget(Verifier verifier, double seconds) {
  JobBudget budget{seconds, encode_state_result({.checks = timed_out_checks(verifier, seconds)}), {}};
  budget.lost = [verifier](const LostJob& lost) {
    return encode_state_result({.checks = lost_checks(verifier, lost.how)});
  };
  return budget;
}

}  // namespace mintime::detail
