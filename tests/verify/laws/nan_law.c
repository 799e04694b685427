/* A law that answers NaN once t passes 1 s: the run fails by a named check. */
#include <math.h>

#include "mintime/law_abi.h"

int mintime_law(void* state, double t, const double* x, int n, double* u, int m) {
  (void)state;
  (void)n;
  (void)m;
  const double sigma = x[0] + 0.5 * x[1] * (x[1] < 0 ? -x[1] : x[1]);
  u[0] = t > 1.0 ? NAN : sigma > 0 ? -1.0 : 1.0;
  return 0;
}
