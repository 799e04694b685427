#pragma once
// A mesh with a node on a bang-bang switch. A control jump inside an interval degrades the local
// error of trapezoidal and Hermite–Simpson collocation to O(h) (Betts, "Practical Methods for
// Optimal Control Using Nonlinear Programming", 2nd ed., 2010, §4.7); with a node on it, and equal
// intervals on both sides, the error keeps its form c·h² under refinement, so Richardson
// extrapolation and the observed order mean what they say.

#include <vector>

namespace mintime {

/// Mesh fractions τ_k (MeshOptions::fractions) of width 1/N on a grid shifted so that a node lies
/// at `switch_fraction` ∈ (0, 1); the two end intervals take what is left, and an end piece
/// narrower than a quarter interval is merged into its neighbour. Throws InvalidInput for
/// switch_fraction outside (0, 1) or intervals < 2.
std::vector<double> switch_aligned_fractions(double switch_fraction, int intervals);

}  // namespace mintime
