#include "mintime/harmonic_oscillator_problem.hpp"

#include "mintime/error.hpp"

namespace mintime {

Problem harmonic_oscillator_problem(const Eigen::Vector2d& start, double bound, double final_time_guess) {
  require_finite("start[0]", start(0));
  require_finite("start[1]", start(1));
  require_positive("bound", bound);
  require_positive("final_time_guess", final_time_guess);
  ProblemBounds b;
  b.states = {Bound{}, Bound{}};
  b.controls = {Bound{-bound, bound}};
  b.initial = {BoundaryCondition::fixed(start(0)), BoundaryCondition::fixed(start(1))};
  b.final = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  Problem p =
      make_problem("harmonic-oscillator", HarmonicOscillatorModel{}, std::move(b), {.final_time = final_time_guess});
  p.linear_dynamics = true;  // ẋ = (x2, −x1 + u)
  validate(p);
  return p;
}

}  // namespace mintime
