#include "python_problem.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <functional>
#include <memory>

#include <string>
#include <utility>
#include <vector>

#include "flag_names.hpp"
#include "mintime/error.hpp"
#include "mintime/expression_problem.hpp"
#include "mintime/front_end_problem.hpp"
#include "mintime/request_options.hpp"

namespace py = pybind11;

namespace mintime::python {
namespace {

using Op = ExpressionOperation;

// The operations by the names the package records them under (python/mintime/symbolic.py).
const std::vector<std::pair<const char*, Op>>& operation_names() {
  static const std::vector<std::pair<const char*, Op>> names = {
      {"input", Op::input},     {"constant", Op::constant}, {"add", Op::add},       {"subtract", Op::subtract},
      {"multiply", Op::multiply}, {"divide", Op::divide},   {"negate", Op::negate}, {"power", Op::power},
      {"sqrt", Op::sqrt},       {"exp", Op::exp},           {"log", Op::log},       {"sin", Op::sin},
      {"cos", Op::cos},         {"tan", Op::tan},           {"asin", Op::asin},     {"acos", Op::acos},
      {"atan", Op::atan},       {"sinh", Op::sinh},         {"cosh", Op::cosh},     {"tanh", Op::tanh},
      {"abs", Op::abs},         {"atan2", Op::atan2},       {"minimum", Op::minimum}, {"maximum", Op::maximum}};
  return names;
}

// (input_count, operations, firsts, seconds, values, outputs) as a graph.
ExpressionGraph graph_of(const py::tuple& t) {
  ExpressionGraph g;
  g.input_count = t[0].cast<int>();
  const auto operations = t[1].cast<std::vector<int>>();
  const auto firsts = t[2].cast<std::vector<int>>(), seconds = t[3].cast<std::vector<int>>();
  const auto values = t[4].cast<std::vector<double>>();
  for (std::size_t k = 0; k < operations.size(); ++k)
    g.nodes.push_back({static_cast<Op>(operations[k]), firsts[k], seconds[k], values[k]});
  g.outputs = t[5].cast<std::vector<int>>();
  return g;
}

std::vector<Bound> bounds_of(const py::dict& spec, const char* lower, const char* upper) {
  const auto lo = spec[lower].cast<std::vector<double>>(), hi = spec[upper].cast<std::vector<double>>();
  std::vector<Bound> b;
  for (std::size_t i = 0; i < lo.size(); ++i) b.push_back({lo[i], hi[i]});
  return b;
}

std::vector<BoundaryCondition> conditions_of(const py::handle& pairs) {
  std::vector<BoundaryCondition> c;
  for (const auto& [lower, upper] : pairs.cast<std::vector<std::pair<double, double>>>()) c.push_back({lower, upper});
  return c;
}

ExpressionFunctions functions_of(const py::dict& spec) {
  ExpressionFunctions f;
  f.state_count = static_cast<int>(spec["state_lower"].cast<std::vector<double>>().size());
  f.control_count = static_cast<int>(spec["control_lower"].cast<std::vector<double>>().size());
  f.parameter_count = static_cast<int>(spec["parameter_lower"].cast<std::vector<double>>().size());
  f.time_dependent = spec["time_dependent"].cast<bool>();
  f.point = graph_of(spec["point"].cast<py::tuple>());
  f.path_count = spec["path_count"].cast<int>();
  f.has_running_cost = spec["has_running_cost"].cast<bool>();
  f.endpoint = graph_of(spec["endpoint"].cast<py::tuple>());
  f.endpoint_count = spec["endpoint_count"].cast<int>();
  f.has_mayer_cost = spec["has_mayer_cost"].cast<bool>();
  return f;
}

ProblemBounds problem_bounds_of(const py::dict& spec) {
  ProblemBounds b;
  b.states = bounds_of(spec, "state_lower", "state_upper");
  b.controls = bounds_of(spec, "control_lower", "control_upper");
  b.path = bounds_of(spec, "path_lower", "path_upper");
  b.initial = conditions_of(spec["initial"]);
  b.final = conditions_of(spec["final"]);
  b.endpoint = bounds_of(spec, "endpoint_lower", "endpoint_upper");
  b.parameters = bounds_of(spec, "parameter_lower", "parameter_upper");
  b.final_time_min = spec["final_time_min"].cast<double>();
  b.final_time_max = spec["final_time_max"].cast<double>();
  b.final_time_weight = spec["final_time_weight"].cast<double>();
  b.running_cost_weight = spec["running_cost_weight"].cast<double>();
  return b;
}

// InvalidInput naming `guess` for its result at tf.
InvalidInput bad_guess(double tf, const std::string& requirement) {
  return InvalidInput("guess", "guess(" + format_value(tf) + ")", requirement);
}

// guess(tf)'s (times, states, controls) as a trajectory of n states and m controls.
TrajectoryGuess trajectory_of(const py::object& result, double tf, int n, int m) {
  const std::string shape = "must return (times, states, controls): k increasing times from 0 to tf, k x " +
                            std::to_string(n) + " states and k x " + std::to_string(m) + " controls";
  TrajectoryGuess g{tf, {}, {}, {}};
  try {
    const auto parts = result.cast<py::tuple>();
    if (parts.size() != 3) throw bad_guess(tf, shape);
    g.times = parts[0].cast<Eigen::VectorXd>();
    g.states = parts[1].cast<Eigen::MatrixXd>();
    g.controls = parts[2].cast<Eigen::MatrixXd>();
  } catch (const py::cast_error&) {
    throw bad_guess(tf, shape);
  }
  const Eigen::Index k = g.times.size();
  if (k < 2 || g.states.rows() != k || g.states.cols() != n || g.controls.rows() != k || g.controls.cols() != m)
    throw bad_guess(tf, shape);
  if (!g.times.allFinite() || !g.states.allFinite() || !g.controls.allFinite())
    throw bad_guess(tf, "must return finite numbers");
  return g;
}

// The Python guess(tf) as Problem::guess. The requests run without the GIL: each call takes it
// back, and the callable is released under it (the function's copies share one reference).
std::function<TrajectoryGuess(double)> python_guess(const py::object& guess, int n, int m) {
  const std::shared_ptr<py::object> held(new py::object(guess), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
  return [held, n, m](double tf) {
    py::gil_scoped_acquire gil;
    try {
      return trajectory_of((*held)(tf), tf, n, m);
    } catch (py::error_already_set& e) {
      if (e.matches(PyExc_KeyboardInterrupt) || e.matches(PyExc_SystemExit)) throw;  // Ctrl-C stops the call
      throw bad_guess(tf, std::string("raised ") + e.what());
    }
  };
}

// The library's fields as mintime.Problem's keywords.
const FlagNames problem_keywords = {{"states", "state_lower"},
                                    {"controls", "control_lower"},
                                    {"path", "path_lower"},
                                    {"initial", "initial_state"},
                                    {"final", "final_state"},
                                    {"endpoint", "endpoint_lower"},
                                    {"parameters", "parameter_lower"},
                                    {"initial_guess.final_time", "final_time_guess"},
                                    {"initial_guess.parameters", "parameter_guess"}};

// The problem of the package's record, InvalidInput naming the library's fields (problem_keywords).
FrontEndProblem recorded_problem(const py::dict& spec) {
  const ExpressionFunctions functions = functions_of(spec);
  InitialGuess guess{spec["final_time_guess"].cast<double>(), spec["parameter_guess"].cast<std::vector<double>>()};
  FrontEndProblem p{validate_under_options(problem_keywords,
                                           [&] {
                                             Problem q = expression_problem(spec["name"].cast<std::string>(),
                                                                            functions, problem_bounds_of(spec), guess);
                                             validate_final_time_guess("initial_guess.final_time",
                                                                       q.initial_guess.final_time, q.bounds);
                                             return q;
                                           }),
                    spec["state_names"].cast<std::vector<std::string>>(),
                    spec["control_names"].cast<std::vector<std::string>>(),
                    spec["path_names"].cast<std::vector<std::string>>()};
  if (const py::object guess = spec["guess"]; !guess.is_none()) {
    p.problem.guess = python_guess(guess, functions.state_count, functions.control_count);
  }
  return named(p);
}

// The package's record of a Problem (problem.py, Problem.__init__) as the requests' problem;
// InvalidInput names the Problem's keywords.
FrontEndProblem problem_of(const py::dict& spec) {
  try {
    return recorded_problem(spec);
  } catch (const InvalidInput& e) {
    throw rendered(e, false);  // keywords, not flags
  }
}

}  // namespace

void bind_problem(py::module_& m) {
  m.def(
      "expression_operations",
      [] {
        py::dict d;
        for (const auto& [name, op] : operation_names()) d[name] = static_cast<int>(op);
        return d;
      },
      "The expression graph's operations: name -> value.");
  py::class_<FrontEndProblem>(m, "ExpressionProblem", "A mintime.Problem's graphs and bounds, as the requests take it.")
      .def(py::init(&problem_of), py::arg("spec"))
      .def_readonly("state_names", &FrontEndProblem::state_names)
      .def_readonly("control_names", &FrontEndProblem::control_names)
      .def_readonly("path_names", &FrontEndProblem::path_names)
      .def_property_readonly("linear_dynamics", [](const FrontEndProblem& p) { return p.problem.linear_dynamics; });
}

}  // namespace mintime::python
