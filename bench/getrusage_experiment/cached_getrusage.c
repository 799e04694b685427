/* An experiment, never linked into mintime: getrusage(2) for RUSAGE_SELF with at most one system
   call per millisecond. Between two calls the answer is the last system call's with ru_utime
   advanced by the vDSO monotonic clock's elapsed time (a busy single thread's CPU time grows as
   wall time does), never below an answer already given; every field is at most a millisecond old.
   It shows what a getrusage that keeps reporting CPU times would save on Ipopt 3.11's always-on
   timers (docs/solvers.md, "Ipopt's timers"), beside vdso_getrusage.c, which reports wall times. */
#include <pthread.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static struct rusage last_real;     /* the last system call's answer */
static long long last_real_ns = -1; /* the monotonic clock at it, ns; -1 before the first */
static long long last_utime_us;     /* the largest ru_utime answered, µs */

static long long now_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (long long)t.tv_sec * 1000000000LL + t.tv_nsec;
}

int getrusage(int who, struct rusage* usage) {
  if (who != RUSAGE_SELF) return (int)syscall(SYS_getrusage, who, usage);
  const long long now = now_ns();
  pthread_mutex_lock(&lock);
  if (last_real_ns < 0 || now - last_real_ns >= 1000000LL) {
    const int status = (int)syscall(SYS_getrusage, who, &last_real);
    if (status != 0) {
      pthread_mutex_unlock(&lock);
      return status;
    }
    last_real_ns = now;
  }
  *usage = last_real;
  long long utime_us =
      (long long)last_real.ru_utime.tv_sec * 1000000LL + last_real.ru_utime.tv_usec + (now - last_real_ns) / 1000;
  if (utime_us < last_utime_us) utime_us = last_utime_us;
  last_utime_us = utime_us;
  pthread_mutex_unlock(&lock);
  usage->ru_utime.tv_sec = utime_us / 1000000LL;
  usage->ru_utime.tv_usec = utime_us % 1000000LL;
  return 0;
}
