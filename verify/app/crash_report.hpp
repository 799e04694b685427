#pragma once
// A crash of mintime itself (a bug: a fault, an abort) reported as the internal error it is: exit
// status 70, a line on stderr, and under --json the one JSON object stdout carries, instead of
// death by a signal with nothing said. A law's crash never gets here: it happens in a worker
// process, which resets these handlers (process_pool.cpp) so that its own signal names it.

namespace mintime::cli {

/// Installs the handlers of SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT (on a stack of their own,
/// for a stack overflow); with `json`, they also write the error object to stdout. Not under a
/// sanitizer, whose own report says more.
void install_crash_report(bool json);

}  // namespace mintime::cli
