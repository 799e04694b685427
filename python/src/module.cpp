// mintime._mintime: the library's typed requests (solve, reproduce, verify, merge) for the Python package
// (python/mintime/__init__.py), with their reports as Python objects and NumPy arrays.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "flag_names.hpp"
#include "mintime/call_control.hpp"
#include "mintime/error.hpp"
#include "mintime/front_end_problem.hpp"
#include "mintime/monte_carlo.hpp"
#include "mintime/output_transaction.hpp"
#include "mintime/paper_figures.hpp"
#include "mintime/reproduce_request.hpp"
#include "mintime/solve_request.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/merge_request.hpp"
#include "mintime/verification_laws.hpp"
#include "mintime/verify_request.hpp"
#include "call_runner.hpp"
#include "process_pool.hpp"
#include "python_law.hpp"
#include "python_problem.hpp"
#include "version.hpp"

namespace py = pybind11;
using namespace mintime;

namespace {

// The kept solution's arrays (solve_result.hpp names them).
py::dict solution_arrays(const SolveReport& report) {
  py::dict d;
  if (report.run.best < 0) return d;
  const SolveResult& r = report.run.result();
  d["times"] = r.times;
  d["states"] = r.states;
  d["controls"] = r.controls;
  d["path_values"] = r.path_values;
  py::array_t<bool> is_node(static_cast<py::ssize_t>(r.is_node.size()));
  for (std::size_t k = 0; k < r.is_node.size(); ++k) is_node.mutable_at(static_cast<py::ssize_t>(k)) = r.is_node[k];
  d["is_node"] = is_node;
  d["costate_times"] = r.costate_times;
  d["costates"] = r.costates;
  d["parameters"] = r.parameters;
  return d;
}

// The law's run from x0, a row per sample (closed_loop.hpp's ClosedLoopTrajectory).
py::dict closed_loop_arrays(const ClosedLoopTrajectory& run) {
  py::dict d;
  d["times"] = run.times;
  d["states"] = run.states;
  d["controls"] = run.controls;
  return d;
}

// Every sample of the run, one row each (arm_simulation.hpp's ArmSample).
py::dict trajectory_arrays(const ReproductionReport& report) {
  const std::vector<ArmSample>& samples = report.simulation.samples;
  const auto rows = static_cast<Eigen::Index>(samples.size());
  Eigen::VectorXd t(rows);
  Eigen::MatrixXd theta(rows, 2), theta_dot(rows, 2), v(rows, 2), tau(rows, 2), measured(rows, 2), estimated(rows, 2),
      estimated_dot(rows, 2);
  for (Eigen::Index k = 0; k < rows; ++k) {
    const ArmSample& s = samples[static_cast<std::size_t>(k)];
    t(k) = s.t;
    theta.row(k) = s.theta.transpose();
    theta_dot.row(k) = s.theta_dot.transpose();
    v.row(k) = s.v.transpose();
    tau.row(k) = s.tau.transpose();
    measured.row(k) = s.measured_theta.transpose();
    estimated.row(k) = s.estimated_theta.transpose();
    estimated_dot.row(k) = s.estimated_theta_dot.transpose();
  }
  py::dict d;
  d["t"] = t;
  d["theta"] = theta;
  d["theta_dot"] = theta_dot;
  d["v"] = v;
  d["tau"] = tau;
  d["measured_theta"] = measured;
  d["estimated_theta"] = estimated;
  d["estimated_theta_dot"] = estimated_dot;
  return d;
}

// A JSON value as the Python object json.loads would make of its text: a NaN or an infinity, which
// JSON cannot hold and nlohmann writes as null, is None.
py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: {
      const double v = j.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const nlohmann::json& item : j) list.append(to_python(item));
      return list;
    }
    default: {
      py::dict dict;
      for (const auto& [key, item] : j.items()) dict[py::str(key)] = to_python(item);
      return dict;
    }
  }
}

// A keyword's value as an option's value: True/False, an int, a float, text, or numbers.
OptionValue option_value_of(const std::string& name, const py::handle& value) {
  const py::module_ numpy = py::module_::import("numpy");
  if (py::isinstance<py::bool_>(value) || py::isinstance(value, numpy.attr("bool_"))) return value.cast<bool>();
  if (py::isinstance<py::int_>(value) || py::isinstance(value, numpy.attr("integer"))) return value.cast<long long>();
  if (py::isinstance<py::float_>(value) || py::isinstance(value, numpy.attr("floating"))) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::sequence>(value) || py::isinstance<py::array>(value)) {
    std::vector<double> numbers;
    for (const py::handle item : py::iter(value)) {
      if (py::isinstance<py::bool_>(item) || !(py::isinstance<py::int_>(item) || py::isinstance<py::float_>(item)))
        throw InvalidInput(name, std::string(py::repr(value)), "must be a number, text or a sequence of numbers");
      numbers.push_back(item.cast<double>());
    }
    return numbers;
  }
  throw InvalidInput(name, std::string(py::repr(value)), "must be a number, text or a sequence of numbers");
}

// Each keyword that is not None sets the request's option of its name, through `set`.
template <class R, class Set>
void set_from_keywords(R& request, const py::dict& keywords, const Set& set) {
  for (const auto& [key, value] : keywords) {
    if (value.is_none()) continue;
    const std::string name = py::cast<std::string>(key);
    set(request, name, option_value_of(name, value));
  }
}

// mintime.solve: the keywords set the request's options (None: the default); the report as the
// JSON of `mintime solve --json` (as Python objects) and the kept solution's arrays.
py::dict solve_from_python(const py::dict& keywords, const std::string& csv, const py::object& problem,
                           const py::object& progress) {
  SolveRequest request;
  SolveReport report;
  try {
    set_from_keywords(request, keywords, set_solve_option);
    if (!problem.is_none()) request.front_end_problem = problem.cast<const FrontEndProblem&>();
    python::run_interruptibly([&] { report = run_solve(request); }, progress);
  } catch (const InvalidInput& e) {
    throw rendered(e, false);  // keywords, not flags
  }
  const bool converged = report.run.best >= 0;
  if (!csv.empty() && converged) write_file_atomically(csv, solution_csv(report));
  py::dict result;
  result["json"] = to_python(to_json(report));
  result["converged"] = converged;
  result["solution"] = solution_arrays(report);
  return result;
}

// One built-in joint law v = law(e, ė) for the bounds, callable from Python.
struct BuiltInJointLaw {
  std::string name;
  ControlBounds bounds;
  LawUnderTest law;
  std::shared_ptr<ControlLaw> instance;  // for calls from Python: the built-in laws are stateless
};

// The law a Python caller hands over in place of the option `law`: a mintime.laws object, or a
// callable with its claimed time-to-go; none for None.
std::optional<FrontEndLaw> front_end_law(const py::object& law, const std::string& law_name,
                                         const py::object& time_to_go) {
  if (law.is_none()) return std::nullopt;
  if (py::isinstance<BuiltInJointLaw>(law)) {
    const LawUnderTest joint = law.cast<const BuiltInJointLaw&>().law;  // its sizes checked where it is used
    return FrontEndLaw{joint.name, [joint](int, int) { return joint; }, true};
  }
  // Handles, not objects: the verifier copies the factory without the GIL; the call holds both.
  // The interpreter is kept consistent across the worker processes' forks (fork_hooks below).
  const py::handle callable = law, claimed = time_to_go;
  return FrontEndLaw{law_name,
                     [law_name, callable, claimed](int n, int m) {
                       return python::python_law_under_test(law_name, callable, n, m, claimed);
                     },
                     true};
}

// mintime.reproduce: the keywords set the request's options (None: the default); one run's JSON
// and trajectory, or with `runs` the Monte Carlo study's JSON. `csv` and `plot` as the command's.
py::dict reproduce_from_python(const py::dict& keywords, const std::string& csv, const std::string& plot,
                               const py::object& law, const std::string& law_name, const py::object& progress) {
  ReproduceRequest request;
  py::dict result;
  try {
    set_from_keywords(request, keywords, set_reproduce_option);
    request.front_end_law = front_end_law(law, law_name, py::none());
    if (is_monte_carlo(request)) {
      const MonteCarloRequest mc = monte_carlo_request(request);
      MonteCarloReport report;
      python::run_interruptibly([&] { report = run_monte_carlo(mc); }, progress);
      result["json"] = to_python(to_json(report));
      return result;
    }
    const ReproductionRequest run = reproduction_request(request);
    ReproductionReport report;
    python::run_interruptibly([&] { report = run_reproduction(run); }, progress);
    write_reproduction_files(report, csv, plot);
    result["json"] = to_python(to_json(report));
    result["trajectory"] = trajectory_arrays(report);
  } catch (const InvalidInput& e) {
    throw rendered(e, false);  // keywords, not flags
  }
  return result;
}

// mintime.verify: the keywords set the request's options (None: the default), `law` replaces the
// option law; the JSON of `mintime verify --json` (as Python objects). The
// request's files (the report, a sweep's CSV and heat maps) are written as the command's.
py::dict verify_from_python(const py::dict& keywords, const py::object& law, const std::string& law_name,
                            const py::object& time_to_go, const py::object& problem, const py::object& progress) {
  VerifyRequest request;
  VerifyOutcome outcome;
  std::string csv;
  try {
    set_from_keywords(request, keywords, set_verify_option);
    request.front_end_law = front_end_law(law, law_name, time_to_go);
    if (!problem.is_none()) request.front_end_problem = problem.cast<const FrontEndProblem&>();
    python::run_interruptibly(  // a Python law takes the GIL back for each call
        [&] {
          outcome = run_verify(request);
          throw_if_interrupted();  // no output for a call its caller stopped
          csv = write_verify_files(outcome, request);
        },
        progress);
  } catch (const InvalidInput& e) {
    throw rendered(e, false);  // keywords, not flags
  }
  py::dict result;
  result["json"] = to_python(to_json(outcome, csv));
  if (outcome.problem) result["closed_loop"] = closed_loop_arrays(outcome.problem->closed_loop);
  return result;
}

// mintime.merge: the keywords set the request's options (None: the default); the JSON of
// `mintime merge --json`, the merged sweep.csv and heat maps written as the command's.
py::dict merge_from_python(const py::dict& keywords, const std::vector<std::string>& inputs,
                           const py::object& progress) {
  MergeRequest request;
  request.inputs = inputs;
  SweepTable merged;
  std::string csv;
  try {
    set_from_keywords(request, keywords, set_merge_option);
    python::run_interruptibly(
        [&] {
          merged = run_merge(request);
          throw_if_interrupted();  // no output for a call its caller stopped
          csv = write_merge_files(merged, request);
        },
        progress);
  } catch (const InvalidInput& e) {
    throw rendered(e, false);  // keywords, not flags
  }
  py::dict result;
  result["json"] = to_python(to_json(summarize(merged), merged.parameters, csv, "merge"));
  return result;
}

// Each option of a request's table: (name, kind, default as text, doc, choices).
template <class R>
py::list option_table(const std::vector<RequestOption<R>>& options) {
  py::list table;
  for (const RequestOption<R>& o : options)
    table.append(
        py::make_tuple(o.name, std::string(enum_name(o.kind)), o.default_text, rendered(o.doc, false), o.choices));
  return table;
}


// The C++ exceptions as the module's: InvalidInput keeps its fields, so that the package can name the keyword.
void register_exceptions(py::module_& m) {
  static py::exception<InvalidInput> invalid_input(m, "InvalidInput", PyExc_ValueError);
  static py::exception<OutputError> output_error(m, "OutputError", PyExc_OSError);
  static py::exception<NumericalFailure> computation_error(m, "ComputationError", PyExc_RuntimeError);
  static py::exception<std::logic_error> internal_error(m, "InternalError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (py::error_already_set& e) {
      e.restore();  // a KeyboardInterrupt or SystemExit inside a Python law: raised as it was
    } catch (const InvalidInput& e) {
      PyErr_SetObject(invalid_input.ptr(), py::make_tuple(e.field(), e.value(), e.requirement()).ptr());
    } catch (const OutputError& e) {
      output_error(e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      output_error(e.what());
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);  // the caller's Ctrl-C stopped the work
    } catch (const NumericalFailure& e) {
      // A computation that could not be completed (the command line's exit status 3).
      computation_error(e.what());
    } catch (const std::exception& e) {
      // A bug in mintime: a broken invariant or the unexpected (the command line's exit status 70).
      internal_error(e.what());
    }
  });
}

// solve and reproduce over their typed requests.
void bind_requests(py::module_& m) {
  m.def("solve", &solve_from_python, py::arg("keywords"), py::arg("csv") = "", py::arg("problem") = py::none(),
        py::arg("progress") = py::none(),
        "Solves a built-in problem, or `problem` (an ExpressionProblem): the keywords are the options of "
        "solve_options(); returns json, converged, solution.");
  m.def(
      "solve_options", [] { return option_table(solve_options()); },
      "Each option of solve: (name, kind, default, doc, choices).");
  m.def("reproduce", &reproduce_from_python, py::arg("keywords"), py::arg("csv") = "", py::arg("plot") = "",
        py::arg("law") = py::none(), py::arg("law_name") = "python", py::arg("progress") = py::none(),
        "Reproduces the paper's case: the keywords are the options of reproduce_options(); returns json and, "
        "without runs, trajectory.");
  m.def(
      "reproduce_options", [] { return option_table(reproduce_options()); },
      "Each option of reproduce: (name, kind, default, doc, choices).");
  m.def("verify", &verify_from_python, py::arg("keywords"), py::arg("law") = py::none(), py::arg("law_name") = "python",
        py::arg("time_to_go") = py::none(), py::arg("problem") = py::none(), py::arg("progress") = py::none(),
        "Verifies a law: the keywords are the options of verify_options(), `law` a JointLaw or a callable in place "
        "of the option law; returns json.");
  m.def(
      "verify_options", [] { return option_table(verify_options()); },
      "Each option of verify: (name, kind, default, doc, choices).");
  m.def("merge", &merge_from_python, py::arg("keywords"), py::arg("inputs"), py::arg("progress") = py::none(),
        "Joins a sweep's shards: the keywords are the options of merge_options(); returns json.");
  m.def(
      "merge_options", [] { return option_table(merge_options()); },
      "Each option of merge: (name, kind, default, doc, choices).");
}

// The built-in joint laws as callable objects.
void bind_joint_law(py::module_& m) {
  py::class_<BuiltInJointLaw>(m, "JointLaw", "A built-in joint law v = law(t, (e, de/dt)) of mintime's C++ library.")
      .def(py::init([](const std::string& name, double v_min, double v_max) {
             const ControlBounds bounds{v_min, v_max};
             validate_under_options({{"lower", "v_min"}, {"upper", "v_max"}}, [&] { validate(bounds); });
             LawUnderTest law = verification_law(name, bounds);  // InvalidInput naming law
             std::shared_ptr<ControlLaw> instance = instantiate(law, 2, 1);
             return BuiltInJointLaw{name, bounds, std::move(law), std::move(instance)};
           }),
           py::arg("name"), py::arg("v_min") = -1.0, py::arg("v_max") = 1.0)
      .def_readonly("name", &BuiltInJointLaw::name)
      .def_property_readonly("v_min", [](const BuiltInJointLaw& l) { return l.bounds.lower; })
      .def_property_readonly("v_max", [](const BuiltInJointLaw& l) { return l.bounds.upper; })
      .def(
          "__call__",
          [](const BuiltInJointLaw& l, double t, const Eigen::Vector2d& x) {
            return evaluate_scalar(*l.instance, t, x);
          },
          py::arg("t"), py::arg("x"), "v at time t and error state x = (e, de/dt).")
      .def("__repr__", [](const BuiltInJointLaw& l) {
        std::string function = l.name;  // the package's function: "sign-error" is laws.sign_error
        std::replace(function.begin(), function.end(), '-', '_');
        return "mintime.laws." + function + "(v_min=" + format_value(l.bounds.lower) +
               ", v_max=" + format_value(l.bounds.upper) + ")";
      });
}

}  // namespace

namespace {

// The interpreter around each fork of a worker process, as os.fork keeps it: the GIL taken and
// PyOS_BeforeFork before, PyOS_AfterFork_Parent or _Child after, the GIL given back; so that a
// worker process can call a Python law (the forking thread is the only one in the child).
thread_local PyGILState_STATE fork_gil;
void before_fork() {
  fork_gil = PyGILState_Ensure();
  PyOS_BeforeFork();
}
void after_fork_in_parent() {
  PyOS_AfterFork_Parent();
  PyGILState_Release(fork_gil);
}
void after_fork_in_child() {
  PyOS_AfterFork_Child();
  PyGILState_Release(fork_gil);
}

}  // namespace

PYBIND11_MODULE(_mintime, m) {
  m.doc() = "mintime's commands in-process; use the mintime package, which documents them.";
  m.attr("version") = mintime_version();
  register_exceptions(m);
  bind_requests(m);
  bind_joint_law(m);
  python::bind_problem(m);
  set_fork_hooks({before_fork, after_fork_in_parent, after_fork_in_child});
}
