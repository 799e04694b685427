#pragma once
// Feedback laws for one joint, v = law(e, ė), each a named function, so that the law is a parameter.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string_view>

#include "mintime/double_integrator.hpp"
#include "mintime/enum_names.hpp"

namespace mintime {

/// A feedback law for one joint: error state (e, ė) = (θ − θd, θ̇) to synthetic control v.
using JointLaw = std::function<double(const Eigen::Vector2d& error_state)>;

/// The law (22) evaluated at each sample and held: the paper's law taken literally.
JointLaw make_sign_at_sample_law(const ControlBounds& bounds);
/// The sample mean of law (22)'s control (sampled_switching_curve_law.hpp): the default.
JointLaw make_sampled_switching_curve_law(const ControlBounds& bounds, double sample_period);

/// Tuning of the proximate time-optimal servomechanism below.
struct PtosParameters {
  double bandwidth = 10.0;             ///< √k1 of the linear zone, rad/s
  double acceleration_fraction = 0.95;  ///< α ∈ (0, 1]: the braking curve uses αU
};

/// Workman's proximate time-optimal servomechanism (PTOS; M. L. Workman, "Adaptive Proximate
/// Time-Optimal Servomechanisms", PhD thesis, Stanford, 1987): v = sat(k2(−f(e) − ė)) with
/// f(e) = (k1/k2)e for |e| ≤ U/k1 and sgn(e)(√(2αU|e|) − U/k2) beyond, k2 = √(2k1/α), U the
/// braking side's bound. Near the switching curve and the target the law is linear, so estimate
/// noise perturbs v instead of flipping it; the price is the slower braking, T·√((1+α)/(2α)).
JointLaw make_ptos_law(const ControlBounds& bounds, const PtosParameters& parameters);

/// Law (22) as pure state feedback, lower/upper by the sign of σ: the law a verifier tests.
JointLaw make_switching_curve_law(const ControlBounds& bounds);

/// The time-optimal feedback of the harmonic oscillator ẍ = −x + u, |u| ≤ bound, to the origin
/// (Pontryagin et al. 1962, §I.6): arcs of u = ±bound are circles about (±bound, 0), and the
/// switching curve is the semicircles of radius bound about ±bound, ±3·bound, …, below the x1
/// axis for x1 > 0 and above it for x1 < 0; u = −bound above the curve, +bound below, and on it
/// the arc it rides (+bound on the lower semicircles, −bound on the upper).
JointLaw make_semicircle_law(double bound);

/// Deliberately wrong laws, which a verifier must reject.
/// The switching curve scaled: −sgn(x1 + scale·x2|x2|/(2U)), switching early (scale > 1) or late.
JointLaw make_scaled_curve_law(const ControlBounds& bounds, double scale);
/// A sign error: +sgn σ, which drives the state away.
JointLaw make_sign_error_law(const ControlBounds& bounds);
/// A linear PD law saturated at the bounds, v = sat(−kp x1 − kd x2): stable, but not time-optimal.
JointLaw make_saturated_pd_law(const ControlBounds& bounds, double kp, double kd);

/// The laws a simulation of the arm can run on its joints, each one of the functions above.
enum class JointLawKind { SwitchingCurve, SignAtSample, Ptos };

/// The names of JointLawKind (enum_names.hpp), the default first.
constexpr std::array<EnumName<JointLawKind>, 3> enum_names(JointLawKind) {
  return {{{JointLawKind::SwitchingCurve, "switching-curve"},
           {JointLawKind::SignAtSample, "sign-at-sample"},
           {JointLawKind::Ptos, "ptos"}}};
}

/// "switching-curve", "sign-at-sample" or "ptos".
inline std::string_view to_string(JointLawKind kind) { return enum_name(kind); }

/// The law of that kind for these bounds and sample period (the sampled switching curve, law
/// (22) at each sample, or PTOS with `ptos`).
JointLaw make_law(JointLawKind kind, const ControlBounds& bounds, double sample_period,
                  const PtosParameters& ptos = {});

/// Throws InvalidInput naming the PTOS field that is out of range.
void validate(const PtosParameters& parameters, std::string_view prefix = "");

}  // namespace mintime
