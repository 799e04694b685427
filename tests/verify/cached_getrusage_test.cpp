// cached_getrusage against the system call it stands in for: the contract's 1 ms bound, at most
// one system call per millisecond, never a smaller answer, and a forked child's own times.

#include "cached_getrusage.hpp"

#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>

namespace {

using mintime::cached_getrusage;

struct rusage system_answer(int who) {
  struct rusage r {};
  EXPECT_EQ(syscall(SYS_getrusage, who, &r), 0);
  return r;
}

double microseconds(const timeval& t) { return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_usec); }

// User plus system time, µs: the kernel's sum is its exact run time; each field is truncated to
// a microsecond, so a sum is within 2 µs of it.
double cpu_us(const struct rusage& r) { return microseconds(r.ru_utime) + microseconds(r.ru_stime); }

// Busy work for about `ms` of wall time (this single thread on the CPU meanwhile).
void spin_for(double ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double, std::milli>(ms);
  volatile double x = 1.0;
  while (std::chrono::steady_clock::now() < end) x = std::sqrt(x + 1.0);
}

// The contract for a busy single thread: every answer within 1 ms of the kernel's figure at the
// time of the call, i.e. between the system call just before it less 1 ms and the one just after
// plus 1 ms (2 µs more for the truncation of each sum to whole microseconds).
TEST(CachedGetrusage, EveryAnswerIsWithinAMillisecondOfTheSystemCalls) {
  constexpr double bound_us = 1000.0 + 2.0;
  int answers = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(30);
  while (std::chrono::steady_clock::now() < end) {
    const struct rusage before = system_answer(RUSAGE_SELF);
    struct rusage cached {};
    ASSERT_EQ(cached_getrusage(RUSAGE_SELF, &cached), 0);
    const struct rusage after = system_answer(RUSAGE_SELF);
    ASSERT_GE(cpu_us(cached), cpu_us(before) - bound_us);
    ASSERT_LE(cpu_us(cached), cpu_us(after) + bound_us);
    ++answers;
  }
  EXPECT_GT(answers, 100);  // the loop ran, and most answers came from the cache
}

// At most one system call per started millisecond: n calls over E ms make at most ⌊E⌋ + 1.
TEST(CachedGetrusage, MakesAtMostOneSystemCallPerMillisecond) {
  const long calls_before = mintime::cached_getrusage_system_calls();
  const auto start = std::chrono::steady_clock::now();
  struct rusage r {};
  for (int i = 0; i < 200'000; ++i) ASSERT_EQ(cached_getrusage(RUSAGE_SELF, &r), 0);
  const double elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const long calls = mintime::cached_getrusage_system_calls() - calls_before;
  EXPECT_LE(static_cast<double>(calls), std::floor(elapsed_ms) + 1.0) << "over " << elapsed_ms << " ms";
  EXPECT_GE(calls, 0);
}

// Ipopt subtracts one answer from the next: neither user nor system time may go back.
TEST(CachedGetrusage, AnswersNeverDecrease) {
  struct rusage previous {};
  ASSERT_EQ(cached_getrusage(RUSAGE_SELF, &previous), 0);
  for (int i = 0; i < 100'000; ++i) {
    struct rusage next {};
    ASSERT_EQ(cached_getrusage(RUSAGE_SELF, &next), 0);
    ASSERT_GE(microseconds(next.ru_utime), microseconds(previous.ru_utime)) << "call " << i;
    ASSERT_GE(microseconds(next.ru_stime), microseconds(previous.ru_stime)) << "call " << i;
    if (i % 1000 == 0) spin_for(0.3);  // answers across refreshes, not only from one cached call
    previous = next;
  }
}

// Only RUSAGE_SELF is cached: the children's times (none reaped between the calls) are the
// system call's, field by field.
TEST(CachedGetrusage, OtherWhoGoToTheSystemCall) {
  struct rusage cached {};
  ASSERT_EQ(cached_getrusage(RUSAGE_CHILDREN, &cached), 0);
  const struct rusage direct = system_answer(RUSAGE_CHILDREN);
  EXPECT_EQ(microseconds(cached.ru_utime), microseconds(direct.ru_utime));
  EXPECT_EQ(microseconds(cached.ru_stime), microseconds(direct.ru_stime));
  EXPECT_EQ(cached.ru_maxrss, direct.ru_maxrss);
  EXPECT_EQ(cached_getrusage(12345, &cached), -1);  // an invalid `who`, as the system call says
}

// A forked child's times start at zero: its answers are its own, not clamped to the parent's
// (the sweep's worker processes are forks of the command line).
TEST(CachedGetrusage, AForkedChildAnswersItsOwnTimes) {
  spin_for(20.0);  // the parent has used at least 20 ms
  struct rusage parent {};
  ASSERT_EQ(cached_getrusage(RUSAGE_SELF, &parent), 0);
  ASSERT_GT(cpu_us(parent), 15'000.0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    struct rusage child {};
    const bool answered = cached_getrusage(RUSAGE_SELF, &child) == 0;
    const struct rusage after = system_answer(RUSAGE_SELF);
    _exit(answered && cpu_us(child) <= cpu_us(after) + 1002.0 ? 0 : 1);  // the contract's bound
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the child answered more than its own times";
}

}  // namespace
