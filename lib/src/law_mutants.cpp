#include "mintime/law_mutants.hpp"

#include <memory>
#include <utility>

namespace mintime {
namespace {

// An instance of the inner law whose control is `change`d at the states where it applies.
class MutatedLaw : public ControlLaw {
 public:
  using Change = std::function<void(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> u)>;
  MutatedLaw(std::unique_ptr<ControlLaw> inner, Change change) : inner_(std::move(inner)), change_(std::move(change)) {}
  [[nodiscard]] int state_count() const override { return inner_->state_count(); }
  [[nodiscard]] int control_count() const override { return inner_->control_count(); }
  void reset() override { inner_->reset(); }
  void evaluate(double t, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
    inner_->evaluate(t, x, u);
    change_(x, u);
  }

 private:
  std::unique_ptr<ControlLaw> inner_;
  Change change_;
};

LawUnderTest mutated(const LawUnderTest& law, std::string name, MutatedLaw::Change change) {
  ControlLawFactory make = law.make;
  return {std::move(name),
          [make, change = std::move(change)] {
            std::unique_ptr<ControlLaw> inner = make();
            if (!inner) throw LawFailure("the law's factory made no instance");
            return std::make_unique<MutatedLaw>(std::move(inner), change);
          },
          {}};
}

}  // namespace

LawUnderTest flipped_where(const LawUnderTest& law, std::string name, StateRegion region, const Eigen::VectorXd& lower,
                           const Eigen::VectorXd& upper) {
  const Eigen::VectorXd sum = lower + upper;
  return mutated(law, std::move(name),
                 [region = std::move(region), sum](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> u) {
                   if (region(x)) u = sum - u;
                 });
}

LawUnderTest slowed_near(const LawUnderTest& law, std::string name, const Eigen::VectorXd& target, double radius,
                         double factor) {
  return mutated(law, std::move(name), [target, radius, factor](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> u) {
    if ((x - target).lpNorm<Eigen::Infinity>() < radius) u *= factor;
  });
}

bool moving_away(const Eigen::VectorXd& x, const Eigen::VectorXd& target) {
  if (x.size() % 2 != 0) return false;
  const Eigen::Index k = x.size() / 2;
  return (x.head(k) - target.head(k)).dot(x.tail(k)) > 0.05;
}

LawUnderTest law_mutant(MutantKind kind, const LawForBounds& law_for_bounds, const Eigen::VectorXd& target,
                        const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  if (kind == MutantKind::BoundHigh || kind == MutantKind::BoundLow) {
    LawUnderTest law = law_for_bounds(kind == MutantKind::BoundHigh ? 1.05 : 0.95);
    law.name += ", " + std::string(enum_name(kind));
    return law;
  }
  const LawUnderTest law = law_for_bounds(1.0);
  const std::string name = law.name + ", " + std::string(enum_name(kind));
  switch (kind) {
    case MutantKind::FlippedMovingAway:
      return flipped_where(law, name, [target](const Eigen::VectorXd& x) { return moving_away(x, target); }, lower,
                           upper);
    case MutantKind::SlowNearTarget: return slowed_near(law, name, target, 0.2, 0.5);
    case MutantKind::SignError: return flipped_where(law, name, [](const Eigen::VectorXd&) { return true; }, lower, upper);
    default: return law;
  }
}

}  // namespace mintime
