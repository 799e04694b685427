#include <IpIpoptApplication.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "mintime/error.hpp"
#include "mintime/ipopt_solver.hpp"

namespace mintime {
namespace {

// Each line of an Ipopt options file read on its own by an application of Ipopt's registered
// options (silent: no console; Ipopt throws OPTION_INVALID or returns false for a line it refuses), so that the first one Ipopt refuses is named with its number;
// InvalidInput naming options_file, the file and that line.
void check_options_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidInput("options_file", "'" + path + "'", "cannot be read");
  const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string text = line.substr(0, line.find('#'));
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream one(text);
    bool read = false;
    try {
      read = app->Options()->ReadFromStream(*app->Jnlst(), one);
    } catch (const Ipopt::IpoptException&) {  // OPTION_INVALID: Ipopt's way of saying no
    }
    if (!read)
      throw InvalidInput("options_file", "'" + path + "' line " + std::to_string(number),
                         "'" + text + "': Ipopt refuses it (an option it does not have, or a value of the wrong "
                         "type or outside its range)");
  }
}

}  // namespace

void validate(const IpoptOptions& o) {
  require_positive("tolerance", o.tolerance);
  require_positive("constraint_tolerance", o.constraint_tolerance);
  if (o.max_iterations < 0)
    throw InvalidInput("max_iterations", std::to_string(o.max_iterations), "must not be negative");
  require_non_negative("max_cpu_seconds", o.max_cpu_seconds);
  if (!(o.max_wall_seconds >= 0.0 && o.max_wall_seconds <= 1e6))
    throw InvalidInput("max_wall_seconds", format_value(o.max_wall_seconds), "must be between 0 (none) and 1e6 s");
  if (o.print_level < 0 || o.print_level > 12)
    throw InvalidInput("print_level", std::to_string(o.print_level), "must be between 0 and 12");
  if (!(o.linear.pivot_tolerance > 0.0 && o.linear.pivot_tolerance < 1.0))
    throw InvalidInput("linear.pivot_tolerance", format_value(o.linear.pivot_tolerance), "must lie in (0, 1)");
  if (!(o.linear.pivot_tolerance_max >= o.linear.pivot_tolerance && o.linear.pivot_tolerance_max < 1.0))
    throw InvalidInput("linear.pivot_tolerance_max", format_value(o.linear.pivot_tolerance_max),
                       "must lie in [linear.pivot_tolerance, 1)");
  if (o.linear.amalgamation < 1)
    throw InvalidInput("linear.amalgamation", std::to_string(o.linear.amalgamation), "must be at least 1");
  require_non_negative("linear.max_factor_growth", o.linear.max_factor_growth);
  if (o.min_refinement_steps < 0)
    throw InvalidInput("min_refinement_steps", std::to_string(o.min_refinement_steps), "must not be negative");
  if (!(o.residual_ratio_max > 0.0 && o.residual_ratio_max < 1.0))
    throw InvalidInput("residual_ratio_max", format_value(o.residual_ratio_max), "must lie in (0, 1)");
  if (!(o.bound_relax_factor >= 0.0 && o.bound_relax_factor < 1.0))
    throw InvalidInput("bound_relax_factor", format_value(o.bound_relax_factor), "must lie in [0, 1)");
  require_positive("derivative_test_tolerance", o.derivative_test_tolerance);
  if (o.start.mehrotra_iterations < 0)
    throw InvalidInput("start.mehrotra_iterations", std::to_string(o.start.mehrotra_iterations),
                       "must not be negative");
  if (!(o.start.final_time_growth > 1.0) || !std::isfinite(o.start.final_time_growth))
    throw InvalidInput("start.final_time_growth", format_value(o.start.final_time_growth),
                       "must be finite and above 1");
  if (o.start.final_time_growth_steps < 0)
    throw InvalidInput("start.final_time_growth_steps", std::to_string(o.start.final_time_growth_steps),
                       "must not be negative");
  if (!o.options_file.empty()) check_options_file(o.options_file);
}

}  // namespace mintime
