#include "mintime/law_library.hpp"

#include <dlfcn.h>
#include <time.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "call_note.hpp"
#include "law_file.hpp"
#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"

namespace mintime {
namespace {

// Doubles past each buffer a law is handed, filled with a signalling NaN of a pattern no
// arithmetic produces: a law that writes past u[m − 1] or x[n − 1] changes one.
constexpr int guard = 8;
constexpr std::uint64_t canary_bits = 0x7ff4deadbeefcafeULL;

void fill_guard(double* first) { std::fill(first, first + guard, std::bit_cast<double>(canary_bits)); }

// The first guard double that was written, or -1.
int written_guard(const double* first) {
  for (int k = 0; k < guard; ++k)
    if (std::bit_cast<std::uint64_t>(first[k]) != canary_bits) return k;
  return -1;
}

// A buffer of `size` doubles and its guard.
std::vector<double> guarded(int size) {
  std::vector<double> v(static_cast<std::size_t>(size + guard), 0.0);
  fill_guard(v.data() + size);
  return v;
}

double thread_cpu_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

CallNote& note_of_this_process() {
  static CallNote local;  // in process: nobody reads it
  CallNote* note = this_process_call_note();
  return note != nullptr ? *note : local;
}

// " at t = 0.5 s" for a call that has one.
std::string at_time(LawEntryPoint entry, double t) {
  return entry == LawEntryPoint::Law ? printf_string(" at t = %.9g s", t) : std::string();
}

}  // namespace

// How a call is timed: not at all, by the wall clock (cheap: tens of nanoseconds, but a
// preempted call looks slow), or in this thread's CPU time (about a microsecond here, and blind
// to preemption), which alone can fail a call.
enum class CallTiming { None, Wall, Cpu };

double wall_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// One call of the library's code: marked in this process's note (where it is, at what t) while
// it runs, and timed as `timing` says.
class LawCall {
 public:
  LawCall(const LawLibrary& library, LawEntryPoint entry, double t, CallTiming timing)
      : library_(library), note_(note_of_this_process()), entry_(entry), t_(t), timing_(timing) {
    // Every call declares the hang limit: a worker forked after the library loaded has a note of its own.
    note_.hang_seconds.store(library.options_.hang_seconds, std::memory_order_relaxed);
    note_.entry_point.store(static_cast<int>(entry), std::memory_order_relaxed);
    note_.t.store(t, std::memory_order_relaxed);
    note_.begun.store(note_.begun.load(std::memory_order_relaxed) + 1, std::memory_order_release);
    start_ = now();
  }

  /// Marks the call returned and says whether it took longer than its limit by the wall clock;
  /// LawLimitExceeded when it did in CPU time.
  bool finish() {
    const double used = timing_ == CallTiming::None ? 0.0 : now() - start_;
    note_.ended.store(note_.begun.load(std::memory_order_relaxed), std::memory_order_release);
    const double limit = library_.options_.call_seconds;
    if (limit <= 0.0 || used <= limit) return false;
    if (timing_ == CallTiming::Wall) return true;
    throw LawLimitExceeded(printf_string("%s took %.3g s of CPU time", entry_point_name(entry_), used) +
                           at_time(entry_, t_) +
                           printf_string(", more than the %g s one call may take (--law-timeout)", limit));
  }

  /// LawLimitExceeded when the call wrote into the guard after `buffer` (named so, of `size` values).
  void require_guard(const double* buffer, int size, const char* name) const {
    const int k = written_guard(buffer + size);
    if (k >= 0)
      throw LawLimitExceeded(std::string(entry_point_name(entry_)) + " wrote " + name + "[" +
                             std::to_string(size + k) + "], past the " + std::to_string(size) +
                             " values it was given" + at_time(entry_, t_));
  }

 private:
  [[nodiscard]] double now() const {
    return timing_ == CallTiming::Cpu ? thread_cpu_seconds() : timing_ == CallTiming::Wall ? wall_seconds() : 0.0;
  }

  const LawLibrary& library_;
  CallNote& note_;
  LawEntryPoint entry_;
  double t_, start_ = 0.0;
  CallTiming timing_;
};

// One instance of a loaded law: its own state from mintime_law_create, renewed at every reset,
// and the guarded buffers its calls are handed.
class LoadedLaw final : public ControlLaw {
 public:
  LoadedLaw(std::shared_ptr<LawLibrary> library, int n, int m)
      : library_(std::move(library)), n_(n), m_(m), x_(guarded(n)), u_(guarded(m)) {}
  ~LoadedLaw() override { release(); }
  LoadedLaw(const LoadedLaw&) = delete;
  LoadedLaw& operator=(const LoadedLaw&) = delete;

  int state_count() const override { return n_; }
  int control_count() const override { return m_; }

  void reset() override {
    release();
    library_->load();
    calls_ = 0;
    suspect_ = false;
    if (library_->create_ == nullptr) return;
    LawCall call(*library_, LawEntryPoint::Create, 0.0, CallTiming::Cpu);
    state_ = library_->create_(n_, m_);
    call.finish();
    if (state_ == nullptr)
      throw InvalidInput(library_->field_, library_->path_,
                         "mintime_law_create(" + std::to_string(n_) + ", " + std::to_string(m_) +
                             ") returned NULL: the law refuses the problem's sizes");
  }

  // (reset, which every run begins with, has loaded the library.)
  void evaluate(double t, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
    if (library_->evaluate_ == nullptr) throw std::logic_error("a loaded law evaluated before its reset");
    std::copy(x.data(), x.data() + n_, x_.begin());
    std::fill(u_.begin(), u_.begin() + m_, std::numeric_limits<double>::quiet_NaN());  // unwritten: not finite
    LawCall call(*library_, LawEntryPoint::Law, t, next_timing());
    const int status = library_->evaluate_(state_, t, x_.data(), n_, u_.data(), m_);
    suspect_ = call.finish();
    call.require_guard(u_.data(), m_, "u");
    call.require_guard(x_.data(), n_, "x");
    if (status != 0)
      throw LawFailure("mintime_law returned " + std::to_string(status) + " at t = " + format_value(t));
    std::copy(u_.begin(), u_.begin() + m_, u.data());
  }

 private:
  // The first call of a run and the one after a call that was slow by the wall clock in CPU
  // time, every 64th by the wall clock: a law slow from some state on is caught within 65 calls.
  CallTiming next_timing() {
    const std::uint64_t k = calls_++;
    if (k == 0 || suspect_) return CallTiming::Cpu;
    return (k & 63) == 0 ? CallTiming::Wall : CallTiming::None;
  }

  void release() {
    if (state_ != nullptr && library_->destroy_ != nullptr) {
      LawCall call(*library_, LawEntryPoint::Destroy, 0.0, CallTiming::Cpu);
      library_->destroy_(state_);
      call.finish();
    }
    state_ = nullptr;
  }

  std::shared_ptr<LawLibrary> library_;
  int n_, m_;
  std::vector<double> x_, u_;
  void* state_ = nullptr;
  std::uint64_t calls_ = 0;
  bool suspect_ = false;
};

LawLibrary::LawLibrary(std::string path, std::string field, const LawLibraryOptions& options)
    : path_(std::move(path)), field_(std::move(field)), options_(options) {}

LawLibrary::~LawLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

std::shared_ptr<LawLibrary> LawLibrary::open(const std::string& path, const std::string& field,
                                             const LawLibraryOptions& options) {
  const LawFileSymbols symbols = check_law_file(path, field);
  std::shared_ptr<LawLibrary> library(new LawLibrary(path, field, options));
  library->symbols_time_to_go_ = symbols.time_to_go;
  return library;
}

void LawLibrary::load() {
  static std::mutex loading;
  const std::lock_guard<std::mutex> lock(loading);
  if (handle_ != nullptr) return;
  CallNote* const note = this_process_call_note();
  if (!options_.in_process && note == nullptr)
    throw std::logic_error("the law library " + path_ + " would be loaded into mintime's own process: only a worker "
                           "process loads it (LawLibraryOptions::in_process)");
  // A bare file name would make dlopen search the library path; a law file is named as a path.
  const std::string name = path_.find('/') == std::string::npos ? "./" + path_ : path_;
  void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw InvalidInput(field_, path_, std::string("cannot be loaded: ") + (why ? why : "dlopen failed"));
  }
  handle_ = handle;
  evaluate_ = reinterpret_cast<Evaluate>(dlsym(handle, "mintime_law"));
  create_ = reinterpret_cast<Create>(dlsym(handle, "mintime_law_create"));
  destroy_ = reinterpret_cast<Destroy>(dlsym(handle, "mintime_law_destroy"));
  time_to_go_ = reinterpret_cast<TimeToGo>(dlsym(handle, "mintime_time_to_go"));
  if (evaluate_ == nullptr) throw InvalidInput(field_, path_, "does not define mintime_law");
}

LawUnderTest LawLibrary::law(int n, int m) {
  std::shared_ptr<LawLibrary> self = shared_from_this();
  const auto make = [self, n, m]() -> std::unique_ptr<ControlLaw> { return std::make_unique<LoadedLaw>(self, n, m); };
  LawUnderTest law{"library:" + path_, make, {}};
  if (symbols_time_to_go_)
    law.time_to_go = [self, n](const Eigen::VectorXd& x, Eigen::VectorXd& gradient) -> std::optional<double> {
      if (x.size() != n || gradient.size() != n) return std::nullopt;
      self->load();
      if (self->time_to_go_ == nullptr) return std::nullopt;
      std::vector<double> xs = guarded(n), g = guarded(n);
      std::copy(x.data(), x.data() + n, xs.begin());
      double value = 0.0;
      LawCall call(*self, LawEntryPoint::TimeToGo, 0.0, CallTiming::Cpu);
      const int status = self->time_to_go_(xs.data(), n, &value, g.data());
      call.finish();
      call.require_guard(g.data(), n, "gradient");
      call.require_guard(xs.data(), n, "x");
      if (status != 0) return std::nullopt;
      std::copy(g.begin(), g.begin() + n, gradient.data());
      return value;
    };
  return law;
}

}  // namespace mintime
