/* The paper's law (22), made hostile on demand, as a user's law can be by mistake: the
 * environment says what it does and where (tests/verify/law_isolation_cli_test.cpp).
 *   HOSTILE_DOES   segv, abort, double_free, exit0, _exit0, exit1, loop, sleep, slow (10 ms of
 *                  CPU every call), overrun (writes u[m .. m+3]), print (garbage on stdout)
 *   HOSTILE_IN     law (default), create, destroy, time_to_go
 *   HOSTILE_AFTER  in law: only once t exceeds it, s (default 1)
 *   HOSTILE_ABOVE  in law: only where x[0] exceeds it (default: everywhere) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "mintime/law_abi.h"

static const char* setting(const char* name, const char* otherwise) {
  const char* v = getenv(name);
  return v && *v ? v : otherwise;
}

/* The settings, read once: the law is called millions of times. */
static int read_settings = 0, in_law = 0, everywhere = 1;
static double after = 1.0, above = 0.0;

static void read_once(void) {
  if (read_settings) return;
  read_settings = 1;
  in_law = strcmp(setting("HOSTILE_IN", "law"), "law") == 0 && *setting("HOSTILE_DOES", "") != 0;
  after = atof(setting("HOSTILE_AFTER", "1"));
  everywhere = getenv("HOSTILE_ABOVE") == 0;
  if (!everywhere) above = atof(getenv("HOSTILE_ABOVE"));
}

static void busy_cpu(double seconds) {
  struct timespec start, now;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &start);
  do {
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  } while ((double)(now.tv_sec - start.tv_sec) + 1e-9 * (double)(now.tv_nsec - start.tv_nsec) < seconds);
}

/* Does what HOSTILE_DOES says, if `where` is HOSTILE_IN. */
static void misbehave(const char* where, double* u, int m) {
  if (strcmp(setting("HOSTILE_IN", "law"), where) != 0) return;
  const char* does = setting("HOSTILE_DOES", "");
  volatile int* nowhere = 0;
  if (strcmp(does, "segv") == 0) *nowhere = 1;
  if (strcmp(does, "abort") == 0) abort();
  if (strcmp(does, "double_free") == 0) {
    char* volatile p = malloc(16);
    free(p);
    free(p);
  }
  if (strcmp(does, "exit0") == 0) exit(0);
  if (strcmp(does, "_exit0") == 0) _exit(0);
  if (strcmp(does, "exit1") == 0) exit(1);
  if (strcmp(does, "loop") == 0)
    for (volatile int spin = 0;; ++spin) {
    }
  if (strcmp(does, "sleep") == 0) sleep(1000);
  if (strcmp(does, "slow") == 0) busy_cpu(0.01);
  if (strcmp(does, "overrun") == 0 && u != 0)
    for (int k = m; k < m + 4; ++k) u[k] = 0.0;
  if (strcmp(does, "print") == 0) printf("{not json\n");
}

void* mintime_law_create(int n, int m) {
  (void)n;
  (void)m;
  misbehave("create", 0, 0);
  return malloc(1);
}

void mintime_law_destroy(void* state) {
  misbehave("destroy", 0, 0);
  free(state);
}

int mintime_law(void* state, double t, const double* x, int n, double* u, int m) {
  (void)state;
  if (n != 2 || m != 1) return 1;
  const double sigma = x[0] + 0.5 * x[1] * (x[1] < 0 ? -x[1] : x[1]);
  u[0] = sigma > 0 ? -1.0 : sigma < 0 ? 1.0 : x[1] > 0 ? -1.0 : x[1] < 0 ? 1.0 : 0.0;
  read_once();
  if (in_law && t > after && (everywhere || x[0] > above)) misbehave("law", u, m);
  return 0;
}

/* The closed form's time-to-go for |v| <= 1 (as switching_curve_law.c), undefined on the curve. */
int mintime_time_to_go(const double* x, int n, double* value, double* gradient) {
  if (n != 2) return 1;
  misbehave("time_to_go", 0, 0);
  if (x[0] == 0.0 && x[1] == 0.0) {
    *value = gradient[0] = gradient[1] = 0.0;
    return 0;
  }
  const double sigma = x[0] + 0.5 * x[1] * (x[1] < 0 ? -x[1] : x[1]);
  if (sigma == 0.0) return 1;
  const double s = sigma > 0 ? 1.0 : -1.0, e = s * x[0] + 0.5 * x[1] * x[1], root = sqrt(e);
  *value = s * x[1] + 2.0 * root;
  gradient[0] = s / root;
  gradient[1] = s + x[1] / root;
  return 0;
}
