#include "mintime/sweep.hpp"

#include <charconv>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "check_text.hpp"
#include "mintime/check_catalog.hpp"
#include "mintime/error.hpp"
#include "mintime/joint_laws.hpp"
#include "mintime/sweep_table.hpp"
#include "process_pool.hpp"
#include "sweep_budget.hpp"
#include "sweep_state_result.hpp"

namespace mintime {

using detail::state_budget;
using detail::validate_state_seconds;

namespace {

// A whole number from the Slurm variable `name`, or InvalidInput naming `field` and it.
long slurm_number(const std::function<const char*(const char*)>& variable, const char* name,
                  const std::string& field) {
  const char* text = variable(name);
  if (text == nullptr)
    throw InvalidInput(field, "'slurm'", std::string("needs ") + name +
                                             ", which sbatch --array sets in an array task: it is not set here");
  long v = 0;
  const std::string_view s(text);
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (error != std::errc() || end != s.data() + s.size() || v < 0)
    throw InvalidInput(field, "'slurm'", std::string(name) + " = " + detail::quoted_bytes(s) + " is not a whole number");
  return v;
}

}  // namespace

Shard slurm_array_shard(const std::function<const char*(const char*)>& variable, const std::string& field) {
  const long id = slurm_number(variable, "SLURM_ARRAY_TASK_ID", field);
  const long min = slurm_number(variable, "SLURM_ARRAY_TASK_MIN", field);
  const long max = slurm_number(variable, "SLURM_ARRAY_TASK_MAX", field);
  const long count = slurm_number(variable, "SLURM_ARRAY_TASK_COUNT", field);
  const long step = variable("SLURM_ARRAY_TASK_STEP") ? slurm_number(variable, "SLURM_ARRAY_TASK_STEP", field) : 1;
  const bool range = step >= 1 && min <= max && (max - min) % step == 0 && (max - min) / step + 1 == count;
  if (!range || id < min || id > max || (id - min) % step != 0 || count > 1000000)
    throw InvalidInput(field, "'slurm'",
                       "needs an array of the form --array=MIN-MAX[:STEP] (this task: ID " + std::to_string(id) +
                           ", MIN " + std::to_string(min) + ", MAX " + std::to_string(max) + ", STEP " +
                           std::to_string(step) + ", COUNT " + std::to_string(count) + ")");
  return {static_cast<int>((id - min) / step + 1), static_cast<int>(count)};
}

Shard parse_shard(std::string_view text, const std::string& field) {
  if (text == "slurm") return slurm_array_shard([](const char* name) { return std::getenv(name); }, field);
  const std::string value(text);
  const std::size_t slash = value.find('/');
  int k = 0, n = 0;
  bool ok = slash != std::string::npos;
  if (ok) {
    const auto a = std::from_chars(value.data(), value.data() + slash, k);
    const auto b = std::from_chars(value.data() + slash + 1, value.data() + value.size(), n);
    ok = a.ec == std::errc() && a.ptr == value.data() + slash && b.ec == std::errc() &&
         b.ptr == value.data() + value.size() && n >= 1 && k >= 1 && k <= n;
  }
  if (!ok) throw InvalidInput(field, "'" + value + "'", "must be K/N with 1 <= K <= N");
  return {k, n};
}

void validate(const SweepOptions& o) {
  validate(o.verification.bounds, "bounds.");
  const SweepGrid& g = o.grid;
  // Within ±1e6 the grid's coordinates (x_min + span · i / (points − 1)) stay finite.
  require_between("x1_min", g.x1_min, -1e6, 1e6, "rad");
  require_between("x1_max", g.x1_max, -1e6, 1e6, "rad");
  require_between("x2_min", g.x2_min, -1e6, 1e6, "rad/s");
  require_between("x2_max", g.x2_max, -1e6, 1e6, "rad/s");
  if (!(g.x1_min < g.x1_max)) throw InvalidInput("x1_min", format_value(g.x1_min), "must be below x1_max");
  if (!(g.x2_min < g.x2_max)) throw InvalidInput("x2_min", format_value(g.x2_min), "must be below x2_max");
  if (g.x1_points < 2 || g.x1_points > 1001)
    throw InvalidInput("x1_points", std::to_string(g.x1_points), "must be between 2 and 1001");
  if (g.x2_points < 2 || g.x2_points > 1001)
    throw InvalidInput("x2_points", std::to_string(g.x2_points), "must be between 2 and 1001");
  if (o.shard.count < 1 || o.shard.index < 1 || o.shard.index > o.shard.count)
    throw InvalidInput("shard", std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count),
                       "must be K/N with 1 <= K <= N");
  validate_state_seconds(o.state_seconds);
  validate(o.verification);  // the arm's fields too: they are defaults, and valid
}

std::vector<Eigen::Vector2d> sweep_states(const SweepGrid& g) {
  std::vector<Eigen::Vector2d> states;
  for (int j = 0; j < g.x2_points; ++j)
    for (int i = 0; i < g.x1_points; ++i)
      states.emplace_back(g.x1_min + (g.x1_max - g.x1_min) * i / (g.x1_points - 1),
                          g.x2_min + (g.x2_max - g.x2_min) * j / (g.x2_points - 1));
  return states;
}

const std::vector<std::string>& sweep_check_names() {
  static const std::vector<std::string> names = sweep_check_names(Verifier::PaperCase);
  return names;
}

SweepReport run_sweep(const SweepOptions& o, const ProgressCallback& progress) {
  validate(o);
  const std::vector<Eigen::Vector2d> states = sweep_states(o.grid);
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < states.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(o.shard.count)) == o.shard.index - 1) mine.push_back(k);

  const std::vector<std::string> results = run_in_processes(
      mine.size(), o.workers,
      [&](std::size_t m) -> std::string {
        const Eigen::Vector2d& x0 = states[mine[m]];
        if (x0.isZero(0.0)) return detail::encode_state_result({.skipped = true});
        return detail::encode_state_result({.checks = verify_state(x0, o.verification)});
      },
      progress, state_budget(Verifier::PaperCase, o.state_seconds));

  SweepReport report{o, {}, CheckStatus::Pass};
  VerdictCounts counts;
  for (std::size_t m = 0; m < mine.size(); ++m) {
    const std::size_t k = mine[m];
    const auto n1 = static_cast<std::size_t>(o.grid.x1_points);
    detail::StateResult result = detail::decode_state_result(results[m]);
    SweepRow row{k,     static_cast<int>(k % n1), static_cast<int>(k / n1), states[k],
                 time_to_go(states[k], o.verification.bounds), result.skipped, std::move(result.checks),
                 CheckStatus::Pass};
    row.verdict = verdict_of(row.checks);
    counts.add(row.skipped, row.verdict);
    report.rows.push_back(std::move(row));
  }
  report.verdict = counts.verdict();
  return report;
}

}  // namespace mintime
