#include "mintime/coriolis_model.hpp"

namespace mintime {

std::string_view to_string(CoriolisModel model) {
  return model == CoriolisModel::EulerLagrange ? "euler-lagrange" : "paper";
}

std::optional<CoriolisModel> parse_coriolis_model(std::string_view name) {
  if (name == "euler-lagrange") return CoriolisModel::EulerLagrange;
  if (name == "paper") return CoriolisModel::PaperPrinted;
  return std::nullopt;
}

}  // namespace mintime
