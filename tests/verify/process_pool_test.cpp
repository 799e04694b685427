// Worker processes: results by index whatever the number of workers, errors carried back, and a
// watchdog that times out a stopped or hung job without losing the others.

#include "process_pool.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "call_note.hpp"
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
  const JobBudget budget{0.5, "timed out", {}};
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
  EXPECT_THROW(run_in_processes(2, 2, job, {}, JobBudget{-1.0, "", {}}), std::invalid_argument);
  EXPECT_THROW(run_in_processes(2, 2, job, {}, JobBudget{std::nan(""), "", {}}), std::invalid_argument);
}

// Jobs 2 and 5 end their worker (a segfault, an exit with status 0 before the result, _exit);
// with JobBudget::lost each costs its own job only, which says how the worker ended, and a
// fresh worker takes the jobs after it (one worker under a watchdog is a worker process too).
TEST(ProcessPool, ADeadWorkerCostsItsJobOnlyWhenTheBudgetSaysWhatALostJobIs) {
  JobBudget budget{60.0, "timed out", {}};
  budget.lost = [](const LostJob& lost) { return "lost: " + lost.how; };
  const std::vector<std::pair<std::function<void()>, std::string>> deaths = {
      {[] { ::raise(SIGSEGV); }, "was killed by signal 11 (SIGSEGV"},
      {[] { std::exit(0); }, "exited with status 0 before returning its result"},
      {[] { ::_exit(7); }, "exited with status 7 before returning its result"}};
  for (const auto& [die, how] : deaths) {
    for (const unsigned workers : {1u, 2u}) {
      const auto job = [&die](std::size_t i) -> std::string {
        if (i == 2 || i == 5) die();
        return std::to_string(i * i);
      };
      const std::vector<std::string> r = run_in_processes(8, workers, job, {}, budget);
      ASSERT_EQ(r.size(), 8u);
      for (std::size_t i = 0; i < 8; ++i) {
        if (i == 2 || i == 5) {
          EXPECT_EQ(r[i].rfind("lost: " + how, 0), 0u) << r[i];
        } else {
          EXPECT_EQ(r[i], std::to_string(i * i));
        }
      }
    }
  }
}

// Without JobBudget::lost a dead worker is the run's NumericalFailure, naming the signal.
TEST(ProcessPool, WithoutALostResultADeadWorkerIsANumericalFailureNamingTheSignal) {
  const auto job = [](std::size_t i) -> std::string {
    if (i == 1) ::abort();
    return "ok";
  };
  try {
    (void)run_in_processes(4, 2, job);
    FAIL() << "a dead worker must not pass";
  } catch (const NumericalFailure& e) {
    EXPECT_NE(std::string(e.what()).find("was killed by signal 6 (SIGABRT"), std::string::npos) << e.what();
  }
}

// A worker whose note shows a call of user code in progress past the hang limit it declares is
// killed: its job is lost with where the call was, and the others come back.
TEST(ProcessPool, ACallInProgressPastItsHangLimitLosesItsJob) {
  JobBudget budget{60.0, "timed out", {}};
  budget.lost = [](const LostJob& lost) { return lost.how; };
  const auto job = [](std::size_t i) -> std::string {
    CallNote* note = this_process_call_note();
    if (note == nullptr) return "no note";
    if (i == 1) {
      note->hang_seconds = 0.2;
      note->entry_point = static_cast<int>(LawEntryPoint::Law);
      note->t = 0.25;
      ++note->begun;
      for (;;) ::pause();
    }
    return "ok";
  };
  const std::vector<std::string> r = run_in_processes(3, 1, job, {}, budget);
  EXPECT_EQ(r[0], "ok");
  EXPECT_EQ(r[1], "did not return within 0.2 s in mintime_law at t = 0.25 s");
  EXPECT_EQ(r[2], "ok");
}

// A worker's last words (a budget overrun it found itself) say how it ended in place of SIGKILL.
TEST(ProcessPool, AWorkersLastWordsSayHowItEnded) {
  JobBudget budget{60.0, "timed out", {}};
  budget.lost = [](const LostJob& lost) { return lost.how; };
  const auto job = [](std::size_t) -> std::string { end_worker_with(*this_process_call_note(), "it ran out"); };
  EXPECT_EQ(run_in_processes(1, 1, job, {}, budget).at(0), "was stopped: it ran out");
}

// In a worker, one worker's jobs run in a process of their own too: a job's death costs that job.
TEST(ProcessPool, InAWorkerEvenOneWorkersJobsRunInAProcessOfTheirOwn) {
  const auto outer = [](std::size_t) -> std::string {
    JobBudget budget;
    budget.lost = [](const LostJob&) { return std::string("lost"); };
    const pid_t worker = ::getpid();
    const auto inner = [worker](std::size_t i) -> std::string {
      if (i == 0) ::raise(SIGSEGV);
      return ::getpid() == worker ? "same" : "other";
    };
    const std::vector<std::string> r = run_in_processes(2, 1, inner, {}, budget);
    return r[0] + " " + r[1];
  };
  EXPECT_EQ(run_in_processes(1, 1, outer, {}, JobBudget{60.0, "", {}}).at(0), "lost other");
}

}  // namespace
}  // namespace mintime
