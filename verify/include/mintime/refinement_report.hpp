#pragma once
// `mintime solve --refine`: a switching-time refinement as JSON and as readable lines.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mintime/switching_time_refinement.hpp"

namespace mintime {

/// Names of a problem's states and controls, for the report's keys.
struct RefinementNames {
  std::vector<std::string> states;
  std::vector<std::string> controls;
};

/// `status`, `reason`, the collocation's and the refined tf, switch times per control, the arcs,
/// terminal defect, integrator error and its tf equivalent, the terminal multipliers, Ipopt's
/// iterations and status, seconds, the structure read from collocation, and the certificate
/// (`passed`, each condition with value, tolerance and its source, missing switches). Fields that
/// only a refined result has are null otherwise.
nlohmann::json to_json(const RefinementResult& result, const RefinementNames& names);

/// A few lines: status, tf and its change, switches, accuracy, cost and the certificate.
std::string format_refinement(const RefinementResult& result, const RefinementNames& names);

}  // namespace mintime
