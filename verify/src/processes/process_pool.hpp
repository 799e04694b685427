#pragma once
// Independent jobs spread over forked worker processes, for work that calls libraries which are
// not thread-safe: MUMPS, Ipopt's linear solver here, keeps global state ("MUMPS isn't
// threadsafe", coin-or/Ipopt#733), so collocation solves cannot share a process's threads.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "mintime/parallel_for.hpp"

namespace mintime {

/// How a worker died on a job: how it ended (describe_worker_end, call_note.hpp), and whether it
/// was stopped from outside (SIGKILL with no word of its own), which says nothing about its job.
struct LostJob {
  std::string how;
  bool from_outside = false;
};

/// A watchdog on the workers: one that reports nothing for `seconds` (stopped, hung, swapped out)
/// is killed, the job it was on gets `timed_out` as its result, and a fresh worker goes on with
/// the jobs after it, so that one stuck job costs its own result only, never the run.
struct JobBudget {
  double seconds = 0.0;  ///< per job; 0: no watchdog
  std::string timed_out = "timeout";
  /// What the job of a worker that died (a signal, an exit before its result, a call of user
  /// code past the hang limit its note declares, call_note.hpp) returns, given how it ended; a
  /// fresh worker goes on with the jobs after it. Empty: such a death is a NumericalFailure.
  /// (Jobs that run in this process, see run_in_processes, have no worker to lose.)
  std::function<std::string(const LostJob& lost)> lost;
  /// Even one worker's jobs run in a worker process (whose death budget.lost then reports).
  bool own_process = false;
};

/// What runs around each fork of a worker process, for a front end whose state must stay
/// consistent across it: the Python module sets the interpreter's own (PyOS_BeforeFork and the
/// AfterFork pair, as os.fork calls them), so that a worker can run a Python law. Each may be null.
struct ForkHooks {
  void (*before)() = nullptr;  ///< in the parent, before fork
  void (*parent)() = nullptr;  ///< in the parent, after fork
  void (*child)() = nullptr;   ///< in the worker, first
};

/// Sets the hooks of every later fork (process-wide; the default: none).
void set_fork_hooks(const ForkHooks& hooks);

/// Runs job(i) for i in [0, count) in thread_count(workers, count) processes, worker w taking
/// i ≡ w (mod workers), and returns the strings by index, so the result does not depend on the
/// number of workers. With one worker and no budget the jobs run in this process, unless it is a
/// worker itself (a law's host: there one job's death must cost that job only); with a budget, in
/// one worker process, which the watchdog can stop. Each worker has a CallNote its parent reads.
/// An exception in a job is rethrown here: an InvalidInput or a NumericalFailure as itself,
/// anything else as std::runtime_error with its message; a worker that writes what is not a
/// record is a NumericalFailure, and one that dies is one too unless budget.lost says what its job returns.
std::vector<std::string> run_in_processes(std::size_t count, unsigned workers,
                                          const std::function<std::string(std::size_t)>& job,
                                          const ProgressCallback& progress = {}, const JobBudget& budget = {});

}  // namespace mintime
