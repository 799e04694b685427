#include "sweep_budget.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "check_text.hpp"
#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"

namespace mintime::detail {

void validate_state_seconds(double seconds) {
  if (!(seconds >= 0.0 && seconds <= 1e6))
    throw InvalidInput("state_seconds", format_value(seconds), "must be between 0 (no watchdog) and 1e6 s");
}

std::vector<Check> timed_out_checks(Verifier verifier, double seconds) {
  std::vector<Check> checks;
  const std::string why =
      printf_string("no result within %g s: the state's worker was stopped or hung, and was killed", seconds);
  for (const std::string& name : sweep_check_names(verifier))
    checks.push_back(unverified_check(verifier, name, std::numeric_limits<double>::quiet_NaN(), why));
  return checks;
}

}  // namespace mintime::detail
