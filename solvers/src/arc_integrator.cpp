#include "mintime/arc_integrator.hpp"

#include <algorithm>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <cstddef>

namespace mintime {
namespace {

using State = std::vector<double>;
using Stepper = boost::numeric::odeint::runge_kutta_fehlberg78<State>;

// dy/ds for y = (x, Ψ row-major, ψ) — or y = x alone without sensitivities — over one arc of
// duration d under the constant control u.
class ArcSystem {
 public:
  ArcSystem(const PointFunctions& functions, const Eigen::VectorXd& control, double duration, bool sensitivities)
      : functions_(functions),
        n_(functions.state_count()),
        nz_(n_ + functions.control_count()),
        d_(duration),
        sensitivities_(sensitivities),
        z_(static_cast<std::size_t>(nz_)),
        f_(static_cast<std::size_t>(n_)),
        jf_(static_cast<std::size_t>(n_ * nz_)),
        c_(static_cast<std::size_t>(std::max(1, functions.path_count()))),
        jc_(static_cast<std::size_t>(std::max(1, functions.path_count() * nz_))),
        g_(static_cast<std::size_t>(nz_)) {
    for (int j = 0; j < functions.control_count(); ++j) z_[static_cast<std::size_t>(n_ + j)] = control(j);
  }

  void operator()(const State& y, State& dy, double /*s*/) {
    const auto n = static_cast<std::size_t>(n_), nz = static_cast<std::size_t>(nz_);
    std::copy(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(n), z_.begin());
    double cost = 0.0;
    if (!sensitivities_) {
      functions_.values(z_.data(), f_.data(), c_.data(), &cost);
      for (std::size_t i = 0; i < n; ++i) dy[i] = d_ * f_[i];
      return;
    }
    functions_.first_derivatives(z_.data(), f_.data(), jf_.data(), c_.data(), jc_.data(), &cost, g_.data());
    const double* psi_matrix = y.data() + n;
    const double* psi_duration = y.data() + n + n * n;
    for (std::size_t i = 0; i < n; ++i) {
      dy[i] = d_ * f_[i];
      const double* a = jf_.data() + i * nz;  // row i of A = ∂f/∂x
      for (std::size_t c = 0; c < n; ++c) {
        double sum = 0.0;
        for (std::size_t k = 0; k < n; ++k) sum += a[k] * psi_matrix[k * n + c];
        dy[n + i * n + c] = d_ * sum;
      }
      double sum = 0.0;
      for (std::size_t k = 0; k < n; ++k) sum += a[k] * psi_duration[k];
      dy[n + n * n + i] = d_ * sum + f_[i];
    }
  }

 private:
  const PointFunctions& functions_;
  int n_, nz_;
  double d_;
  bool sensitivities_;
  State z_, f_, jf_, c_, jc_, g_;
};

// y = (x, I, 0): the start of an arc, or of a step, with sensitivities.
State initial_state(const Eigen::VectorXd& x, bool sensitivities) {
  const auto n = static_cast<std::size_t>(x.size());
  State y(sensitivities ? n + n * n + n : n, 0.0);
  for (std::size_t i = 0; i < n; ++i) y[i] = x(static_cast<Eigen::Index>(i));
  if (sensitivities)
    for (std::size_t i = 0; i < n; ++i) y[n + i * n + i] = 1.0;
  return y;
}

void run_steps(ArcSystem& system, State& y, int steps) {
  Stepper stepper;
  const double ds = 1.0 / steps;
  for (int k = 0; k < steps; ++k) stepper.do_step(std::ref(system), y, k * ds, ds);
}

}  // namespace

ArcEnd ArcIntegrator::integrate(const Eigen::VectorXd& start, const Eigen::VectorXd& control, double duration,
                                int steps, bool sensitivities) const {
  ArcSystem system(functions_, control, duration, sensitivities);
  State y = initial_state(start, sensitivities);
  run_steps(system, y, steps);
  const auto n = static_cast<Eigen::Index>(start.size());
  ArcEnd end;
  end.state = Eigen::Map<const Eigen::VectorXd>(y.data(), n);
  if (sensitivities) {
    end.state_jacobian = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        y.data() + n, n, n);
    end.duration_derivative = Eigen::Map<const Eigen::VectorXd>(y.data() + n + n * n, n);
  }
  return end;
}

ArcPath ArcIntegrator::path(const Eigen::VectorXd& start, const Eigen::VectorXd& control, double duration,
                            int steps) const {
  const auto n = static_cast<Eigen::Index>(start.size());
  ArcSystem system(functions_, control, duration, true);
  ArcPath path;
  path.times = Eigen::VectorXd::LinSpaced(steps + 1, 0.0, duration);
  path.states.resize(steps + 1, n);
  path.states.row(0) = start.transpose();
  Stepper stepper;
  const double ds = 1.0 / steps;
  Eigen::VectorXd x = start;
  for (int k = 0; k < steps; ++k) {
    State y = initial_state(x, true);  // Ψ restarts at I: the step's own Jacobian
    stepper.do_step(std::ref(system), y, k * ds, ds);
    x = Eigen::Map<const Eigen::VectorXd>(y.data(), n);
    path.states.row(k + 1) = x.transpose();
    path.step_jacobians.emplace_back(
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(y.data() + n, n, n));
  }
  return path;
}

double ArcIntegrator::doubling_error(const Eigen::VectorXd& start, const Eigen::VectorXd& control, double duration,
                                     int steps) const {
  const ArcEnd coarse = integrate(start, control, duration, steps, false);
  const ArcEnd fine = integrate(start, control, duration, 2 * steps, false);
  return (coarse.state - fine.state).lpNorm<Eigen::Infinity>();
}

}  // namespace mintime
