#include "mintime/solve_result.hpp"

namespace mintime {

std::vector<double> sign_change_times(const Eigen::VectorXd& times, const Eigen::VectorXd& values, double threshold) {
  std::vector<double> switches;
  int last_sign = 0;
  double last_t = 0.0, last_u = 0.0;
  for (Eigen::Index p = 0; p < values.size(); ++p) {
    const double u = values(p);
    const int s = u > threshold ? 1 : (u < -threshold ? -1 : 0);
    if (s == 0) continue;
    if (last_sign != 0 && s != last_sign) switches.push_back(last_t + (times(p) - last_t) * last_u / (last_u - u));
    last_sign = s;
    last_t = times(p);
    last_u = u;
  }
  return switches;
}

std::vector<double> control_switch_times(const SolveResult& r, int component, double threshold) {
  return sign_change_times(r.times, r.controls.col(component), threshold);
}

}  // namespace mintime
