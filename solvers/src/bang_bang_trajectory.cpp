#include "mintime/bang_bang_trajectory.hpp"

namespace mintime {

double BangBangTrajectory::final_time() const { return arc_start(arcs.size()); }

double BangBangTrajectory::arc_start(std::size_t k) const {
  double t = 0.0;
  for (std::size_t i = 0; i < k && i < arcs.size(); ++i) t += arcs[i].duration;
  return t;
}

std::vector<double> BangBangTrajectory::switch_times(int control) const {
  std::vector<double> times;
  double t = 0.0;
  for (std::size_t k = 0; k + 1 < arcs.size(); ++k) {
    t += arcs[k].duration;
    if (arcs[k].control(control) != arcs[k + 1].control(control)) times.push_back(t);
  }
  return times;
}

}  // namespace mintime
