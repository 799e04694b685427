#pragma once
// The paper's Figs. 2–6 regenerated from one run: `mintime reproduce --plot DIR`.

#include <filesystem>
#include <string>
#include <vector>

#include "mintime/output_transaction.hpp"
#include "mintime/reproduction.hpp"

namespace mintime {

/// Stages into `directory` (created if missing) trajectory.csv, the data behind every figure, and
/// as PNG and SVG: fig2_end_effector (true and estimated path), fig3_joint1 and fig4_joint2
/// (measured, estimated, true and desired angle, angular velocity, v), fig5_angle_errors and
/// fig6_torques, in `outputs` (they appear when it commits). Returns the files staged; throws
/// OutputError when gnuplot fails.
std::vector<std::filesystem::path> write_paper_figures(const ReproductionReport& report,
                                                       const std::filesystem::path& directory,
                                                       OutputTransaction& outputs);

/// `mintime reproduce`'s files, all or none (a figure gnuplot cannot draw leaves every earlier
/// file as it was): the trajectory CSV at `csv` and the figures in `plot`, each where it is not
/// empty. Returns the figures' files.
std::vector<std::filesystem::path> write_reproduction_files(const ReproductionReport& report, const std::string& csv,
                                                            const std::string& plot);

}  // namespace mintime
