#include "crash_report.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "commands.hpp"
#include "version.hpp"

namespace mintime::cli {
namespace {

constexpr int crash_signals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
constexpr int message_size = 320;

// What the handler writes, formatted before any crash (the JSON by error_json, as for any other
// failure): a handler may only write(2) and _exit.
char stderr_text[std::size(crash_signals)][message_size];
char stdout_text[std::size(crash_signals)][message_size];
bool with_json = false;
alignas(16) char handler_stack[1 << 16];

void write_text(int fd, const char* text) {
  std::size_t left = std::strlen(text);
  while (left > 0) {
    const ssize_t n = ::write(fd, text, left);
    if (n <= 0) return;
    text += n;
    left -= static_cast<std::size_t>(n);
  }
}

void on_crash(int signal) {
  for (std::size_t k = 0; k < std::size(crash_signals); ++k) {
    if (crash_signals[k] != signal) continue;
    write_text(STDERR_FILENO, stderr_text[k]);
    if (with_json) write_text(STDOUT_FILENO, stdout_text[k]);
  }
  ::_exit(exit_internal_error);
}

}  // namespace

void install_crash_report(bool json) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  (void)json;
#else
  with_json = json;
  stack_t stack{};
  stack.ss_sp = handler_stack;
  stack.ss_size = sizeof handler_stack;
  ::sigaltstack(&stack, nullptr);
  for (std::size_t k = 0; k < std::size(crash_signals); ++k) {
    const int s = crash_signals[k];
    const char* name = sigabbrev_np(s);
    std::snprintf(stderr_text[k], message_size,
                  "mintime: internal error: killed by signal %d (SIG%s) (a bug in mintime %s)\n", s, name ? name : "?",
                  mintime_version().c_str());
    const std::string json = error_json(nullptr, exit_internal_error,
                                        "killed by signal " + std::to_string(s) + " (SIG" + (name ? name : "?") + ")");
    std::snprintf(stdout_text[k], message_size, "%s\n", json.c_str());
    struct sigaction action {};
    action.sa_handler = on_crash;
    action.sa_flags = SA_ONSTACK | SA_RESETHAND;
    sigemptyset(&action.sa_mask);
    ::sigaction(s, &action, nullptr);
  }
#endif
}

}  // namespace mintime::cli
