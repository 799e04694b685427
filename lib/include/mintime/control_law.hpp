#pragma once
// The feedback law under test, u = law(t, x), as an object: n states, m controls, and memory
// that reset() clears at the start of every closed-loop run. A verifier takes a factory of
// them, so that each run (and each joint of the arm) has an instance of its own and no state
// crosses between runs.

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "mintime/error.hpp"
#include "mintime/joint_laws.hpp"

namespace mintime {

/// A law that could not give a control (its own error, or a non-finite value): a failed check
/// where it happens during a run, a NumericalFailure where it escapes one.
class LawFailure : public NumericalFailure {
 public:
  using NumericalFailure::NumericalFailure;
};

/// A law's call past a limit it is held to (its CPU time, its buffers): a LawFailure that is
/// never taken for a law refusing the problem's sizes.
class LawLimitExceeded : public LawFailure {
 public:
  using LawFailure::LawFailure;
};

/// u = law(t, x) for a problem with n states and m controls.
class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  /// n and m.
  [[nodiscard]] virtual int state_count() const = 0;
  [[nodiscard]] virtual int control_count() const = 0;
  /// Forgets everything: called before the first evaluation of every closed-loop run.
  virtual void reset() {}
  /// u (m) at time t since the run's start and state x (n); throws LawFailure. Eigen::Ref, so
  /// that fixed-size vectors pass without a copy or an allocation on the closed loop's hot path.
  virtual void evaluate(double t, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) = 0;
};

/// Fresh, independent instances of one law.
using ControlLawFactory = std::function<std::unique_ptr<ControlLaw>()>;

/// A time-to-go V(x) a law claims (its value function): V at x and ∇V into `gradient` (n, sized
/// by the caller); nullopt where V is not defined (on a switching surface, say).
using ClaimedTimeToGo = std::function<std::optional<double>(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)>;

/// The law under test: a name for reports, the factory of its instances and, optionally, the
/// time-to-go it claims, for the HJB checks.
struct LawUnderTest {
  std::string name;
  ControlLawFactory make;
  ClaimedTimeToGo time_to_go;  ///< empty: none claimed
};

/// A joint law v = law(e, ė) (stateless) as a ControlLaw with n = 2, m = 1.
std::unique_ptr<ControlLaw> make_joint_control_law(JointLaw law);

/// `name` and a factory of make_joint_control_law(law).
LawUnderTest joint_law_under_test(std::string name, JointLaw law);

/// A claimed time-to-go from a function templated on the scalar type, V<S>(x) with x an
/// Eigen::Matrix<S, n, 1> returning S itself (an AD expression would dangle: refused at compile
/// time), its gradient by forward-mode automatic differentiation.
template <int n, class F>
ClaimedTimeToGo claimed_time_to_go(F v) {
  return [v](const Eigen::VectorXd& x, Eigen::VectorXd& gradient) -> std::optional<double> {
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, n, 1>>;
    Eigen::Matrix<AD, n, 1> xa;
    for (int i = 0; i < n; ++i) xa(i) = AD(x(i), n, i);
    static_assert(std::is_same_v<decltype(v(xa)), AD>, "the time-to-go must return the scalar type, not an expression");
    const AD value = v(xa);
    for (int i = 0; i < n; ++i) gradient(i) = value.derivatives().size() == 0 ? 0.0 : value.derivatives()(i);
    return value.value();
  };
}

/// A fresh, reset instance from `law` checked to have n states and m controls; InvalidInput
/// naming "law" otherwise (a null factory, a null instance, other sizes).
std::unique_ptr<ControlLaw> instantiate(const LawUnderTest& law, int n, int m);

/// law.evaluate for one control, checked finite; throws LawFailure naming t otherwise.
double evaluate_scalar(ControlLaw& law, double t, const Eigen::Vector2d& x);

}  // namespace mintime
