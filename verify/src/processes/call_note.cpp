#include "call_note.hpp"

#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <system_error>

#include "mintime/printf_string.hpp"

namespace mintime {
namespace {

CallNote*& process_note() {
  static CallNote* note = nullptr;
  return note;
}

// "SIGSEGV, Segmentation fault"; the number alone where the C library has no name for it.
std::string signal_name(int signal) {
  const char* abbreviation = sigabbrev_np(signal);
  const char* description = strsignal(signal);
  if (abbreviation == nullptr) return description ? description : "unnamed";
  return "SIG" + std::string(abbreviation) + (description ? ", " + std::string(description) : "");
}

}  // namespace

const char* entry_point_name(LawEntryPoint entry) {
  switch (entry) {
    case LawEntryPoint::Create: return "mintime_law_create";
    case LawEntryPoint::Law: return "mintime_law";
    case LawEntryPoint::Destroy: return "mintime_law_destroy";
    case LawEntryPoint::TimeToGo: return "mintime_time_to_go";
    case LawEntryPoint::None: break;
  }
  return "";
}

CallNote* this_process_call_note() { return process_note(); }

CallNote* map_call_note() {
  void* page = ::mmap(nullptr, sizeof(CallNote), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (page == MAP_FAILED) throw std::system_error(errno, std::generic_category(), "mmap");
  return new (page) CallNote;
}

void release_call_note(CallNote* note) {
  if (note == nullptr) return;
  note->~CallNote();
  ::munmap(note, sizeof(CallNote));
}

void adopt_call_note(CallNote* note) { process_note() = note; }

std::string call_in_progress(const CallNote& note) {
  if (note.begun.load() == note.ended.load()) return "";
  const auto entry = static_cast<LawEntryPoint>(note.entry_point.load());
  std::string where = std::string("in ") + entry_point_name(entry);
  if (entry == LawEntryPoint::Law) where += printf_string(" at t = %.9g s", note.t.load());
  return where;
}

std::string describe_worker_end(int wait_status, const CallNote* note) {
  std::string words, where;
  if (note != nullptr) {
    words.assign(note->last_words, strnlen(note->last_words, sizeof note->last_words));
    where = call_in_progress(*note);
  }
  std::string how;
  if (!words.empty()) {
    how = "was stopped: " + words;
  } else if (WIFSIGNALED(wait_status)) {
    how = "was killed by signal " + std::to_string(WTERMSIG(wait_status)) + " (" +
          signal_name(WTERMSIG(wait_status)) + ")";
  } else {
    how = "exited with status " + std::to_string(WEXITSTATUS(wait_status)) + " before returning its result";
  }
  return words.empty() && !where.empty() ? how + " " + where : how;
}

bool killed_from_outside(int wait_status, const CallNote* note) {
  const bool spoke = note != nullptr && note->last_words[0] != '\0';
  return WIFSIGNALED(wait_status) && WTERMSIG(wait_status) == SIGKILL && !spoke;
}

void end_worker_with(CallNote& note, const std::string& words) {
  const std::size_t size = std::min(words.size(), sizeof note.last_words - 1);
  std::memcpy(note.last_words, words.data(), size);
  note.last_words[size] = '\0';
  ::kill(::getpid(), SIGKILL);
  ::_exit(137);
}

}  // namespace mintime
