#pragma once
// Model consistency check: the energy identity θ̇ᵀC = ½ θ̇ᵀṀθ̇.
//
// For any Lagrangian model, d/dt(KE + V) = θ̇ᵀτ; with M θ̈ = τ − C − G this holds exactly when
// θ̇ᵀC(θ, θ̇) = ½ θ̇ᵀṀ(θ, θ̇)θ̇ at every state. A C that breaks it creates or destroys energy.

#include <cstdint>

#include <Eigen/Core>

#include "mintime/arm_parameters.hpp"
#include "mintime/coriolis_model.hpp"

namespace mintime {

/// Residual θ̇ᵀC − ½ θ̇ᵀṀθ̇ at one state, in watts (N·m·rad/s).
double energy_identity_residual(const ArmParameters& p, CoriolisModel model,
                                const Eigen::Vector2d& theta, const Eigen::Vector2d& theta_dot);

/// The result of the check over random states.
struct EnergyCheckResult {
  double max_relative_residual;  ///< max |residual| / (|θ̇ᵀC| + ½|θ̇ᵀṀθ̇| + tiny)
  Eigen::Vector2d worst_theta;   ///< the state where it is largest
  Eigen::Vector2d worst_theta_dot;
  int samples;
  std::uint64_t seed;
  bool passed;  ///< max_relative_residual ≤ tolerance
};

/// Checks the identity at `samples` states, θ uniform on [−π, π)², θ̇ on [−5, 5)² rad/s, drawn
/// from `seed`. The default tolerance, 1e-12, is a few hundred ulps of the terms' magnitude.
EnergyCheckResult check_energy_identity(const ArmParameters& p, CoriolisModel model,
                                        int samples = 1000, std::uint64_t seed = 1,
                                        double tolerance = 1e-12);

}  // namespace mintime
