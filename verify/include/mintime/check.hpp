#pragma once
// One optimality condition checked: its record, its verdict and its one JSON form, shared by
// `mintime verify`, the general verifier, the sweep's worker results and `mintime merge`.

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mintime/check_catalog.hpp"
#include "mintime/enum_names.hpp"

namespace mintime {

/// pass, fail, or unverified (a solver did not converge, so the check could not be made).
enum class CheckStatus { Pass, Fail, Unverified };

/// The names of CheckStatus (enum_names.hpp).
constexpr std::array<EnumName<CheckStatus>, 3> enum_names(CheckStatus) {
  return {{{CheckStatus::Pass, "pass"}, {CheckStatus::Fail, "fail"}, {CheckStatus::Unverified, "unverified"}}};
}

/// "pass", "fail", "unverified".
inline std::string to_string(CheckStatus status) { return std::string(enum_name(status)); }

/// The inverse of to_string; anything else is Unverified (a record that cannot be trusted).
CheckStatus parse_check_status(const std::string& text);

/// The measured figure, its tolerance and where that comes from.
struct Check {
  std::string name;
  CheckStatus status;
  double value;          ///< NaN when it could not be measured
  double tolerance;
  std::string tolerance_source;
  std::string detail;
};

/// A check with `status` whose tolerance_source is the catalog's tolerance rule for `name`, so
/// that reports, sweeps and docs state one text; std::logic_error when the catalog does not
/// define `name` for `verifier` (every check is defined there first), or when it fixes the
/// tolerance and `tolerance` is another number (NaN: the catalog's).
Check catalog_check(Verifier verifier, std::string name, CheckStatus status, double value, double tolerance,
                    std::string detail);

/// catalog_check, Pass when `ok`, else Fail.
Check judged_check(Verifier verifier, std::string name, bool ok, double value, double tolerance,
                   std::string detail = "");

/// catalog_check of a check whose catalog row fixes its tolerance (catalog_tolerance): Pass when
/// |value| is within it, else Fail (a NaN value too).
Check fixed_tolerance_check(Verifier verifier, std::string name, double value, std::string detail = "");

/// catalog_check, Unverified with no value: why it could not be made goes in `detail`.
Check unverified_check(Verifier verifier, std::string name, double tolerance, std::string detail);

/// The first check named `name`; nullptr when there is none.
const Check* find_check(const std::vector<Check>& checks, const std::string& name);

/// fail if any check failed, else unverified if any was, else pass (also for no checks: callers
/// that can have none decide what nothing verified means).
CheckStatus verdict_of(const std::vector<Check>& checks);

/// {name, status, value, tolerance, tolerance_source, detail}; a NaN is null and ±∞ is the
/// string "inf" / "-inf", so that check_from_json gives the record back exactly.
nlohmann::json to_json(const Check& check);

/// The record to_json wrote; throws InvalidInput (field `check`) for anything else.
Check check_from_json(const nlohmann::json& json);

/// A Markdown table, one row per check: name, status, value, tolerance, its source, detail.
std::string markdown_table(const std::vector<Check>& checks);

}  // namespace mintime
