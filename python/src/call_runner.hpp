#pragma once
// A call's C++ work on a thread of its own, so that the calling Python thread stays free to run
// Python's signal handlers (Ctrl-C) and the caller's progress callback while it waits.

#include <pybind11/pybind11.h>

#include <functional>

namespace mintime::python {

/// Runs `work` on the calling thread's worker thread (one per calling thread, kept for the
/// solvers' per-thread caches) under a CallControl (call_control.hpp), while the calling thread,
/// which must hold the GIL, waits without it and wakes every 20 ms to run Python's signal
/// handlers and, when the work reported progress, `progress(done, total)` (None: nothing; for a
/// solve, done is Ipopt's iteration and total 0). An exception from either (KeyboardInterrupt
/// from Ctrl-C) asks the work to stop, waits for it and is raised; the work's own exception is
/// rethrown here, of its class. Returns with the GIL held.
void run_interruptibly(const std::function<void()>& work, const pybind11::object& progress);

}  // namespace mintime::python
