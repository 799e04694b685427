#pragma once
// A front end's hold on the work one call starts (a Python call's Ctrl-C and progress bar): a
// flag that asks the work to stop, which it checks between steps and answers by throwing
// Interrupted, and the progress it reports. The calling thread installs it (CallScope); the
// threads the work starts install the same one (parallel_for.hpp); a call without one is neither
// interruptible nor followed, at the cost of a thread-local load per check.

#include <atomic>
#include <cstddef>

namespace mintime {

/// Thrown where work stops because its caller asked it to (CallControl::request_interrupt): not a
/// failed computation, and on purpose not a std::exception, so that no handler of failures (a
/// coverage state's, a refinement's) takes it for one; the front end that asked catches it. Its
/// partial results are discarded: nothing is written.
class Interrupted {
 public:
  /// What happened, for a message.
  [[nodiscard]] const char* what() const noexcept { return "interrupted by the caller"; }
};

/// The work's progress: `done` of `total` (0: unknown) units, outer loops' (states, runs)
/// separately from a solve's iterations; `updates` counts reports, so a reader sees a change.
struct CallProgress {
  std::size_t done = 0, total = 0;
  std::size_t iterations = 0, iteration_limit = 0;
  std::size_t updates = 0;
};

/// A call's interrupt flag and progress, shared by every thread of its work.
class CallControl {
 public:
  /// Asks the work to stop (any thread, or a signal handler's thread).
  void request_interrupt() { interrupted_.store(true, std::memory_order_relaxed); }
  /// True once request_interrupt was called.
  [[nodiscard]] bool interrupt_requested() const { return interrupted_.load(std::memory_order_relaxed); }
  /// The work has done `done` of `total` outer units (states, runs).
  void report(std::size_t done, std::size_t total);
  /// A solve is at `iteration` of at most `limit`.
  void report_iteration(std::size_t iteration, std::size_t limit);
  /// The latest reports.
  [[nodiscard]] CallProgress progress() const;

 private:
  std::atomic<bool> interrupted_{false};
  std::atomic<std::size_t> done_{0}, total_{0}, iterations_{0}, limit_{0}, updates_{0};
};

/// While alive, makes `control` the calling thread's (null: none), then restores the previous one.
class CallScope {
 public:
  explicit CallScope(CallControl* control);
  ~CallScope();
  CallScope(const CallScope&) = delete;
  CallScope& operator=(const CallScope&) = delete;

 private:
  CallControl* previous_;
};

/// The calling thread's control, or null.
CallControl* current_call();

/// True when the calling thread's control asks its work to stop.
bool interrupt_requested();

/// Throws Interrupted when the calling thread's control asks its work to stop.
void throw_if_interrupted();

/// Reports `done` of `total` outer units to the calling thread's control, if any.
void report_progress(std::size_t done, std::size_t total);

/// Reports a solve's iteration to the calling thread's control, if any.
void report_iteration(std::size_t iteration, std::size_t limit);

}  // namespace mintime
