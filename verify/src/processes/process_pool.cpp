#include "process_pool.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <system_error>

#include "call_note.hpp"
#include "mintime/call_control.hpp"
#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"

namespace mintime {
namespace {

ForkHooks& fork_hooks() {
  static ForkHooks hooks;
  return hooks;
}

// Records on a worker's pipe: "R <index> <size>\n<payload>", or for a job that threw "I", "N" or
// "X" in place of "R" and the exception as the payload (JobError below).
bool write_all(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void run_worker(int fd, std::size_t count, std::size_t first, std::size_t stride,
                             const std::function<std::string(std::size_t)>& job) {
  for (std::size_t i = first; i < count; i += stride) {
    char kind = 'R';
    std::string payload;
    try {
      payload = job(i);
    } catch (const InvalidInput& e) {
      kind = 'I';
      payload = e.field() + '\0' + e.value() + '\0' + e.requirement();
    } catch (const NumericalFailure& e) {
      kind = 'N';
      payload = e.what();
    } catch (const std::exception& e) {
      kind = 'X';
      payload = e.what();
    } catch (...) {
      kind = 'X';
      payload = "unknown exception";
    }
    const std::string head = std::string(1, kind) + " " + std::to_string(i) + " " +
                             std::to_string(payload.size()) + "\n";
    if (!write_all(fd, head + payload)) ::_exit(3);
    if (kind != 'R') ::_exit(2);
  }
  ::_exit(0);
}

// A job's exception as a worker recorded it: its class ('I' InvalidInput, 'N' NumericalFailure,
// 'X' anything else) and its message (an InvalidInput's field, value and requirement, NUL-separated).
struct JobError {
  char kind = 0;
  std::string payload;
};

// Throws the job's exception again, of its class.
[[noreturn]] void rethrow(const JobError& e) {
  if (e.kind == 'I') {
    const std::size_t first = e.payload.find('\0'), second = e.payload.find('\0', first + 1);
    if (second != std::string::npos)
      throw InvalidInput(e.payload.substr(0, first), e.payload.substr(first + 1, second - first - 1),
                         e.payload.substr(second + 1));
  }
  if (e.kind == 'N') throw NumericalFailure(e.payload);
  throw std::runtime_error(e.payload);
}

using Clock = std::chrono::steady_clock;

// How often the pool looks at its workers' notes for a hung call of user code, and at an
// interruptible caller's flag, while it waits for its workers.
constexpr int hang_poll_ms = 20;

// One worker process: its pipe, what it has sent and not yet been read, the job it is on, its
// note, and since when the call its note shows in progress has been.
struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string buffer;
  bool open = false;
  std::size_t next = 0;  // the job it is on: the first of its jobs not reported yet
  Clock::time_point heard;  // when it started or last reported
  CallNote* note = nullptr;
  std::uint64_t call = 0;  // the call in progress at the last look (its begun count), 0: none
  Clock::time_point call_seen;  // when that call was first seen in progress
};

// The jobs [0, count) on `stride` worker processes, worker w doing w, w + stride, …, with a
// watchdog when the budget is positive; run() is its event loop.
class ProcessPool {
 public:
  ProcessPool(std::size_t count, unsigned stride, const std::function<std::string(std::size_t)>& job,
              const ProgressCallback& progress, const JobBudget& budget)
      : count_(count), stride_(stride), job_(job), progress_(progress), budget_(budget), results_(count),
        have_(count, false),
        limit_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget.seconds))) {}
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;
  // No worker outlives the pool, whatever ended it.
  ~ProcessPool() {
    for (Worker& w : pool_) {
      if (w.open) kill_worker(w);
      release_call_note(w.note);
    }
  }

  // Every job's result by index; a job's exception rethrown of its class, a dead worker a NumericalFailure.
  std::vector<std::string> run() {
    for (unsigned w = 0; w < stride_; ++w) pool_.push_back(start(w));
    while (wait_for_workers()) {
      if (interrupt_requested()) stop_all();  // throws Interrupted
      for (Worker& w : pool_) serve(w);
    }
    if (error_.kind != 0) rethrow(error_);
    if (!died_.empty()) throw NumericalFailure(died_);
    if (done_ != count_)
      throw NumericalFailure("worker processes returned " + std::to_string(done_) + " of " + std::to_string(count_) +
                             " results");
    return std::move(results_);
  }

 private:
  [[nodiscard]] bool watched() const { return budget_.seconds > 0.0; }

  // A worker doing jobs first, first + stride, …
  Worker start(std::size_t first) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
    CallNote* const note = map_call_note();
    const ForkHooks& hooks = fork_hooks();
    if (hooks.before) hooks.before();
    const pid_t pid = ::fork();
    if (pid != 0 && hooks.parent) hooks.parent();
    if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
    if (pid == 0) {
      if (hooks.child) hooks.child();
      // A crash here is the worker's own death by its signal, which its parent reports.
      for (const int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::signal(s, SIG_DFL);
      adopt_call_note(note);
      ::close(fds[0]);
      for (const Worker& other : pool_)
        if (other.open) ::close(other.fd);
      run_worker(fds[1], count_, first, stride_, job_);
    }
    ::close(fds[1]);
    Worker w;
    w.pid = pid;
    w.fd = fds[0];
    w.open = true;
    w.next = first;
    w.heard = Clock::now();
    w.note = note;
    return w;
  }

  // Polls the open workers until one has something or a watchdog deadline passes; false when none is open.
  bool wait_for_workers() {
    polled_.clear();
    Clock::time_point deadline = Clock::time_point::max();
    for (const Worker& w : pool_) {
      if (!w.open) continue;
      polled_.push_back({w.fd, POLLIN, 0});
      if (watched()) deadline = std::min(deadline, w.heard + limit_);
    }
    if (polled_.empty()) return false;
    int wait_ms = -1;
    if (watched()) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      wait_ms = static_cast<int>(std::clamp<long long>(left + 1, 0, 60000));
    }
    // The workers' notes are looked at for a hung call every 20 ms (a worker declares its hang
    // limit when it starts user code, which the parent cannot foresee), which also serves a
    // caller that may interrupt.
    wait_ms = wait_ms < 0 ? hang_poll_ms : std::min(wait_ms, hang_poll_ms);
    if (::poll(polled_.data(), polled_.size(), wait_ms) < 0 && errno != EINTR)
      throw std::system_error(errno, std::generic_category(), "poll");
    return true;
  }

  // Reads what a ready worker sent, or times out one silent past its budget.
  void serve(Worker& w) {
    if (!w.open) return;
    bool ready = false;
    for (const pollfd& p : polled_) ready = ready || (p.fd == w.fd && p.revents != 0);
    if (ready) {
      read_from(w);
    } else if (watched() && Clock::now() >= w.heard + limit_) {
      time_out(w);
    } else {
      look_for_hang(w);
    }
  }

  // A call of user code that the worker's note has shown in progress for longer than the hang
  // limit the note declares: the worker is killed and its job lost.
  void look_for_hang(Worker& w) {
    const CallNote& note = *w.note;
    const double hang = note.hang_seconds.load();
    const std::uint64_t begun = note.begun.load();
    if (hang <= 0.0 || begun == note.ended.load()) {
      w.call = 0;
      return;
    }
    const Clock::time_point now = Clock::now();
    if (w.call != begun) {
      w.call = begun;
      w.call_seen = now;
      return;
    }
    if (std::chrono::duration<double>(now - w.call_seen).count() < hang) return;
    const std::string how = printf_string("did not return within %g s ", hang) + call_in_progress(note);
    kill_worker(w);
    lose_job(w, {how, false});
  }

  void read_from(Worker& w) {
    char chunk[65536];
    const ssize_t got = ::read(w.fd, chunk, sizeof chunk);
    if (got < 0 && (errno == EINTR || errno == EAGAIN)) return;
    if (got <= 0) {
      w.open = false;
      ::close(w.fd);
      reap(w);
      return;
    }
    w.call = 0;
    w.buffer.append(chunk, static_cast<std::size_t>(got));
    std::size_t last = w.next;
    const std::size_t before = done_;
    take_records(w.buffer, last);
    if (done_ != before) {
      w.next = last + stride_;
      w.heard = Clock::now();
    }
  }

  // Kills an open worker, reaps it and closes its pipe.
  static void kill_worker(Worker& w) {
    ::kill(w.pid, SIGKILL);
    ::waitpid(w.pid, nullptr, 0);
    ::close(w.fd);
    w.open = false;
  }

  // The caller asked to stop: every worker is killed and reaped, and nothing is returned.
  [[noreturn]] void stop_all() {
    for (Worker& w : pool_)
      if (w.open) kill_worker(w);
    throw Interrupted();
  }

  // A worker silent past its budget: its job is timed out, and a fresh worker takes the jobs after it.
  void time_out(Worker& w) {
    kill_worker(w);
    if (w.next < count_ && !have_[w.next]) record(w.next, budget_.timed_out);
    restart_after(w);
  }

  // A fresh worker, in w's place, for the jobs after the one w was on (none past the last).
  void restart_after(Worker& w) {
    if (w.next + stride_ >= count_) return;
    release_call_note(w.note);
    w = start(w.next + stride_);
  }

  // A worker whose pipe closed: one that ended before its last job's result lost that job.
  void reap(Worker& w) {
    int status = 0;
    ::waitpid(w.pid, &status, 0);
    if (error_.kind != 0 || w.next >= count_ || have_[w.next]) return;
    lose_job(w, {describe_worker_end(status, w.note), killed_from_outside(status, w.note)});
  }

  // The job w was on ends as `lost` says: budget.lost's result, and a fresh worker for the jobs
  // after it; without budget.lost, the run is a NumericalFailure.
  void lose_job(Worker& w, const LostJob& lost) {
    if (!budget_.lost) {
      if (died_.empty()) died_ = "a worker process " + lost.how;
      return;
    }
    record(w.next, budget_.lost(lost));
    restart_after(w);
  }

  void record(std::size_t index, std::string payload) {
    results_[index] = std::move(payload);
    if (have_[index]) return;
    have_[index] = true;
    ++done_;
    if (progress_) progress_(done_, count_);
    report_progress(done_, count_);
  }

  // Takes every complete record off the front of `buffer`; `last` is the index of the last one taken.
  void take_records(std::string& buffer, std::size_t& last) {
    for (;;) {
      const std::size_t newline = buffer.find('\n');
      if (newline == std::string::npos) return;
      char kind = 0;
      std::size_t index = 0, size = 0;
      if (std::sscanf(buffer.c_str(), "%c %zu %zu", &kind, &index, &size) != 3 || index >= count_)
        throw NumericalFailure("a worker wrote a malformed record");
      if (buffer.size() < newline + 1 + size) return;
      std::string payload = buffer.substr(newline + 1, size);
      buffer.erase(0, newline + 1 + size);
      last = index;
      if (kind != 'R') {
        if (error_.kind == 0) error_ = {kind, std::move(payload)};
        continue;
      }
      record(index, std::move(payload));
    }
  }

  std::size_t count_;
  unsigned stride_;
  const std::function<std::string(std::size_t)>& job_;
  const ProgressCallback& progress_;
  const JobBudget& budget_;
  std::vector<std::string> results_;
  std::vector<bool> have_;
  Clock::duration limit_;
  std::vector<Worker> pool_;
  std::vector<pollfd> polled_;
  std::size_t done_ = 0;
  JobError error_;
  std::string died_;
};

}  // namespace

void set_fork_hooks(const ForkHooks& hooks) { fork_hooks() = hooks; }

std::vector<std::string> run_in_processes(std::size_t count, unsigned workers,
                                          const std::function<std::string(std::size_t)>& job,
                                          const ProgressCallback& progress, const JobBudget& budget) {
  if (!(budget.seconds >= 0.0) || !std::isfinite(budget.seconds))
    throw std::invalid_argument("job budget: " + std::to_string(budget.seconds) + " s must be finite and >= 0");
  const unsigned n = thread_count(workers, count);
  const bool own_process = budget.own_process || budget.seconds > 0.0 || this_process_call_note() != nullptr;
  if (n == 0 || (n == 1 && !own_process)) {  // in this process
    std::vector<std::string> results(count);
    for (std::size_t i = 0; i < count; ++i) {
      throw_if_interrupted();
      results[i] = job(i);
      if (progress) progress(i + 1, count);
      report_progress(i + 1, count);
    }
    return results;
  }
  std::cout.flush();  // a child must not inherit unwritten output
  std::fflush(nullptr);
  return ProcessPool(count, n, job, progress, budget).run();
}

}  // namespace mintime
