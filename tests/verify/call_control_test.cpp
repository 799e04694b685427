// A caller's interrupt (call_control.hpp) stops the work between steps with Interrupted — thread
// pools, process pools and Ipopt solves — and the work reports its progress; without a CallScope
// nothing changes.

#include "mintime/call_control.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "mintime/double_integrator_problem.hpp"
#include "mintime/ipopt_solver.hpp"
#include "mintime/parallel_for.hpp"
#include "mintime/transcription.hpp"
#include "process_pool.hpp"

namespace mintime {
namespace {

TEST(CallControl, WithoutAScopeNothingIsInterruptedOrReported) {
  EXPECT_EQ(current_call(), nullptr);
  EXPECT_FALSE(interrupt_requested());
  EXPECT_NO_THROW(throw_if_interrupted());
  report_progress(1, 2);  // nowhere to go: a no-op
}

TEST(CallControl, AScopeInstallsItsControlAndRestoresThePrevious) {
  CallControl outer, inner;
  {
    const CallScope a(&outer);
    {
      const CallScope b(&inner);
      inner.request_interrupt();
      EXPECT_THROW(throw_if_interrupted(), Interrupted);
      report_progress(3, 7);
    }
    EXPECT_EQ(current_call(), &outer);
    EXPECT_NO_THROW(throw_if_interrupted());
  }
  EXPECT_EQ(current_call(), nullptr);
  const CallProgress p = inner.progress();
  EXPECT_EQ(p.done, 3u);
  EXPECT_EQ(p.total, 7u);
  EXPECT_EQ(p.updates, 1u);
}

TEST(CallControl, ParallelForStopsBetweenJobsOnEveryThread) {
  // Job 5 asks to stop: the threads take no job after the one each is on.
  CallControl control;
  const CallScope scope(&control);
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_for(1000, 2,
                            [&](std::size_t i) {
                              ++ran;
                              if (i == 5) control.request_interrupt();
                            }),
               Interrupted);
  EXPECT_LT(ran.load(), 1000);
}

TEST(CallControl, AProcessPoolKillsItsWorkersAndThrows) {
  // 200 jobs of 20 ms on 2 workers take 2 s; interrupted after 0.2 s, the pool kills both.
  CallControl control;
  const CallScope scope(&control);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    control.request_interrupt();
  });
  EXPECT_THROW(run_in_processes(200, 2,
                                [](std::size_t i) {
                                  ::usleep(20000);
                                  return std::to_string(i);
                                }),
               Interrupted);
  stopper.join();
  EXPECT_GT(control.progress().done, 0u);    // some jobs were reported
  EXPECT_LT(control.progress().done, 200u);  // and not all
}

TEST(CallControl, AnIpoptSolveStopsAtItsNextIterationAndReportsIterations) {
  const Transcription t(double_integrator_problem({}), {CollocationMethod::Trapezoidal, 50, {}});
  CallControl finished;
  {
    const CallScope scope(&finished);
    ASSERT_TRUE(solve_with_ipopt(t).converged());
  }
  EXPECT_GT(finished.progress().iterations, 0u);
  CallControl stopped;
  stopped.request_interrupt();
  const CallScope scope(&stopped);
  EXPECT_THROW(solve_with_ipopt(t), Interrupted);
}

}  // namespace
}  // namespace mintime
