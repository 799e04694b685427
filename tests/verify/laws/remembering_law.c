/* Law (22) with a state of its own per run: the time it was last asked. Time runs strictly
 * forward within one run of one joint, so a state shared between runs or joints makes the law
 * return an error (2). It refuses sizes other than n = 2, m = 1 at creation. */
#include <stdlib.h>

#include "mintime/law_abi.h"

struct memory {
  double last_t;
};

void* mintime_law_create(int n, int m) {
  if (n != 2 || m != 1) return NULL;
  struct memory* s = malloc(sizeof *s);
  if (s != NULL) s->last_t = -1.0;
  return s;
}

void mintime_law_destroy(void* state) { free(state); }

int mintime_law(void* state, double t, const double* x, int n, double* u, int m) {
  struct memory* s = state;
  if (s == NULL || n != 2 || m != 1) return 1;
  if (t <= s->last_t) return 2;
  s->last_t = t;
  const double sigma = x[0] + 0.5 * x[1] * (x[1] < 0 ? -x[1] : x[1]);
  u[0] = sigma > 0 ? -1.0 : sigma < 0 ? 1.0 : x[1] > 0 ? -1.0 : x[1] < 0 ? 1.0 : 0.0;
  return 0;
}
