#pragma once
// A Problem whose functions are expression graphs (expression_graph.hpp): a model written in
// another language (Python: python/mintime/problem.py), recorded once as data and evaluated here
// with the exact first and second derivatives the C++ models get (autodiff_point_functions.hpp).

#include <memory>
#include <string>

#include "mintime/endpoint_functions.hpp"
#include "mintime/expression_graph.hpp"
#include "mintime/problem.hpp"

namespace mintime {

/// A problem's functions as two graphs and the sizes they are read with.
struct ExpressionFunctions {
  int state_count = 0;      ///< n
  int control_count = 0;    ///< m
  int parameter_count = 0;  ///< np, the static parameters
  bool time_dependent = false;
  /// Inputs z = (x, u, p, t) (t only when time_dependent); outputs f (n), then c (path_count),
  /// then L when has_running_cost.
  ExpressionGraph point;
  int path_count = 0;
  bool has_running_cost = false;
  /// Inputs e = (x(0), x(tf), p, tf); outputs ψ (endpoint_count), then Φ when has_mayer_cost.
  /// Unused (and may be empty) when there is neither.
  ExpressionGraph endpoint;
  int endpoint_count = 0;
  bool has_mayer_cost = false;
};

/// Throws InvalidInput naming the first field that disagrees: a size below its minimum, a graph
/// with the wrong input or output count, a malformed graph (validate(ExpressionGraph)).
void validate(const ExpressionFunctions& functions);

/// True when the graph's outputs `first` … `first + count − 1` are affine in the inputs: built of
/// inputs and constants by sums, differences, negations, products with a constant factor and
/// quotients by a constant.
bool outputs_are_affine(const ExpressionGraph& graph, int first, int count);

/// The point functions f, c and L of the graphs, with exact derivatives.
std::shared_ptr<const PointFunctions> expression_point_functions(const ExpressionFunctions& functions);

/// The endpoint functions ψ and Φ of the graphs; null when there is neither.
std::shared_ptr<const EndpointFunctions> expression_endpoint_functions(const ExpressionFunctions& functions);

/// The problem of the graphs with its bounds and guess, validated (validate(Problem)); minimum
/// time with affine dynamics (Problem::linear_dynamics) is recognized from the graph.
Problem expression_problem(std::string name, const ExpressionFunctions& functions, ProblemBounds bounds,
                           InitialGuess initial_guess = {});

}  // namespace mintime
