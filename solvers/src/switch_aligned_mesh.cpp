#include "mintime/switch_aligned_mesh.hpp"

#include <cmath>
#include <string>

#include "mintime/error.hpp"

namespace mintime {

std::vector<double> switch_aligned_fractions(double s, int intervals) {
  if (!(s > 0.0 && s < 1.0))
    throw InvalidInput("switch_fraction", format_value(s), "must be inside (0, 1)");
  if (intervals < 2)
    throw InvalidInput("intervals", std::to_string(intervals), "must be at least 2");
  const double h = 1.0 / intervals;
  // Nodes s + kh for integer k inside (0, 1), and the ends; slivers at the ends are merged.
  std::vector<double> nodes{0.0};
  const long below = static_cast<long>(std::floor(s / h + 1e-9));
  const long above = static_cast<long>(std::floor((1.0 - s) / h + 1e-9));
  for (long k = -below; k <= above; ++k) {
    const double t = s + static_cast<double>(k) * h;
    if (t > 0.0 && t < 1.0) nodes.push_back(t);
  }
  nodes.push_back(1.0);
  // Merge an end sliver into its neighbour (never the switch node itself).
  if (nodes.size() > 3 && nodes[1] < 0.25 * h && nodes[1] != s) nodes.erase(nodes.begin() + 1);
  if (nodes.size() > 3 && 1.0 - nodes[nodes.size() - 2] < 0.25 * h && nodes[nodes.size() - 2] != s)
    nodes.erase(nodes.end() - 2);
  std::vector<double> fractions;
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) fractions.push_back(nodes[k + 1] - nodes[k]);
  return fractions;
}

}  // namespace mintime
