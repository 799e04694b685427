#include "mintime/switching_time_refinement.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "arc_nlp.hpp"
#include "mintime/arc_integrator.hpp"
#include "mintime/error.hpp"

namespace mintime {
namespace {

using detail::FinalCondition;

void validate(const RefinementOptions& o) {
  if (!(o.integration_tolerance > 0.0)) throw InvalidInput("integration_tolerance", format_value(o.integration_tolerance), "must be positive");
  if (o.min_steps < 1) throw InvalidInput("min_steps", std::to_string(o.min_steps), "must be positive");
  if (o.max_steps < o.min_steps)
    throw InvalidInput("max_steps", std::to_string(o.max_steps), "must be at least min_steps = " + std::to_string(o.min_steps));
  require_positive("tolerance", o.tolerance);
  require_positive("constraint_tolerance", o.constraint_tolerance);
  if (o.max_iterations < 1) throw InvalidInput("max_iterations", std::to_string(o.max_iterations), "must be positive");
  if (!(o.shrink_fraction >= 0.0 && o.shrink_fraction < 1.0))
    throw InvalidInput("shrink_fraction", format_value(o.shrink_fraction), "must lie in [0, 1)");
  if (!(o.short_arc_fraction >= o.shrink_fraction && o.short_arc_fraction < 1.0))
    throw InvalidInput("short_arc_fraction", format_value(o.short_arc_fraction), "must lie in [shrink_fraction, 1)");
  if (!(o.removal_tolerance >= 0.0) || !std::isfinite(o.removal_tolerance))
    throw InvalidInput("removal_tolerance", format_value(o.removal_tolerance), "must be finite and not negative");
  if (o.max_removals < 0) throw InvalidInput("max_removals", std::to_string(o.max_removals), "must not be negative");
}

std::vector<FinalCondition> final_conditions(const Problem& p) {
  std::vector<FinalCondition> conditions;
  for (std::size_t i = 0; i < p.bounds.final.size(); ++i) {
    const BoundaryCondition& c = p.bounds.final[i];
    if (std::isfinite(c.lower) || std::isfinite(c.upper)) conditions.push_back({static_cast<int>(i), c.lower, c.upper});
  }
  return conditions;
}

// Why the problem is not one the arc problem describes; empty when it is.
std::string inapplicable(const Problem& p, const SolveResult& collocation) {
  const ProblemBounds& b = p.bounds;
  if (const std::string why = not_minimum_time(p); !why.empty())
    return why + ": the refinement is for minimum time (tf alone) with boxed final conditions";
  if (p.path_count() > 0)
    return std::to_string(p.path_count()) + " path constraint(s): arcs on which they are active are not described "
                                            "by switching times";
  for (std::size_t i = 0; i < b.initial.size(); ++i)
    if (!b.initial[i].is_fixed()) return "initial[" + std::to_string(i) + "] is free; the refinement shoots from a fixed state";
  if (final_conditions(p).empty()) return "no final condition constrains x(tf)";
  for (std::size_t j = 0; j < b.controls.size(); ++j)
    if (!std::isfinite(b.controls[j].lower) || !std::isfinite(b.controls[j].upper))
      return "controls[" + std::to_string(j) + "] has an infinite bound: not bang-bang";
  // A state bound the collocation solution touches makes a state-constrained arc.
  for (std::size_t i = 0; i < b.states.size(); ++i)
    for (Eigen::Index p = 0; p < collocation.states.rows(); ++p) {
      const double x = collocation.states(p, static_cast<Eigen::Index>(i));
      const double lo = b.states[i].lower, hi = b.states[i].upper;
      const bool at_lower = std::isfinite(lo) && x - lo <= 1e-6 * (1.0 + std::abs(lo));
      const bool at_upper = std::isfinite(hi) && hi - x <= 1e-6 * (1.0 + std::abs(hi));
      if (at_lower || at_upper)
        return "states[" + std::to_string(i) + "] is on its bound at t = " + format_value(collocation.times(p)) +
               ": a state-constrained arc";
    }
  return "";
}

double bound_of(const Bound& b, ArcKind kind) { return kind == ArcKind::Lower ? b.lower : b.upper; }

// The bound of `b` that `value` is not on.
double other_bound(const Bound& b, double value) { return value == b.lower ? b.upper : b.lower; }

// Sets every arc shorter than `threshold` to zero duration; returns how many.
int empty_arcs_shorter_than(BangBangTrajectory& t, double threshold) {
  int emptied = 0;
  for (BangBangArc& a : t.arcs)
    if (a.duration < threshold) {
      a.duration = 0.0;
      ++emptied;
    }
  return emptied;
}

// The arcs the detected switches make, all controls' switches merged in time order.
BangBangTrajectory trajectory_from(const Problem& p, const ArcStructure& s, double tf) {
  struct Event {
    double time;
    int control;
  };
  std::vector<Event> events;
  const int m = p.control_count();
  Eigen::VectorXd u(m);
  for (int j = 0; j < m; ++j) {
    const ControlStructure& c = s.controls[static_cast<std::size_t>(j)];
    u(j) = bound_of(p.bounds.controls[static_cast<std::size_t>(j)], c.arcs.front().kind);
    for (const SwitchBracket& w : c.switches) events.push_back({w.estimate, j});
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.time < b.time; });
  BangBangTrajectory t;
  t.initial_state.resize(p.state_count());
  for (int i = 0; i < p.state_count(); ++i) t.initial_state(i) = p.bounds.initial[static_cast<std::size_t>(i)].lower;
  double previous = 0.0;
  for (const Event& e : events) {
    t.arcs.push_back({u, std::max(0.0, e.time - previous), 1});
    u(e.control) = other_bound(p.bounds.controls[static_cast<std::size_t>(e.control)], u(e.control));
    previous = e.time;
  }
  t.arcs.push_back({u, std::max(0.0, tf - previous), 1});
  return t;
}

// Steps per arc, doubled until step doubling moves each arc's end by at most `tolerance`
// (relative to 1 + ‖x‖∞ at the arc's start); false when an arc would need more than max_steps.
bool choose_steps(const ArcIntegrator& integrator, BangBangTrajectory& t, double tolerance, const RefinementOptions& o) {
  Eigen::VectorXd x = t.initial_state;
  for (BangBangArc& a : t.arcs) {
    a.steps = std::max(a.steps, o.min_steps);
    while (integrator.doubling_error(x, a.control, a.duration, a.steps) >
           tolerance * (1.0 + x.lpNorm<Eigen::Infinity>())) {
      if (2 * a.steps > o.max_steps) return false;
      a.steps *= 2;
    }
    x = integrator.integrate(x, a.control, a.duration, a.steps, false).state;
  }
  return true;
}

// Removes arcs shorter than the threshold and merges neighbours that then hold the same
// controls; returns how many arcs were removed. When fewer than min_arcs would remain, the short
// arcs stay instead, with zero duration: the optimum lies on a switching surface, where fewer arcs
// meet the fixed final conditions only by coincidence, which the arc NLP cannot be posed with.
int remove_short_arcs(BangBangTrajectory& t, double threshold, std::size_t min_arcs) {
  BangBangTrajectory shorter = t;
  const int removed = empty_arcs_shorter_than(shorter, threshold);
  if (removed == 0) return 0;
  const BangBangTrajectory kept = shorter.without_empty_arcs();
  if (!kept.arcs.empty() && kept.arcs.size() >= min_arcs) {
    t = kept;
    return removed;
  }
  t = shorter;
  return 0;
}

// Arcs on the other bound of one control at a time before the first, until there are as many
// arcs as fixed final conditions (a state on a switching surface shows fewer); the arc NLP
// shrinks those it does not need.
void pad_arcs(const Problem& p, BangBangTrajectory& t, std::size_t count) {
  const double duration = 1e-3 * std::max(t.final_time(), 1e-3);
  for (int flip = 0; t.arcs.size() < count; ++flip) {
    BangBangArc pad = t.arcs.front();
    const int j = flip % p.control_count();
    pad.control(j) = other_bound(p.bounds.controls[static_cast<std::size_t>(j)], pad.control(j));
    pad.duration = duration;
    t.arcs.insert(t.arcs.begin(), pad);
  }
}

// The refined trajectory's figures: tf and switches, x(tf) and its defect, the integrator's
// error by step doubling and the tf it stands for, the terminal multipliers.
void describe_solution(const ArcIntegrator& integrator, const BangBangTrajectory& t,
                       const std::vector<FinalCondition>& conditions, const Eigen::VectorXd& multipliers,
                       RefinementResult& r) {
  r.trajectory = t;
  r.final_time = t.final_time();
  for (Eigen::Index j = 0; j < t.arcs.front().control.size(); ++j) r.switch_times.push_back(t.switch_times(static_cast<int>(j)));
  Eigen::VectorXd durations(static_cast<Eigen::Index>(t.arcs.size()));
  for (std::size_t k = 0; k < t.arcs.size(); ++k) durations(static_cast<Eigen::Index>(k)) = t.arcs[k].duration;
  r.final_state = detail::shoot(integrator, t, durations, false).final_state;
  BangBangTrajectory doubled = t;
  for (BangBangArc& a : doubled.arcs) a.steps *= 2;
  const Eigen::VectorXd fine = detail::shoot(integrator, doubled, durations, false).final_state;
  r.integrator_error = (fine - r.final_state).lpNorm<Eigen::Infinity>();
  r.terminal_multipliers = Eigen::VectorXd::Zero(t.initial_state.size());
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const int c = conditions[i].component;
    const double x = r.final_state(c);
    r.terminal_defect = std::max({r.terminal_defect, conditions[i].lower - x, x - conditions[i].upper});
    r.terminal_multipliers(c) = multipliers(static_cast<Eigen::Index>(i));
    r.final_time_error += std::abs(r.terminal_multipliers(c)) * std::abs(fine(c) - x);
  }
}

double seconds_since(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

}  // namespace

namespace {

// The refinement of one start: the arc NLP solved, arcs that shrink to nothing or are merely
// short removed, and the integrator's steps settled at the solution, in rounds until nothing
// changes.
class ArcRefiner {
 public:
  ArcRefiner(const Problem& problem, const RefinementOptions& o)
      : problem_(problem), o_(o), conditions_(final_conditions(problem)),
        fixed_(static_cast<std::size_t>(std::count_if(conditions_.begin(), conditions_.end(),
                                                      [](const FinalCondition& c) { return c.lower == c.upper; }))),
        integrator_(*problem.functions), begin_(std::chrono::steady_clock::now()) {}

  RefinementResult run(const BangBangTrajectory& start) {
    if (start.arcs.empty()) return fail("the trajectory has no arc");
    BangBangTrajectory t = start;
    pad_arcs(problem_, t, fixed_);
    // Before the solve, to an eighth of the tolerance: the durations still move by about the
    // collocation's error, and an arc that then needs more steps costs a second solve.
    if (!choose_steps(integrator_, t, o_.integration_tolerance / 8.0, o_)) return fail(steps_exceeded);
    detail::ArcNlpSolution solution;
    if (!solve(t, solution)) return fail(not_converged());
    // Each round removes arcs or raises steps, both bounded, or ends the loop.
    const int max_rounds = 2 * o_.max_removals + 2 + static_cast<int>(std::log2(static_cast<double>(o_.max_steps)));
    for (int round = 0;; ++round) {
      if (round > max_rounds) return fail("the arcs did not settle after " + std::to_string(round) + " rounds");
      Outcome outcome = remove_shrunk_arcs(t, solution);
      if (outcome == Outcome::Failed) return fail(failure_);
      if (outcome == Outcome::Changed || drop_short_arcs(t, solution)) continue;
      outcome = settle_steps(t, solution);
      if (outcome == Outcome::Failed) return fail(failure_);
      if (outcome == Outcome::Unchanged) break;
    }
    r_.solver_status = solution.status;  // not a rejected trial's
    describe_solution(integrator_, t, conditions_, solution.multipliers, r_);
    r_.certificate = certify_bang_bang(problem_, t, r_.terminal_multipliers, o_.certificate);
    r_.status = RefinementStatus::Refined;
    r_.seconds = seconds_since(begin_);
    return r_;
  }

 private:
  enum class Outcome { Unchanged, Changed, Failed };
  static constexpr const char* steps_exceeded = "an arc needs more than max_steps integrator steps";

  RefinementResult fail(std::string why) {
    r_.status = RefinementStatus::Failed;
    r_.reason = std::move(why);
    r_.seconds = seconds_since(begin_);
    return r_;
  }

  std::string not_converged() const { return "the arc NLP did not converge (" + r_.solver_status + ")"; }

  // One solve of the arc NLP from `arcs`' durations, which it overwrites; false when it fails.
  bool solve(BangBangTrajectory& arcs, detail::ArcNlpSolution& out) {
    out = detail::solve_arc_nlp(problem_, arcs, conditions_, o_.tolerance, o_.constraint_tolerance, o_.max_iterations);
    r_.iterations += out.iterations;
    ++r_.solves;
    r_.solver_status = out.status;
    if (!out.converged || out.durations.size() != static_cast<Eigen::Index>(arcs.arcs.size())) return false;
    for (std::size_t k = 0; k < arcs.arcs.size(); ++k)
      arcs.arcs[k].duration = out.durations(static_cast<Eigen::Index>(k));
    return true;
  }

  // Arcs that shrank to nothing go (or stay, empty, where fewer would not meet the final
  // conditions), and the rest is solved again.
  Outcome remove_shrunk_arcs(BangBangTrajectory& t, detail::ArcNlpSolution& solution) {
    const int removed = remove_short_arcs(t, o_.shrink_fraction * t.final_time(), fixed_);
    if (removed == 0) return Outcome::Unchanged;
    r_.removed_arcs += removed;
    if (r_.removed_arcs > o_.max_removals)
      failure_ = "more than max_removals arcs shrank to zero";
    else if (!choose_steps(integrator_, t, o_.integration_tolerance / 8.0, o_))
      failure_ = steps_exceeded;
    else if (!solve(t, solution))
      failure_ = not_converged();
    else
      failure_.clear();
    return failure_.empty() ? Outcome::Changed : Outcome::Failed;
  }

  // Arcs that are merely short: an interior-point method leaves an arc whose removal costs tf only
  // to second order at about the square root of its barrier parameter (3e-7 s was seen). They are
  // tried without, and stay out when the arc problem without them is as fast to removal_tolerance.
  bool drop_short_arcs(BangBangTrajectory& t, detail::ArcNlpSolution& solution) {
    BangBangTrajectory without = t;
    const int short_arcs = empty_arcs_shorter_than(without, o_.short_arc_fraction * t.final_time());
    without = without.without_empty_arcs();
    if (short_arcs == 0 || without.arcs.empty() || without.arcs.size() < fixed_ ||
        r_.removed_arcs + short_arcs > o_.max_removals ||
        !choose_steps(integrator_, without, o_.integration_tolerance / 8.0, o_))
      return false;
    detail::ArcNlpSolution trial;
    if (!solve(without, trial) ||
        without.final_time() > t.final_time() + o_.removal_tolerance * std::max(1.0, t.final_time()))
      return false;
    t = without;
    solution = trial;
    r_.removed_arcs += short_arcs;
    return true;
  }

  // The steps chosen before the solve must still meet the tolerance at its solution: raised where
  // they do not, and solved again.
  Outcome settle_steps(BangBangTrajectory& t, detail::ArcNlpSolution& solution) {
    std::vector<int> before;
    for (const BangBangArc& a : t.arcs) before.push_back(a.steps);
    failure_ = steps_exceeded;
    if (!choose_steps(integrator_, t, o_.integration_tolerance, o_)) return Outcome::Failed;
    bool changed = false;
    for (std::size_t k = 0; k < t.arcs.size(); ++k) changed = changed || t.arcs[k].steps != before[k];
    if (!changed) return Outcome::Unchanged;
    if (solve(t, solution)) return Outcome::Changed;
    failure_ = not_converged();
    return Outcome::Failed;
  }

  const Problem& problem_;
  const RefinementOptions& o_;
  std::vector<FinalCondition> conditions_;
  std::size_t fixed_;
  ArcIntegrator integrator_;
  std::chrono::steady_clock::time_point begin_;
  RefinementResult r_;
  std::string failure_;
};

}  // namespace

RefinementResult refine_arcs(const Problem& problem, const BangBangTrajectory& start, const RefinementOptions& o) {
  validate(o);
  validate(problem);
  return ArcRefiner(problem, o).run(start);
}

RefinementResult refine_switching_times(const Problem& problem, const SolveResult& collocation,
                                        const RefinementOptions& o) {
  validate(o);
  validate(problem);
  const auto begin = std::chrono::steady_clock::now();
  RefinementResult r;
  r.collocation_final_time = collocation.final_time;
  const auto decline = [&](std::string why) {
    r.status = RefinementStatus::NotApplicable;
    r.reason = std::move(why);
    r.seconds = seconds_since(begin);
    return r;
  };
  if (!collocation.converged())
    return decline("the collocation solve did not converge (" + collocation.solver_status + ")");
  if (const std::string why = inapplicable(problem, collocation); !why.empty()) return decline(why);
  r.structure = detect_arc_structure(problem, collocation, o.detection);
  if (!r.structure.bang_bang())
    return decline("an interior (singular or smooth) arc: " + r.structure.first_interior_arc());
  RefinementResult refined = refine_arcs(problem, trajectory_from(problem, r.structure, collocation.final_time), o);
  refined.structure = std::move(r.structure);
  refined.collocation_final_time = collocation.final_time;
  refined.seconds = seconds_since(begin);
  return refined;
}

}  // namespace mintime
