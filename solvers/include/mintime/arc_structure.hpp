#pragma once
// The arc structure of a converged collocation solution: per control, the stretches at its lower
// bound, at its upper bound, and in between, with every switch bracketed by the collocation
// points around it. Read from the control itself and from the switching function
// σⱼ = λᵀ ∂f/∂uⱼ (the collocation costates): on a bang arc σⱼ has one sign and the control sits
// on the bound that sign selects; where σⱼ vanishes over several intervals, or the control stays
// off its bounds, the arc is interior (singular or smooth) and no switching-time parameterization
// describes it.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "mintime/enum_names.hpp"
#include "mintime/problem.hpp"
#include "mintime/solve_result.hpp"

namespace mintime {

/// Where a control is on an arc.
enum class ArcKind { Lower, Upper, Interior };

/// The names of ArcKind (enum_names.hpp).
constexpr std::array<EnumName<ArcKind>, 3> enum_names(ArcKind) {
  return {{{ArcKind::Lower, "lower"}, {ArcKind::Upper, "upper"}, {ArcKind::Interior, "interior"}}};
}

/// "lower", "upper", "interior".
inline std::string to_string(ArcKind kind) { return std::string(enum_name(kind)); }

/// One arc of one control, [start, end] in seconds.
struct ControlArc {
  ArcKind kind;
  double start;
  double end;
};

/// A switch of one control between its bounds: the collocation points around it and an estimate.
struct SwitchBracket {
  double earliest;  ///< the last point on the arc before
  double latest;    ///< the first point on the arc after
  double estimate;  ///< the switching function's root inside the bracket, else the control's mid crossing
};

/// The arcs and switches of one control.
struct ControlStructure {
  std::vector<ControlArc> arcs;
  std::vector<SwitchBracket> switches;  ///< arcs.size() − 1 of them when every arc is a bang arc
  double switching_function_scale = 0.0;  ///< max |σⱼ| over the intervals
};

/// Thresholds of the detection. A point is on a bound within bound_tolerance·(upper − lower); an
/// interval's σⱼ counts as zero within switching_function_tolerance·max|σⱼ|; at least
/// interior_intervals consecutive intervals of zero σⱼ or of points off the bounds make an
/// interior arc, fewer are the passage of a switch (a jump inside an interval leaves up to two
/// points between the bounds; σⱼ crosses zero within one interval at a regular switch).
struct ArcDetectionOptions {
  double bound_tolerance = 1e-3;
  double switching_function_tolerance = 1e-3;
  int interior_intervals = 3;
};

/// Per control, what detect_arc_structure found.
struct ArcStructure {
  std::vector<ControlStructure> controls;
  /// True when every arc of every control is a bang arc.
  [[nodiscard]] bool bang_bang() const;
  /// The first interior arc, as "control j on [a, b] s" (empty when bang_bang()).
  [[nodiscard]] std::string first_interior_arc() const;
};

/// The structure of a converged solution of `problem` (InvalidInput when it is not converged, or
/// its sizes do not fit). A control without finite bounds is one interior arc.
ArcStructure detect_arc_structure(const Problem& problem, const SolveResult& solution,
                                  const ArcDetectionOptions& options = {});

/// σⱼ = λᵀ ∂f/∂uⱼ of every control on each interval of the solution (rows: intervals), with λ the
/// collocation costates and ∂f/∂u at the interval's mean point.
Eigen::MatrixXd collocation_switching_functions(const Problem& problem, const SolveResult& solution);

}  // namespace mintime
