#pragma once
// What a worker process tells its parent about the user code it is running, through a page of
// memory the two share: which entry point of a law library it is in and at what t, the wall time
// one call may take before the parent counts it hung, and its last words when it ends itself (a
// budget overrun). The parent reads it when the worker dies, so that a crash is reported with
// where it happened; it survives whatever the worker's own memory suffers short of that page.

#include <sys/types.h>

#include <atomic>
#include <cstdint>
#include <string>

namespace mintime {

/// The entry points of law_abi.h, as CallNote::entry_point numbers them.
enum class LawEntryPoint : int { None = 0, Create, Law, Destroy, TimeToGo };

/// The C name of an entry point ("mintime_law", …; "" for None).
const char* entry_point_name(LawEntryPoint entry);

/// One worker's note, in a page shared with its parent.
struct CallNote {
  std::atomic<std::uint64_t> begun{0}, ended{0};  ///< calls of user code entered and returned
  std::atomic<int> entry_point{0};                ///< the LawEntryPoint of the call begun last
  std::atomic<double> t{0.0};                     ///< its t (s since the run's start), where it has one
  std::atomic<double> hang_seconds{0.0};          ///< a call in progress longer than this is hung; 0: none
  char last_words[448] = {};                      ///< NUL-terminated: why the worker ends itself
};

/// This process's note when it is a worker of run_in_processes (the page its parent watches), else null.
CallNote* this_process_call_note();

/// A fresh note in memory shared with the children forked after it; munmap'd by release_call_note.
CallNote* map_call_note();
void release_call_note(CallNote* note);

/// Makes `note` this process's (in a freshly forked worker).
void adopt_call_note(CallNote* note);

/// "in mintime_law at t = 0.5 s" while a call is in progress, else "" (the note as last written).
std::string call_in_progress(const CallNote& note);

/// How a worker process ended, from waitpid's status and its note: "was killed by signal 11
/// (SIGSEGV, Segmentation fault) in mintime_law at t = 0.5 s", "exited with status 0 …"; its last
/// words in place of the signal's name where it ended itself.
std::string describe_worker_end(int wait_status, const CallNote* note);

/// Whether a worker that ended so was stopped from outside (SIGKILL with no last words), which
/// says nothing about the code it ran.
bool killed_from_outside(int wait_status, const CallNote* note);

/// Writes `words` as the note's last words and ends this process by SIGKILL (a budget overrun
/// found inside the worker).
[[noreturn]] void end_worker_with(CallNote& note, const std::string& words);

}  // namespace mintime
