#include "mintime/law_library.hpp"

#include <dlfcn.h>

#include <vector>

#include "mintime/error.hpp"

namespace mintime {

// One instance of a loaded law: its own state from mintime_law_create, renewed at every reset.
class LoadedLaw final : public ControlLaw {
 public:
  LoadedLaw(std::shared_ptr<LawLibrary> library, int n, int m) : library_(std::move(library)), n_(n), m_(m) {}
  ~LoadedLaw() override { release(); }
  LoadedLaw(const LoadedLaw&) = delete;
  LoadedLaw& operator=(const LoadedLaw&) = delete;

  int state_count() const override { return n_; }
  int control_count() const override { return m_; }

  void reset() override {
    release();
    if (library_->create_ == nullptr) return;
    state_ = library_->create_(n_, m_);
    if (state_ == nullptr)
      throw InvalidInput(library_->field_, library_->path_,
                         "mintime_law_create(" + std::to_string(n_) + ", " + std::to_string(m_) +
                             ") returned NULL: the law refuses the problem's sizes");
  }

  void evaluate(double t, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
    const int status = library_->evaluate_(state_, t, x.data(), n_, u.data(), m_);
    if (status != 0)
      throw LawFailure("mintime_law returned " + std::to_string(status) + " at t = " + format_value(t));
  }

 private:
  void release() {
    if (state_ != nullptr && library_->destroy_ != nullptr) library_->destroy_(state_);
    state_ = nullptr;
  }

  std::shared_ptr<LawLibrary> library_;
  int n_, m_;
  void* state_ = nullptr;
};

LawLibrary::LawLibrary(std::string path, std::string field, void* handle)
    : path_(std::move(path)), field_(std::move(field)), handle_(handle) {}

LawLibrary::~LawLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

std::shared_ptr<LawLibrary> LawLibrary::open(const std::string& path, const std::string& field) {
  // A bare file name would make dlopen search the library path; a law file is named as a path.
  const std::string name = path.find('/') == std::string::npos ? "./" + path : path;
  void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw InvalidInput(field, path, std::string("cannot be loaded: ") + (why ? why : "dlopen failed"));
  }
  std::shared_ptr<LawLibrary> library(new LawLibrary(path, field, handle));
  const auto symbol = [&](const char* s) { return dlsym(handle, s); };
  library->evaluate_ = reinterpret_cast<Evaluate>(symbol("mintime_law"));
  library->create_ = reinterpret_cast<Create>(symbol("mintime_law_create"));
  library->destroy_ = reinterpret_cast<Destroy>(symbol("mintime_law_destroy"));
  library->time_to_go_ = reinterpret_cast<TimeToGo>(symbol("mintime_time_to_go"));
  if (library->evaluate_ == nullptr) throw InvalidInput(field, path, "does not define mintime_law");
  if ((library->create_ == nullptr) != (library->destroy_ == nullptr))
    throw InvalidInput(field, path, library->create_ ? "defines mintime_law_create without mintime_law_destroy"
                                                     : "defines mintime_law_destroy without mintime_law_create");
  return library;
}

LawUnderTest LawLibrary::law(int n, int m) {
  std::shared_ptr<LawLibrary> self = shared_from_this();
  LawUnderTest law{"library:" + path_, [self, n, m]() -> std::unique_ptr<ControlLaw> { return std::make_unique<LoadedLaw>(self, n, m); }, {}};
  if (time_to_go_ != nullptr)
    law.time_to_go = [self, n](const Eigen::VectorXd& x, Eigen::VectorXd& gradient) -> std::optional<double> {
      double value = 0.0;
      if (x.size() != n || gradient.size() != n || self->time_to_go_(x.data(), n, &value, gradient.data()) != 0)
        return std::nullopt;
      return value;
    };
  return law;
}

}  // namespace mintime
