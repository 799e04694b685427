#pragma once
// Deliberately wrong versions of a law, for showing that a verification rejects them: the
// mutation testing of a verifier (docs/verification.md, "Soundness"). Each wraps a law under
// test and keeps its name apart; none claims a time-to-go.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>

#include "mintime/control_law.hpp"
#include "mintime/enum_names.hpp"

namespace mintime {

/// Which states a mutant acts on.
using StateRegion = std::function<bool(const Eigen::VectorXd& x)>;

/// `law` with its control reflected within the box [lower, upper], u ↦ lower + upper − u (the
/// opposite bound for a bang-bang control, −u for symmetric bounds), where `region` holds: a sign
/// error where it always holds, a fault off the nominal path where the region is one the optimum
/// from x0 never enters.
LawUnderTest flipped_where(const LawUnderTest& law, std::string name, StateRegion region, const Eigen::VectorXd& lower,
                           const Eigen::VectorXd& upper);

/// `law` with its control times `factor` (in (0, 1): slow) where ‖x − target‖∞ < radius.
LawUnderTest slowed_near(const LawUnderTest& law, std::string name, const Eigen::VectorXd& target, double radius,
                         double factor);

/// The five kinds of wrong law a verification must reject (docs/verification.md, "Soundness").
enum class MutantKind {
  None,               ///< the law itself
  BoundHigh,          ///< made for control bounds believed 5 % larger than they are
  BoundLow,           ///< made for bounds believed 5 % smaller
  FlippedMovingAway,  ///< flipped where the state moves away from the target (moving_away)
  SlowNearTarget,     ///< half the control within 0.2 of the target (‖x − x*‖∞)
  SignError,          ///< flipped everywhere
};

/// The names of MutantKind (enum_names.hpp), None first.
constexpr std::array<EnumName<MutantKind>, 6> enum_names(MutantKind) {
  return {{{MutantKind::None, "none"},
           {MutantKind::BoundHigh, "bound-high"},
           {MutantKind::BoundLow, "bound-low"},
           {MutantKind::FlippedMovingAway, "flipped-moving-away"},
           {MutantKind::SlowNearTarget, "slow-near-target"},
           {MutantKind::SignError, "sign-error"}}};
}

/// For a state x = (q, q̇) of n = 2k positions and their rates: d/dt ½‖q − q*‖² = (q − q*)·q̇ >
/// 0.05, which no rest-to-rest optimum of a double integrator does (it closes on the target all the
/// way; a coupled system's may); false for odd n.
bool moving_away(const Eigen::VectorXd& x, const Eigen::VectorXd& target);

/// A law made for control bounds believed `scale` times the true ones (1: the law itself).
using LawForBounds = std::function<LawUnderTest(double scale)>;

/// The mutant of `kind` of the law law_for_bounds(1), on a problem whose target is `target` and
/// whose control box is [lower, upper]; named "<law>, <kind>".
LawUnderTest law_mutant(MutantKind kind, const LawForBounds& law_for_bounds, const Eigen::VectorXd& target,
                        const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

}  // namespace mintime
