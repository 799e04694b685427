// A user's program against the installed mintime::core alone: the closed form's time to go.

#include <cmath>
#include <cstdio>

#include "mintime/double_integrator.hpp"

int main() {
  // From (π, 0) at rest with |v| ≤ 1: accelerate for √π, brake for √π, T = 2√π = 3.5449077018.
  const double t = mintime::time_to_go(Eigen::Vector2d(3.14159265358979, 0.0), mintime::ControlBounds{});
  std::printf("T = %.10f\n", t);
  return std::abs(t - 3.5449077018) < 1e-9 ? 0 : 1;
}
