#pragma once
// The getrusage of a benchmark executable, which Ipopt 3.11's timer calls resolve to (an
// executable's definition comes first in the dynamic lookup): it counts the calls and either hands
// them on to the next definition, glibc's system call as in the libraries, or answers as the
// `mintime` executable's own getrusage does (verify/app/getrusage_override.cpp), so both are
// measured in one run (docs/solvers.md, "Ipopt's timers"). Include it in one file per executable.

#include <dlfcn.h>
#include <sys/resource.h>

#include <atomic>

#include "mintime/cached_getrusage.hpp"

namespace benchmark_getrusage {

/// Every getrusage call of this process so far.
inline std::atomic<long> calls{0};
/// While set, getrusage answers as the `mintime` executable does (mintime::cached_getrusage).
inline std::atomic<bool> as_command_line{false};

using Function = int (*)(__rusage_who_t, struct rusage*);

/// The getrusage after this executable's in the lookup order: glibc's, or the one
/// bench/getrusage_experiment/run preloads (an executable's definition comes before every
/// LD_PRELOAD library's, so a preloaded getrusage is only reached through this one). Looked up once.
inline Function next() {
  static const auto next = reinterpret_cast<Function>(dlsym(RTLD_NEXT, "getrusage"));
  return next;
}

/// Sets as_command_line for one scope (one benchmark's timed solves).
class AsCommandLine {
 public:
  explicit AsCommandLine(bool on) { as_command_line = on; }
  ~AsCommandLine() { as_command_line = false; }
  AsCommandLine(const AsCommandLine&) = delete;
  AsCommandLine& operator=(const AsCommandLine&) = delete;
};

}  // namespace benchmark_getrusage

/// This executable's getrusage: counted, then glibc's or the command line's answer.
extern "C" int getrusage(__rusage_who_t who, struct rusage* usage) noexcept {
  benchmark_getrusage::calls.fetch_add(1, std::memory_order_relaxed);
  if (benchmark_getrusage::as_command_line.load(std::memory_order_relaxed))
    return mintime::cached_getrusage(who, usage);
  return benchmark_getrusage::next()(who, usage);
}
