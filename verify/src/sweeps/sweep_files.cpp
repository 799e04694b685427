// A sweep's files and its summary as JSON, the same for every front end.

#include <filesystem>

#include "mintime/output_transaction.hpp"
#include "mintime/sweep_table.hpp"

namespace mintime {

std::string write_sweep_files(const SweepTable& table, const std::string& directory, bool heat_maps) {
  const std::string path = (std::filesystem::path(directory) / "sweep.csv").string();
  OutputTransaction outputs;
  outputs.create_directories(directory);
  const std::filesystem::path staged = outputs.stage(path, write_sweep_csv(table));
  if (heat_maps) write_sweep_heat_maps(table, staged.string(), directory, outputs);
  outputs.commit();
  return path;
}

nlohmann::json to_json(const SweepSummary& s, const SweepParameters& parameters, const std::string& csv_path,
                       const std::string& command) {
  const std::string line = sweep_parameter_line(parameters);
  return nlohmann::json{{"command", command},
                        {"verdict", to_string(s.verdict)},
                        {"csv", csv_path},
                        {"states", s.states},
                        {"passed", s.passed},
                        {"failed", s.failed},
                        {"unverified", s.unverified},
                        {"skipped", s.skipped},
                        {"failed_checks", s.failed_checks},
                        {"without_result", s.without_result},
                        {"worst_collocation_relative_gap", s.worst_collocation_gap},
                        {"worst_closed_loop_relative_gap", s.worst_closed_loop_gap},
                        {"parameters", line.substr(2)}};
}

}  // namespace mintime
