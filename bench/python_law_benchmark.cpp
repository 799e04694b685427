// What a law written in Python costs the verifier: one call from C++ into Python, and a whole
// verification with the Python law beside the same law in C++, in one run (docs/benchmarks.md,
// "Python laws"); and what a problem written in Python costs a solve beside the same problem
// built in C++ ("Problems written in Python"). The interpreter is embedded; the law is the
// adapter the Python module uses.

#include <benchmark/benchmark.h>
#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include <cmath>
#include <memory>
#include <string>

#include "mintime/double_integrator_problem.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/problem_verification.hpp"
#include "mintime/verification.hpp"
#include "python_law.hpp"

namespace {

namespace py = pybind11;
using namespace mintime;

// The paper's law (22) for |v| <= 1 in Python, as tests/python/test_verify.py writes it.
constexpr const char* python_source = R"(
def switching_curve(t, x):
    s = x[0] + x[1] * abs(x[1]) / 2.0
    return -1.0 if s > 0 else (1.0 if s < 0 else 0.0)
)";

// The package's functions the problem benchmarks call (python_problems() imports them), or
// why they could not be imported.
struct PythonProblems {
  py::object solve, torque_arm, problem;
  std::string why;
  bool loaded = false;
};

// The interpreter, started once for the whole run, its main thread's GIL released as the module
// releases it around a command: every call below takes it back. Its Python objects are members,
// so that they are released after the GIL is taken back and before the interpreter ends.
struct Interpreter {
  py::scoped_interpreter interpreter;
  py::object law;
  PythonProblems problems;
  std::unique_ptr<py::gil_scoped_release> released;
  Interpreter() {
    py::exec(python_source);
    law = py::globals()["switching_curve"];
    released = std::make_unique<py::gil_scoped_release>();
  }
};

Interpreter& interpreter() {
  static Interpreter instance;
  return instance;
}

LawUnderTest cpp_law() { return joint_law_under_test("switching-curve", make_switching_curve_law({})); }

LawUnderTest python_law() {
  return python::python_law_under_test("python:switching_curve", interpreter().law, 2, 1, py::none());
}

// One evaluation u = law(t, x) at states cycling over a small set (both sides of the curve).
void law_call(benchmark::State& state, const LawUnderTest& law) {
  const std::unique_ptr<ControlLaw> instance = instantiate(law, 2, 1);
  const Eigen::Vector2d states[] = {{1.0, 0.5}, {-1.0, 0.25}, {0.3, -1.0}, {-0.2, 0.9}};
  Eigen::VectorXd u(1);
  std::size_t k = 0;
  for (auto _ : state) {
    instance->evaluate(0.0, states[k], u);
    benchmark::DoNotOptimize(u.data());
    k = (k + 1) % 4;
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_LawCall_cpp(benchmark::State& state) { law_call(state, cpp_law()); }
void BM_LawCall_python(benchmark::State& state) { law_call(state, python_law()); }
BENCHMARK(BM_LawCall_cpp);
BENCHMARK(BM_LawCall_python);

// The parts of one Python call, each alone: taking and giving back the GIL (from a thread that
// released it, as the verifier's), making the NumPy array of x, and calling the function with it
// and converting its float (both with the GIL held).
void BM_PythonCallPart_gil(benchmark::State& state) {
  interpreter();
  for (auto _ : state) {
    py::gil_scoped_acquire gil;
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_PythonCallPart_array(benchmark::State& state) {
  interpreter();
  py::gil_scoped_acquire gil;
  for (auto _ : state) {
    py::array_t<double> a(2);
    a.mutable_data()[0] = 1.0;
    a.mutable_data()[1] = 0.5;
    benchmark::DoNotOptimize(a.ptr());
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_PythonCallPart_call(benchmark::State& state) {
  interpreter();
  py::gil_scoped_acquire gil;
  py::array_t<double> x(2);
  x.mutable_data()[0] = 1.0;
  x.mutable_data()[1] = 0.5;
  const py::object law = interpreter().law;
  for (auto _ : state) benchmark::DoNotOptimize(law(0.0, x).cast<double>());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PythonCallPart_gil);
BENCHMARK(BM_PythonCallPart_array);
BENCHMARK(BM_PythonCallPart_call);

// A law that counts its evaluations: how many calls a verification makes.
class CountingLaw final : public ControlLaw {
 public:
  CountingLaw(std::unique_ptr<ControlLaw> law, long& calls) : law_(std::move(law)), calls_(calls) {}
  [[nodiscard]] int state_count() const override { return law_->state_count(); }
  [[nodiscard]] int control_count() const override { return law_->control_count(); }
  void reset() override { law_->reset(); }
  void evaluate(double t, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
    ++calls_;
    law_->evaluate(t, x, u);
  }

 private:
  std::unique_ptr<ControlLaw> law_;
  long& calls_;
};

// `law` with every evaluation counted in `calls`.
LawUnderTest counting(const LawUnderTest& law, long& calls) {
  return {law.name, [&law, &calls] { return std::make_unique<CountingLaw>(law.make(), calls); }, law.time_to_go};
}

// The paper's case: with the defaults (`mintime.verify(law)`), and with tests/python/
// test_verify.py's lighter options (the double integrator's closed loops at 1e-4 s instead of
// 1e-5 s, 8 coverage states instead of 64, meshes 50, 100, 200, no torque budget).
// The C++ rows count the law's calls in one more verification, outside the timed loop (the count
// is the same for any law that makes the same decisions; the wrapper would add to the timing).
void verify_paper(benchmark::State& state, const LawUnderTest& law, bool light, bool count) {
  VerificationOptions o;
  if (light) {
    o.closed_loop_step = 1e-4;
    o.coverage_samples = 8;
    o.trapezoidal_meshes = {50, 100, 200};
    o.torque_budget = false;
  }
  o.law = law;
  for (auto _ : state) {
    const VerificationReport r = verify(o);
    if (r.verdict != CheckStatus::Pass) state.SkipWithError("the law did not pass");
  }
  state.SetItemsProcessed(state.iterations());
  if (!count) return;
  long calls = 0;
  o.law = counting(law, calls);
  verify(o);
  state.counters["law_calls"] = static_cast<double>(calls);
}
void BM_VerifyPaper_cpp(benchmark::State& state) { verify_paper(state, cpp_law(), true, true); }
void BM_VerifyPaper_python(benchmark::State& state) { verify_paper(state, python_law(), true, false); }
void BM_VerifyPaperDefaults_cpp(benchmark::State& state) { verify_paper(state, cpp_law(), false, true); }
void BM_VerifyPaperDefaults_python(benchmark::State& state) { verify_paper(state, python_law(), false, false); }
BENCHMARK(BM_VerifyPaper_cpp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VerifyPaper_python)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VerifyPaperDefaults_cpp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VerifyPaperDefaults_python)->Unit(benchmark::kMillisecond);

// `mintime.verify(law, problem="double-integrator")` with the defaults, as the command line runs it
// (its coverage in worker processes, for the Python law too).
void verify_double_integrator(benchmark::State& state, const LawUnderTest& law, bool count) {
  DoubleIntegratorProblemOptions po;
  po.start = {-5.0 * M_PI / 6.0, 0.0};
  po.final_time_guess = time_to_go(po.start, po.bounds);
  const Problem problem = double_integrator_problem(po);
  ProblemVerificationOptions o;
  o.sample_lower = Eigen::Vector2d(-4.0, -3.0);
  o.sample_upper = Eigen::Vector2d(4.0, 3.0);
  for (auto _ : state) {
    const ProblemVerification r = verify_problem(problem, law, o);
    if (r.verdict != CheckStatus::Pass) state.SkipWithError("the law did not pass");
  }
  state.SetItemsProcessed(state.iterations());
  if (!count) return;
  long calls = 0;
  o.workers = 1;  // counted in this process: a worker process's calls are its own
  verify_problem(problem, counting(law, calls), o);
  state.counters["law_calls"] = static_cast<double>(calls);
}
void BM_VerifyProblem_cpp(benchmark::State& state) { verify_double_integrator(state, cpp_law(), true); }
void BM_VerifyProblem_python(benchmark::State& state) { verify_double_integrator(state, python_law(), false); }
// Real time: the coverage sample runs in worker processes, whose CPU time is not this process's.
BENCHMARK(BM_VerifyProblem_cpp)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_VerifyProblem_python)->Unit(benchmark::kMillisecond)->UseRealTime();

// Problems written in Python: mintime.examples.torque_arm, the built-in arm-torque written with
// mintime.Problem, recorded once into expression graphs. `solve` returns the solver's own
// solve_seconds (what both rows are timed by, the Python call around it excluded), its
// iterations and tf. The package is imported from PYTHONPATH (bench/run sets it).
constexpr const char* problem_source = R"(
import mintime, mintime.examples
def solve(problem, method, intervals):
    r = mintime.solve(problem, method=method, intervals=intervals, tf_guess=[1.0], progress=False)
    return r.solve_seconds, r.iterations, r.final_time
)";

// The package's functions, imported once; none (and `why`) when the package cannot be imported.
PythonProblems& python_problems() {
  PythonProblems& r = interpreter().problems;
  py::gil_scoped_acquire gil;
  if (r.loaded) return r;
  r.loaded = true;
  try {
    py::exec(problem_source);
    r.solve = py::globals()["solve"];
    r.torque_arm = py::module_::import("mintime.examples").attr("torque_arm");
    r.problem = r.torque_arm();
  } catch (const py::error_already_set& e) {
    r.why = std::string("mintime could not be imported (bench/run sets PYTHONPATH): ") + e.what();
  }
  return r;
}

// Recording the arm's functions: mintime.examples.torque_arm(), a Problem made from Python.
void BM_PythonProblemTrace(benchmark::State& state) {
  PythonProblems& p = python_problems();
  if (!p.why.empty()) return state.SkipWithError(p.why.c_str());
  py::gil_scoped_acquire gil;
  for (auto _ : state) benchmark::DoNotOptimize(p.torque_arm().ptr());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PythonProblemTrace)->Unit(benchmark::kMillisecond);

// One solve from tf guess 1 of the built-in arm-torque or of its Python twin, timed by its
// solve_seconds; args: method (0 trapezoidal, 1 Hermite–Simpson) and N.
void arm_torque_solve(benchmark::State& state, bool python) {
  PythonProblems& p = python_problems();
  if (!p.why.empty()) return state.SkipWithError(p.why.c_str());
  py::gil_scoped_acquire gil;
  const py::object problem = python ? p.problem : py::str("arm-torque");
  const char* method = state.range(0) == 0 ? "trapezoidal" : "hermite-simpson";
  py::tuple r;
  for (auto _ : state) {
    r = p.solve(problem, method, state.range(1));
    state.SetIterationTime(r[0].cast<double>());
  }
  state.counters["ipopt_iterations"] = r[1].cast<double>();
  state.counters["final_time"] = r[2].cast<double>();
}
// Registered row by row, built-in then Python, so that both sides of a row run side by side in time.
const bool arm_torque_rows = [] {
  for (const int method : {0, 1})
    for (const int intervals : {50, 200, 800})
      for (const bool python : {false, true})
        benchmark::RegisterBenchmark(python ? "BM_ArmTorqueSolve_python" : "BM_ArmTorqueSolve_builtin",
                                     arm_torque_solve, python)
            ->Args({method, intervals})
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
