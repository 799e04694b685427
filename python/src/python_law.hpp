#pragma once
// A Python callable as the law under test, and a Python function as its claimed time-to-go: the
// adapters the Python module hands to the verifier (and bench/ measures).

#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <memory>
#include <string>

#include "mintime/control_law.hpp"

namespace mintime::python {

/// u = law(t, x) called with the GIL held (the verifier runs with it released), x a NumPy array of
/// n values, u a sequence of m numbers (or a number when m = 1). Before every run, reset() of the
/// object when it has one. A Python exception, a result of the wrong size or a non-finite value is
/// a LawFailure carrying Python's message: a failed check, as for any law; but KeyboardInterrupt
/// and SystemExit propagate (as pybind11::error_already_set), so that Ctrl-C stops the command.
class PythonLaw final : public ControlLaw {
 public:
  /// `law` is called as is; it must outlive this object (the module's call holds it).
  PythonLaw(pybind11::handle law, int n, int m);
  ~PythonLaw() override;
  PythonLaw(const PythonLaw&) = delete;
  PythonLaw& operator=(const PythonLaw&) = delete;
  [[nodiscard]] int state_count() const override { return n_; }
  [[nodiscard]] int control_count() const override { return m_; }
  void reset() override;
  void evaluate(double t, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override;

 private:
  pybind11::object law_;  // the class's instance, or the callable: released with the GIL held
  pybind11::object reset_;
  int n_, m_;
};

/// A LawUnderTest named `name` whose instances call `law`. When `law` is a class, each instance
/// of the law under test is a fresh instance of it (a law with memory, one per run and joint);
/// otherwise every instance calls the same object. `time_to_go`, when not None, is the claimed
/// V: time_to_go(x) returns (V, ∇V) or None where V is undefined; an exception or a malformed
/// result is InvalidInput naming time_to_go. Both handles must outlive the LawUnderTest.
LawUnderTest python_law_under_test(const std::string& name, pybind11::handle law, int n, int m,
                                   pybind11::handle time_to_go);

}  // namespace mintime::python
