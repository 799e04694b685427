#include "cached_getrusage.hpp"

#include <pthread.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <atomic>

namespace mintime {
namespace {

constexpr long long refresh_ns = 1'000'000;  // the answers' age limit: one system call per ms

// One process's cache. A plain mutex (uncontended: ~20 ns) guards it; fork() resets it in the
// child (pthread_atfork below), whose times start at zero and must not be clamped to the parent's.
struct Cache {
  pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
  struct rusage last_system {};    // the last system call's answer
  long long last_system_ns = -1;   // the monotonic clock at it; -1: none yet
  long long largest_utime_us = 0;  // the largest ru_utime answered
};

Cache cache;
std::atomic<long> system_calls{0};

long long monotonic_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);  // the vDSO: no system call
  return static_cast<long long>(t.tv_sec) * 1'000'000'000LL + t.tv_nsec;
}

int system_getrusage(int who, struct rusage* usage) {
  system_calls.fetch_add(1, std::memory_order_relaxed);
  return static_cast<int>(syscall(SYS_getrusage, who, usage));
}

void lock_before_fork() { pthread_mutex_lock(&cache.lock); }
void unlock_in_parent() { pthread_mutex_unlock(&cache.lock); }
void reset_in_child() {
  cache.last_system_ns = -1;
  cache.largest_utime_us = 0;
  pthread_mutex_unlock(&cache.lock);
}

void register_fork_handlers() {
  static const bool registered = [] {
    pthread_atfork(lock_before_fork, unlock_in_parent, reset_in_child);
    return true;
  }();
  (void)registered;
}

}  // namespace

int cached_getrusage(int who, struct rusage* usage) noexcept {
  if (who != RUSAGE_SELF) return system_getrusage(who, usage);
  const long long now = monotonic_ns();
  pthread_mutex_lock(&cache.lock);
  if (cache.last_system_ns < 0 || now - cache.last_system_ns >= refresh_ns) {
    if (cache.last_system_ns < 0) register_fork_handlers();  // before the cache holds anything to reset
    struct rusage fresh {};
    if (const int status = system_getrusage(who, &fresh); status != 0) {
      pthread_mutex_unlock(&cache.lock);
      return status;
    }
    cache.last_system = fresh;
    cache.last_system_ns = now;
  }
  *usage = cache.last_system;
  long long utime_us = static_cast<long long>(cache.last_system.ru_utime.tv_sec) * 1'000'000LL +
                       cache.last_system.ru_utime.tv_usec + (now - cache.last_system_ns) / 1000;
  if (utime_us < cache.largest_utime_us) utime_us = cache.largest_utime_us;
  cache.largest_utime_us = utime_us;
  pthread_mutex_unlock(&cache.lock);
  usage->ru_utime.tv_sec = static_cast<time_t>(utime_us / 1'000'000LL);
  usage->ru_utime.tv_usec = static_cast<suseconds_t>(utime_us % 1'000'000LL);
  return 0;
}

long cached_getrusage_system_calls() noexcept { return system_calls.load(std::memory_order_relaxed); }

}  // namespace mintime
