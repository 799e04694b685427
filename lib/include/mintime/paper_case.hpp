#pragma once
// The paper's simulation case (Section 5), the default of every mintime command.

#include <Eigen/Core>
#include <array>
#include <numbers>

#include "mintime/arm_parameters.hpp"

namespace mintime::paper {

/// M1 = M2 = 1 kg, L1 = L2 = 1 m; g = 9.81 m/s² (not given in the paper, docs/errata.md).
inline ArmParameters arm() { return ArmParameters{}; }
/// θ(0) = (−π/3, π/2), at rest.
inline Eigen::Vector2d start() { return {-std::numbers::pi / 3.0, std::numbers::pi / 2.0}; }
/// θd = (π/2, −π/2).
inline Eigen::Vector2d target() { return {std::numbers::pi / 2.0, -std::numbers::pi / 2.0}; }
/// Arrival times as printed in Section 5, to two decimals (so ±0.01 s at best).
inline constexpr std::array<double, 2> printed_arrival_times = {3.23, 3.55};
/// Resolution of the printed times: they are given to two decimals.
inline constexpr double printed_resolution = 0.01;

}  // namespace mintime::paper
