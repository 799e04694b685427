#include "mintime/double_integrator_problem.hpp"

#include "mintime/error.hpp"

namespace mintime {

Problem double_integrator_problem(const DoubleIntegratorProblemOptions& o) {
  validate(o.bounds, "bounds.");
  require_finite("start[0]", o.start(0));
  require_finite("start[1]", o.start(1));
  require_finite("target[0]", o.target(0));
  require_finite("target[1]", o.target(1));
  ProblemBounds b;
  b.states = {Bound{}, Bound{}};
  b.controls = {Bound{o.bounds.lower, o.bounds.upper}};
  b.initial = {BoundaryCondition::fixed(o.start(0)), BoundaryCondition::fixed(o.start(1))};
  b.final = {BoundaryCondition::fixed(o.target(0)), BoundaryCondition::fixed(o.target(1))};
  b.final_time_max = o.final_time_max;
  Problem p =
      make_problem("double-integrator", DoubleIntegratorModel{}, std::move(b), {.final_time = o.final_time_guess});
  p.linear_dynamics = true;  // ẋ = (x2, u)
  validate(p);
  return p;
}

}  // namespace mintime
