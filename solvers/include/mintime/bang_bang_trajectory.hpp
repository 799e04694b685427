#pragma once
// A bang-bang trajectory as a sequence of arcs, each with every control held at a value (a vertex
// of the control box) for a duration: what the switching-time refinement solves for and the
// Pontryagin certificate checks.

#include <Eigen/Core>
#include <vector>

namespace mintime {

/// One arc: the controls held on it, its duration, and the integrator's uniform steps across it.
struct BangBangArc {
  Eigen::VectorXd control;  ///< m
  double duration = 0.0;    ///< s
  int steps = 1;            ///< ArcIntegrator steps
};

/// The arcs in time order from a fixed initial state.
struct BangBangTrajectory {
  Eigen::VectorXd initial_state;
  std::vector<BangBangArc> arcs;
  /// Σ durations.
  [[nodiscard]] double final_time() const;
  /// Start time of arc k (k = arcs.size() gives the final time).
  [[nodiscard]] double arc_start(std::size_t k) const;
  /// The times where control j changes value between consecutive arcs of positive duration.
  [[nodiscard]] std::vector<double> switch_times(int control) const;
  /// The same trajectory without arcs of zero duration, neighbours holding the same controls merged.
  [[nodiscard]] BangBangTrajectory without_empty_arcs() const;
};

}  // namespace mintime
