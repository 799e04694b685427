#pragma once
// getrusage(2) for RUSAGE_SELF answered with at most one system call per millisecond, for a
// program to define as its getrusage: Ipopt 3.11's always-on timers call it 90-330 times per
// iteration, a third of a solve on this machine (docs/solvers.md, "Ipopt's timers, and the command line's getrusage").

#include <sys/resource.h>

namespace mintime {

/// getrusage(who, usage) with the system call's contract, except that for RUSAGE_SELF the
/// answer is the last system call's (made at most a millisecond ago) with ru_utime advanced by
/// the monotonic clock since, never below an answer already given: every field is a CPU-time
/// figure at most 1 ms from the kernel's for a busy single thread (with several busy threads
/// ru_utime lags, by what they used in that millisecond). Other `who` go to the system call.
/// Thread-safe; a forked child starts afresh with its own times.
int cached_getrusage(int who, struct rusage* usage) noexcept;

/// How many getrusage system calls cached_getrusage has made in this process.
long cached_getrusage_system_calls() noexcept;

}  // namespace mintime
