#include "mintime/process_pool.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace mintime {
namespace {

// Records on a worker's pipe: "R <index> <size>\n<payload>" or "E <index> <size>\n<message>".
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
    } catch (const std::exception& e) {
      kind = 'E';
      payload = e.what();
    } catch (...) {
      kind = 'E';
      payload = "unknown exception";
    }
    const std::string head = std::string(1, kind) + " " + std::to_string(i) + " " +
                             std::to_string(payload.size()) + "\n";
    if (!write_all(fd, head + payload)) ::_exit(3);
    if (kind == 'E') ::_exit(2);
  }
  ::_exit(0);
}

// Takes every complete record off the front of `buffer`.
void parse_records(std::string& buffer, std::vector<std::string>& results, std::vector<bool>& have,
                   std::string& error, std::size_t& done, std::size_t count,
                   const ProgressCallback& progress) {
  for (;;) {
    const std::size_t newline = buffer.find('\n');
    if (newline == std::string::npos) return;
    char kind = 0;
    std::size_t index = 0, size = 0;
    if (std::sscanf(buffer.c_str(), "%c %zu %zu", &kind, &index, &size) != 3 || index >= count)
      throw std::runtime_error("a worker wrote a malformed record");
    if (buffer.size() < newline + 1 + size) return;
    std::string payload = buffer.substr(newline + 1, size);
    buffer.erase(0, newline + 1 + size);
    if (kind == 'E') {
      if (error.empty()) error = payload;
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
                                          const ProgressCallback& progress) {
  std::vector<std::string> results(count);
  const unsigned n = thread_count(workers, count);
  if (n <= 1) {
    for (std::size_t i = 0; i < count; ++i) {
      results[i] = job(i);
      if (progress) progress(i + 1, count);
    }
    return results;
  }
  std::cout.flush();  // a child must not inherit unwritten output
  std::fflush(nullptr);
  struct Worker {
    pid_t pid;
    int fd;
    std::string buffer;
    bool open;
  };
  std::vector<Worker> pool;
  for (unsigned w = 0; w < n; ++w) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(fds[0]);
      for (const Worker& other : pool) ::close(other.fd);
      run_worker(fds[1], count, w, n, job);
    }
    ::close(fds[1]);
    pool.push_back({pid, fds[0], {}, true});
  }
  std::vector<bool> have(count, false);
  std::size_t done = 0;
  std::string error;
  std::vector<pollfd> polled;
  for (;;) {
    polled.clear();
    for (const Worker& w : pool)
      if (w.open) polled.push_back({w.fd, POLLIN, 0});
    if (polled.empty()) break;
    if (::poll(polled.data(), polled.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    }
    for (Worker& w : pool) {
      if (!w.open) continue;
      bool ready = false;
      for (const pollfd& p : polled) ready = ready || (p.fd == w.fd && p.revents != 0);
      if (!ready) continue;  // reading it now would block
      char chunk[65536];
      const ssize_t got = ::read(w.fd, chunk, sizeof chunk);
      if (got < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (got <= 0) {
        w.open = false;
        ::close(w.fd);
        continue;
      }
      w.buffer.append(chunk, static_cast<std::size_t>(got));
      parse_records(w.buffer, results, have, error, done, count, progress);
    }
  }
  std::string died;
  for (const Worker& w : pool) {
    int status = 0;
    ::waitpid(w.pid, &status, 0);
    if (!WIFEXITED(status) && died.empty())
      died = "a worker process was killed by signal " + std::to_string(WTERMSIG(status));
  }
  if (!error.empty()) throw std::runtime_error(error);
  if (!died.empty()) throw std::runtime_error(died);
  if (done != count)
    throw std::runtime_error("worker processes returned " + std::to_string(done) + " of " +
                             std::to_string(count) + " results");
  return results;
}

}  // namespace mintime
