#include "mintime/feedback_linearized_law.hpp"

#include <algorithm>
#include <array>

#include "mintime/error.hpp"
#include "mintime/feedback_linearization.hpp"

namespace mintime {
namespace {

class FeedbackLinearizedControlLaw final : public ControlLaw {
 public:
  FeedbackLinearizedControlLaw(const LawUnderTest& joint, const FeedbackLinearizedLawOptions& o)
      : options_(o), joints_{instantiate(joint, 2, 1), instantiate(joint, 2, 1)} {}
  [[nodiscard]] int state_count() const override { return 4; }
  [[nodiscard]] int control_count() const override { return 2; }
  void reset() override {
    for (auto& j : joints_) j->reset();
  }
  void evaluate(double t, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
    const Eigen::Vector2d theta = x.head<2>(), theta_dot = x.tail<2>();
    Eigen::Vector2d v;
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d e(theta(i) - options_.target(i), theta_dot(i));
      v(i) = std::clamp(evaluate_scalar(*joints_[static_cast<std::size_t>(i)], t, e), options_.bounds.lower,
                        options_.bounds.upper);
    }
    u = feedback_linearization_torque<double>(options_.model, theta, theta_dot, v, options_.coriolis);
  }

 private:
  FeedbackLinearizedLawOptions options_;
  std::array<std::unique_ptr<ControlLaw>, 2> joints_;
};

}  // namespace

LawUnderTest feedback_linearized_law(std::string name, const LawUnderTest& joint,
                                     const FeedbackLinearizedLawOptions& o) {
  validate(o.model);
  validate(o.bounds, "bounds.");
  require_finite("target[0]", o.target(0));
  require_finite("target[1]", o.target(1));
  (void)instantiate(joint, 2, 1);
  return {std::move(name), [joint, o] { return std::make_unique<FeedbackLinearizedControlLaw>(joint, o); }, {}};
}

}  // namespace mintime
