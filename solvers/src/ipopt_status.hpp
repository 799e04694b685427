#pragma once
// Ipopt's return statuses by name (private to solvers/).

#include <IpReturnCodes.hpp>
#include <string>

#include "mintime/solve_result.hpp"

namespace mintime::detail {

/// Ipopt's own name of a return status, e.g. "Solve_Succeeded".
std::string ipopt_status_name(Ipopt::ApplicationReturnStatus status);

/// The status as SolveResult classifies it (only Solve_Succeeded is Converged).
SolveStatus classify(Ipopt::ApplicationReturnStatus status);

}  // namespace mintime::detail
