#pragma once
// A feedback law loaded from a shared library through the C ABI of law_abi.h, as a LawUnderTest.

#include <memory>
#include <string>

#include "mintime/control_law.hpp"

namespace mintime {

/// An open shared library that defines mintime_law (and optionally create/destroy and
/// mintime_time_to_go); closed when the last law made from it is gone.
class LawLibrary : public std::enable_shared_from_this<LawLibrary> {
 public:
  /// Loads `path`; InvalidInput naming `field` (the command line's option) when the file cannot
  /// be loaded, lacks mintime_law, or defines only one of mintime_law_create and
  /// mintime_law_destroy.
  static std::shared_ptr<LawLibrary> open(const std::string& path, const std::string& field);
  ~LawLibrary();
  LawLibrary(const LawLibrary&) = delete;
  LawLibrary& operator=(const LawLibrary&) = delete;

  /// The law for n states and m controls, named "library:PATH". Each instance creates its own
  /// state at reset() (InvalidInput naming mintime_law_create if it returns NULL); a non-zero
  /// return of mintime_law is a LawFailure naming the symbol, the status and t.
  [[nodiscard]] LawUnderTest law(int n, int m);
  /// Whether the library defines mintime_time_to_go (then law() carries it as the claimed V,
  /// undefined where it returns non-zero).
  [[nodiscard]] bool has_time_to_go() const { return time_to_go_ != nullptr; }

  using Create = void* (*)(int, int);
  using Evaluate = int (*)(void*, double, const double*, int, double*, int);
  using Destroy = void (*)(void*);
  using TimeToGo = int (*)(const double*, int, double*, double*);

 private:
  LawLibrary(std::string path, std::string field, void* handle);
  friend class LoadedLaw;
  std::string path_, field_;
  void* handle_;
  Create create_ = nullptr;
  Evaluate evaluate_ = nullptr;
  Destroy destroy_ = nullptr;
  TimeToGo time_to_go_ = nullptr;
};

}  // namespace mintime
