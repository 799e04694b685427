#include "mintime/control_law.hpp"

#include <cmath>

#include "mintime/error.hpp"

namespace mintime {
namespace {

class JointControlLaw final : public ControlLaw {
 public:
  explicit JointControlLaw(JointLaw law) : law_(std::move(law)) {}
  int state_count() const override { return 2; }
  int control_count() const override { return 1; }
  void evaluate(double, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
    u(0) = law_(Eigen::Vector2d(x(0), x(1)));
  }

 private:
  JointLaw law_;
};

}  // namespace

std::unique_ptr<ControlLaw> make_joint_control_law(JointLaw law) {
  return std::make_unique<JointControlLaw>(std::move(law));
}

LawUnderTest joint_law_under_test(std::string name, JointLaw law) {
  return {std::move(name), [law = std::move(law)] { return make_joint_control_law(law); }, {}};
}

std::unique_ptr<ControlLaw> instantiate(const LawUnderTest& law, int n, int m) {
  if (!law.make) throw InvalidInput("law", "'" + law.name + "'", "has no factory");
  std::unique_ptr<ControlLaw> instance = law.make();
  if (!instance) throw InvalidInput("law", "'" + law.name + "'", "made no instance");
  if (instance->state_count() != n || instance->control_count() != m)
    throw InvalidInput("law", "'" + law.name + "'",
                       "has " + std::to_string(instance->state_count()) + " states and " +
                           std::to_string(instance->control_count()) + " controls; the problem has " +
                           std::to_string(n) + " and " + std::to_string(m));
  instance->reset();
  return instance;
}

double evaluate_scalar(ControlLaw& law, double t, const Eigen::Vector2d& x) {
  Eigen::Matrix<double, 1, 1> u;
  law.evaluate(t, x, u);
  if (!std::isfinite(u(0)))
    throw LawFailure("the law returned " + format_value(u(0)) + " at t = " + format_value(t));
  return u(0);
}

}  // namespace mintime
