// Monte Carlo over noise seeds: the statistics, independence from the thread count, and the
// figures required of the Kalman observer with the PTOS remedy.

#include "mintime/monte_carlo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mintime/error.hpp"

namespace mintime {
namespace {

constexpr double pi = std::numbers::pi;

MonteCarloRequest noisy_request(std::size_t runs, unsigned threads) {
  MonteCarloRequest r;
  r.base.simulation.estimation.enabled = true;
  r.base.simulation.tolerance = {0.01, 0.05};  // the command line's band under noise
  r.runs = runs;
  r.threads = threads;
  return r;
}

TEST(MonteCarlo, StatisticsOfAKnownSample) {
  // 1..20: mean 10.5, sample variance n(n+1)/12 = 35, nearest-rank p95 = the 19th value.
  std::vector<double> values;
  for (int k = 20; k >= 1; --k) values.push_back(k);
  const SampleStatistics s = statistics(values);
  EXPECT_EQ(s.count, 20u);
  EXPECT_DOUBLE_EQ(s.mean, 10.5);
  EXPECT_NEAR(s.standard_deviation, std::sqrt(35.0), 1e-12);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 20.0);
  EXPECT_EQ(s.p95, 19.0);
  EXPECT_EQ(statistics({}).count, 0u);
  EXPECT_EQ(statistics({4.0}).p95, 4.0);
}

TEST(MonteCarlo, ResultsDoNotDependOnTheNumberOfThreads) {
  const MonteCarloReport one = run_monte_carlo(noisy_request(6, 1));
  const MonteCarloReport two = run_monte_carlo(noisy_request(6, 2));
  const MonteCarloReport four = run_monte_carlo(noisy_request(6, 4));
  EXPECT_EQ(to_json(one).dump(), to_json(two).dump());
  EXPECT_EQ(to_json(one).dump(), to_json(four).dump());
  // And the seeds matter: another base seed gives other arrival times.
  MonteCarloRequest other = noisy_request(6, 2);
  other.base.simulation.estimation.noise.seed = 1000;
  EXPECT_NE(run_monte_carlo(other).laws[0].joints[0].arrival_time.mean,
            one.laws[0].joints[0].arrival_time.mean);
}

TEST(MonteCarlo, KalmanWithPtosMeetsTheIssueOverAHundredRuns) {
  // The requirement: 100 runs at the paper's noise (uniform ±0.03 rad), Kalman observer and the
  // remedy: mean arrival within 2% of 2√(5π/6) and 2√π, RMS error after arrival below 0.01 rad.
  // The paper-faithful law's extra switches are counted: it switches more than once on average.
  const MonteCarloReport r = run_monte_carlo(noisy_request(100, 0));
  ASSERT_EQ(r.laws.size(), 2u);
  const LawMonteCarlo& faithful = r.laws[0];
  const LawMonteCarlo& ptos = r.laws[1];
  ASSERT_EQ(ptos.law, JointLawKind::Ptos);
  const double closed[] = {2.0 * std::sqrt(5.0 * pi / 6.0), 2.0 * std::sqrt(pi)};
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    EXPECT_NEAR(r.closed_form_arrival_time[i], closed[i], 1e-12);
    EXPECT_EQ(ptos.joints[i].arrived, 100u);
    EXPECT_NEAR(ptos.joints[i].arrival_time.mean / closed[i], 1.0, 0.02);
    EXPECT_LT(ptos.joints[i].rms_error_after_arrival.max, 0.01);
    EXPECT_GT(faithful.joints[i].switches_before_arrival.mean, 2.0);
    EXPECT_LT(ptos.joints[i].switches_before_arrival.mean,
              faithful.joints[i].switches_before_arrival.mean);
  }
}

TEST(MonteCarlo, BadRequestsNameTheField) {
  MonteCarloRequest r = noisy_request(0, 1);
  try {
    run_monte_carlo(r);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "runs");
  }
  r = noisy_request(3, 1);
  r.base.simulation.estimation.enabled = false;
  EXPECT_THROW(run_monte_carlo(r), InvalidInput);
  r = noisy_request(3, 1);
  r.laws = {};
  EXPECT_THROW(run_monte_carlo(r), InvalidInput);
  // PTOS's tuning is checked before any run starts, under its field's name.
  r = noisy_request(3, 1);
  r.base.ptos.acceleration_fraction = 1.5;
  try {
    run_monte_carlo(r);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.field(), "ptos.acceleration_fraction");
  }
}

}  // namespace
}  // namespace mintime
