#include "mintime/dubins_car_problem.hpp"

#include "mintime/error.hpp"

namespace mintime {

Problem dubins_car_problem(const DubinsCarProblemOptions& o) {
  require_finite("target[0]", o.target(0));
  require_finite("target[1]", o.target(1));
  require_positive("turning_rate_max", o.turning_rate_max);
  ProblemBounds b;
  b.states = {Bound{}, Bound{}, Bound{}};
  b.controls = {Bound{-o.turning_rate_max, o.turning_rate_max}};
  b.initial = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  b.final = {BoundaryCondition::fixed(o.target(0)), BoundaryCondition::fixed(o.target(1)), BoundaryCondition::free()};
  b.final_time_max = o.final_time_max;
  Problem p = make_problem("dubins-car", DubinsCarModel{}, std::move(b), {.final_time = o.final_time_guess});
  validate(p);
  return p;
}

}  // namespace mintime
