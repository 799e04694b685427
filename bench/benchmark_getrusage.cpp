#include "benchmark_getrusage.hpp"

#include <dlfcn.h>
#include <sys/resource.h>

#include "cached_getrusage.hpp"

namespace benchmark_getrusage {

std::atomic<long> calls{0};
std::atomic<bool> as_command_line{false};

namespace {

using Function = int (*)(__rusage_who_t, struct rusage*);

// The getrusage after this executable's in the lookup order: glibc's (or a preloaded one, which
// an executable's definition also comes before). Looked up once.
Function next() {
  static const auto next = reinterpret_cast<Function>(dlsym(RTLD_NEXT, "getrusage"));
  return next;
}

}  // namespace
}  // namespace benchmark_getrusage

/// This executable's getrusage: counted, then glibc's or the command line's answer.
extern "C" int getrusage(__rusage_who_t who, struct rusage* usage) noexcept {
  benchmark_getrusage::calls.fetch_add(1, std::memory_order_relaxed);
  if (benchmark_getrusage::as_command_line.load(std::memory_order_relaxed))
    return mintime::cached_getrusage(who, usage);
  return benchmark_getrusage::next()(who, usage);
}
