#pragma once
// Which Coriolis and centrifugal vector C(θ, θ̇) a model uses.

#include <optional>
#include <string_view>

namespace mintime {

/// EulerLagrange is derived from the Lagrangian (the default, see ERRATA.md); PaperPrinted is
/// the vector printed in the paper's Section 2, kept for reproducing Fig. 6 and mismatch studies.
enum class CoriolisModel { EulerLagrange, PaperPrinted };

/// The command-line name: "euler-lagrange" or "paper".
std::string_view to_string(CoriolisModel model);
/// Parses a command-line name; nullopt when it is neither.
std::optional<CoriolisModel> parse_coriolis_model(std::string_view name);

}  // namespace mintime
