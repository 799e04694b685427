#pragma once
// A law that is time-optimal open loop, for a problem whose optimal feedback nobody has written
// down (the torque-limited arm): at its first call it finds the optimum from the state it is
// given (optimum_search.hpp: Hermite–Simpson refined to its switching times) and then plays the
// refined bang-bang arcs back. Without noise the closed loop then follows the optimum up to its
// sampling: the reference that shows the general verifier passes an optimal law on such a problem
// (docs/verification.md, "Soundness").

#include <string>

#include "mintime/control_law.hpp"
#include "mintime/optimum_search.hpp"
#include "mintime/problem.hpp"

namespace mintime {

/// The law `name` on `problem` (n, m as the problem's): each run's first call solves from its
/// state (LawFailure when no refined optimum is found), and each sample period [t, t + Ts) holds
/// the mean of the arcs' control over it, so that a switch inside a period moves the state as the
/// continuous switch does to O(Ts²); past the optimum's tf it holds the last arc's control.
/// `sample_period` is the closed loop's Ts.
LawUnderTest optimal_replay_law(std::string name, const Problem& problem, double sample_period,
                                const OptimumSearchOptions& options = {});

}  // namespace mintime
