// The expression graph's validation and its evaluation on three scalars: double for values,
// Eigen's AutoDiff (first derivatives, N directions) and TapedDual (weighted Hessians), one
// interpreter written once on the scalar type and instantiated for every input count up to
// max_expression_inputs.

#include "mintime/expression_graph.hpp"

#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>
#include <utility>

#include "mintime/elementary_derivatives.hpp"
#include "mintime/error.hpp"
#include "mintime/taped_dual.hpp"

namespace mintime {

int operand_count(ExpressionOperation operation) {
  switch (operation) {
    case ExpressionOperation::input:
    case ExpressionOperation::constant:
      return 0;
    case ExpressionOperation::add:
    case ExpressionOperation::subtract:
    case ExpressionOperation::multiply:
    case ExpressionOperation::divide:
    case ExpressionOperation::atan2:
    case ExpressionOperation::minimum:
    case ExpressionOperation::maximum:
      return 2;
    default:
      return 1;
  }
}

namespace {

// Node k's operands are earlier nodes, and it has exactly the operands its operation takes.
void validate_node(const ExpressionGraph& g, int k, const std::string& field) {
  const ExpressionNode& node = g.nodes[static_cast<std::size_t>(k)];
  const std::string where = field + ".nodes[" + std::to_string(k) + "]";
  const auto in_range = static_cast<int>(node.operation) >= 0 &&
                        node.operation <= ExpressionOperation::maximum;
  if (!in_range) throw InvalidInput(where + ".operation", std::to_string(static_cast<int>(node.operation)),
                                    "must be an ExpressionOperation");
  if (node.operation == ExpressionOperation::input && (node.first < 0 || node.first >= g.input_count))
    throw InvalidInput(where + ".first", std::to_string(node.first),
                       "must be an input, 0 to " + std::to_string(g.input_count - 1));
  if ((node.operation == ExpressionOperation::constant || node.operation == ExpressionOperation::power) &&
      !std::isfinite(node.value))
    throw InvalidInput(where + ".value", format_value(node.value), "must be finite");
  const int operands = operand_count(node.operation);
  const int given[2] = {node.first, node.second};
  for (int j = 0; j < operands; ++j)
    if (given[j] < 0 || given[j] >= k)
      throw InvalidInput(where + (j == 0 ? ".first" : ".second"), std::to_string(given[j]),
                         "must be an earlier node, 0 to " + std::to_string(k - 1));
}

}  // namespace

void validate(const ExpressionGraph& g, const std::string& field) {
  if (g.input_count < 1 || g.input_count > max_expression_inputs)
    throw InvalidInput(field + ".input_count", std::to_string(g.input_count),
                       "must be between 1 and " + std::to_string(max_expression_inputs));
  for (int k = 0; k < static_cast<int>(g.nodes.size()); ++k) validate_node(g, k, field);
  for (std::size_t i = 0; i < g.outputs.size(); ++i)
    if (g.outputs[i] < 0 || g.outputs[i] >= static_cast<int>(g.nodes.size()))
      throw InvalidInput(field + ".outputs[" + std::to_string(i) + "]", std::to_string(g.outputs[i]),
                         "must be a node, 0 to " + std::to_string(static_cast<int>(g.nodes.size()) - 1));
}

namespace {

using Op = ExpressionOperation;

// The table's derivatives of a one-operand function (elementary_derivatives.hpp), for the scalars
// that take them from it; abs's is its sign.
elementary::Derivatives table(Op op, double x, double exponent) {
  switch (op) {
    case Op::power: return elementary::pow(x, exponent);
    case Op::sqrt: return elementary::sqrt(x);
    case Op::exp: return elementary::exp(x);
    case Op::log: return elementary::log(x);
    case Op::sin: return elementary::sin(x);
    case Op::cos: return elementary::cos(x);
    case Op::tan: return elementary::tan(x);
    case Op::asin: return elementary::asin(x);
    case Op::acos: return elementary::acos(x);
    case Op::atan: return elementary::atan(x);
    case Op::sinh: return elementary::sinh(x);
    case Op::cosh: return elementary::cosh(x);
    case Op::tanh: return elementary::tanh(x);
    default: return {std::abs(x), x < 0 ? -1.0 : 1.0, 0.0};  // abs
  }
}

// A one-operand function of a double.
double unary(Op op, double x, double exponent) {
  switch (op) {
    case Op::power: return std::pow(x, exponent);
    case Op::sqrt: return std::sqrt(x);
    case Op::exp: return std::exp(x);
    case Op::log: return std::log(x);
    case Op::sin: return std::sin(x);
    case Op::cos: return std::cos(x);
    case Op::tan: return std::tan(x);
    case Op::asin: return std::asin(x);
    case Op::acos: return std::acos(x);
    case Op::atan: return std::atan(x);
    case Op::sinh: return std::sinh(x);
    case Op::cosh: return std::cosh(x);
    case Op::tanh: return std::tanh(x);
    default: return std::abs(x);
  }
}

template <int N>
using Forward = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

// A one-operand function of a first-order AutoDiff scalar, by the chain rule on the table.
template <int N>
Forward<N> unary(Op op, const Forward<N>& x, double exponent) {
  const elementary::Derivatives d = table(op, x.value(), exponent);
  return Forward<N>(d.f0, x.derivatives() * d.f1);
}

// A one-operand function of a TapedDual: its own functions, which take the same table.
template <int N>
TapedDual<N> unary(Op op, const TapedDual<N>& x, double exponent) {
  switch (op) {
    case Op::power: return pow(x, exponent);
    case Op::sqrt: return sqrt(x);
    case Op::exp: return exp(x);
    case Op::log: return log(x);
    case Op::sin: return sin(x);
    case Op::cos: return cos(x);
    case Op::tan: return tan(x);
    case Op::asin: return asin(x);
    case Op::acos: return acos(x);
    case Op::atan: return atan(x);
    case Op::sinh: return sinh(x);
    case Op::cosh: return cosh(x);
    case Op::tanh: return tanh(x);
    default: return abs(x);
  }
}

// A two-operand operation on any of the scalars.
template <class S>
S binary(Op op, const S& a, const S& b) {
  using std::atan2;
  switch (op) {
    case Op::add: return a + b;
    case Op::subtract: return a - b;
    case Op::multiply: return a * b;
    case Op::divide: return a / b;
    case Op::atan2: return S(atan2(a, b));
    case Op::minimum: return b < a ? b : a;
    default: return a < b ? b : a;  // maximum
  }
}

// Every node's value in `node` (sized to the graph) from the inputs z.
template <class S>
void evaluate(const ExpressionGraph& g, const S* z, std::vector<S>& node) {
  node.resize(g.nodes.size());
  for (std::size_t k = 0; k < g.nodes.size(); ++k) {
    const ExpressionNode& e = g.nodes[k];
    const auto at = [&](int i) -> const S& { return node[static_cast<std::size_t>(i)]; };
    switch (e.operation) {
      case Op::input: node[k] = z[e.first]; break;
      case Op::constant: node[k] = S(e.value); break;
      case Op::negate: node[k] = -at(e.first); break;
      default:
        node[k] = operand_count(e.operation) == 2 ? binary<S>(e.operation, at(e.first), at(e.second))
                                                   : unary(e.operation, at(e.first), e.value);
    }
  }
}

// A graph of N inputs with its derivatives; each thread evaluates on buffers of its own.
template <int N>
class FixedExpressionDerivatives final : public ExpressionDerivatives {
 public:
  explicit FixedExpressionDerivatives(ExpressionGraph graph) : g_(std::move(graph)) {}

  int input_count() const override { return N; }
  int output_count() const override { return static_cast<int>(g_.outputs.size()); }

  void values(const double* z, double* y) const override {
    thread_local std::vector<double> node;
    evaluate(g_, z, node);
    for (std::size_t i = 0; i < g_.outputs.size(); ++i) y[i] = node[static_cast<std::size_t>(g_.outputs[i])];
  }

  void jacobian(const double* z, double* y, double* jacobian) const override {
    thread_local std::vector<Forward<N>> node;
    Forward<N> zz[N];
    for (int i = 0; i < N; ++i) zz[i] = Forward<N>(z[i], N, i);
    evaluate(g_, zz, node);
    for (std::size_t i = 0; i < g_.outputs.size(); ++i) {
      const Forward<N>& out = node[static_cast<std::size_t>(g_.outputs[i])];
      y[i] = out.value();
      for (int j = 0; j < N; ++j) jacobian[i * N + j] = out.derivatives()(j);
    }
  }

  // Second-order adjoints (taped_dual.hpp): one recorded pass, one reverse sweep of Σ wᵢ yᵢ.
  void weighted_hessian(const double* z, const double* w, double* hessian, double* jacobian) const override {
    thread_local std::vector<TapedDual<N>> node;
    Tape<N>& tape = Tape<N>::current();
    tape.clear();
    TapedDual<N> zz[N];
    for (int i = 0; i < N; ++i) zz[i] = TapedDual<N>::variable(z[i], i);
    evaluate(g_, zz, node);
    tape.begin_sweep();
    for (std::size_t i = 0; i < g_.outputs.size(); ++i) {
      const TapedDual<N>& out = node[static_cast<std::size_t>(g_.outputs[i])];
      tape.seed(out, w[i]);
      for (int j = 0; j < N; ++j) jacobian[i * N + j] = out.gradient()(j);
    }
    tape.sweep();
    int k = 0;  // the lower triangle row by row
    for (int r = 0; r < N; ++r)
      for (int c = 0; c <= r; ++c) hessian[k++] = tape.hessian(r, c);
  }

 private:
  ExpressionGraph g_;
};

// The derivatives for the graph's input count, one instantiation per count.
template <int N>
std::shared_ptr<const ExpressionDerivatives> sized(ExpressionGraph graph) {
  if constexpr (N > max_expression_inputs) {
    throw std::logic_error("expression graph: input count beyond max_expression_inputs after validation");
  } else {
    if (graph.input_count == N) return std::make_shared<FixedExpressionDerivatives<N>>(std::move(graph));
    return sized<N + 1>(std::move(graph));
  }
}

}  // namespace

std::shared_ptr<const ExpressionDerivatives> expression_derivatives(ExpressionGraph graph, const std::string& field) {
  validate(graph, field);
  return sized<1>(std::move(graph));
}

}  // namespace mintime
