#include "mintime/bang_bang_trajectory.hpp"

#include <algorithm>

namespace mintime {

double BangBangTrajectory::final_time() const { return arc_start(arcs.size()); }

double BangBangTrajectory::arc_start(std::size_t k) const {
  double t = 0.0;
  for (std::size_t i = 0; i < k && i < arcs.size(); ++i) t += arcs[i].duration;
  return t;
}

std::vector<double> BangBangTrajectory::switch_times(int control) const {
  const BangBangTrajectory t = without_empty_arcs();
  std::vector<double> times;
  double end = 0.0;
  for (std::size_t k = 0; k + 1 < t.arcs.size(); ++k) {
    end += t.arcs[k].duration;
    if (t.arcs[k].control(control) != t.arcs[k + 1].control(control)) times.push_back(end);
  }
  return times;
}

BangBangTrajectory BangBangTrajectory::without_empty_arcs() const {
  BangBangTrajectory t{initial_state, {}};
  for (const BangBangArc& a : arcs) {
    if (a.duration == 0.0) continue;
    if (!t.arcs.empty() && t.arcs.back().control == a.control) {
      t.arcs.back().duration += a.duration;
      t.arcs.back().steps = std::max(t.arcs.back().steps, a.steps);
    } else {
      t.arcs.push_back(a);
    }
  }
  return t;
}

}  // namespace mintime
