#pragma once
// Which Coriolis and centrifugal vector C(θ, θ̇) a model uses.

#include <array>
#include <string_view>

#include "mintime/enum_names.hpp"

namespace mintime {

/// EulerLagrange is derived from the Lagrangian (the default, docs/errata.md); PaperPrinted is
/// the vector printed in the paper's Section 2, kept for reproducing Fig. 6 and mismatch studies.
enum class CoriolisModel { EulerLagrange, PaperPrinted };

/// The names of CoriolisModel (enum_names.hpp), the default first.
constexpr std::array<EnumName<CoriolisModel>, 2> enum_names(CoriolisModel) {
  return {{{CoriolisModel::EulerLagrange, "euler-lagrange"}, {CoriolisModel::PaperPrinted, "paper"}}};
}

/// The command-line name: "euler-lagrange" or "paper".
inline std::string_view to_string(CoriolisModel model) { return enum_name(model); }

}  // namespace mintime
