// Worker processes: results by index whatever the number of workers, errors carried back, and a
// watchdog that times out a stopped or hung job without losing the others.

#include "process_pool.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "mintime/error.hpp"

namespace mintime {
namespace {

TEST(ProcessPool, ResultsComeBackByIndexForAnyNumberOfWorkers) {
  const auto job = [](std::size_t i) { return std::to_string(i * i) + std::string(i * 1000, 'x'); };
  const std::vector<std::string> one = run_in_processes(23, 1, job);
  for (const unsigned workers : {2u, 3u, 8u})
    EXPECT_EQ(run_in_processes(23, workers, job), one) << workers;
  EXPECT_EQ(one[5].substr(0, 2), "25");
  EXPECT_TRUE(run_in_processes(0, 2, job).empty());
}

TEST(ProcessPool, ItReallyForksAndReportsProgress) {
  const pid_t parent = ::getpid();
  const std::vector<std::string> pids =
      run_in_processes(4, 2, [](std::size_t) { return std::to_string(::getpid()); });
  for (const std::string& pid : pids) EXPECT_NE(pid, std::to_string(parent));
  std::size_t last = 0;
  run_in_processes(
      6, 2, [](std::size_t i) { return std::to_string(i); },
      [&](std::size_t done, std::size_t total) {
        EXPECT_EQ(total, 6u);
        EXPECT_EQ(done, last + 1);
        last = done;
      });
  EXPECT_EQ(last, 6u);
}

TEST(ProcessPool, AJobsExceptionIsRethrownWithItsMessage) {
  const auto job = [](std::size_t i) -> std::string {
    if (i == 3) throw std::invalid_argument("state 3 is bad");
    return "ok";
  };
  for (const unsigned workers : {1u, 2u}) {
    try {
      run_in_processes(6, workers, job);
      FAIL() << workers;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("state 3 is bad"), std::string::npos) << workers;
    }
  }
}

// The class of a job's exception decides the command line's exit status (bad input 2, a numerical
// failure 3, a bug apart), so it must come back through a worker process as it left the job.
TEST(ProcessPool, AJobsExceptionKeepsItsClassAcrossTheProcessBoundary) {
  for (const unsigned workers : {1u, 2u}) {
    const auto bad_input = [](std::size_t i) -> std::string {
      if (i == 1) throw InvalidInput("--x1-min", "-1e308", "must be finite");
      return "ok";
    };
    try {
      run_in_processes(4, workers, bad_input);
      ADD_FAILURE() << workers;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(e.field(), "--x1-min");
      EXPECT_EQ(e.value(), "-1e308");
      EXPECT_EQ(e.requirement(), "must be finite");
    }
    const auto numerical = [](std::size_t i) -> std::string {
      if (i == 2) throw NumericalFailure("did not converge");
      return "ok";
    };
    EXPECT_THROW(run_in_processes(4, workers, numerical), NumericalFailure) << workers;
    const auto bug = [](std::size_t i) -> std::string {
      if (i == 0) throw std::logic_error("a bug");
      return "ok";
    };
    try {
      run_in_processes(4, workers, bug);
      ADD_FAILURE() << workers;
    } catch (const NumericalFailure&) {
      ADD_FAILURE() << "a bug reported as a numerical failure, " << workers << " workers";
    } catch (const InvalidInput&) {
      ADD_FAILURE() << "a bug reported as bad input, " << workers << " workers";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("a bug"), std::string::npos);
    }
  }
}

// Job 3 stops its own worker (as SIGSTOP from outside would) or hangs; every other job must still
// come back, and job 3 as timed out. Before the watchdog the parent waited for ever.
TEST(ProcessPool, AStoppedOrHungJobTimesOutAndTheOthersComeBack) {
  const JobBudget budget{0.5, "timed out"};
  for (const bool stop : {true, false}) {
    for (const unsigned workers : {1u, 2u}) {
      const auto job = [stop](std::size_t i) -> std::string {
        if (i == 3) {
          if (stop) ::raise(SIGSTOP);
          for (;;) ::pause();
        }
        return std::to_string(i * i);
      };
      const std::vector<std::string> r = run_in_processes(8, workers, job, {}, budget);
      ASSERT_EQ(r.size(), 8u);
      for (std::size_t i = 0; i < 8; ++i)
        EXPECT_EQ(r[i], i == 3 ? "timed out" : std::to_string(i * i)) << "stop " << stop << ", workers " << workers;
    }
  }
}

TEST(ProcessPool, ABudgetThatIsNotANumberIsRefused) {
  const auto job = [](std::size_t) { return std::string("ok"); };
  EXPECT_THROW(run_in_processes(2, 2, job, {}, JobBudget{-1.0}), std::invalid_argument);
  EXPECT_THROW(run_in_processes(2, 2, job, {}, JobBudget{std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace mintime
