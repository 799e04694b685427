// A user's program against the installed mintime: one collocation solve with a known answer.

#include <cmath>
#include <cstdio>

#include "mintime/double_integrator_problem.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/verification.hpp"
int main() {
  mintime::DoubleIntegratorProblemOptions o;
  o.start = {3.14159265358979, 0.0};
  o.final_time_guess = 3;
  // The double integrator from (π, 0): tf = 2√π = 3.5449077 (Hermite–Simpson, switch on a node).
  const auto r = mintime::solve_with_ipopt(mintime::Transcription(
      mintime::double_integrator_problem(o), {mintime::CollocationMethod::HermiteSimpson, 50, {}}));
  std::printf("%s %.8f\n", r.solver_status.c_str(), r.final_time);
  return r.converged() && std::abs(r.final_time - 3.5449077018) < 1e-5 ? 0 : 1;
}
