#pragma once
// Ipopt's return statuses by name (private to solvers/).

#include <IpReturnCodes.hpp>
#include <string>

namespace mintime::detail {

/// Ipopt's own name of a return status, e.g. "Solve_Succeeded".
std::string ipopt_status_name(Ipopt::ApplicationReturnStatus status);

}  // namespace mintime::detail
