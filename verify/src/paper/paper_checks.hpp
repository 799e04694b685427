#pragma once
// The paper-case verifier's checks (verification.hpp), one kind per file: the sampled double
// integrator and the coverage sample (paper_closed_loop.cpp), collocation with Pontryagin's
// conditions and the refinement (paper_collocation_checks.cpp), HJB (paper_hjb_checks.cpp).
// Private to verify/.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "mintime/check.hpp"
#include "mintime/control_law.hpp"
#include "mintime/problem.hpp"
#include "mintime/switching_time_solver.hpp"
#include "mintime/transcription.hpp"
#include "mintime/verification.hpp"

namespace mintime::paper_case {

// The double integrator under `law`, sampled every h and integrated exactly; arrival is the first
// entry into the band the sampling analysis gives (tests/lib/double_integrator_test.cpp).
struct SampledRun {
  std::optional<double> arrival;
  std::vector<double> switches;
  std::string failure;  ///< the law's LawFailure, when it ended the run
};

/// The double integrator from x0 under `law` (reset by the caller), sampled every h, for at most
/// `horizon` seconds.
SampledRun sampled_double_integrator(ControlLaw& law, const Eigen::Vector2d& x0, const ControlBounds& bounds,
                                     double h, double horizon);

/// The law's control at x as a run of its own (reset, t = 0), clamped into the bounds; nullopt,
/// and the first failure with its state kept in `failure`, where it fails.
std::optional<double> fresh_control(ControlLaw& law, const Eigen::Vector2d& x, const ControlBounds& bounds,
                                    std::string& failure);

/// The double integrator's minimum-time problem from x0 to the origin under the verified bounds.
Problem state_problem(const Eigen::Vector2d& x0, const VerificationOptions& options, double final_time_guess = 1.0);

/// N intervals of tf/N with a node at `switch_fraction` of tf (uniform without one).
MeshOptions aligned_mesh(CollocationMethod method, int n, std::optional<double> switch_fraction);

/// The independent method's one switch as a fraction of its tf; none without one inside (0, tf).
std::optional<double> mesh_switch_fraction(const SwitchingTimeResult& independent);

/// Trapezoidal (Richardson), Hermite–Simpson, the switch, Pontryagin's conditions on the
/// collocation costates, and the refinement's checks, on meshes with a node on `independent`'s switch.
void add_collocation_checks(const Eigen::Vector2d& x0, const VerificationOptions& options, double closed_time,
                            std::optional<double> closed_switch, const SwitchingTimeResult& independent,
                            std::vector<Check>& checks);

/// hjb.closed_form and hjb.law_attains_minimum over the HJB states.
void add_hjb_checks(const VerificationOptions& options, std::vector<Check>& checks);

/// The claimed time-to-go's checks (three of them the general verifier's), when the law claims one.
void add_claimed_value_checks(const VerificationOptions& options, std::vector<Check>& checks);

/// coverage.closed_loop_double_integrator over the seeded states of the HJB box, against the closed form.
void add_closed_form_coverage_check(const VerificationOptions& options, std::vector<Check>& checks);

}  // namespace mintime::paper_case
