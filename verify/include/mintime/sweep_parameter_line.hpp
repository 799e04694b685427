#pragma once
// The first line of a sweep CSV, "# mintime sweep: …", as a typed record: what write_sweep_csv
// (sweep_table.hpp) writes and parse_sweep_csv reads back, so that the text is written and parsed by
// one pair of functions whose round trip is tested (tests/verify/sweep_parameter_line_test.cpp).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "mintime/double_integrator.hpp"
#include "mintime/sweep.hpp"

namespace mintime {

/// How a sweep CSV's first line, and so the file, begins.
inline constexpr std::string_view sweep_parameter_line_prefix = "# mintime sweep: ";

/// The paper's sweep: the double integrator's bounds, the grid of (e, ė), what each state is checked with.
struct PaperSweepParameters {
  std::string law;
  ControlBounds bounds;
  SweepGrid grid;
  std::vector<int> trapezoidal_meshes;
  int hermite_simpson_intervals = 0;
  double closed_loop_step = 0.0;  ///< s
  std::string version;            ///< mintime's, of the writer
};

/// A --problem sweep: the box, a grid of it or a seeded sample, what each state is checked with.
struct ProblemSweepParameters {
  std::string problem, law;
  Eigen::VectorXd lower, upper;  ///< the box, one value per state component
  int samples = 0;               ///< > 0: a seeded sample of this many states; 0: a grid
  std::uint64_t seed = 0;        ///< of the sample (not written for a grid)
  int points = 0;                ///< per component, for a grid (not written for a sample)
  std::size_t states = 0;        ///< of the whole sweep, every shard
  int n = 0;                     ///< state dimension
  double sample_period = 0.0;    ///< s
  int substeps = 0;
  int hermite_simpson_intervals = 0;
  std::vector<int> trapezoidal_meshes;
  std::string version;
};

/// Either sweep's first line.
using SweepParameters = std::variant<PaperSweepParameters, ProblemSweepParameters>;

/// The line, without its newline: "# mintime sweep: law …; bounds […]; …" or "# mintime sweep: problem …; …".
std::string sweep_parameter_line(const SweepParameters& parameters);

/// Reads a line sweep_parameter_line wrote; throws InvalidInput (field `inputs`, value `where`)
/// naming the first item that is missing or malformed, or when the line is not exactly what its
/// parameters would write (so that two shards agree on the sweep exactly when their lines do).
SweepParameters parse_sweep_parameter_line(std::string_view line, const std::string& where);

/// The number of states of the whole sweep (for the paper's, the grid's points).
std::size_t sweep_state_count(const SweepParameters& parameters);

}  // namespace mintime
