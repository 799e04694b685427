#include "mintime/check_catalog.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mintime {
namespace {

using V = Verifier;
constexpr bool sweep = true, once = false;
// A tolerance the check derives per case (its rule says from what), not one number.
constexpr double derived = std::numeric_limits<double>::quiet_NaN();

// The checks of a claimed time-to-go that both verifiers make, with one implementation
// (claimed_value_checks.cpp) over each verifier's HJB states.
constexpr const char* claimed_at_target_rule = "1e-9: rounding";
constexpr const char* claimed_at_target_measures = "the claimed V at the target";
constexpr const char* claimed_value_rule = "1e-9 of 1 + |grad V| max|f|";
constexpr const char* claimed_value_measures = "max |1 + min_u grad V . f| over the HJB states where V is defined";
constexpr const char* claimed_minimum_rule = "1e-9, as hjb.claimed_value";
constexpr const char* claimed_minimum_measures = "max |1 + grad V . f(x, law(x))| over the same states";

// A law library's host process that ended before the verification did: the one check reported then.
constexpr const char* law_host_rule = "none: reported only when the host ends early";
constexpr const char* law_host_measures =
    "how the law library's host process ended (a signal, an exit, a hung call, the law failing outside a run) "
    "and where";

// Paper case: report order of verify(); the sweep's columns are the in_sweep ones in this order.
constexpr std::array catalog{
    CheckDefinition{V::PaperCase, "time.closed_loop_arm", "per joint", once, derived,
                    "velocity band / |u| + 5 Ts: the band is entered that early on the last arc",
                    "the closed-loop arm's arrival minus the closed form's T"},
    CheckDefinition{V::PaperCase, "switch.closed_loop_arm", "per joint", once, derived, "two sample periods",
                    "the closed-loop arm's one switch minus the closed form's"},
    CheckDefinition{V::PaperCase, "time.closed_loop_double_integrator", "per joint", sweep, derived,
                    "(2 + max/min) h: a switch up to h late, rest within (1 + max/min) h of the curve's end",
                    "the sampled double integrator's arrival minus T"},
    CheckDefinition{V::PaperCase, "switch.closed_loop_double_integrator", "per joint", sweep, derived,
                    "two sample steps",
                    "the sampled double integrator's one switch minus the closed form's"},
    CheckDefinition{V::PaperCase, "independent.nlopt_time", "per joint", sweep, 1e-8,
                    "1e-8: SLSQP to 1e-12 on exact quadratic arcs, room for the 1e-10 final-state tolerance",
                    "NLopt's switching-time optimum minus T"},
    CheckDefinition{V::PaperCase, "independent.nlopt_switch", "per joint", sweep, 1e-8,
                    "1e-8, as independent.nlopt_time",
                    "NLopt's switch minus the closed form's"},
    CheckDefinition{V::PaperCase, "time.collocation_trapezoidal", "per joint", sweep, derived,
                    "a tenth of the finest mesh's own error, floored at 1e-7",
                    "the trapezoidal sequence's Richardson tf minus T (meshes with a node on the switch)"},
    CheckDefinition{V::PaperCase, "time.collocation_hermite_simpson", "per joint", sweep, 1e-5,
                    "1e-5: exact up to NLP tolerances with a node on the switch", "Hermite-Simpson's tf minus T"},
    CheckDefinition{V::PaperCase, "switch.collocation", "per joint", sweep, derived, "one Hermite-Simpson interval",
                    "Hermite-Simpson's switch of u minus the closed form's"},
    CheckDefinition{V::PaperCase, "pontryagin.lambda1_constant", "per joint", sweep, 1e-6,
                    "1e-6 relative: exact arcs, four orders above the NLP tolerance", "the spread of lambda1"},
    CheckDefinition{V::PaperCase, "pontryagin.lambda2_affine", "per joint", sweep, 1e-6, "1e-6, as lambda1_constant",
                    "lambda2's residual from a straight line over max |lambda2|"},
    CheckDefinition{V::PaperCase, "switch.costate_root", "per joint", sweep, derived, "1e-6 tf",
                    "lambda2's root minus the closed form's switch"},
    CheckDefinition{V::PaperCase, "pontryagin.collocation_minimum_condition", "per joint", sweep, 1e-6,
                    "1e-6: Ipopt stays about 1e-8 inside an active bound",
                    "|u - (-sgn lambda2) bound| at nodes where lambda2 is clearly non-zero"},
    CheckDefinition{V::PaperCase, "pontryagin.collocation_hamiltonian_zero", "per joint", sweep, 1e-6,
                    "1e-6, as lambda1_constant",
                    "max |1 + lambda^T f| away from the switch (free tf: H = 0)"},
    CheckDefinition{V::PaperCase, "refined.time", "per joint", sweep, 1e-10,
                    "1e-10: the arc NLP's 1e-13 on x(tf) times |nu| up to 1000", "the refined tf minus T"},
    CheckDefinition{V::PaperCase, "refined.switch", "per joint", sweep, 1e-10, "1e-10, as refined.time",
                    "the refined switch minus the closed form's"},
    CheckDefinition{V::PaperCase, "refined.hamiltonian_zero", "per joint", sweep, derived,
                    "the certificate's (docs/solvers.md)",
                    "max |H| along the refined arcs, lambda integrated backward"},
    CheckDefinition{V::PaperCase, "refined.minimum_condition", "per joint", sweep, derived, "the certificate's",
                    "sigma against every control's bound along the refined arcs"},
    CheckDefinition{V::PaperCase, "refined.switch_zero", "per joint", sweep, derived, "the certificate's",
                    "|sigma| at the switches"},
    CheckDefinition{V::PaperCase, "refined.switch_regular", "per joint", sweep, derived, "the certificate's",
                    "the least |d sigma / dt| at a switch"},
    CheckDefinition{V::PaperCase, "arm.collocation", "per joint", once, 1e-5, "1e-5, as Hermite-Simpson",
                    "the full arm's Hermite-Simpson tf (this joint's problem) minus T"},
    CheckDefinition{V::PaperCase, "hjb.closed_form", "shared", once, 1e-9,
                    "1e-9: rounding of grad T, which grows like |sigma|^(-1/2)",
                    "max |1 + min_u grad T . f| and T(0) over the HJB states"},
    CheckDefinition{V::PaperCase, "hjb.law_attains_minimum", "shared", once, 1e-9, "1e-9, as hjb.closed_form",
                    "max |1 + grad T . f(x, law(x))| over the HJB states"},
    CheckDefinition{V::PaperCase, "hjb.claimed_value_at_target", "shared", once, 1e-9, claimed_at_target_rule,
                    claimed_at_target_measures},
    CheckDefinition{V::PaperCase, "hjb.claimed_value", "shared", once, 1e-9, claimed_value_rule, claimed_value_measures},
    CheckDefinition{V::PaperCase, "hjb.law_attains_claimed_minimum", "shared", once, 1e-9, claimed_minimum_rule,
                    claimed_minimum_measures},
    CheckDefinition{V::PaperCase, "hjb.claimed_value_is_closed_form", "shared", once, 1e-9, "1e-9 relative: rounding",
                    "max |V - T| / max(1, T) over the HJB states, against the closed form"},
    CheckDefinition{V::PaperCase, "coverage.closed_loop_double_integrator", "shared", once, derived,
                    "(2 + max/min) h, from each state",
                    "the worst |arrival - T| of the seeded states, sampled as time.closed_loop_double_integrator"},
    CheckDefinition{V::PaperCase, "torque_budget", "shared", once, 1.0 + 1e-3,
                    "1 + 1e-3: the trapezoidal overestimate at N = 200",
                    "the minimum time with the law's peak torques as bounds over the law's time"},
    CheckDefinition{V::PaperCase, "law.host", "shared", once, derived, law_host_rule, law_host_measures},
    // General: report order of verify_problem(); a problem sweep's columns are the in_sweep ones.
    CheckDefinition{V::General, "closed_loop.arrives", "from x0", sweep, derived, "the horizon, 3 T* + 1 s",
                    "the first sample in the arrival band (the law sampled every Ts, RK4 on f)"},
    CheckDefinition{V::General, "closed_loop.control_bounds", "from x0", sweep, derived,
                    "1e-12 of the largest bound: rounding",
                    "the law's largest distance outside the control box"},
    CheckDefinition{V::General, "optimum.refined", "from x0", sweep, derived,
                    "1e-10 plus the integrator's error as it moves tf; unverified unless refined and certified",
                    "the refined, certified tf (Hermite-Simpson's best start refined)"},
    CheckDefinition{V::General, "optimum.hermite_simpson", "from x0", once, derived, "unverified only",
                    "reported when no Hermite-Simpson start converged"},
    CheckDefinition{V::General, "optimum.hermite_simpson_agrees", "from x0", sweep, derived,
                    "(s + 1) T / N^2 + 1e-8: the overestimate of s switches inside intervals",
                    "Hermite-Simpson's tf minus the refined tf"},
    CheckDefinition{V::General, "optimum.trapezoidal_agrees", "from x0", sweep, derived,
                    "the sequence's last change |tf_N - tf_N/2| plus the reference's error",
                    "the finest trapezoidal tf minus the refined tf"},
    CheckDefinition{V::General, "gap.arrival", "from x0", sweep, derived,
                    "(s + 1 + rho) Ts: s late switches, the arrival's sample, rho Ts on the last surface (or as given)",
                    "the law's arrival minus the optimum's, through the same band"},
    CheckDefinition{V::General, "pontryagin.certificate", "from x0", once, derived, "unverified only",
                    "reported when there is no refined optimum to certify"},
    CheckDefinition{V::General, "pontryagin.hamiltonian_zero", "from x0", sweep, derived,
                    "the certificate's; pass or unverified (it judges the optimum)",
                    "max |H| along the refined optimum"},
    CheckDefinition{V::General, "pontryagin.minimum_condition", "from x0", sweep, derived, "the certificate's",
                    "sigma against every control's bound along the refined optimum"},
    CheckDefinition{V::General, "pontryagin.switch_zero", "from x0", sweep, derived, "the certificate's",
                    "|sigma| at the switches"},
    CheckDefinition{V::General, "pontryagin.switch_regular", "from x0", sweep, derived, "the certificate's",
                    "the least |d sigma / dt| at a switch"},
    CheckDefinition{V::General, "pontryagin.state_bounds", "from x0", sweep, 0.0,
                    "0: the refinement treats them as inactive",
                    "the largest violation of a state bound along the refined optimum"},
    CheckDefinition{V::General, "hjb.claimed_value_at_target", "from x0", once, 1e-9, claimed_at_target_rule,
                    claimed_at_target_measures},
    CheckDefinition{V::General, "hjb.claimed_value", "from x0", once, 1e-9, claimed_value_rule, claimed_value_measures},
    CheckDefinition{V::General, "hjb.law_attains_claimed_minimum", "from x0", once, 1e-9, claimed_minimum_rule,
                    claimed_minimum_measures},
    CheckDefinition{V::General, "hjb.claimed_value_is_time_to_go", "from x0", once, derived,
                    "the optimum's own error plus 1e-9",
                    "V(x0) minus T*"},
    CheckDefinition{V::General, "coverage.closed_loop", "from x0", once, derived, "as gap.arrival, per state",
                    "the worst gap over the seeded states of the box"},
    CheckDefinition{V::General, "law.host", "from x0", once, derived, law_host_rule, law_host_measures},
};

}  // namespace

std::span<const CheckDefinition> check_catalog() { return catalog; }

const CheckDefinition* find_check_definition(Verifier verifier, std::string_view name) {
  for (const CheckDefinition& d : catalog)
    if (d.verifier == verifier && d.name == name) return &d;
  return nullptr;
}

double catalog_tolerance(Verifier verifier, std::string_view name) {
  const CheckDefinition* d = find_check_definition(verifier, name);
  if (d == nullptr || std::isnan(d->tolerance_value))
    throw std::logic_error("check " + std::string(name) + " has no fixed tolerance in the " +
                           std::string(to_string(verifier)) + " catalog");
  return d->tolerance_value;
}

std::vector<std::string> sweep_check_names(Verifier verifier) {
  std::vector<std::string> names;
  for (const CheckDefinition& d : catalog)
    if (d.verifier == verifier && d.in_sweep) names.emplace_back(d.name);
  return names;
}

namespace {

// A table cell: '|' escaped.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string check_catalog_markdown() {
  std::string out = "| verifier | check | scope | in a sweep | tolerance | measures |\n|---|---|---|---|---|---|\n";
  for (const CheckDefinition& d : catalog) {
    out += "| ";
    out += to_string(d.verifier);
    out += " | `";
    out += d.name;
    out += "` | ";
    out += d.scope;
    out += d.in_sweep ? " | yes | " : " | no | ";
    out += cell(d.tolerance);
    out += " | ";
    out += cell(d.measures);
    out += " |\n";
  }
  return out;
}

}  // namespace mintime
