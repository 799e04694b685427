#include "mintime/arc_structure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"
#include "point_evaluator.hpp"

namespace mintime {
namespace {

enum class PointLabel { Lower, Upper, Off };

// The point indices of the mesh nodes, in time order.
std::vector<Eigen::Index> node_points(const SolveResult& s) {
  std::vector<Eigen::Index> nodes;
  for (Eigen::Index p = 0; p < s.times.size(); ++p)
    if (s.is_node[static_cast<std::size_t>(p)]) nodes.push_back(p);
  return nodes;
}

// A run of consecutive intervals [first, last] of one control that is interior.
struct IntervalRun {
  std::size_t first, last;
};

std::vector<IntervalRun> interior_runs(const std::vector<bool>& interior, int minimum) {
  std::vector<IntervalRun> runs;
  for (std::size_t k = 0; k < interior.size();) {
    if (!interior[k]) {
      ++k;
      continue;
    }
    std::size_t last = k;
    while (last + 1 < interior.size() && interior[last + 1]) ++last;
    if (static_cast<int>(last - k + 1) >= minimum) runs.push_back({k, last});
    k = last + 1;
  }
  return runs;
}

// The first sign change of `values` (sign_change_times, interpolated) inside [earliest, latest].
std::optional<double> crossing_within(const Eigen::VectorXd& times, const Eigen::VectorXd& values, double earliest,
                                      double latest) {
  for (const double t : sign_change_times(times, values))
    if (t >= earliest && t <= latest) return t;
  return std::nullopt;
}

// The bang arcs and switches of one control between points first and last (no interior arc in
// between), appended to `out`. Points between the bounds next to a switch are its passage; a
// stretch of them at either end of the trajectory, or between two runs on the same bound, may be
// an arc shorter than an interval, which the mesh shows only as an average: it becomes an arc on
// the other bound, which the refinement removes again if the optimum does not need it.
void add_bang_arcs(const SolveResult& s, const std::vector<PointLabel>& labels, const Eigen::VectorXd& u,
                   double middle, const Eigen::VectorXd& sigma, Eigen::Index first, Eigen::Index last,
                   double start, double end, ControlStructure& out) {
  struct Run {
    PointLabel label;  // Off: points between the bounds
    Eigen::Index first, last;
  };
  std::vector<Run> groups;
  for (Eigen::Index p = first; p <= last; ++p) {
    const PointLabel l = labels[static_cast<std::size_t>(p)];
    if (!groups.empty() && groups.back().label == l) {
      groups.back().last = p;
    } else {
      groups.push_back({l, p, p});
    }
  }
  const auto other = [](PointLabel l) { return l == PointLabel::Lower ? PointLabel::Upper : PointLabel::Lower; };
  std::vector<Run> runs;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].label != PointLabel::Off) {
      runs.push_back(groups[g]);
      continue;
    }
    const bool has_before = g > 0, has_after = g + 1 < groups.size();
    if (!has_before && !has_after) continue;
    const bool at_trajectory_end = (!has_before && groups[g].first == 0) ||
                                   (!has_after && groups[g].last == u.size() - 1);
    if (at_trajectory_end) {
      runs.push_back({other(has_before ? groups[g - 1].label : groups[g + 1].label), groups[g].first, groups[g].last});
    } else if (has_before && has_after && groups[g - 1].label == groups[g + 1].label) {
      runs.push_back({other(groups[g - 1].label), groups[g].first, groups[g].last});
    }
  }
  if (runs.empty()) {  // every point between the bounds: too short a stretch to be interior
    out.arcs.push_back({ArcKind::Interior, start, end});
    return;
  }
  double arc_start = start;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const ArcKind kind = runs[r].label == PointLabel::Lower ? ArcKind::Lower : ArcKind::Upper;
    if (r + 1 == runs.size()) {
      out.arcs.push_back({kind, arc_start, end});
      break;
    }
    const Eigen::Index a = runs[r].last, b = runs[r + 1].first;
    SwitchBracket bracket{s.times(a), s.times(b), 0.0};
    // σ's root inside the bracket, else where the control crosses the middle of its bounds.
    std::optional<double> estimate = crossing_within(s.costate_times, sigma, bracket.earliest, bracket.latest);
    if (!estimate)
      estimate = crossing_within(s.times.segment(a, b - a + 1), u.segment(a, b - a + 1).array() - middle,
                                 bracket.earliest, bracket.latest);
    bracket.estimate = estimate ? *estimate : 0.5 * (bracket.earliest + bracket.latest);
    out.switches.push_back(bracket);
    out.arcs.push_back({kind, arc_start, bracket.estimate});
    arc_start = bracket.estimate;
  }
}

}  // namespace

bool ArcStructure::bang_bang() const {
  for (const ControlStructure& c : controls)
    for (const ControlArc& a : c.arcs)
      if (a.kind == ArcKind::Interior) return false;
  return true;
}

std::string ArcStructure::first_interior_arc() const {
  for (std::size_t j = 0; j < controls.size(); ++j)
    for (const ControlArc& a : controls[j].arcs)
      if (a.kind == ArcKind::Interior) {
        std::string text;
        text = printf_string("control %zu on [%.6g, %.6g] s", j, a.start, a.end);
        return text;
      }
  return "";
}

Eigen::MatrixXd collocation_switching_functions(const Problem& problem, const SolveResult& s) {
  const int m = problem.control_count();
  const std::vector<Eigen::Index> nodes = node_points(s);
  const auto intervals = static_cast<Eigen::Index>(nodes.size()) - 1;
  Eigen::MatrixXd sigma(intervals, m);
  detail::PointEvaluator point(*problem.functions);
  for (Eigen::Index k = 0; k < intervals; ++k) {
    const Eigen::Index a = nodes[static_cast<std::size_t>(k)], b = nodes[static_cast<std::size_t>(k + 1)];
    // Hermite–Simpson's midpoint sits at the costate's time; trapezoidal takes the nodes' mean.
    if (b - a == 2) {
      point.at(s.states.row(a + 1).transpose(), s.controls.row(a + 1).transpose());
    } else {
      point.at(0.5 * (s.states.row(a) + s.states.row(b)).transpose(), 0.5 * (s.controls.row(a) + s.controls.row(b)).transpose());
    }
    const Eigen::VectorXd lambda = s.costates.row(k).transpose();
    for (int j = 0; j < m; ++j) sigma(k, j) = point.sigma(lambda, j);
  }
  return sigma;
}

namespace {

// Throws InvalidInput naming the first thing about the solution or the options that the
// detection cannot read; the mesh's node points otherwise.
std::vector<Eigen::Index> checked_nodes(const Problem& problem, const SolveResult& s, const ArcDetectionOptions& o) {
  if (!s.converged())
    throw InvalidInput("solution.status", to_string(s.status), "must be converged to read its arcs");
  const int n = problem.state_count(), m = problem.control_count();
  if (s.states.cols() != n || s.controls.cols() != m || s.costates.cols() != n || s.times.size() < 2 ||
      s.states.rows() != s.times.size() || s.controls.rows() != s.times.size() ||
      s.is_node.size() != static_cast<std::size_t>(s.times.size()))
    throw InvalidInput("solution", "sizes", "do not fit the problem's " + std::to_string(n) + " states and " +
                                                std::to_string(m) + " controls");
  std::vector<Eigen::Index> nodes = node_points(s);
  if (static_cast<Eigen::Index>(nodes.size()) - 1 != s.costates.rows())
    throw InvalidInput("solution.costates.rows()", std::to_string(s.costates.rows()),
                       "must equal the mesh's " + std::to_string(nodes.size() - 1) + " intervals");
  if (!(o.bound_tolerance > 0.0 && o.bound_tolerance < 0.5))
    throw InvalidInput("bound_tolerance", format_value(o.bound_tolerance), "must lie in (0, 0.5)");
  if (!(o.switching_function_tolerance >= 0.0 && o.switching_function_tolerance < 1.0))
    throw InvalidInput("switching_function_tolerance", format_value(o.switching_function_tolerance),
                       "must lie in [0, 1)");
  if (o.interior_intervals < 1)
    throw InvalidInput("interior_intervals", std::to_string(o.interior_intervals), "must be positive");
  return nodes;
}

// Control j's arcs: each point labelled by the bound it is near, the intervals where σⱼ vanishes
// or no point is on a bound as interior runs, bang stretches between them.
ControlStructure control_structure(const Problem& problem, const SolveResult& s, const ArcDetectionOptions& o,
                                   const std::vector<Eigen::Index>& nodes, const Eigen::MatrixXd& sigma, int j) {
  ControlStructure out;
  const double tf = s.times(s.times.size() - 1);
  const Bound& bound = problem.bounds.controls[static_cast<std::size_t>(j)];
  out.switching_function_scale = sigma.col(j).cwiseAbs().maxCoeff();
  if (!std::isfinite(bound.lower) || !std::isfinite(bound.upper)) {
    out.arcs.push_back({ArcKind::Interior, 0.0, tf});
    return out;
  }
  const Eigen::VectorXd u = s.controls.col(j);
  const double width = bound.upper - bound.lower, near = o.bound_tolerance * width;
  std::vector<PointLabel> labels(static_cast<std::size_t>(u.size()));
  for (Eigen::Index p = 0; p < u.size(); ++p)
    labels[static_cast<std::size_t>(p)] = u(p) <= bound.lower + near   ? PointLabel::Lower
                                           : u(p) >= bound.upper - near ? PointLabel::Upper
                                                                        : PointLabel::Off;
  // An interval is interior-like when σⱼ vanishes on it or none of its points is on a bound.
  const double zero = o.switching_function_tolerance * out.switching_function_scale;
  std::vector<bool> interior(nodes.size() - 1);
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    bool off = true;
    for (Eigen::Index p = nodes[k]; p <= nodes[k + 1]; ++p) off = off && labels[static_cast<std::size_t>(p)] == PointLabel::Off;
    interior[k] = off || std::abs(sigma(static_cast<Eigen::Index>(k), j)) <= zero;
  }
  // Bang stretches between the interior runs; the runs themselves as interior arcs.
  const double middle = bound.lower + 0.5 * width;
  Eigen::Index first = 0;
  double start = 0.0;
  for (const IntervalRun& run : interior_runs(interior, o.interior_intervals)) {
    const Eigen::Index a = nodes[run.first], b = nodes[run.last + 1];
    if (a > first) add_bang_arcs(s, labels, u, middle, sigma.col(j), first, a, start, s.times(a), out);
    out.arcs.push_back({ArcKind::Interior, s.times(a), s.times(b)});
    first = b;
    start = s.times(b);
  }
  if (first < u.size() - 1) add_bang_arcs(s, labels, u, middle, sigma.col(j), first, u.size() - 1, start, tf, out);
  return out;
}

}  // namespace

ArcStructure detect_arc_structure(const Problem& problem, const SolveResult& s, const ArcDetectionOptions& o) {
  const std::vector<Eigen::Index> nodes = checked_nodes(problem, s, o);
  const Eigen::MatrixXd sigma = collocation_switching_functions(problem, s);
  ArcStructure structure;
  for (int j = 0; j < problem.control_count(); ++j)
    structure.controls.push_back(control_structure(problem, s, o, nodes, sigma, j));
  return structure;
}

}  // namespace mintime
