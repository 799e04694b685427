// What a law written in Python costs the verifier: one call from C++ into Python, and a whole
// verification with the Python law beside the same law in C++, in one run (docs/benchmarks.md,
// "Python laws"). The interpreter is embedded; the law is the adapter the Python module uses.

#include <benchmark/benchmark.h>
#include <pybind11/embed.h>

#include <cmath>
#include <memory>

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

// The interpreter, started once for the whole run, its main thread's GIL released as the module
// releases it around a command: every call below takes it back.
struct Interpreter {
  py::scoped_interpreter interpreter;
  py::object law;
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

// `mintime.verify(law, problem="double-integrator")` with the defaults, as the command line runs it.
void verify_double_integrator(benchmark::State& state, const LawUnderTest& law) {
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
}
void BM_VerifyProblem_cpp(benchmark::State& state) { verify_double_integrator(state, cpp_law()); }
void BM_VerifyProblem_python(benchmark::State& state) { verify_double_integrator(state, python_law()); }
BENCHMARK(BM_VerifyProblem_cpp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VerifyProblem_python)->Unit(benchmark::kMillisecond);

// The paper's case with tests/python/test_verify.py's lighter options (closed loops at 1e-4 s,
// 8 coverage states, meshes 50, 100, 200, no torque budget).
void verify_paper(benchmark::State& state, const LawUnderTest& law) {
  VerificationOptions o;
  o.closed_loop_step = 1e-4;
  o.arm_sample_period = 1e-4;
  o.coverage_samples = 8;
  o.trapezoidal_meshes = {50, 100, 200};
  o.torque_budget = false;
  o.law = law;
  for (auto _ : state) {
    const VerificationReport r = verify(o);
    if (r.verdict != CheckStatus::Pass) state.SkipWithError("the law did not pass");
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_VerifyPaper_cpp(benchmark::State& state) { verify_paper(state, cpp_law()); }
void BM_VerifyPaper_python(benchmark::State& state) { verify_paper(state, python_law()); }
BENCHMARK(BM_VerifyPaper_cpp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VerifyPaper_python)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
