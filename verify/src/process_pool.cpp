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

#include "mintime/error.hpp"

namespace mintime {
namespace {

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

// Takes every complete record off the front of `buffer`.
// `last` is set to the index of the last record taken.
void parse_records(std::string& buffer, std::vector<std::string>& results, std::vector<bool>& have,
                   JobError& error, std::size_t& done, std::size_t count,
                   const ProgressCallback& progress, std::size_t& last) {
  for (;;) {
    const std::size_t newline = buffer.find('\n');
    if (newline == std::string::npos) return;
    char kind = 0;
    std::size_t index = 0, size = 0;
    if (std::sscanf(buffer.c_str(), "%c %zu %zu", &kind, &index, &size) != 3 || index >= count)
      throw NumericalFailure("a worker wrote a malformed record");
    if (buffer.size() < newline + 1 + size) return;
    std::string payload = buffer.substr(newline + 1, size);
    buffer.erase(0, newline + 1 + size);
    last = index;
    if (kind != 'R') {
      if (error.kind == 0) error = {kind, std::move(payload)};
      continue;
    }
    results[index] = std::move(payload);
    if (!have[index]) {
      have[index] = true;
      ++done;
      if (progress) progress(done, count);
    }
  }
}

}  // namespace

std::vector<std::string> run_in_processes(std::size_t count, unsigned workers,
                                          const std::function<std::string(std::size_t)>& job,
                                          const ProgressCallback& progress, const JobBudget& budget) {
  if (!(budget.seconds >= 0.0) || !std::isfinite(budget.seconds))
    throw std::invalid_argument("job budget: " + std::to_string(budget.seconds) + " s must be finite and >= 0");
  std::vector<std::string> results(count);
  const unsigned n = thread_count(workers, count);
  const bool watched = budget.seconds > 0.0;
  if (n == 0 || (n == 1 && !watched)) {
    for (std::size_t i = 0; i < count; ++i) {
      results[i] = job(i);
      if (progress) progress(i + 1, count);
    }
    return results;
  }
  std::cout.flush();  // a child must not inherit unwritten output
  std::fflush(nullptr);
  using Clock = std::chrono::steady_clock;
  struct Worker {
    pid_t pid;
    int fd;
    std::string buffer;
    bool open;
    std::size_t next;  // the job it is on: the first of its jobs not reported yet
    Clock::time_point heard;  // when it started or last reported
  };
  std::vector<Worker> pool;
  // A worker doing jobs first, first + n, …
  auto start = [&](std::size_t first) -> Worker {
    int fds[2];
    if (::pipe(fds) != 0) throw std::system_error(errno, std::generic_category(), "pipe");
    const pid_t pid = ::fork();
    if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
    if (pid == 0) {
      ::close(fds[0]);
      for (const Worker& other : pool)
        if (other.open) ::close(other.fd);
      run_worker(fds[1], count, first, n, job);
    }
    ::close(fds[1]);
    return {pid, fds[0], {}, true, first, Clock::now()};
  };
  for (unsigned w = 0; w < n; ++w) pool.push_back(start(w));
  std::vector<bool> have(count, false);
  std::size_t done = 0;
  JobError error;
  std::string died;
  auto reap = [&](const Worker& w) {
    int status = 0;
    ::waitpid(w.pid, &status, 0);
    if (!WIFEXITED(status) && died.empty())
      died = "a worker process was killed by signal " + std::to_string(WTERMSIG(status));
  };
  const auto limit = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget.seconds));
  std::vector<pollfd> polled;
  for (;;) {
    polled.clear();
    Clock::time_point deadline = Clock::time_point::max();
    for (const Worker& w : pool) {
      if (!w.open) continue;
      polled.push_back({w.fd, POLLIN, 0});
      if (watched) deadline = std::min(deadline, w.heard + limit);
    }
    if (polled.empty()) break;
    int wait_ms = -1;
    if (watched) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      wait_ms = static_cast<int>(std::clamp<long long>(left + 1, 0, 60000));
    }
    if (::poll(polled.data(), polled.size(), wait_ms) < 0) {
      if (errno == EINTR) continue;
      throw std::system_error(errno, std::generic_category(), "poll");
    }
    for (Worker& w : pool) {
      if (!w.open) continue;
      bool ready = false;
      for (const pollfd& p : polled) ready = ready || (p.fd == w.fd && p.revents != 0);
      if (ready) {
        char chunk[65536];
        const ssize_t got = ::read(w.fd, chunk, sizeof chunk);
        if (got < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (got <= 0) {
          w.open = false;
          ::close(w.fd);
          reap(w);
          continue;
        }
        w.buffer.append(chunk, static_cast<std::size_t>(got));
        std::size_t last = w.next;
        const std::size_t before = done;
        parse_records(w.buffer, results, have, error, done, count, progress, last);
        if (done != before) {
          w.next = last + n;
          w.heard = Clock::now();
        }
        continue;
      }
      if (!watched || Clock::now() < w.heard + limit) continue;
      // Silent past its budget: its job is timed out, and a fresh worker takes the jobs after it.
      ::kill(w.pid, SIGKILL);
      ::waitpid(w.pid, nullptr, 0);
      ::close(w.fd);
      w.open = false;
      if (w.next < count && !have[w.next]) {
        results[w.next] = budget.timed_out;
        have[w.next] = true;
        ++done;
        if (progress) progress(done, count);
      }
      if (w.next + n < count) w = start(w.next + n);
    }
  }
  if (error.kind != 0) rethrow(error);
  if (!died.empty()) throw NumericalFailure(died);
  if (done != count)
    throw NumericalFailure("worker processes returned " + std::to_string(done) + " of " +
                             std::to_string(count) + " results");
  return results;
}

}  // namespace mintime
