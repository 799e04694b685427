/* A wrong law, v = +sgn(e + e'|e'|/2): it drives the state away and must fail. */
#include "mintime/law_abi.h"

int mintime_law(void* state, double t, const double* x, int n, double* u, int m) {
  (void)state;
  (void)t;
  if (n != 2 || m != 1) return 1;
  const double sigma = x[0] + 0.5 * x[1] * (x[1] < 0 ? -x[1] : x[1]);
  u[0] = sigma > 0 ? 1.0 : -1.0;
  return 0;
}
