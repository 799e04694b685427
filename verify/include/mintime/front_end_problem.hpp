#pragma once
// A problem a front end hands over in place of the option `problem` (a Python mintime.Problem,
// recorded into expression graphs: expression_problem.hpp): solved and verified as the built-in
// problems are, its reports naming its states and controls as the front end does.

#include <string>
#include <vector>

#include "mintime/problem.hpp"

namespace mintime {

/// The problem and the names its reports give its states, controls and path constraints (empty:
/// x1 …, u1 …, c1 …).
struct FrontEndProblem {
  Problem problem;
  std::vector<std::string> state_names, control_names, path_names;
};

/// The names of `problem`'s states, controls and path constraints: the given ones, or x1 …, u1 …,
/// c1 … where none are given; throws InvalidInput naming `state_names`, `control_names` or
/// `path_names` for a list of the wrong length, a name repeated, or an empty name.
FrontEndProblem named(const FrontEndProblem& problem);

}  // namespace mintime
