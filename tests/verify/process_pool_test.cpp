// Worker processes: results by index whatever the number of workers, errors carried back.

#include "mintime/process_pool.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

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

}  // namespace
}  // namespace mintime
