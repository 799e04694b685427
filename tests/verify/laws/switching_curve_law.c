/* Law (22) of the paper, v = -sgn(e + e'|e'|/2) with |v| <= 1, written against mintime/law_abi.h
 * alone: a stateless law defines mintime_law and nothing else. */
#include "mintime/law_abi.h"

int mintime_law(void* state, double t, const double* x, int n, double* u, int m) {
  (void)state;
  (void)t;
  if (n != 2 || m != 1) return 1;
  const double sigma = x[0] + 0.5 * x[1] * (x[1] < 0 ? -x[1] : x[1]);
  /* On the curve itself: the arc that reaches the origin. */
  u[0] = sigma > 0 ? -1.0 : sigma < 0 ? 1.0 : x[1] > 0 ? -1.0 : x[1] < 0 ? 1.0 : 0.0;
  return 0;
}
