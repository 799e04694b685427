#include "python_law.hpp"

#include <pybind11/numpy.h>

#include <cmath>

#include "mintime/error.hpp"

namespace py = pybind11;

namespace mintime::python {
namespace {

// A NumPy copy of x (the law may keep it).
py::array_t<double> to_array(Eigen::Ref<const Eigen::VectorXd> x) {
  py::array_t<double> a(x.size());
  std::copy(x.data(), x.data() + x.size(), a.mutable_data());
  return a;
}

// The class's fresh instance, or the callable itself; with the GIL held.
py::object instance_of(py::handle law) {
  return PyType_Check(law.ptr()) ? law() : py::reinterpret_borrow<py::object>(law);
}

// KeyboardInterrupt and SystemExit stop the whole command, as in any Python code; every other
// exception of the law is the law's failure. With the GIL held.
bool stops_the_command(const py::error_already_set& e) {
  return e.matches(PyExc_KeyboardInterrupt) || e.matches(PyExc_SystemExit);
}

}  // namespace

PythonLaw::PythonLaw(py::handle law, int n, int m) : n_(n), m_(m) {
  py::gil_scoped_acquire gil;
  try {
    law_ = instance_of(law);
  } catch (py::error_already_set& e) {
    if (stops_the_command(e)) throw;
    throw LawFailure(std::string("the Python law class's constructor raised ") + e.what());
  }
  if (py::hasattr(law_, "reset")) reset_ = law_.attr("reset");
}

PythonLaw::~PythonLaw() {
  py::gil_scoped_acquire gil;  // the references are given back with it
  reset_ = py::object();
  law_ = py::object();
}

void PythonLaw::reset() {
  if (!reset_) return;
  py::gil_scoped_acquire gil;
  try {
    reset_();
  } catch (py::error_already_set& e) {
    if (stops_the_command(e)) throw;
    throw LawFailure(std::string("the Python law's reset() raised ") + e.what());
  }
}

void PythonLaw::evaluate(double t, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) {
  py::gil_scoped_acquire gil;
  try {
    const py::object result = law_(t, to_array(x));
    if (m_ == 1 && PyFloat_Check(result.ptr())) {
      u(0) = PyFloat_AS_DOUBLE(result.ptr());  // the common case, without the checks below
    } else {
      // Real numbers only: not text NumPy would read as one ('-1'), not a bool.
      const py::array raw = py::array::ensure(result);
      const char kind = raw ? raw.dtype().kind() : 'O';
      const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(raw);
      if ((kind != 'f' && kind != 'i' && kind != 'u') || !values || values.size() != m_)
        throw LawFailure("the Python law returned " + std::string(py::repr(result)) + " at t = " + format_value(t) +
                         ", not " + std::to_string(m_) + " real number" + (m_ == 1 ? "" : "s"));
      std::copy(values.data(), values.data() + m_, u.data());
    }
  } catch (py::error_already_set& e) {
    if (stops_the_command(e)) throw;
    throw LawFailure("the Python law raised at t = " + format_value(t) + ": " + e.what());
  }
  for (int j = 0; j < m_; ++j)
    if (!std::isfinite(u(j)))
      throw LawFailure("the Python law returned " + format_value(u(j)) + " at t = " + format_value(t));
}

LawUnderTest python_law_under_test(const std::string& name, py::handle law, int n, int m, py::handle time_to_go) {
  LawUnderTest result{name, [law, n, m] { return std::make_unique<PythonLaw>(law, n, m); }, {}};
  if (time_to_go.is_none()) return result;
  result.time_to_go = [time_to_go, n](const Eigen::VectorXd& x, Eigen::VectorXd& gradient) -> std::optional<double> {
    py::gil_scoped_acquire gil;
    try {
      const py::object value = time_to_go(to_array(x));
      if (value.is_none()) return std::nullopt;
      const py::tuple pair = value.cast<py::tuple>();
      if (pair.size() != 2) throw py::cast_error("not a pair");
      const auto g = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(pair[1]);
      if (!g || g.size() != n) throw py::cast_error("the gradient has not " + std::to_string(n) + " values");
      std::copy(g.data(), g.data() + n, gradient.data());
      return pair[0].cast<double>();
    } catch (py::error_already_set& e) {
      if (stops_the_command(e)) throw;
      throw InvalidInput("--time-to-go", "the Python function", std::string("raised ") + e.what());
    } catch (const py::cast_error& e) {
      throw InvalidInput(
          "--time-to-go", "the Python function",
          std::string("must return (V, gradient of ") + std::to_string(n) + " values) or None: " + e.what());
    }
  };
  return result;
}

}  // namespace mintime::python
