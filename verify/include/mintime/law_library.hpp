#pragma once
// A feedback law loaded from a shared library through the C ABI of law_abi.h, as a LawUnderTest.
// The library is the user's code, which mintime does not trust: by default only a worker process
// (the law's host, process_pool.hpp) loads and calls it, so that a crash, an exit or a hang in it
// ends that process and becomes a failed check, never mintime itself (docs/verification.md, "A
// law of your own").

#include <memory>
#include <string>

#include "mintime/control_law.hpp"

namespace mintime {

/// Where a law library runs and how long one call of it may take.
struct LawLibraryOptions {
  /// Load and call it in this process too (a law you trust; a crash in it ends the process).
  /// Otherwise only in a worker process: elsewhere loading it is a std::logic_error.
  bool in_process = false;
  /// The CPU time one call (create, law, destroy, time-to-go) may take, s; past it the call is a
  /// LawFailure naming it. mintime_law is timed in CPU time on the first call of each run, by the
  /// wall clock on every 64th, and in CPU time on the call after one slow by the wall clock (a
  /// CPU clock read costs about a microsecond here); the others every call. 0: no limit.
  double call_seconds = 0.0;
  /// The wall time a call may stay in progress before the parent process counts it hung and
  /// kills its host (process_pool.hpp); 0: no watchdog. Not in process.
  double hang_seconds = 0.0;
};

/// A shared library that defines mintime_law (and optionally create/destroy and
/// mintime_time_to_go): its file checked when it is opened, the library loaded where it is first
/// called, closed when the last law made from it is gone.
class LawLibrary : public std::enable_shared_from_this<LawLibrary> {
 public:
  /// Checks `path` without loading it (law_file.hpp: an ELF shared library of this machine, whole,
  /// mintime_law a function, create and destroy both or neither); InvalidInput naming `field`
  /// (the command line's option) and the reason otherwise.
  static std::shared_ptr<LawLibrary> open(const std::string& path, const std::string& field,
                                          const LawLibraryOptions& options = {});
  ~LawLibrary();
  LawLibrary(const LawLibrary&) = delete;
  LawLibrary& operator=(const LawLibrary&) = delete;

  /// The law for n states and m controls, named "library:PATH". Each instance creates its own
  /// state at reset() (InvalidInput naming mintime_law_create if it returns NULL); a non-zero
  /// return of mintime_law, a write past u[m − 1] or past x[n − 1], or a call past its CPU limit
  /// is a LawFailure naming the symbol and t.
  [[nodiscard]] LawUnderTest law(int n, int m);
  /// Whether the library defines mintime_time_to_go (then law() carries it as the claimed V,
  /// undefined where it returns non-zero).
  [[nodiscard]] bool has_time_to_go() const { return symbols_time_to_go_; }

  using Create = void* (*)(int, int);
  using Evaluate = int (*)(void*, double, const double*, int, double*, int);
  using Destroy = void (*)(void*);
  using TimeToGo = int (*)(const double*, int, double*, double*);

 private:
  LawLibrary(std::string path, std::string field, const LawLibraryOptions& options);
  // Loads the library on first use (InvalidInput when dlopen refuses it), where that is allowed.
  void load();
  friend class LoadedLaw;
  friend class LawCall;
  std::string path_, field_;
  LawLibraryOptions options_;
  bool symbols_time_to_go_ = false;
  void* handle_ = nullptr;
  Create create_ = nullptr;
  Evaluate evaluate_ = nullptr;
  Destroy destroy_ = nullptr;
  TimeToGo time_to_go_ = nullptr;
};

}  // namespace mintime
