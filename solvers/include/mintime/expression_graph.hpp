#pragma once
// A function written once as data: an expression graph of elementary operations on N inputs, as
// a front end records it by running the user's code on symbols (python/mintime/symbolic.py), and
// evaluated with exact first and second derivatives by the AD scalars the C++ problems use
// (Eigen's AutoDiff for Jacobians, TapedDual for weighted Hessians). No compiler at run time.
//
// Nodes are in evaluation order: an operation's operands are earlier nodes. The graph's outputs
// are nodes (an input or a constant among them).

#include <memory>
#include <string>
#include <vector>

namespace mintime {

/// An elementary operation of the graph.
enum class ExpressionOperation {
  input,      ///< input number `first`
  constant,   ///< `value`
  add,        ///< first + second
  subtract,   ///< first − second
  multiply,   ///< first · second
  divide,     ///< first / second
  negate,     ///< −first
  power,      ///< first ^ value (a constant exponent)
  sqrt,
  exp,
  log,
  sin,
  cos,
  tan,
  asin,
  acos,
  atan,
  sinh,
  cosh,
  tanh,
  abs,
  atan2,      ///< atan2(first, second): the angle of (second, first)
  minimum,    ///< min(first, second)
  maximum,    ///< max(first, second)
};

/// One node: its operation, its operands (node indices; −1 where none) and its constant.
struct ExpressionNode {
  ExpressionOperation operation = ExpressionOperation::constant;
  int first = -1;
  int second = -1;
  double value = 0.0;  ///< a constant's value, a power's exponent
};

/// The graph: its inputs' count, its nodes in evaluation order and the nodes that are its outputs.
struct ExpressionGraph {
  int input_count = 0;
  std::vector<ExpressionNode> nodes;
  std::vector<int> outputs;
};

/// The largest input count an ExpressionGraph is differentiated for (the AD scalars are sized at
/// compile time): n + m + np (+ 1 for t) for a problem's point functions, 2n + np + 1 for its
/// endpoint functions.
inline constexpr int max_expression_inputs = 40;

/// Throws InvalidInput naming `field` (and the node) unless every node's operands are earlier
/// nodes, every input is one of input_count, every constant and exponent is finite, every
/// output is a node, and input_count is within 1 … max_expression_inputs.
void validate(const ExpressionGraph& graph, const std::string& field);

/// The number of operands `operation` takes (1 or 2; 0 for input and constant).
int operand_count(ExpressionOperation operation);

/// A validated graph's outputs with their exact derivatives; safe to call from several threads.
class ExpressionDerivatives {
 public:
  virtual ~ExpressionDerivatives() = default;
  /// The graph's inputs and outputs.
  [[nodiscard]] virtual int input_count() const = 0;
  [[nodiscard]] virtual int output_count() const = 0;
  /// y = g(z).
  virtual void values(const double* z, double* y) const = 0;
  /// y and the Jacobian (outputs × inputs, row-major).
  virtual void jacobian(const double* z, double* y, double* jacobian) const = 0;
  /// The lower triangle, packed row by row, of Σ wᵢ ∇²yᵢ, and the Jacobian on the way.
  virtual void weighted_hessian(const double* z, const double* w, double* hessian, double* jacobian) const = 0;
};

/// The derivatives of `graph`, validated first (InvalidInput naming `field`).
std::shared_ptr<const ExpressionDerivatives> expression_derivatives(ExpressionGraph graph, const std::string& field);

}  // namespace mintime
