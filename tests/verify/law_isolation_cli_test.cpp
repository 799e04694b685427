// A user's law cannot take mintime down, nor pass by dying: `mintime verify --law-library` runs
// the law in a host process of its own, and every way the law can end that process (a signal, an
// exit with any status, a hang, a call past --law-timeout, a write past its buffers) is a named
// failing check with how and where in its detail, under an exit status of the documented classes
// and one JSON object on stdout. The hostile law is tests/verify/laws/hostile_law.c, told by its
// environment what to do; the files mintime refuses are made here from a good one.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_runner.hpp"

extern char** environ;

namespace {

using mintime::testing::mintime;
using mintime::testing::Outcome;
using mintime::testing::scratch_dir;

const std::string hostile = std::string(MINTIME_TEST_LAWS) + "/hostile_law.so";
const std::string hostile_law = "--law-library '" + hostile + "'";

// The one JSON object on stdout and its law.host check; fails the test where there is not one.
nlohmann::json law_host_check(const Outcome& r) {
  const nlohmann::json j = nlohmann::json::parse(r.out);  // throws: not one JSON object
  for (const auto& c : j.at("checks"))
    if (c.at("name") == "law.host") return c;
  ADD_FAILURE() << "no law.host check in\n" << r.out;
  return {};
}

struct Misbehaviour {
  const char* name;  // the test's
  const char* environment;
  const char* detail;  // what law.host's detail must say
};

class HostileLaw : public ::testing::TestWithParam<Misbehaviour> {};

// The paper's case and the general verifier, each run ended by the law at t > 1 s (or in its
// create, destroy or time-to-go): exit 1 and the failing check law.host, never exit 0, never
// mintime killed by a signal.
TEST_P(HostileLaw, EndsItsHostProcessAndFailsANamedCheck) {
  for (const char* problem : {"", "--problem double-integrator"}) {
    const Outcome r = mintime("verify --json " + std::string(problem) + " " + hostile_law, GetParam().environment);
    EXPECT_EQ(r.status, 1) << GetParam().environment << " " << problem << "\n" << r.err;
    const nlohmann::json c = law_host_check(r);
    EXPECT_EQ(c.value("status", ""), "fail");
    EXPECT_NE(c.value("detail", "").find(GetParam().detail), std::string::npos) << c;
    EXPECT_EQ(nlohmann::json::parse(r.out).at("verdict"), "fail");
    EXPECT_NE(r.err.find("verification failed: law.host"), std::string::npos) << r.err;
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryWayOut, HostileLaw,
    ::testing::Values(
        Misbehaviour{"segv", "HOSTILE_DOES=segv",
                     "killed by signal 11 (SIGSEGV, Segmentation fault) in mintime_law at t = 1"},
        Misbehaviour{"abort", "HOSTILE_DOES=abort",
                     "killed by signal 6 (SIGABRT, Aborted) in mintime_law at t = 1"},
        Misbehaviour{"double_free", "HOSTILE_DOES=double_free", "killed by signal 6 (SIGABRT, Aborted) in mintime_law"},
        Misbehaviour{"exit0", "HOSTILE_DOES=exit0",
                     "exited with status 0 before returning its result in mintime_law at t = 1"},
        Misbehaviour{"underscore_exit0", "HOSTILE_DOES=_exit0",
                     "exited with status 0 before returning its result in mintime_law at t = 1"},
        Misbehaviour{"exit1", "HOSTILE_DOES=exit1", "exited with status 1 before returning its result in mintime_law"},
        Misbehaviour{"loop", "HOSTILE_DOES=loop", "did not return within 1 s in mintime_law at t = 1"},
        Misbehaviour{"sleep", "HOSTILE_DOES=sleep", "did not return within 1 s in mintime_law at t = 1"},
        Misbehaviour{"segv_in_create", "HOSTILE_DOES=segv HOSTILE_IN=create",
                     "(SIGSEGV, Segmentation fault) in mintime_law_create"},
        Misbehaviour{"exit0_in_destroy", "HOSTILE_DOES=exit0 HOSTILE_IN=destroy",
                     "exited with status 0 before returning its result in mintime_law_destroy"},
        Misbehaviour{"segv_in_time_to_go", "HOSTILE_DOES=segv HOSTILE_IN=time_to_go",
                     "(SIGSEGV, Segmentation fault) in mintime_time_to_go"}),
    [](const ::testing::TestParamInfo<Misbehaviour>& info) { return std::string(info.param.name); });

// The same law left alone passes: what fails above is the misbehaviour, not the law.
TEST(LawIsolation, TheHostileLawLeftAlonePassesHostedAndInProcessAlike) {
  const Outcome hosted = mintime("verify --json " + hostile_law);
  ASSERT_EQ(hosted.status, 0) << hosted.err;
  const Outcome in_process = mintime("verify --json --law-in-process " + hostile_law);
  ASSERT_EQ(in_process.status, 0) << in_process.err;
  // The same checks with the same values: the host sends its report back exactly.
  auto a = nlohmann::json::parse(hosted.out), b = nlohmann::json::parse(in_process.out);
  EXPECT_EQ(a.at("checks"), b.at("checks"));
}

// A law slow from its first call fails at that call, naming the CPU time it took and the limit
// (the sample period, at least 1 ms); a write past u[m − 1] fails the runs naming it.
TEST(LawIsolation, ACallPastItsCpuLimitOrPastItsBufferFailsNamingIt) {
  const std::string quick = "verify --json --problem double-integrator --coverage-samples 0 --hjb-samples 0 ";
  Outcome r = mintime(quick + hostile_law, "HOSTILE_DOES=slow HOSTILE_AFTER=-1");
  EXPECT_EQ(r.status, 1) << r.err;
  // 10 ms and what the clock reads cost around it: "0.01", or "0.0101" on a loaded machine.
  const std::string detail = law_host_check(r).value("detail", "");
  EXPECT_NE(detail.find("mintime_law took 0.01"), std::string::npos) << detail;
  EXPECT_NE(detail.find("s of CPU time at t = 0 s, more than the 0.001 s one call may take (--law-timeout)"),
            std::string::npos)
      << detail;
  r = mintime(quick + hostile_law, "HOSTILE_DOES=overrun");
  EXPECT_EQ(r.status, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("checks").at(0).at("name"), "closed_loop.arrives");
  EXPECT_NE(j.at("checks").at(0).value("detail", "").find("mintime_law wrote u[1], past the 1 values it was given"),
            std::string::npos)
      << j.at("checks").at(0);
}

// What the law prints goes to stderr: stdout still carries one JSON object.
TEST(LawIsolation, WhatTheLawPrintsNeverReachesStdout) {
  const Outcome r = mintime("verify --json --problem double-integrator --coverage-samples 0 " + hostile_law,
                            "HOSTILE_DOES=print HOSTILE_AFTER=2");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out;
  EXPECT_NE(r.err.find("{not json"), std::string::npos);
}

// The law options need a law library and a sane limit: exit 2 naming the option typed.
TEST(LawIsolation, TheLawOptionsAreRefusedByNameWhereTheyDoNotApply) {
  mintime::testing::expect_bad_input(
      "verify", {{"--law-timeout 1", "--law-timeout"},
                 {"--law-in-process", "--law-in-process"},
                 {("--law-timeout -1 " + hostile_law).c_str(), "--law-timeout"},
                 {("--law-timeout 1e9 " + hostile_law).c_str(), "--law-timeout"}});
}

// A file that is not a law library of this machine is refused by name before anything loads it:
// exit 2, the file and the reason, one JSON error object under --json.
TEST(LawIsolation, AFileThatIsNoLawLibraryOfThisMachineIsBadInputNamingWhy) {
  const std::filesystem::path dir = scratch_dir() / "law-files";
  std::filesystem::create_directories(dir);
  std::ifstream in(hostile, std::ios::binary);
  std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(good.size(), 4096u);
  const auto write = [&](const char* name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return (dir / name).string();
  };
  std::string other_machine = good;
  other_machine[18] = static_cast<char>(183);  // e_machine: EM_AARCH64
  other_machine[19] = 0;
  const std::pair<std::string, std::string> cases[] = {
      {write("truncated.so", good.substr(0, good.size() / 2)), "is truncated"},
      {write("aarch64.so", other_machine), "is an ELF file for AArch64, not for this machine (x86-64)"},
      {write("text.so", "int law;\n"), "is not an ELF shared library: it begins 'int law;\\x0a'"},
      {std::string(MINTIME_TEST_LAWS) + "/data_symbol_law.so", "defines mintime_law as data, not as a function"},
      {dir.string(), "is not a regular file"},
      {"/dev/zero", "is not a regular file"}};
  for (const auto& [file, why] : cases) {
    const Outcome r = mintime("verify --json --law-library '" + file + "'");
    EXPECT_EQ(r.status, 2) << file << "\n" << r.err;
    EXPECT_NE(r.err.find("--law-library"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("error").at("option"), "--law-library") << j;
  }
}

// A law that segfaults at some states of a sweep costs those states only: each row unverified
// with the signal (on stderr and in the JSON), every other state verified, the CSV whole.
TEST(LawIsolation, ASweepOutlivesALawThatCrashesAtSomeStates) {
  const std::string dir = (scratch_dir() / "crashing-sweep").string();
  const Outcome r =
      mintime("verify --sweep --json --no-plot --x1-points 3 --x2-points 3 --x1-min -1 --x1-max 1 --x2-min -1 "
              "--x2-max 1 --workers 2 --output '" + dir + "' " + hostile_law,
              "HOSTILE_DOES=segv HOSTILE_AFTER=-1 HOSTILE_ABOVE=0.9");
  EXPECT_EQ(r.status, 3) << r.err;  // unverified: states without a result
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // The three states that start at e = 1 crash at once; the other five keep their verdicts.
  EXPECT_EQ(j.at("unverified"), 3) << j;
  EXPECT_EQ(j.at("passed"), 5) << j;
  ASSERT_EQ(j.at("without_result").size(), 3u) << j;
  for (const auto& s : j.at("without_result"))
    EXPECT_NE(s.get<std::string>().find("killed by signal 11 (SIGSEGV, Segmentation fault) in mintime_law"),
              std::string::npos)
        << s;
  EXPECT_NE(r.err.find("state 8: no result: the state's worker process was killed by signal 11"), std::string::npos)
      << r.err;
}

// A law that hangs at some coverage states (in the host's own worker processes) costs those
// states only: each is unverified with the hang and where, the run from x0 keeps its checks
// (the HJB states, which the host evaluates itself, are left out).
TEST(LawIsolation, ALawThatHangsAtSomeCoverageStatesCostsThoseStatesOnly) {
  const Outcome r = mintime("verify --json --problem double-integrator --coverage-samples 8 --hjb-samples 0 --workers 2 " +
                                hostile_law,
                            "HOSTILE_DOES=loop HOSTILE_AFTER=-1 HOSTILE_ABOVE=0.5");
  EXPECT_EQ(r.status, 3) << r.err;  // unverified: states without a result
  const nlohmann::json j = nlohmann::json::parse(r.out);
  int hung = 0;
  for (const auto& s : j.at("coverage_states"))
    if (s.value("reason", "").find("did not return within 1 s in mintime_law at t = 0 s") != std::string::npos) {
      EXPECT_EQ(s.at("status"), "unverified") << s;
      ++hung;
    }
  EXPECT_GT(hung, 0) << j.at("coverage_states");
  EXPECT_EQ(j.at("checks").at(0).at("status"), "pass") << j.at("checks").at(0);  // closed_loop.arrives from x0
}

// Fault injection: one worker of a sweep (of a built-in law) killed by SIGKILL from outside
// costs the state it was on only; a fresh worker finishes the others and the CSV has every row.
// (64 states of some 20 ms each: the kill, 100 ms in, finds the worker inside one.)
TEST(LawIsolation, ASweepWorkerKilledFromOutsideCostsItsStateOnly) {
  const std::string dir = (scratch_dir() / "killed-worker").string();
  const std::string out = (scratch_dir() / "killed-worker.json").string();
  const std::string command = "exec '" + std::string(MINTIME_CLI) + "' verify --sweep --json --no-plot --x1-points 8 "
                              "--x2-points 8 --workers 2 --output '" + dir + "' > '" + out + "' 2>/dev/null";
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  pid_t cli = 0;  // the shell, which becomes mintime
  ASSERT_EQ(posix_spawn(&cli, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  // mintime's children are its workers: the first one seen is killed once it has had time to be
  // inside a state.
  const auto children = [](pid_t pid) {
    const std::string list = mintime::testing::read_file("/proc/" + std::to_string(pid) + "/task/" +
                                                         std::to_string(pid) + "/children");
    return list.empty() ? pid_t{0} : static_cast<pid_t>(std::stol(list));
  };
  pid_t worker = 0;
  for (int k = 0; k < 400 && worker == 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    worker = children(cli);
  }
  ASSERT_NE(worker, 0) << "no worker process appeared";
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ::kill(worker, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(cli, &status, 0), cli);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);  // unverified: one state without a result
  const nlohmann::json j = nlohmann::json::parse(mintime::testing::read_file(out));
  EXPECT_EQ(j.at("states"), 64);
  EXPECT_EQ(j.at("unverified"), 1) << j;
  EXPECT_EQ(j.at("passed"), 63) << j;
  ASSERT_EQ(j.at("without_result").size(), 1u) << j;
  EXPECT_NE(j.at("without_result").at(0).get<std::string>().find("was killed by signal 9 (SIGKILL"), std::string::npos);
}

}  // namespace
