#include "call_runner.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "mintime/call_control.hpp"

namespace py = pybind11;

namespace mintime::python {
namespace {

// A thread that runs one task at a time for the Python thread that owns it.
class WorkerThread {
 public:
  WorkerThread() : thread_([this] { loop(); }) {}
  ~WorkerThread() {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;

  /// Starts `task` under `control`.
  void start(const std::function<void()>& task, CallControl* control) {
    const std::lock_guard lock(mutex_);
    task_ = task;
    control_ = control;
    done_ = false;
    error_ = nullptr;
    wake_.notify_all();
  }
  /// Waits up to `period` for the task; true once it is done.
  bool wait_for(std::chrono::milliseconds period) {
    std::unique_lock lock(mutex_);
    return finished_.wait_for(lock, period, [this] { return done_; });
  }
  /// The task's exception, if it threw.
  std::exception_ptr error() {
    const std::lock_guard lock(mutex_);
    return error_;
  }

 private:
  void loop() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return stopping_ || task_; });
      if (stopping_) return;
      const std::function<void()> task = std::move(task_);
      task_ = nullptr;
      CallControl* control = control_;
      lock.unlock();
      std::exception_ptr error;
      try {
        const CallScope scope(control);
        // A Python state for this thread while the task runs, so that its calls into Python (a
        // Python law, a problem's guess) take the GIL without making one each; the GIL itself
        // is free while the C++ runs.
        const py::gil_scoped_acquire python;
        const py::gil_scoped_release without_gil;
        task();
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      error_ = error;
      done_ = true;
      finished_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::function<void()> task_;
  CallControl* control_ = nullptr;
  bool done_ = true, stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

// Calls progress(done, total) when the work reported something new since `seen`.
void show_progress(const CallControl& control, const py::object& progress, std::size_t& seen) {
  const CallProgress p = control.progress();
  if (progress.is_none() || p.updates == seen) return;
  seen = p.updates;
  if (p.total > 0) {
    progress(p.done, p.total);
  } else {
    progress(p.iterations, 0);
  }
}

}  // namespace

void run_interruptibly(const std::function<void()>& work, const py::object& progress) {
  thread_local WorkerThread worker;  // this Python thread's, kept for the solvers' per-thread caches
  CallControl control;
  worker.start(work, &control);
  std::size_t seen = 0;
  std::exception_ptr python_error;  // a KeyboardInterrupt, or the progress callback's exception
  for (bool done = false; !done;) {
    {
      py::gil_scoped_release release;
      done = worker.wait_for(std::chrono::milliseconds(20));
    }
    if (python_error) continue;  // stopping: wait for the work to end
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      show_progress(control, progress, seen);
    } catch (...) {
      python_error = std::current_exception();
      control.request_interrupt();
    }
  }
  if (python_error) std::rethrow_exception(python_error);
  if (const std::exception_ptr error = worker.error()) std::rethrow_exception(error);
  show_progress(control, progress, seen);
}

}  // namespace mintime::python
