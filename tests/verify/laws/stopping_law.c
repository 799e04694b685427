/* Law (22), except that from the state (4, 2) it stops its own process, as a SIGSTOP from outside
 * or a hang would: the sweep's watchdog must time that state out and verify the others. */
#include <signal.h>

#include "mintime/law_abi.h"

int mintime_law(void* state, double t, const double* x, int n, double* u, int m) {
  (void)state;
  if (n != 2 || m != 1) return 1;
  if (t == 0.0 && x[0] == 4.0 && x[1] == 2.0) raise(SIGSTOP);
  const double sigma = x[0] + 0.5 * x[1] * (x[1] < 0 ? -x[1] : x[1]);
  u[0] = sigma > 0 ? -1.0 : sigma < 0 ? 1.0 : x[1] > 0 ? -1.0 : x[1] < 0 ? 1.0 : 0.0;
  return 0;
}
