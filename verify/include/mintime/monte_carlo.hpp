#pragma once
// `mintime reproduce --noise --runs N`: the noisy run repeated over N seeds for several laws, with
// per-joint statistics. Run r of every law uses seed base + r (common random numbers), so laws are
// compared on the same noise and any run can be replayed with `reproduce --noise --seed`.

#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mintime/parallel_for.hpp"
#include "mintime/reproduction.hpp"

namespace mintime {

/// What to repeat: the base request (its noise seed is the base seed), how often, which laws.
struct MonteCarloRequest {
  ReproductionRequest base;
  std::size_t runs = 100;
  std::vector<JointLawKind> laws = {JointLawKind::SwitchingCurve, JointLawKind::Ptos};
  unsigned threads = 0;  ///< 0: every core
};

/// Summary of one figure over the runs. The 95th percentile is the nearest-rank one,
/// sorted[⌈0.95 n⌉ − 1]; the standard deviation is the sample one (n − 1).
struct SampleStatistics {
  std::size_t count = 0;
  double mean = 0.0, standard_deviation = 0.0, min = 0.0, max = 0.0, p95 = 0.0;
};

/// The statistics of `values` (all zero when empty).
SampleStatistics statistics(std::vector<double> values);

/// One joint under one law. Arrival-based figures cover the runs that arrived.
struct JointMonteCarlo {
  std::size_t arrived = 0;                   ///< runs whose joint entered and stayed in the band
  SampleStatistics arrival_time;             ///< s
  SampleStatistics switches_before_arrival;  ///< sign changes of v before arrival (optimum: 1)
  SampleStatistics sign_changes_after_arrival;
  SampleStatistics rms_error_after_arrival;  ///< rad
  SampleStatistics peak_abs_torque;          ///< N·m
};

/// One law's results.
struct LawMonteCarlo {
  JointLawKind law;
  std::array<JointMonteCarlo, 2> joints;
};

/// Everything `--runs` reports.
struct MonteCarloReport {
  MonteCarloRequest request;
  std::array<double, 2> closed_form_arrival_time{};  ///< T per joint from the start state
  std::vector<LawMonteCarlo> laws;
};

/// Runs runs × laws simulations on request.threads threads; the result does not depend on the
/// number of threads. Throws InvalidInput for bad options, no law, or runs = 0.
MonteCarloReport run_monte_carlo(const MonteCarloRequest& request,
                                 const ProgressCallback& progress = {});

/// The report as JSON: parameters (with base seed), software versions, per law and joint the
/// statistics.
nlohmann::json to_json(const MonteCarloReport& report);

/// A readable table: per joint, the laws side by side.
std::string format_table(const MonteCarloReport& report);

}  // namespace mintime
