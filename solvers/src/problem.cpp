#include "mintime/problem.hpp"

#include <cmath>
#include <string>

#include "mintime/error.hpp"

namespace mintime {
namespace {

std::string indexed(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

void require_count(const char* field, std::size_t actual, int expected) {
  if (actual != static_cast<std::size_t>(expected))
    throw InvalidInput(std::string(field) + ".size()", std::to_string(actual),
                       "must equal the model's " + std::to_string(expected));
}

void require_interval(const std::string& field, double lower, double upper) {
  if (std::isnan(lower)) throw InvalidInput(field + ".lower", "nan", "must be a number");
  if (std::isnan(upper)) throw InvalidInput(field + ".upper", "nan", "must be a number");
  if (lower > upper)
    throw InvalidInput(field, "[" + format_value(lower) + ", " + format_value(upper) + "]",
                       "lower is above upper");
}

void validate_boundary(const char* name, const std::vector<BoundaryCondition>& conditions,
                       const std::vector<Bound>& states) {
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const BoundaryCondition& c = conditions[i];
    require_interval(indexed(name, i), c.lower, c.upper);
    if (c.is_fixed()) require_finite(indexed(name, i), c.lower);
    if (c.upper < states[i].lower || c.lower > states[i].upper)
      throw InvalidInput(indexed(name, i),
                         "[" + format_value(c.lower) + ", " + format_value(c.upper) + "]",
                         "lies outside the bounds of states[" + std::to_string(i) + "]");
  }
}

}  // namespace

void validate(const Problem& problem) {
  if (!problem.functions) throw InvalidInput("functions", "null", "the problem has no model");
  const ProblemBounds& b = problem.bounds;
  require_count("states", b.states.size(), problem.state_count());
  require_count("controls", b.controls.size(), problem.control_count());
  require_count("path", b.path.size(), problem.path_count());
  require_count("initial", b.initial.size(), problem.state_count());
  require_count("final", b.final.size(), problem.state_count());
  for (std::size_t i = 0; i < b.states.size(); ++i)
    require_interval(indexed("states", i), b.states[i].lower, b.states[i].upper);
  for (std::size_t i = 0; i < b.controls.size(); ++i)
    require_interval(indexed("controls", i), b.controls[i].lower, b.controls[i].upper);
  for (std::size_t i = 0; i < b.path.size(); ++i)
    require_interval(indexed("path", i), b.path[i].lower, b.path[i].upper);
  validate_boundary("initial", b.initial, b.states);
  validate_boundary("final", b.final, b.states);
  require_non_negative("final_time_min", b.final_time_min);
  if (std::isnan(b.final_time_max) || b.final_time_max <= b.final_time_min)
    throw InvalidInput("final_time_max", format_value(b.final_time_max),
                       "must be above final_time_min = " + format_value(b.final_time_min));
  validate_final_time_guess("final_time_guess", b.final_time_guess, b);
  require_non_negative("running_cost_weight", b.running_cost_weight);
}

void validate_final_time_guess(const std::string& field, double guess, const ProblemBounds& b) {
  require_positive(field, guess);
  if (guess < b.final_time_min || guess > b.final_time_max)
    throw InvalidInput(field, format_value(guess),
                       "must lie in [final_time_min, final_time_max] = [" + format_value(b.final_time_min) + ", " +
                           format_value(b.final_time_max) + "]");
}

}  // namespace mintime
