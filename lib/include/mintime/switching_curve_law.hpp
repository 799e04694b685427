#pragma once
// Law (22) as an object for a controller's hot path: the bounds' reciprocals computed once, the
// symmetric case (the paper's |v| ≤ 1) without the per-call choice of arc, and the result selected
// without branches on σ, whose sign a noisy or random state does not let a predictor guess.

#include <Eigen/Core>
#include <cmath>

#include "mintime/double_integrator.hpp"

namespace mintime {

/// v = law (22) at x for fixed bounds: the values of switching_curve_law(x, bounds) (tested over
/// random states and on the curve), at about half its cost (docs/benchmarks.md).
class SwitchingCurveLaw {
 public:
  /// Precomputes 1/(2d) and 1/(2a) for bounds [−d, a].
  explicit SwitchingCurveLaw(const ControlBounds& bounds)
      : lower_(bounds.lower),
        upper_(bounds.upper),
        inverse_2d_(1.0 / (-2.0 * bounds.lower)),
        inverse_2a_(1.0 / (2.0 * bounds.upper)),
        symmetric_(-bounds.lower == bounds.upper) {}

  /// The control at error state x = (e, ė).
  [[nodiscard]] double operator()(const Eigen::Vector2d& x) const {
    const double x2 = x(1);
    const double inverse = symmetric_ ? inverse_2d_ : (x2 >= 0.0 ? inverse_2d_ : inverse_2a_);
    const double sigma = x(0) + x2 * std::abs(x2) * inverse;
    // Off the curve the sign of σ decides; on it, the sign of x2 (the arc's own bound); 0 at 0.
    const double key = sigma != 0.0 ? sigma : x2;
    return key > 0.0 ? lower_ : (key < 0.0 ? upper_ : 0.0);
  }

 private:
  double lower_, upper_, inverse_2d_, inverse_2a_;
  bool symmetric_;
};

}  // namespace mintime
