// The `mintime` executable's getrusage, which Ipopt 3.11's timer calls resolve to (an
// executable's definition comes first in the dynamic lookup): the cached answer, one system call
// per millisecond at most, saves about a third of a solve here (docs/solvers.md, "Ipopt's
// timers"). Only this executable: the libraries and the Python module leave getrusage alone.

#include <sys/resource.h>

#include "cached_getrusage.hpp"

extern "C" int getrusage(__rusage_who_t who, struct rusage* usage) noexcept {
  return mintime::cached_getrusage(who, usage);
}
