/* LD_PRELOAD wrapper around MUMPS's dmumps_c: writes every matrix Ipopt factorizes to
 * $KKT_DIR/kkt_NNN.txt ("n nz negative_pivots info" then "row col value" per entry, 1-based, as
 * MUMPS received them) and, at exit, prints the count and time of each MUMPS job to stderr. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <dmumps_c.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static long calls[4];
static double seconds[4];
static int factorizations;

static void report(void) {
  static const char* names[4] = {"analysis", "factorization", "solve", "other"};
  for (int k = 0; k < 4; ++k)
    if (calls[k]) fprintf(stderr, "mumps %s: %ld calls, %.3f ms\n", names[k], calls[k], 1e3 * seconds[k]);
}

static void dump(const DMUMPS_STRUC_C* id) {
  const char* dir = getenv("KKT_DIR");
  if (!dir) return;
  char name[4096];
  snprintf(name, sizeof name, "%s/kkt_%03d.txt", dir, factorizations);
  FILE* f = fopen(name, "w");
  if (!f) return;
  const long nz = id->nz ? id->nz : (long)id->nnz;
  fprintf(f, "%d %ld %d %d\n", id->n, nz, id->infog[11], id->info[0]);
  for (long k = 0; k < nz; ++k) fprintf(f, "%d %d %.17g\n", id->irn[k], id->jcn[k], id->a[k]);
  fclose(f);
}

void dmumps_c(DMUMPS_STRUC_C* id) {
  static void (*real)(DMUMPS_STRUC_C*) = NULL;
  if (!real) {
    real = (void (*)(DMUMPS_STRUC_C*))dlsym(RTLD_NEXT, "dmumps_c");
    atexit(report);
  }
  const int job = id->job;
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  real(id);
  clock_gettime(CLOCK_MONOTONIC, &b);
  const int k = job == 1 ? 0 : job == 2 ? 1 : job == 3 ? 2 : 3;
  calls[k]++;
  seconds[k] += (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
  if (job == 2) {
    ++factorizations;
    dump(id);
  }
}
