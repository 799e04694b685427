#include "mintime/optimal_replay_law.hpp"

#include <algorithm>
#include <memory>
#include <utility>

#include "mintime/problem_verification.hpp"

namespace mintime {
namespace {

class OptimalReplayLaw : public ControlLaw {
 public:
  OptimalReplayLaw(std::shared_ptr<const Problem> problem, double sample_period, OptimumSearchOptions options)
      : problem_(std::move(problem)), period_(sample_period), options_(std::move(options)) {}
  [[nodiscard]] int state_count() const override { return problem_->state_count(); }
  [[nodiscard]] int control_count() const override { return problem_->control_count(); }
  void reset() override { arcs_.arcs.clear(); }

  void evaluate(double t, Eigen::Ref<const Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> u) override {
    if (arcs_.arcs.empty()) solve_from(x);
    // The mean over [t, t + Ts) of the arcs' control, the last arc's continued past tf.
    u.setZero();
    for (std::size_t k = 0; k < arcs_.arcs.size(); ++k) {
      const double begin = arcs_.arc_start(k);
      const double end = k + 1 == arcs_.arcs.size() ? t + period_ : arcs_.arc_start(k + 1);
      const double overlap = std::min(end, t + period_) - std::max(begin, t);
      if (overlap > 0.0) u += (overlap / period_) * arcs_.arcs[k].control;
    }
  }

 private:
  void solve_from(const Eigen::VectorXd& x) {
    OptimumSearchOptions o = options_;
    o.trapezoidal_meshes.clear();  // the refinement is the optimum played back
    const OptimumSearch s = search_optimum(starting_at(*problem_, x), o);
    if (s.refined.status != RefinementStatus::Refined || s.refined.trajectory.arcs.empty())
      throw LawFailure("no refined optimum from the run's first state: " + s.refined.reason);
    arcs_ = s.refined.trajectory.without_empty_arcs();
  }

  std::shared_ptr<const Problem> problem_;
  double period_;
  OptimumSearchOptions options_;
  BangBangTrajectory arcs_;
};

}  // namespace

LawUnderTest optimal_replay_law(std::string name, const Problem& problem, double sample_period,
                                const OptimumSearchOptions& options) {
  auto shared = std::make_shared<const Problem>(problem);
  return {std::move(name),
          [shared, sample_period, options] { return std::make_unique<OptimalReplayLaw>(shared, sample_period, options); },
          {}};
}

}  // namespace mintime
