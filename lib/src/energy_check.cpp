#include "mintime/energy_check.hpp"

#include <cmath>
#include <numbers>

#include "mintime/arm_dynamics.hpp"
#include "mintime/random.hpp"

namespace mintime {
namespace {

struct EnergyTerms {
  double coriolis_power;  // θ̇ᵀC
  double half_rate;       // ½ θ̇ᵀṀθ̇
};

EnergyTerms energy_terms(const ArmParameters& p, CoriolisModel model, const Eigen::Vector2d& q,
                         const Eigen::Vector2d& qd) {
  const Eigen::Vector2d c = coriolis_vector<double>(p, q, qd, model);
  const Eigen::Matrix2d m_dot = inertia_matrix_rate<double>(p, q, qd);
  return {qd.dot(c), 0.5 * qd.dot(m_dot * qd)};
}

}  // namespace

double energy_identity_residual(const ArmParameters& p, CoriolisModel model,
                                const Eigen::Vector2d& theta, const Eigen::Vector2d& theta_dot) {
  const EnergyTerms terms = energy_terms(p, model, theta, theta_dot);
  return terms.coriolis_power - terms.half_rate;
}

EnergyCheckResult check_energy_identity(const ArmParameters& p, CoriolisModel model, int samples,
                                        std::uint64_t seed, double tolerance) {
  RandomEngine engine(seed);
  EnergyCheckResult result{0.0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), samples, seed,
                           true};
  constexpr double pi = std::numbers::pi;
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector2d q{uniform(engine, -pi, pi), uniform(engine, -pi, pi)};
    const Eigen::Vector2d qd{uniform(engine, -5.0, 5.0), uniform(engine, -5.0, 5.0)};
    const EnergyTerms terms = energy_terms(p, model, q, qd);
    const double scale = std::abs(terms.coriolis_power) + std::abs(terms.half_rate) + 1e-300;
    const double relative = std::abs(terms.coriolis_power - terms.half_rate) / scale;
    if (relative > result.max_relative_residual) {
      result.max_relative_residual = relative;
      result.worst_theta = q;
      result.worst_theta_dot = qd;
    }
  }
  result.passed = result.max_relative_residual <= tolerance;
  return result;
}

}  // namespace mintime
