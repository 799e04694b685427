/* An experiment, never linked into mintime: getrusage(2) answered from the vDSO's monotonic clock,
   without a system call, so that a solve run under LD_PRELOAD shows what Ipopt 3.11's always-on
   timers (CpuTime() and SysTime() call getrusage at every start and end of a timed task) cost.
   The times it reports are wall times, which is why it is an experiment and not a fix
   (docs/solvers.md, "Performance"). */
#include <string.h>
#include <sys/resource.h>
#include <time.h>

int getrusage(int who, struct rusage* usage) {
  (void)who;
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  memset(usage, 0, sizeof *usage);
  usage->ru_utime.tv_sec = now.tv_sec;
  usage->ru_utime.tv_usec = now.tv_nsec / 1000;
  return 0;
}
