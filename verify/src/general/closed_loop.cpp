#include "mintime/closed_loop.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics_rate.hpp"
#include "mintime/arc_integrator.hpp"
#include "mintime/arm_simulation.hpp"
#include "mintime/call_control.hpp"
#include "mintime/double_integrator.hpp"
#include "mintime/error.hpp"

namespace mintime {

const IntegrationFields closed_loop_fields{"sample_period", "substeps", ClosedLoopOptions{}.substeps};

void validate(const ClosedLoopOptions& o, int n, const std::string& prefix) {
  require_positive(prefix + "sample_period", o.sample_period);
  if (o.substeps < 1 || o.substeps > 100000)
    throw InvalidInput(prefix + "substeps", std::to_string(o.substeps), "must be between 1 and 100000");
  require_finite(prefix + "horizon", o.horizon);
  if (o.horizon < 0.0) throw InvalidInput(prefix + "horizon", format_value(o.horizon), "must not be negative");
  if (o.arrival_band.size() != 0 && o.arrival_band.size() != n)
    throw InvalidInput(prefix + "arrival_band", std::to_string(o.arrival_band.size()) + " values",
                       "needs one per state (" + std::to_string(n) + ")");
  for (Eigen::Index i = 0; i < o.arrival_band.size(); ++i)
    require_positive(prefix + "arrival_band[" + std::to_string(i) + "]", o.arrival_band(i));
}

bool in_arrival_band(const ProblemBounds& b, const Eigen::VectorXd& x, const Eigen::VectorXd& band) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const BoundaryCondition& c = b.final[static_cast<std::size_t>(i)];
    if (x(i) < c.lower - band(i) || x(i) > c.upper + band(i)) return false;
  }
  return true;
}

bool is_target(const ProblemBounds& bounds, const Eigen::VectorXd& x) {
  return in_arrival_band(bounds, x, Eigen::VectorXd::Zero(x.size()));
}

namespace {

// ẋ = f(x, u) by one classical RK4 step of h; its stages in buffers of its own, since a closed
// loop takes hundreds of thousands of steps.
class Rk4 {
 public:
  explicit Rk4(const Problem& p) : f_(p), k1_(p.state_count()), k2_(k1_), k3_(k1_), k4_(k1_), y_(k1_) {}
  void step(Eigen::VectorXd& x, const Eigen::VectorXd& u, double h) {
    k1_ = f_(x, u);
    y_ = x + 0.5 * h * k1_;
    k2_ = f_(y_, u);
    y_ = x + 0.5 * h * k2_;
    k3_ = f_(y_, u);
    y_ = x + h * k3_;
    k4_ = f_(y_, u);
    x += h / 6.0 * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  }

 private:
  detail::DynamicsRate f_;
  Eigen::VectorXd k1_, k2_, k3_, k4_, y_;
};

}  // namespace

Eigen::VectorXd derived_arrival_band(const Problem& problem, const SolveResult& optimum,
                                     const BangBangTrajectory& refined, double Ts) {
  Eigen::VectorXd rate = Eigen::VectorXd::Zero(problem.state_count());
  detail::DynamicsRate f(problem);
  const auto add = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& u) { rate = rate.cwiseMax(f(x, u).cwiseAbs()); };
  for (Eigen::Index p = 0; p < optimum.times.size(); ++p)
    add(optimum.states.row(p).transpose(), optimum.controls.row(p).transpose());
  const ArcIntegrator integrator(*problem.functions);
  Eigen::VectorXd x = refined.initial_state;
  for (const BangBangArc& arc : refined.arcs) {
    if (!(arc.duration > 0.0)) continue;
    const ArcPath path = integrator.path(x, arc.control, arc.duration, arc.steps);
    for (Eigen::Index k = 0; k < path.states.rows(); ++k) add(path.states.row(k).transpose(), arc.control);
    x = path.states.row(path.states.rows() - 1).transpose();
  }
  return ((1.0 + control_bound_ratio(problem)) * Ts * rate).cwiseMax(1e-9);
}

double control_bound_ratio(const Problem& problem) {
  double rho = 1.0;
  for (const Bound& b : problem.bounds.controls)
    if (b.lower < 0.0 && b.upper > 0.0) rho = std::max(rho, bound_ratio(ControlBounds{b.lower, b.upper}));
  return rho;
}

namespace {

// u clamped into the box as `held`, with the run's bound violation, peak controls and the switches
// (crossings of the middle of a finite range; `side` is each control's last side of it) at t.
void hold_control(const std::vector<Bound>& box, double t, const Eigen::VectorXd& u, Eigen::VectorXd& held,
                  std::vector<int>& side, ClosedLoopRun& run) {
  for (Eigen::Index j = 0; j < u.size(); ++j) {
    const auto jj = static_cast<std::size_t>(j);
    const Bound& b = box[jj];
    held(j) = std::clamp(u(j), b.lower, b.upper);
    run.bound_violation = std::max(run.bound_violation, std::abs(u(j) - held(j)));
    run.peak_control(j) = std::max(run.peak_control(j), std::abs(u(j)));
    if (!std::isfinite(b.lower) || !std::isfinite(b.upper)) continue;
    const double middle = 0.5 * (b.lower + b.upper);
    const int s = held(j) > middle ? 1 : held(j) < middle ? -1 : 0;
    if (s == 0) continue;
    if (side[jj] != 0 && s != side[jj]) run.switch_times[jj].push_back(t);
    side[jj] = s;
  }
}

// The recorded rows as the run's trajectory.
ClosedLoopTrajectory packed_trajectory(const std::vector<double>& times, const std::vector<Eigen::VectorXd>& states,
                                       const std::vector<Eigen::VectorXd>& controls, int n, int m) {
  ClosedLoopTrajectory r;
  const auto rows = static_cast<Eigen::Index>(times.size());
  r.times = Eigen::Map<const Eigen::VectorXd>(times.data(), rows);
  r.states.resize(rows, n);
  r.controls.resize(rows, m);
  for (Eigen::Index k = 0; k < rows; ++k) {
    r.states.row(k) = states[static_cast<std::size_t>(k)].transpose();
    r.controls.row(k) = controls[static_cast<std::size_t>(k)].transpose();
  }
  return r;
}

}  // namespace

ClosedLoopRun run_closed_loop(const Problem& problem, ControlLaw& law, const Eigen::VectorXd& x0,
                              const ClosedLoopOptions& o) {
  const int n = problem.state_count(), m = problem.control_count();
  validate(o, n);
  require_positive("horizon", o.horizon);
  require_integration_budget(o.horizon, o.sample_period, o.substeps, closed_loop_fields);
  if (o.arrival_band.size() != n)
    throw InvalidInput("arrival_band", std::to_string(o.arrival_band.size()) + " values",
                       "needs one per state (" + std::to_string(n) + ")");
  ClosedLoopRun run;
  run.switch_times.resize(static_cast<std::size_t>(m));
  run.peak_control = Eigen::VectorXd::Zero(m);
  Rk4 rk4(problem);
  Eigen::VectorXd x = x0, u(m), held = Eigen::VectorXd::Constant(m, std::nan(""));
  std::vector<int> side(static_cast<std::size_t>(m), 0);  // −1 below the middle of the range, +1 above
  std::vector<double> times;
  std::vector<Eigen::VectorXd> states, controls;
  law.reset();
  const double h = o.sample_period / o.substeps;
  const auto steps = static_cast<long>(std::floor(o.horizon / o.sample_period));
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * o.sample_period;
    if (k % 1024 == 0) throw_if_interrupted();  // a caller's Ctrl-C (call_control.hpp)
    if (o.record) {
      times.push_back(t);
      states.push_back(x);
      controls.push_back(Eigen::VectorXd::Constant(m, std::nan("")));  // the held control, once there is one
    }
    if (!x.allFinite()) {
      run.failure = "the state became non-finite at t = " + format_value(t) + " s";
      break;
    }
    if (in_arrival_band(problem.bounds, x, o.arrival_band)) {
      run.arrival = t;
      break;
    }
    try {
      law.evaluate(t, x, u);
      ++run.samples;
    } catch (const LawFailure& e) {
      run.failure = e.what();
      break;
    }
    if (!u.allFinite()) {
      run.failure = "the law returned a non-finite control at t = " + format_value(t) + " s";
      break;
    }
    hold_control(problem.bounds.controls, t, u, held, side, run);
    if (o.record) controls.back() = held;
    for (int s = 0; s < o.substeps; ++s) rk4.step(x, held, h);
  }
  if (o.record) run.trajectory = packed_trajectory(times, states, controls, n, m);
  return run;
}

std::optional<double> band_entry_time(const Problem& problem, const BangBangTrajectory& trajectory,
                                      const Eigen::VectorXd& band, double Ts) {
  // From sample to sample (and arc end), each piece with the arc's step density, so that the
  // states are those of the refined arcs to the integrator's accuracy.
  const ArcIntegrator integrator(*problem.functions);
  Eigen::VectorXd x = trajectory.initial_state;
  double t = 0.0;
  long k = 0;
  if (in_arrival_band(problem.bounds, x, band)) return 0.0;
  double arc_start = 0.0;
  for (const BangBangArc& arc : trajectory.arcs) {
    const double arc_end = arc_start + arc.duration;
    while (t < arc_end) {
      const double next_sample = static_cast<double>(k + 1) * Ts;
      const double next = std::min(next_sample, arc_end);
      const double d = next - t;
      const int steps = std::max(1, static_cast<int>(std::ceil(arc.steps * d / std::max(arc.duration, 1e-300))));
      x = integrator.integrate(x, arc.control, d, steps, false).state;
      t = next;
      if (next == next_sample) {
        ++k;
        if (in_arrival_band(problem.bounds, x, band)) return t;
      }
    }
    arc_start = arc_end;
  }
  // Entered only between the last sample and tf: the next sample sees the state at rest there.
  if (in_arrival_band(problem.bounds, x, band)) return static_cast<double>(k + 1) * Ts;
  return std::nullopt;
}

std::optional<double> band_entry_time(const Problem& problem, const SolveResult& r, const Eigen::VectorXd& band,
                                      double Ts) {
  Eigen::Index p = 0;
  for (long k = 0; static_cast<double>(k) * Ts <= r.final_time; ++k) {
    const double t = static_cast<double>(k) * Ts;
    while (p + 2 < r.times.size() && r.times(p + 1) < t) ++p;
    const double w = std::clamp((t - r.times(p)) / std::max(r.times(p + 1) - r.times(p), 1e-300), 0.0, 1.0);
    const Eigen::VectorXd x = ((1.0 - w) * r.states.row(p) + w * r.states.row(p + 1)).transpose();
    if (in_arrival_band(problem.bounds, x, band)) return t;
  }
  return std::nullopt;
}

}  // namespace mintime
