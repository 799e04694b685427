#pragma once
// The laws `verify` knows by name (its option `law`), and the check that a law handed over
// without declared sizes (the C ABI, a front end's callable) fits the problem it is to control.

#include <string>
#include <vector>

#include "mintime/control_law.hpp"
#include "mintime/double_integrator.hpp"

namespace mintime {

/// The names the option `law` accepts, the paper's law first.
std::vector<std::string> verification_law_names();

/// The built-in joint law of that name for these bounds (the wrong ones with fixed parameters:
/// scale 1.3, kp = 1, kd = 2); InvalidInput naming the option `law` for any other name, and for
/// "optimal-replay", which is made for its problem (optimal_replay_law.hpp).
LawUnderTest verification_law(const std::string& name, const ControlBounds& bounds);

/// A law that cannot declare its sizes (the C ABI, a Python callable) must be made, reset and give
/// a control at the first state it is given, x0: otherwise (a LawFailure on the way) it does not
/// fit the problem, which is bad input (InvalidInput naming `field` and `value`) rather than a
/// failed check.
void require_law_fits(const LawUnderTest& law, const Eigen::VectorXd& x0, int m, const std::string& field,
                      const std::string& value);

}  // namespace mintime
