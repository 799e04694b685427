// PointFunctions and EndpointFunctions over expression graphs: each a thin adapter that lays the
// graph's outputs and derivatives out as the interfaces want them.

#include "mintime/expression_problem.hpp"

#include <utility>
#include <vector>

#include "mintime/error.hpp"

namespace mintime {
namespace {

// Throws InvalidInput naming field unless actual == expected.
void require_size(const std::string& field, std::size_t actual, int expected, const std::string& what) {
  if (actual != static_cast<std::size_t>(expected))
    throw InvalidInput(field, std::to_string(actual), "must be " + std::to_string(expected) + ", " + what);
}

int point_input_count(const ExpressionFunctions& f) {
  return f.state_count + f.control_count + f.parameter_count + (f.time_dependent ? 1 : 0);
}

int point_output_count(const ExpressionFunctions& f) {
  return f.state_count + f.path_count + (f.has_running_cost ? 1 : 0);
}

bool has_endpoint_functions(const ExpressionFunctions& f) { return f.endpoint_count > 0 || f.has_mayer_cost; }

// f (n), c (nc) and L of the point graph.
class ExpressionPointFunctions final : public PointFunctions {
 public:
  explicit ExpressionPointFunctions(const ExpressionFunctions& f)
      : n_(f.state_count),
        m_(f.control_count),
        nc_(f.path_count),
        np_(f.parameter_count),
        timed_(f.time_dependent),
        cost_(f.has_running_cost),
        graph_(expression_derivatives(f.point, "point")) {}

  int state_count() const override { return n_; }
  int control_count() const override { return m_; }
  int path_count() const override { return nc_; }
  bool has_running_cost() const override { return cost_; }
  int parameter_count() const override { return np_; }
  bool time_dependent() const override { return timed_; }

  void values(const double* z, double* f, double* c, double* cost) const override {
    std::vector<double>& y = buffer(0, graph_->output_count());
    graph_->values(z, y.data());
    split(y.data(), 1, f, c, cost);
  }

  void first_derivatives(const double* z, double* f, double* jf, double* c, double* jc, double* cost,
                         double* gcost) const override {
    const int nz = graph_->input_count();
    std::vector<double>& y = buffer(0, graph_->output_count());
    std::vector<double>& j = buffer(1, graph_->output_count() * nz);
    graph_->jacobian(z, y.data(), j.data());
    split(y.data(), 1, f, c, cost);
    split(j.data(), nz, jf, jc, gcost);
  }

  void weighted_hessian(const double* z, const double* wf, const double* wc, double wcost, double* hessian,
                        double* jf, double* gcost) const override {
    const int nz = graph_->input_count();
    std::vector<double>& w = buffer(0, graph_->output_count());
    std::copy(wf, wf + n_, w.begin());
    std::copy(wc, wc + nc_, w.begin() + n_);
    if (cost_) w[static_cast<std::size_t>(n_ + nc_)] = wcost;
    std::vector<double>& j = buffer(1, graph_->output_count() * nz);
    graph_->weighted_hessian(z, w.data(), hessian, j.data());
    std::copy(j.begin(), j.begin() + n_ * nz, jf);
    if (cost_) {
      std::copy(j.begin() + (n_ + nc_) * nz, j.begin() + (n_ + nc_ + 1) * nz, gcost);
    } else {
      std::fill(gcost, gcost + nz, 0.0);
    }
  }

 private:
  // This thread's buffer `which`, sized.
  static std::vector<double>& buffer(int which, int size) {
    thread_local std::vector<double> buffers[2];
    std::vector<double>& b = buffers[which];
    b.resize(static_cast<std::size_t>(size));
    return b;
  }

  // The graph's rows (of `width` values each) laid out as f, c and L (0 rows without a running cost).
  void split(const double* rows, int width, double* f, double* c, double* cost) const {
    std::copy(rows, rows + n_ * width, f);
    std::copy(rows + n_ * width, rows + (n_ + nc_) * width, c);
    if (cost_) {
      std::copy(rows + (n_ + nc_) * width, rows + (n_ + nc_ + 1) * width, cost);
    } else {
      std::fill(cost, cost + width, 0.0);
    }
  }

  int n_, m_, nc_, np_;
  bool timed_, cost_;
  std::shared_ptr<const ExpressionDerivatives> graph_;
};

// ψ (k) and Φ of the endpoint graph.
class ExpressionEndpointFunctions final : public EndpointFunctions {
 public:
  explicit ExpressionEndpointFunctions(const ExpressionFunctions& f)
      : n_(f.state_count),
        np_(f.parameter_count),
        k_(f.endpoint_count),
        mayer_(f.has_mayer_cost),
        graph_(expression_derivatives(f.endpoint, "endpoint")) {}

  int state_count() const override { return n_; }
  int parameter_count() const override { return np_; }
  int constraint_count() const override { return k_; }
  bool has_mayer_cost() const override { return mayer_; }

  void values(const double* e, double* psi, double* phi) const override {
    std::vector<double> y(static_cast<std::size_t>(graph_->output_count()));
    graph_->values(e, y.data());
    split(y.data(), 1, psi, phi);
  }

  void first_derivatives(const double* e, double* psi, double* jpsi, double* phi, double* gphi) const override {
    const int ne = graph_->input_count();
    std::vector<double> y(static_cast<std::size_t>(graph_->output_count()));
    std::vector<double> j(y.size() * static_cast<std::size_t>(ne));
    graph_->jacobian(e, y.data(), j.data());
    split(y.data(), 1, psi, phi);
    split(j.data(), ne, jpsi, gphi);
  }

  void weighted_hessian(const double* e, const double* wpsi, double wphi, double* hessian) const override {
    const int ne = graph_->input_count();
    std::vector<double> w(wpsi, wpsi + k_);
    if (mayer_) w.push_back(wphi);
    std::vector<double> j(w.size() * static_cast<std::size_t>(ne));
    graph_->weighted_hessian(e, w.data(), hessian, j.data());
  }

 private:
  // The graph's rows (of `width` values each) laid out as ψ and Φ (0 without a Mayer cost).
  void split(const double* rows, int width, double* psi, double* phi) const {
    std::copy(rows, rows + k_ * width, psi);
    if (mayer_) {
      std::copy(rows + k_ * width, rows + (k_ + 1) * width, phi);
    } else {
      std::fill(phi, phi + width, 0.0);
    }
  }

  int n_, np_, k_;
  bool mayer_;
  std::shared_ptr<const ExpressionDerivatives> graph_;
};

// Whether each node is affine in the inputs, and whether it is a constant.
struct Affinity {
  std::vector<char> affine, constant;
};

Affinity affinity(const ExpressionGraph& g) {
  using Op = ExpressionOperation;
  Affinity a{std::vector<char>(g.nodes.size(), 0), std::vector<char>(g.nodes.size(), 0)};
  for (std::size_t k = 0; k < g.nodes.size(); ++k) {
    const ExpressionNode& e = g.nodes[k];
    const auto first = static_cast<std::size_t>(e.first), second = static_cast<std::size_t>(e.second);
    const int operands = operand_count(e.operation);
    bool constant = e.operation == Op::constant;
    if (operands >= 1) constant = a.constant[first] && (operands == 1 || a.constant[second]);
    bool affine = constant || e.operation == Op::input;
    if (e.operation == Op::add || e.operation == Op::subtract) affine = a.affine[first] && a.affine[second];
    if (e.operation == Op::negate) affine = a.affine[first];
    if (e.operation == Op::multiply)
      affine = (a.constant[first] && a.affine[second]) || (a.affine[first] && a.constant[second]);
    if (e.operation == Op::divide) affine = a.affine[first] && a.constant[second];
    a.affine[k] = affine;
    a.constant[k] = constant;
  }
  return a;
}

}  // namespace

void validate(const ExpressionFunctions& f) {
  if (f.state_count < 1) throw InvalidInput("state_count", std::to_string(f.state_count), "must be at least 1");
  if (f.control_count < 1) throw InvalidInput("control_count", std::to_string(f.control_count), "must be at least 1");
  if (f.parameter_count < 0)
    throw InvalidInput("parameter_count", std::to_string(f.parameter_count), "must not be negative");
  if (f.path_count < 0) throw InvalidInput("path_count", std::to_string(f.path_count), "must not be negative");
  if (f.endpoint_count < 0)
    throw InvalidInput("endpoint_count", std::to_string(f.endpoint_count), "must not be negative");
  validate(f.point, "point");
  require_size("point.input_count", static_cast<std::size_t>(f.point.input_count), point_input_count(f),
               "the states, controls, parameters and (when time dependent) t");
  require_size("point.outputs.size()", f.point.outputs.size(), point_output_count(f),
               "the dynamics, the path constraints and (with one) the running cost");
  if (!has_endpoint_functions(f)) return;
  validate(f.endpoint, "endpoint");
  require_size("endpoint.input_count", static_cast<std::size_t>(f.endpoint.input_count),
               2 * f.state_count + f.parameter_count + 1, "x(0), x(tf), the parameters and tf");
  require_size("endpoint.outputs.size()", f.endpoint.outputs.size(), f.endpoint_count + (f.has_mayer_cost ? 1 : 0),
               "the endpoint constraints and (with one) the Mayer cost");
}

bool outputs_are_affine(const ExpressionGraph& g, int first, int count) {
  const Affinity a = affinity(g);
  for (int i = first; i < first + count; ++i)
    if (!a.affine[static_cast<std::size_t>(g.outputs[static_cast<std::size_t>(i)])]) return false;
  return true;
}

std::shared_ptr<const PointFunctions> expression_point_functions(const ExpressionFunctions& f) {
  validate(f);
  return std::make_shared<ExpressionPointFunctions>(f);
}

std::shared_ptr<const EndpointFunctions> expression_endpoint_functions(const ExpressionFunctions& f) {
  validate(f);
  if (!has_endpoint_functions(f)) return nullptr;
  return std::make_shared<ExpressionEndpointFunctions>(f);
}

Problem expression_problem(std::string name, const ExpressionFunctions& f, ProblemBounds bounds,
                           InitialGuess initial_guess) {
  Problem p{std::move(name), expression_point_functions(f), std::move(bounds), std::move(initial_guess), {}, false,
            expression_endpoint_functions(f)};
  // Minimum time with affine f(x, u): the NLP's only nonlinearity is then tf·f (Problem::linear_dynamics).
  p.linear_dynamics = f.path_count == 0 && !f.has_running_cost && !has_endpoint_functions(f) &&
                      f.parameter_count == 0 && !f.time_dependent && outputs_are_affine(f.point, 0, f.state_count);
  validate(p);
  return p;
}

}  // namespace mintime
