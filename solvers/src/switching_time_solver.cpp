#include "mintime/switching_time_solver.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <numeric>
#include <optional>

#include "mintime/error.hpp"

namespace mintime {
namespace {

struct Shooting {
  const Problem& problem;
  const SwitchingTimeOptions& options;
  double first_control;
  double second_control;
  int evaluations = 0;

  // The state after the arcs of these durations, RK4 on the problem's own f.
  std::vector<double> final_state(const double* durations) {
    ++evaluations;
    const int n = problem.state_count();
    std::vector<double> x(static_cast<std::size_t>(n)), z(static_cast<std::size_t>(n + 1)), k1(x.size()),
        k2(x.size()), k3(x.size()), k4(x.size()), c(static_cast<std::size_t>(std::max(1, problem.path_count())));
    for (int i = 0; i < n; ++i) x[static_cast<std::size_t>(i)] = problem.bounds.initial[static_cast<std::size_t>(i)].lower;
    const auto f = [&](const std::vector<double>& state, double u, std::vector<double>& out) {
      std::copy(state.begin(), state.end(), z.begin());
      z[static_cast<std::size_t>(n)] = u;
      double cost = 0.0;
      problem.functions->values(z.data(), out.data(), c.data(), &cost);
    };
    std::vector<double> tmp(x.size());
    for (int arc = 0; arc <= options.switches; ++arc) {
      const double u = arc % 2 == 0 ? first_control : second_control;
      const double h = durations[arc] / options.steps_per_arc;
      for (int s = 0; s < options.steps_per_arc; ++s) {
        f(x, u, k1);
        for (std::size_t i = 0; i < x.size(); ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
        f(tmp, u, k2);
        for (std::size_t i = 0; i < x.size(); ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
        f(tmp, u, k3);
        for (std::size_t i = 0; i < x.size(); ++i) tmp[i] = x[i] + h * k3[i];
        f(tmp, u, k4);
        for (std::size_t i = 0; i < x.size(); ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      }
    }
    return x;
  }
};

struct Constraint {
  Shooting* shooting;
  int component;
  double target;
};

double total_duration(unsigned n, const double* d, double* grad, void*) {
  if (grad != nullptr) std::fill(grad, grad + n, 1.0);
  return std::accumulate(d, d + n, 0.0);
}

// x_i(T) − target; the gradient by central differences (the shooting is smooth in the durations).
double final_state_error(unsigned n, const double* d, double* grad, void* data) {
  auto* c = static_cast<Constraint*>(data);
  const auto i = static_cast<std::size_t>(c->component);
  if (grad != nullptr) {
    std::vector<double> p(d, d + n);
    for (unsigned j = 0; j < n; ++j) {
      const double h = 1e-7 * std::max(1.0, std::abs(d[j]));
      p[j] = d[j] + h;
      const double up = c->shooting->final_state(p.data())[i];
      p[j] = d[j] - h;
      const double down = c->shooting->final_state(p.data())[i];
      p[j] = d[j];
      grad[j] = (up - down) / (2.0 * h);
    }
  }
  return c->shooting->final_state(d)[i] - c->target;
}

struct Residual {
  Shooting* shooting;
  const Problem* problem;
};

// Phase 1: ½‖x(T) − target‖², with its gradient by central differences.
double squared_residual(unsigned n, const double* d, double* grad, void* data) {
  auto* r = static_cast<Residual*>(data);
  const auto value = [&](const double* durations) {
    const std::vector<double> end = r->shooting->final_state(durations);
    double sum = 0.0;
    for (std::size_t i = 0; i < end.size(); ++i) {
      const double e = end[i] - r->problem->bounds.final[i].lower;
      sum += 0.5 * e * e;
    }
    return sum;
  };
  if (grad != nullptr) {
    std::vector<double> p(d, d + n);
    for (unsigned j = 0; j < n; ++j) {
      const double h = 1e-7 * std::max(1.0, std::abs(d[j]));
      p[j] = d[j] + h;
      const double up = value(p.data());
      p[j] = d[j] - h;
      const double down = value(p.data());
      p[j] = d[j];
      grad[j] = (up - down) / (2.0 * h);
    }
  }
  return value(d);
}

std::string result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "SUCCESS";
    case nlopt::STOPVAL_REACHED: return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "MAXTIME_REACHED";
    default: return "FAILURE_" + std::to_string(static_cast<int>(r));
  }
}

SwitchingTimeResult solve_from(const Problem& problem, const SwitchingTimeOptions& o, double first, double second,
                               const std::vector<double>& start) {
  Shooting shooting{problem, o, first, second};
  const unsigned arcs = static_cast<unsigned>(o.switches + 1);
  nlopt::opt opt(nlopt::LD_SLSQP, arcs);
  opt.set_lower_bounds(0.0);
  opt.set_upper_bounds(problem.bounds.final_time_max);
  opt.set_min_objective(total_duration, nullptr);
  std::vector<Constraint> constraints;
  for (int i = 0; i < problem.state_count(); ++i)
    constraints.push_back({&shooting, i, problem.bounds.final[static_cast<std::size_t>(i)].lower});
  for (Constraint& c : constraints) opt.add_equality_constraint(final_state_error, &c, o.constraint_tolerance);
  opt.set_xtol_rel(o.tolerance);
  opt.set_ftol_rel(o.tolerance);
  opt.set_maxeval(o.max_evaluations);
  std::vector<double> d = start;
  SwitchingTimeResult r;
  r.first_control = first;
  double value = 0.0;
  // Phase 1 reaches the final state, ignoring the duration (minimizing it first pulls SLSQP to
  // short, infeasible arcs from poor guesses); phase 2 minimizes the duration from there.
  try {
    Residual residual{&shooting, &problem};
    nlopt::opt reach(nlopt::LD_SLSQP, arcs);
    reach.set_lower_bounds(0.0);
    reach.set_upper_bounds(problem.bounds.final_time_max);
    reach.set_min_objective(squared_residual, &residual);
    reach.set_ftol_abs(1e-24);
    reach.set_xtol_rel(o.tolerance);
    reach.set_maxeval(o.max_evaluations);
    reach.optimize(d, value);
  } catch (const std::exception&) {
    // Phase 2 starts from wherever phase 1 stopped.
  }
  if (static_cast<int>(arcs) == problem.state_count()) {
    // As many arcs as states: the final conditions fix the durations locally, there is nothing
    // left to minimize, and phase 1's root is the answer (the caller compares the roots).
    r.status = "ROOT_FOUND";
  } else {
    try {
      r.status = result_name(opt.optimize(d, value));
    } catch (const std::exception& e) {
      r.status = std::string("exception: ") + e.what();
    }
  }
  r.durations = d;
  r.final_time = std::accumulate(d.begin(), d.end(), 0.0);
  double t = 0.0;
  for (unsigned j = 0; j + 1 < arcs; ++j) r.switch_times.push_back(t += d[j]);
  const std::vector<double> end = shooting.final_state(d.data());
  for (int i = 0; i < problem.state_count(); ++i)
    r.max_violation = std::max(r.max_violation,
                               std::abs(end[static_cast<std::size_t>(i)] - problem.bounds.final[static_cast<std::size_t>(i)].lower));
  r.evaluations = shooting.evaluations;
  r.converged = r.status.rfind("exception", 0) != 0 && r.status.rfind("FAILURE", 0) != 0 &&
                r.status != "MAXEVAL_REACHED" && r.max_violation <= 10.0 * o.constraint_tolerance;
  return r;
}

}  // namespace

SwitchingTimeResult solve_switching_times(const Problem& problem, const SwitchingTimeOptions& o) {
  validate(problem);
  if (problem.control_count() != 1)
    throw InvalidInput("controls.size()", std::to_string(problem.control_count()), "must be 1 for switching times");
  const Bound& u = problem.bounds.controls[0];
  require_finite("controls[0].lower", u.lower);
  require_finite("controls[0].upper", u.upper);
  for (std::size_t i = 0; i < problem.bounds.initial.size(); ++i) {
    if (!problem.bounds.initial[i].is_fixed())
      throw InvalidInput("initial[" + std::to_string(i) + "]", "free", "must be fixed for switching times");
    if (!problem.bounds.final[i].is_fixed())
      throw InvalidInput("final[" + std::to_string(i) + "]", "free", "must be fixed for switching times");
  }
  if (o.switches < 0 || o.switches > 20)
    throw InvalidInput("switches", std::to_string(o.switches), "must be between 0 and 20");
  require_positive("duration_guess", o.duration_guess);
  if (o.steps_per_arc < 1) throw InvalidInput("steps_per_arc", std::to_string(o.steps_per_arc), "must be positive");
  // Starts: either bound first; arcs of the guessed duration times 1, 4 or 1/4, all equal or with
  // the first or the last four times longer (shooting's residual has local minima where an arc
  // shrinks to zero, and which start avoids them depends on the state). The converged solve of
  // least duration is kept.
  std::optional<SwitchingTimeResult> best, closest;
  const auto arcs = static_cast<std::size_t>(o.switches + 1);
  for (const double scale : {1.0, 4.0, 0.25})
    for (int pattern = 0; pattern < 3; ++pattern)
      for (const bool lower_first : {true, false}) {
        std::vector<double> start(arcs, scale * o.duration_guess);
        if (pattern == 1) start.front() *= 4.0;
        if (pattern == 2) start.back() *= 4.0;
        SwitchingTimeResult r = lower_first ? solve_from(problem, o, u.lower, u.upper, start)
                                            : solve_from(problem, o, u.upper, u.lower, start);
        if (r.converged && (!best || r.final_time < best->final_time)) best = r;
        if (!closest || r.max_violation < closest->max_violation) closest = r;
      }
  return best ? *best : *closest;
}

}  // namespace mintime
