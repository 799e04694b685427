#pragma once
// The getrusage of a benchmark executable (benchmark_getrusage.cpp, linked into each), which
// Ipopt 3.11's timer calls resolve to (an executable's definition comes first in the dynamic
// lookup): it counts the calls and either hands them on to the next definition, glibc's system
// call as in the libraries, or answers as the `mintime` executable's own getrusage does
// (verify/app/getrusage_override.cpp), so that both are measured in one run.

#include <atomic>

namespace benchmark_getrusage {

/// Every getrusage call of this process so far.
extern std::atomic<long> calls;
/// While set, getrusage answers as the `mintime` executable does (mintime::cached_getrusage).
extern std::atomic<bool> as_command_line;

/// Sets as_command_line for one scope (one benchmark's timed solves).
class AsCommandLine {
 public:
  explicit AsCommandLine(bool on) { as_command_line = on; }
  ~AsCommandLine() { as_command_line = false; }
  AsCommandLine(const AsCommandLine&) = delete;
  AsCommandLine& operator=(const AsCommandLine&) = delete;
};

}  // namespace benchmark_getrusage
