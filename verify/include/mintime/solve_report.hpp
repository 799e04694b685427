#pragma once
// `mintime solve`: a collocation solve's results as JSON, a table and CSV.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mintime/ipopt_solver.hpp"
#include "mintime/switching_time_refinement.hpp"

namespace mintime {

/// A named signal whose sign changes are the switches (a control, or a path value such as θ̈).
struct SwitchingSignal {
  std::string name;
  bool is_path;  ///< a column of path_values rather than of controls
  int column;
};

/// Everything `mintime solve` reports.
struct SolveReport {
  std::string problem;
  MeshOptions mesh;
  nlohmann::json parameters;  ///< the problem's parameters, as given
  std::vector<std::string> state_names;
  std::vector<std::string> control_names;
  std::vector<std::string> path_names;
  std::vector<SwitchingSignal> signals;
  MultiStartResult run;
  std::optional<RefinementResult> refinement;  ///< with --refine
};

/// Switch times of each signal in the kept solution.
nlohmann::json switch_times_json(const SolveReport& report);
/// `status`, `solver_status`, `final_time`, `iterations`, `solve_seconds`, `max_violation`,
/// `switch_times`, every attempt, the parameters, the software versions, and `refinement`
/// (refinement_report.hpp; null without one).
nlohmann::json to_json(const SolveReport& report);
/// A readable summary.
std::string format_table(const SolveReport& report);
/// The solution as CSV: one row per collocation point (kind node or midpoint: t, states,
/// controls, path values) and one per interval (kind costate: t at the interval's middle, λ).
std::string solution_csv(const SolveReport& report);

}  // namespace mintime
