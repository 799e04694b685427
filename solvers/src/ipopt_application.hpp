#pragma once
// A fresh Ipopt application for one solve (private to solvers/).

#include <IpIpoptApplication.hpp>

namespace mintime::detail {

/// A new IpoptApplication with its own options list and journalist, whose console journal writes
/// to stderr (a caller's stdout, e.g. `--json`, stays its own) at print_level, and which does
/// not rethrow non-Ipopt exceptions. Ipopt's registry of its options is built once per thread
/// and shared, since it does not change after registration and building it is a measurable part
/// of a small solve (docs/verification.md, "Sweep throughput").
Ipopt::SmartPtr<Ipopt::IpoptApplication> new_ipopt_application();

}  // namespace mintime::detail
