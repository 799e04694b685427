#pragma once
// `mintime reproduce` as a typed request: the paper's case on the full nonlinear arm with every
// parameter an option, optionally with noisy measurements and observers, once or as a Monte Carlo
// study. The command line and Python are front ends over reproduce_options() and
// reproduction_request(); run_reproduction and run_monte_carlo do the work.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mintime/front_end_law.hpp"
#include "mintime/monte_carlo.hpp"
#include "mintime/reproduction.hpp"
#include "mintime/request_options.hpp"

namespace mintime {

/// Everything a reproduction is given; each field is the option of its name (reproduce_options).
struct ReproduceRequest {
  ArmSimulationOptions simulation;  ///< the plant, its start and target, bounds, sampling, bands, hold, noise
  double controller_m1 = 1.0, controller_m2 = 1.0, controller_l1 = 1.0, controller_l2 = 1.0;  ///< when given
  JointLawKind law = JointLawKind::SwitchingCurve;
  bool no_hold = false;
  PtosParameters ptos;
  bool noise = false;
  std::uint64_t seed = 1;
  long long runs = 0;     ///< > 0: a Monte Carlo study of this many seeds, for the law and for ptos
  unsigned threads = 0;   ///< for the runs; 0: every core
  /// Instead of `law`: a front end's law of (e, ė) (a Python callable), one run only; only a front
  /// end in the same process gives it.
  std::optional<FrontEndLaw> front_end_law;
  std::vector<std::string> given;  ///< the options a front end set, in order (set_reproduce_option)
};

/// The options of a reproduction, in --help order; those of group "Noisy measurements and
/// observers" need `noise`.
const std::vector<RequestOption<ReproduceRequest>>& reproduce_options();

/// Sets option `name` of `request` to `value` and records it as given; InvalidInput naming it.
void set_reproduce_option(ReproduceRequest& request, const std::string& name, const OptionValue& value);

/// Whether the request is a Monte Carlo study (runs given) rather than one run.
bool is_monte_carlo(const ReproduceRequest& request);

/// The validated run (InvalidInput naming the option): the controller's model the plant's unless
/// given, the arrival band widened under noise unless given, PTOS's tuning checked whatever the law.
ReproductionRequest reproduction_request(const ReproduceRequest& request);

/// The Monte Carlo study of request.runs seeds, the law asked for and PTOS beside it.
MonteCarloRequest monte_carlo_request(const ReproduceRequest& request);

}  // namespace mintime
