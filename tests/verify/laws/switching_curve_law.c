/* Law (22) of the paper, v = -sgn(e + e'|e'|/2) with |v| <= 1, written against mintime/law_abi.h
 * alone: stateless (no create or destroy), and with the time-to-go it claims for the HJB checks. */
#include <math.h>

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

/* Its time-to-go for |v| <= 1 (Athans & Falb 1966, §7.2): with E = e + e'^2/2 above the curve,
 * T = e' + 2 sqrt(E); below it, with E = e'^2/2 - e, T = -e' + 2 sqrt(E). Undefined on the curve,
 * where the gradient is infinite; 0 (gradient 0 by convention) at the target. */
int mintime_time_to_go(const double* x, int n, double* value, double* gradient) {
  if (n != 2) return 1;
  if (x[0] == 0.0 && x[1] == 0.0) {
    *value = gradient[0] = gradient[1] = 0.0;
    return 0;
  }
  const double sigma = x[0] + 0.5 * x[1] * (x[1] < 0 ? -x[1] : x[1]);
  if (sigma == 0.0) return 1;
  const double e = sigma > 0 ? x[0] + 0.5 * x[1] * x[1] : 0.5 * x[1] * x[1] - x[0];
  const double root = sqrt(e);
  if (sigma > 0) {
    *value = x[1] + 2.0 * root;
    gradient[0] = 1.0 / root;
    gradient[1] = 1.0 + x[1] / root;
  } else {
    *value = -x[1] + 2.0 * root;
    gradient[0] = -1.0 / root;
    gradient[1] = -1.0 + x[1] / root;
  }
  return 0;
}
