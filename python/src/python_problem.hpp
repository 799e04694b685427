#pragma once
// mintime.Problem's core: the expression graphs and bounds the package records
// (python/mintime/problem.py) as the FrontEndProblem the typed requests take.

#include <pybind11/pybind11.h>

namespace mintime::python {

/// Binds ExpressionProblem (made from the package's record of a Problem) and
/// expression_operations() (the graph's operation names and their values).
void bind_problem(pybind11::module_& m);

}  // namespace mintime::python
