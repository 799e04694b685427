#include "mintime/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <sstream>

#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"
#include "version.hpp"

namespace mintime {
namespace {

// What one run contributes, per joint.
struct RunFigures {
  bool arrived = false;
  double arrival_time = 0.0, switches_before = 0.0, changes_after = 0.0, rms = 0.0, peak = 0.0;
};

nlohmann::json statistics_json(const SampleStatistics& s) {
  return {{"count", s.count}, {"mean", s.mean}, {"standard_deviation", s.standard_deviation},
          {"min", s.min},     {"max", s.max},   {"p95", s.p95}};
}

}  // namespace

SampleStatistics statistics(std::vector<double> values) {
  SampleStatistics s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.standard_deviation = values.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
  s.min = values.front();
  s.max = values.back();
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * n));
  s.p95 = values[std::max<std::size_t>(rank, 1) - 1];
  return s;
}

MonteCarloReport run_monte_carlo(const MonteCarloRequest& request,
                                 const ProgressCallback& progress) {
  if (request.runs == 0) throw InvalidInput("runs", "0", "must be at least 1");
  if (request.laws.empty()) throw InvalidInput("laws", "none", "must name at least one law");
  const ArmSimulationOptions& base = request.base.simulation;
  validate(base);
  if (!base.estimation.enabled)
    throw InvalidInput("estimation.enabled", "false",
                       "must be true: without noise every run is the same");
  for (const JointLawKind law : request.laws)
    if (law == JointLawKind::Ptos) validate(request.base.ptos, "ptos.");

  MonteCarloReport report{request, {}, {}};
  for (int i = 0; i < 2; ++i)
    report.closed_form_arrival_time[static_cast<std::size_t>(i)] = time_to_go(
        Eigen::Vector2d(base.start(i) - base.target(i), base.start_velocity(i)), base.bounds);

  const std::size_t laws = request.laws.size(), runs = request.runs;
  std::vector<std::array<RunFigures, 2>> figures(laws * runs);
  parallel_for(
      laws * runs, request.threads,
      [&](std::size_t job) {
        ReproductionRequest r = request.base;
        r.law = request.laws[job / runs];
        r.simulation.estimation.noise.seed = base.estimation.noise.seed + job % runs;
        const ReproductionReport run = run_reproduction(r);
        for (std::size_t i = 0; i < 2; ++i) {
          const JointReproduction& j = run.joints[i];
          RunFigures& f = figures[job][i];
          f.peak = j.peak_abs_torque;
          f.arrived = j.arrival_time.has_value();
          f.switches_before = j.sign_changes - (f.arrived ? j.sign_changes_after_arrival : 0);
          if (!f.arrived) continue;
          f.arrival_time = *j.arrival_time;
          f.changes_after = j.sign_changes_after_arrival;
          f.rms = *j.rms_error_after_arrival;
        }
      },
      progress);

  for (std::size_t l = 0; l < laws; ++l) {
    LawMonteCarlo law{request.laws[l], {}};
    for (std::size_t i = 0; i < 2; ++i) {
      std::vector<double> arrival, before, after, rms, peak;
      for (std::size_t r = 0; r < runs; ++r) {
        const RunFigures& f = figures[l * runs + r][i];
        before.push_back(f.switches_before);
        peak.push_back(f.peak);
        if (!f.arrived) continue;
        arrival.push_back(f.arrival_time);
        after.push_back(f.changes_after);
        rms.push_back(f.rms);
      }
      law.joints[i] = {arrival.size(),    statistics(arrival), statistics(before),
                       statistics(after), statistics(rms),     statistics(peak)};
    }
    report.laws.push_back(std::move(law));
  }
  return report;
}

nlohmann::json to_json(const MonteCarloReport& report) {
  const ArmSimulationOptions& o = report.request.base.simulation;
  nlohmann::json parameters =
      parameters_json(report.request.base, o.duration > 0.0 ? o.duration : default_duration(o));
  parameters.erase("law");  // the laws are listed below; the seed in it is the base seed
  const std::uint64_t base_seed = report.request.base.simulation.estimation.noise.seed;
  nlohmann::json laws = nlohmann::json::array();
  for (const LawMonteCarlo& law : report.laws) {
    nlohmann::json joints = nlohmann::json::array();
    for (std::size_t i = 0; i < 2; ++i) {
      const JointMonteCarlo& j = law.joints[i];
      joints.push_back(
          {{"joint", i + 1},
           {"closed_form_arrival_time", report.closed_form_arrival_time[i]},
           {"arrived", j.arrived},
           {"arrival_time", statistics_json(j.arrival_time)},
           {"switches_before_arrival", statistics_json(j.switches_before_arrival)},
           {"sign_changes_after_arrival", statistics_json(j.sign_changes_after_arrival)},
           {"rms_error_after_arrival", statistics_json(j.rms_error_after_arrival)},
           {"peak_abs_torque", statistics_json(j.peak_abs_torque)}});
    }
    laws.push_back({{"law", to_string(law.law)}, {"joints", joints}});
  }
  return {{"command", "reproduce --runs"},
          {"software",
           {{"mintime", mintime_version()},
            {"eigen", eigen_version()},
            {"compiler", compiler_version()}}},
          {"runs", report.request.runs},
          {"base_seed", base_seed},
          {"seeds", {{"first", base_seed}, {"last", base_seed + report.request.runs - 1}}},
          {"parameters", parameters},
          {"laws", laws}};
}

std::string format_table(const MonteCarloReport& report) {
  const ArmSimulationOptions& o = report.request.base.simulation;
  const std::uint64_t seed = o.estimation.noise.seed;
  std::ostringstream out;
  out << printf_string(
      "mintime reproduce --runs %zu: seeds %llu..%llu, %s noise (variance %.3g rad^2), "
      "%s observer\n",
      report.request.runs, static_cast<unsigned long long>(seed),
      static_cast<unsigned long long>(seed + report.request.runs - 1),
      std::string(to_string(o.estimation.noise.distribution)).c_str(), noise_variance(o.estimation.noise),
      std::string(to_string(o.estimation.observer.kind)).c_str());
  out << printf_string(
      "arrival: first sample from which |e| <= %g rad and |de| <= %g rad/s hold to the "
      "end; statistics over the runs that arrived\n",
      o.tolerance.position, o.tolerance.velocity);
  for (std::size_t i = 0; i < 2; ++i) {
    out << printf_string("\ntheta%zu (closed-form T = %.5f s)\n", i + 1, report.closed_form_arrival_time[i]);
    const std::string header =
        printf_string("%-16s %-26s %9s %9s %9s %9s %9s\n", "law", "figure", "mean", "std", "min", "max", "p95");
    out << header << std::string(header.size() - 1, '-') << "\n";
    for (const LawMonteCarlo& law : report.laws) {
      const JointMonteCarlo& j = law.joints[i];
      const std::pair<const char*, const SampleStatistics*> rows[] = {
          {"arrival time, s", &j.arrival_time},
          {"switches before arrival", &j.switches_before_arrival},
          {"sign changes after arr.", &j.sign_changes_after_arrival},
          {"RMS error after arr., rad", &j.rms_error_after_arrival},
          {"peak |tau|, N*m", &j.peak_abs_torque}};
      for (const auto& [name, s] : rows) {
        out << printf_string("%-16s %-26s %9.5g %9.3g %9.5g %9.5g %9.5g\n", std::string(to_string(law.law)).c_str(),
                             name, s->mean, s->standard_deviation, s->min, s->max, s->p95);
      }
      out << printf_string("%-16s arrived in %zu of %zu runs; mean arrival %+.2f%% of T\n",
                           std::string(to_string(law.law)).c_str(), j.arrived, report.request.runs,
                           j.arrived ? 100.0 * (j.arrival_time.mean / report.closed_form_arrival_time[i] - 1.0) : 0.0);
    }
  }
  return out.str();
}

}  // namespace mintime
