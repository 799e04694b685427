/* A torque law for the paper's arm (n = 4: theta1, theta2, and their rates; m = 2: torques):
 * gravity compensation and a PD loop about the paper's target, clipped to |tau| <= 30 N*m.
 * It arrives, but slowly: `verify --problem arm-torque` must fail it by its gap. */
#include <math.h>

#include "mintime/law_abi.h"

int mintime_law(void* state, double t, const double* x, int n, double* u, int m) {
  (void)state;
  (void)t;
  if (n != 4 || m != 2) return 1;
  const double g = 9.81, pi = 3.14159265358979323846;
  const double target[2] = {pi / 2, -pi / 2};
  /* G(theta) of tau = M v + C + G, M1 = M2 = 1 kg, L1 = L2 = 1 m. */
  const double outer = g * sin(x[0] + x[1]);
  const double gravity[2] = {-2.0 * g * sin(x[0]) - outer, -outer};
  for (int i = 0; i < 2; ++i) {
    const double tau = gravity[i] - 40.0 * (x[i] - target[i]) - 15.0 * x[2 + i];
    u[i] = tau > 30.0 ? 30.0 : tau < -30.0 ? -30.0 : tau;
  }
  return 0;
}
