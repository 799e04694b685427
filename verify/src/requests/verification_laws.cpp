#include "mintime/verification_laws.hpp"

#include "mintime/error.hpp"
#include "mintime/joint_laws.hpp"

namespace mintime {

std::vector<std::string> verification_law_names() {
  return {"switching-curve", "scaled-curve", "sign-error", "saturated-pd", "optimal-replay"};
}

LawUnderTest verification_law(const std::string& name, const ControlBounds& bounds) {
  if (name == "switching-curve") return joint_law_under_test(name, make_switching_curve_law(bounds));
  if (name == "scaled-curve") return joint_law_under_test(name, make_scaled_curve_law(bounds, 1.3));
  if (name == "sign-error") return joint_law_under_test(name, make_sign_error_law(bounds));
  if (name == "saturated-pd") return joint_law_under_test(name, make_saturated_pd_law(bounds, 1.0, 2.0));
  if (name == "optimal-replay")
    throw InvalidInput("law", "'" + name + "'", "plays back a problem's optimum: it needs {problem} other than paper");
  throw InvalidInput("law", "'" + name + "'", "is not a known law");
}

void require_law_fits(const LawUnderTest& law, const Eigen::VectorXd& x0, int m, const std::string& field,
                      const std::string& value) {
  const int n = static_cast<int>(x0.size());
  const std::string sizes = " with n = " + std::to_string(n) + ", m = " + std::to_string(m);
  Eigen::VectorXd u(m);
  std::unique_ptr<ControlLaw> probe;
  // As a run starts it: a fresh instance, reset, then its first control.
  try {
    probe = instantiate(law, n, m);
    probe->reset();
  } catch (const LawFailure& e) {
    throw InvalidInput(field, value, "cannot be made and reset" + sizes + ": " + e.what());
  }
  try {
    probe->evaluate(0.0, x0, u);
  } catch (const LawLimitExceeded&) {
    throw;  // not a question of sizes
  } catch (const LawFailure& e) {
    throw InvalidInput(field, value, "fails at the initial state" + sizes + " (sizes that do not fit?): " + e.what());
  }
}

}  // namespace mintime
