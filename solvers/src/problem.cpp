#include "mintime/problem.hpp"

#include <algorithm>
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
  require_count("endpoint", b.endpoint.size(), problem.endpoint_count());
  if (problem.endpoints && problem.endpoints->state_count() != problem.state_count())
    throw InvalidInput("endpoints", std::to_string(problem.endpoints->state_count()) + " states",
                       "must equal the model's " + std::to_string(problem.state_count()));
  for (std::size_t i = 0; i < b.endpoint.size(); ++i)
    require_interval(indexed("endpoint", i), b.endpoint[i].lower, b.endpoint[i].upper);
  require_count("parameters", b.parameters.size(), problem.parameter_count());
  if (problem.endpoints && problem.endpoints->parameter_count() != problem.parameter_count())
    throw InvalidInput("endpoints", std::to_string(problem.endpoints->parameter_count()) + " parameters",
                       "must equal the model's " + std::to_string(problem.parameter_count()));
  for (std::size_t i = 0; i < b.parameters.size(); ++i)
    require_interval(indexed("parameters", i), b.parameters[i].lower, b.parameters[i].upper);
  const std::vector<double>& guess = problem.initial_guess.parameters;
  if (!guess.empty()) {
    require_count("initial_guess.parameters", guess.size(), problem.parameter_count());
    for (std::size_t i = 0; i < guess.size(); ++i) {
      require_finite(indexed("initial_guess.parameters", i), guess[i]);
      if (guess[i] < b.parameters[i].lower || guess[i] > b.parameters[i].upper)
        throw InvalidInput(indexed("initial_guess.parameters", i), format_value(guess[i]),
                           "lies outside the bounds of parameters[" + std::to_string(i) + "]");
    }
  }
  require_non_negative("final_time_min", b.final_time_min);
  // Equal bounds fix the final time (a positive one: the mesh is tf times its fractions).
  if (std::isnan(b.final_time_max) || b.final_time_max < b.final_time_min || !(b.final_time_max > 0.0))
    throw InvalidInput("final_time_max", format_value(b.final_time_max),
                       "must be positive and at least final_time_min = " + format_value(b.final_time_min));
  validate_final_time_guess("initial_guess.final_time", problem.initial_guess.final_time, b);
  require_non_negative("final_time_weight", b.final_time_weight);
  require_non_negative("running_cost_weight", b.running_cost_weight);
  if (b.final_time_weight == 0.0 && !problem.has_running_cost() && !problem.has_mayer_cost())
    throw InvalidInput("final_time_weight", "0",
                       "leaves the objective empty: the problem has no running cost (with a nonzero weight) and no "
                       "Mayer cost");
}

std::string not_minimum_time(const Problem& p) {
  const ProblemBounds& b = p.bounds;
  if (b.final_time_weight != 1.0) return "the objective weighs tf by " + format_value(b.final_time_weight) + ", not 1";
  if (p.has_running_cost())
    return "the objective has a running cost (weight " + format_value(b.running_cost_weight) + ")";
  if (p.has_mayer_cost()) return "the objective has a Mayer cost";
  if (b.final_time_min == b.final_time_max) return "the final time is fixed";
  if (p.endpoint_count() > 0) return std::to_string(p.endpoint_count()) + " endpoint constraint(s)";
  if (p.parameter_count() > 0) return std::to_string(p.parameter_count()) + " static parameter(s)";
  if (p.time_dependent()) return "the dynamics, path or running cost depend on t";
  return "";
}

double bound_middle(const Bound& b) {
  if (std::isfinite(b.lower) && std::isfinite(b.upper)) return 0.5 * (b.lower + b.upper);
  if (std::isfinite(b.lower)) return std::max(b.lower, 0.0);
  if (std::isfinite(b.upper)) return std::min(b.upper, 0.0);
  return 0.0;
}

double parameter_guess(const Problem& p, int k) {
  const auto i = static_cast<std::size_t>(k);
  const std::vector<double>& guess = p.initial_guess.parameters;
  return guess.empty() ? bound_middle(p.bounds.parameters[i]) : guess[i];
}

void validate_bound(const std::string& field, const Bound& bound) { require_interval(field, bound.lower, bound.upper); }

void require_autonomous(const PointFunctions& functions, const std::string& field) {
  if (functions.parameter_count() > 0)
    throw InvalidInput(field, std::to_string(functions.parameter_count()) + " static parameter(s)",
                       "only f(x, u) without parameters is supported here");
  if (functions.time_dependent())
    throw InvalidInput(field, "time-dependent functions", "only f(x, u) without t is supported here");
}

void validate_final_time_guess(const std::string& field, double guess, const ProblemBounds& b) {
  require_positive(field, guess);
  if (guess < b.final_time_min || guess > b.final_time_max)
    throw InvalidInput(field, format_value(guess),
                       "must lie in [final_time_min, final_time_max] = [" + format_value(b.final_time_min) + ", " +
                           format_value(b.final_time_max) + "]");
}

}  // namespace mintime
