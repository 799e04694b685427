#pragma once
// Every check the two verifiers report, in one table: its name, where it is reported, whether a
// sweep repeats it per state, its tolerance -- the number itself where it is one, and the rule it
// follows -- and what it measures. The checks take a fixed tolerance from here
// (catalog_tolerance), the sweeps' CSV columns and `mintime verify --list-checks` come from it,
// and a test holds the reports and docs/verification.md to it.

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mintime/enum_names.hpp"

namespace mintime {

/// The paper's closed-form verifier (verification.hpp) or the general one (problem_verification.hpp).
enum class Verifier { PaperCase, General };

/// The names of Verifier (enum_names.hpp).
constexpr std::array<EnumName<Verifier>, 2> enum_names(Verifier) {
  return {{{Verifier::PaperCase, "paper-case"}, {Verifier::General, "general"}}};
}

/// "paper-case", "general".
inline std::string_view to_string(Verifier verifier) { return enum_name(verifier); }

/// One check as the catalog defines it.
struct CheckDefinition {
  Verifier verifier;
  std::string_view name;
  std::string_view scope;       ///< paper case: "per joint" or "shared"; general: "from x0"
  bool in_sweep;                ///< a sweep reports it per state (a CSV column)
  double tolerance_value;       ///< the tolerance where it is one number; NaN where the check derives it per case
  std::string_view tolerance;   ///< the rule the tolerance follows
  std::string_view measures;    ///< what the value is
};

/// Every definition, each verifier's in report order.
std::span<const CheckDefinition> check_catalog();

/// The definition of `name` in `verifier`'s checks; nullptr when there is none.
const CheckDefinition* find_check_definition(Verifier verifier, std::string_view name);

/// The fixed tolerance of `name` in `verifier`'s checks, the one number every report of it
/// carries; std::logic_error when the catalog does not define `name` or derives its tolerance per case.
double catalog_tolerance(Verifier verifier, std::string_view name);

/// The names `verifier`'s sweep reports per state, in catalog order: its CSV columns.
std::vector<std::string> sweep_check_names(Verifier verifier);

/// The catalog as a Markdown table (verifier, check, scope, in sweep, tolerance, measures).
std::string check_catalog_markdown();

}  // namespace mintime
