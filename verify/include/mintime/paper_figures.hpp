#pragma once
// The paper's Figs. 2–6 regenerated from one run: `mintime reproduce --plot DIR`.

#include <filesystem>
#include <string>
#include <vector>

#include "mintime/reproduction.hpp"

namespace mintime {

/// Writes into `directory` (created if missing) trajectory.csv, the data behind every figure, and
/// as PNG and SVG: fig2_end_effector (true and estimated path), fig3_joint1 and fig4_joint2
/// (measured, estimated, true and desired angle, angular velocity, v), fig5_angle_errors and
/// fig6_torques. Returns the files written; throws std::runtime_error when gnuplot fails.
std::vector<std::filesystem::path> write_paper_figures(const ReproductionReport& report,
                                                       const std::filesystem::path& directory);

}  // namespace mintime
