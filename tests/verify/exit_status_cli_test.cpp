// Exit status by failure class (0 ok, 1 a check failed, 2 bad input, 3 a solver or numerical
// failure, 4 I/O) on inputs once misclassified, each of which exited 0, 1 or 4 before: empty
// values read as 0, a wrapped seed, a mesh sequence the check cannot use, numerical
// failures reported as I/O, a corrupt shard index, a shard that verifies nothing.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <fstream>
#include <string>
#include <thread>

#include "cli_runner.hpp"

extern char** environ;

namespace {

using mintime::testing::expect_bad_input;
using mintime::testing::mintime;
using mintime::testing::Outcome;
using mintime::testing::read_file;
using mintime::testing::scratch_dir;

TEST(ExitStatusCli, EmptyValuesAreBadInputNamingTheOption) {
  expect_bad_input("verify", {{"--g ''", "--g"}, {"--seed ''", "--seed"}, {"--sweep --x1-min ''", "--x1-min"},
                              {"--sweep --workers ''", "--workers"}, {"--report ''", "--report"}});
  expect_bad_input("solve", {{"--max-iterations ''", "--max-iterations"}, {"--csv ''", "--csv"}});
  expect_bad_input("reproduce", {{"--plot ''", "--plot"}, {"--m1 ''", "--m1"}});
}

TEST(ExitStatusCli, SeedsAreWholeNumbers) {
  expect_bad_input("verify", {{"--seed -1", "--seed"}, {"--seed 1.5", "--seed"}});
  expect_bad_input("reproduce", {{"--noise --seed -1", "--seed"}});
}

// With fewer than three meshes there is no observed order, and the check could never pass.
TEST(ExitStatusCli, AMeshSequenceTheCheckCannotUseIsBadInput) {
  expect_bad_input("verify", {{"--meshes 50,100", "--meshes"},
                              {"--meshes 400", "--meshes"},
                              {"--meshes 50,100,300", "--meshes = 300: must be twice the mesh before it"},
                              {"--meshes 1,2,4", "--meshes = 1: must be between 2 and 100000"},
                              {"--meshes 50,1e2,200", "--meshes = '50,1e2,200': must be whole numbers"},
                              {"--hjb-grid 1001", "--hjb-grid = 1001"}});
}

// Each of these was accepted (read as something else, ignored, or left running for ever).
TEST(ExitStatusCli, NonsenseIsRefusedByTheOptionsName) {
  expect_bad_input("verify", {{"--theta1-start 0 --theta1-target 0", "--theta1-start"},
                              {"--m1 1e-30 --m2 1e-30", "--m1"},  // ran for ever in the arm's collocation
                              {"--g 1e308", "--g"},
                              {"--theta1-start 1e308", "--theta1-start"},
                              {"--meshes 50,100,", "--meshes"}});
  expect_bad_input("reproduce", {{"--noise --acceleration-intensity 1e308", "--acceleration-intensity"},
                                 {"--noise --acceleration-intensity 1e-20", "--acceleration-intensity"}});
  expect_bad_input("solve", {{"--problem double-integrator --tau1-max nan", "--tau1-max"},
                             {"--problem double-integrator --m1 -1", "--m1"},
                             {"--problem arm-torque --v-max 2", "--v-max"},
                             {"--problem dubins-car --x1 1", "--x1"},
                             {"--problem arm-torque --tau1-max 1e308", "--tau1-max"},  // crawled 3 x 3000 iterations
                             {"--tf-guess 1,", "--tf-guess"},
                             {"--tf-guess ' 1'", "--tf-guess"}});
}

TEST(ExitStatusCli, NumericalFailuresExitThree) {
  // (reproduce --m1 1e308, a law returning NaN, and --noise --acceleration-intensity 1e308, a
  // Riccati recursion that could not converge, exited 4 here; both are now refused as bad input.)
  for (const char* arguments : {"solve --max-iterations 1"}) {
    const Outcome r = mintime(arguments);
    EXPECT_EQ(r.status, 3) << arguments << "\n" << r.err;
  }
}

// A solve that would take seconds (Hermite-Simpson, N = 800, the torque-limited arm: about 0.3 s
// when it converges) stopped by its wall-clock budget of 20 ms: unconverged, exit 3, the reason
// named, well within a budget a hang would never meet.
TEST(ExitStatusCli, ASolvePastItsWallClockBudgetEndsUnverified) {
  const Outcome r = mintime("solve --problem arm-torque --method hermite-simpson --intervals 800 --max-seconds 0.02");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("Maximum_WallTime_Exceeded: past --max-seconds"), std::string::npos) << r.err;
  expect_bad_input("solve", {{"--max-seconds -1", "--max-seconds"}, {"--max-seconds nan", "--max-seconds"}});
}

// A legal-looking value whose derived quantities overflow (a horizon, a variance, a grid
// coordinate, a time to the target past the final-time bound) is refused under the option the
// user typed, first in the message, never under the internal field it overflowed.
// A legal-looking value whose run would integrate past max_integration_steps (2e7, some 30 s of
// the arm) is refused under the option typed, with the count, rather than run for minutes.
TEST(ExitStatusCli, ARunFinerThanItsIntegrationBudgetIsRefusedUnderItsOwnOption) {
  const struct {
    const char* arguments;
    const char* option;
  } cases[] = {
      {"reproduce --substeps 10000", "--substeps"},
      {"verify --closed-loop-step 1e-9", "--closed-loop-step"},
      {"verify --arm-sample-period 1e-9", "--arm-sample-period"},
      {"verify --problem double-integrator --sample-period 1e-9 --coverage-samples 0", "--sample-period"},
  };
  for (const auto& c : cases) {
    const Outcome r = mintime(c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(std::string("mintime: error: ") + c.option + " = ", 0), 0u) << c.arguments << "\n" << r.err;
    EXPECT_NE(r.err.find("integration steps"), std::string::npos) << r.err;
  }
}

// mintime itself faulting (a bug; here a SIGSEGV sent to it mid-run, as a fault would raise it)
// is an internal error, exit 70, with its one JSON object under --json: never a death by signal.
TEST(ExitStatusCli, ACrashOfMintimeItselfIsAnInternalErrorWithItsJson) {
  const std::string out = (scratch_dir() / "crash.json").string();
  const std::string command = "exec '" + std::string(MINTIME_CLI) + "' verify --json > '" + out + "' 2>/dev/null";
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // inside the verification (1.5 s)
  ::kill(pid, SIGSEGV);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 70);
  const nlohmann::json j = nlohmann::json::parse(read_file(out));
  EXPECT_EQ(j.at("error").at("class"), "internal");
  EXPECT_EQ(j.at("error").at("message"), "killed by signal 11 (SIGSEGV)");
}

TEST(ExitStatusCli, AValueThatOverflowsWhatIsDerivedFromItIsRefusedUnderItsOwnOption) {
  const std::string d = scratch_dir().string();
  const struct {
    std::string arguments;
    const char* option;
  } cases[] = {
      {"verify --v-max 1e308", "--v-max"},
      {"verify --problem double-integrator --v-min -1e308 --coverage-samples 0", "--v-min"},
      {"reproduce --v-max 1e308", "--v-max"},
      {"reproduce --noise --noise-bound 1e308", "--noise-bound"},
      {"reproduce --noise --noise-distribution gaussian --noise-sigma 1e200", "--noise-sigma"},
      {"verify --sweep --x1-min -1e308 --no-plot --output '" + d + "/x'", "--x1-min"},
      {"verify --sweep --x2-max 1e300 --no-plot --output '" + d + "/y'", "--x2-max"},
      {"verify --problem double-integrator --x1 1e6 --coverage-samples 0", "--x1"},
      {"solve --v-max 1e308", "--v-max"},
      {"solve --problem arm-acceleration --v-min -1e300", "--v-min"},
  };
  for (const auto& c : cases) {
    const Outcome r = mintime(c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(std::string("mintime: error: ") + c.option + " = ", 0), 0u) << c.arguments << "\n" << r.err;
  }
}

TEST(ExitStatusCli, MergeRefusesACorruptIndexNamingFileAndLine) {
  const std::string d = scratch_dir().string();
  ASSERT_EQ(mintime("verify --sweep --x1-points 2 --x2-points 2 --no-plot --shard 1/2 --output '" + d + "/c1'").status, 0);
  std::string csv = read_file(d + "/c1/sweep.csv");
  const std::size_t third = csv.find('\n', csv.find('\n', csv.find('\n') + 1) + 1);  // after the first row
  ASSERT_NE(third, std::string::npos);
  csv.replace(third + 1, csv.find(',', third + 1) - third - 1, "abc");
  std::ofstream(d + "/corrupt.csv") << csv;
  const Outcome r = mintime("merge --no-plot --output '" + d + "/cm' '" + d + "/corrupt.csv'");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("input 1 line 4"), std::string::npos) << r.err;
}

// What is not a sweep CSV is refused by its first bytes, quoted with every byte outside printable
// ASCII escaped, and nothing is written: /dev/zero, endless, after its first chunk; a binary file;
// a row of control bytes, never echoed raw; a directory, by what it is.
TEST(ExitStatusCli, MergeRefusesWhatIsNotASweepCsvByItsFirstBytesEscaped) {
  const std::string d = scratch_dir().string();
  const Outcome zeros = mintime("merge --no-plot --output '" + d + "/z' /dev/zero");
  EXPECT_EQ(zeros.status, 2) << zeros.err;
  EXPECT_NE(zeros.err.find("'/dev/zero': is not a mintime sweep CSV: it begins '\\x00\\x00"), std::string::npos)
      << zeros.err;
  std::ofstream(d + "/binary.dat") << "GIF89a\x01\xff\n";
  const Outcome binary = mintime("merge --no-plot --output '" + d + "/b' '" + d + "/binary.dat'");
  EXPECT_EQ(binary.status, 2) << binary.err;
  EXPECT_NE(binary.err.find("it begins 'GIF89a\\x01\\xff\\x0a'"), std::string::npos) << binary.err;
  ASSERT_EQ(mintime("verify --sweep --x1-points 2 --x2-points 2 --no-plot --output '" + d + "/s'").status, 0);
  std::string csv = read_file(d + "/s/sweep.csv");
  const std::size_t row = csv.find('\n', csv.find('\n') + 1) + 1;  // state 0's line
  csv.replace(row, csv.find(',', row) - row, "\x01\x1b[31m");
  std::ofstream(d + "/control.csv") << csv;
  const Outcome control = mintime("merge --no-plot --output '" + d + "/c' '" + d + "/control.csv'");
  EXPECT_EQ(control.status, 2) << control.err;
  EXPECT_NE(control.err.find("has '\\x01\\x1b[31m' where a whole number belongs"), std::string::npos) << control.err;
  EXPECT_EQ(control.err.find('\x1b'), std::string::npos) << "an escape byte echoed raw";
  const Outcome directory = mintime("merge --no-plot --output '" + d + "/e' '" + d + "/s'");
  EXPECT_EQ(directory.status, 2) << directory.err;
  EXPECT_NE(directory.err.find("'" + d + "/s': is a directory: give its sweep.csv"), std::string::npos) << directory.err;
  for (const char* output : {"/z", "/b", "/c", "/e"}) EXPECT_FALSE(std::filesystem::exists(d + output)) << output;
}

// Shards edited after the run: each corruption was merged to "pass" before; now exit 2 naming
// the file and line.
TEST(ExitStatusCli, MergeRefusesEveryCorruptionOfARow) {
  const std::string d = scratch_dir().string();
  ASSERT_EQ(mintime("verify --sweep --x1-points 3 --x2-points 3 --no-plot --shard 1/2 --output '" + d + "/k1'").status, 0);
  ASSERT_EQ(mintime("verify --sweep --x1-points 3 --x2-points 3 --no-plot --shard 2/2 --output '" + d + "/k2'").status, 0);
  const std::string good = read_file(d + "/k1/sweep.csv");
  // Line 3 is state 0, (-4, -2); its fields: index,i,j,x1,x2,T,..., verdict at 10, failed at 11,
  // then status/value pairs from 12.
  const std::size_t start = good.find('\n', good.find('\n') + 1) + 1, end = good.find('\n', start);
  const std::string row = good.substr(start, end - start);
  const auto field = [&](std::size_t k) {
    std::size_t a = 0;
    for (std::size_t i = 0; i < k; ++i) a = row.find(',', a) + 1;
    return std::pair{a, row.find(',', a) - a};
  };
  const auto with = [&](std::size_t k, const std::string& value) {
    std::string r = row;
    const auto [a, n] = field(k);
    r.replace(a, n, value);
    return r;
  };
  const struct {
    const char* what;
    std::string row;
  } corruptions[] = {
      {"cut mid-row", row.substr(0, row.size() / 2)},
      {"a value edited to abc", with(13, "abc")},
      {"a verdict edited to banana", with(10, "banana")},
      {"a status set to fail under a verdict of pass", with(12, "fail")},
      {"coordinates moved off the grid", with(3, "-3.5")},
      {"a negative closed-form time", with(5, "-1")},
  };
  for (const auto& c : corruptions) {
    std::string csv = good;
    csv.replace(start, end - start, c.row);
    std::ofstream(d + "/edited.csv") << csv;
    const Outcome r = mintime("merge --no-plot --output '" + d + "/em' '" + d + "/edited.csv' '" + d + "/k2/sweep.csv'");
    EXPECT_EQ(r.status, 2) << c.what << "\n" << r.err;
    EXPECT_NE(r.err.find("input 1 line 3"), std::string::npos) << c.what << "\n" << r.err;
  }
  // The unedited shards still merge.
  EXPECT_EQ(mintime("merge --no-plot --output '" + d + "/ok' '" + d + "/k1/sweep.csv' '" + d + "/k2/sweep.csv'").status, 0);
}

// Under --json stdout carries one JSON object on failure too: the class, the exit status, the
// message and, for bad input, the option, its value and the requirement; a parse error and an
// output error alike.
TEST(ExitStatusCli, JsonPrintsOneObjectOnFailureToo) {
  const struct {
    std::string arguments;
    int status;
    const char* error_class;
    const char* option;  // for bad input the option named; else null
  } cases[] = {
      {"verify --json --v-max 1e308", 2, "bad_input", "--v-max"},
      {"solve --json --intervals 0", 2, "bad_input", "--intervals"},
      {"merge --json /dev/zero", 2, "bad_input", "inputs"},
      {"solve --json --no-such-flag", 2, "bad_input", nullptr},
      {"solve --json --intervals 20 --csv /proc/no-such-dir/x.csv", 4, "output", nullptr},
  };
  for (const auto& c : cases) {
    const Outcome r = mintime(c.arguments);
    EXPECT_EQ(r.status, c.status) << c.arguments << "\n" << r.err;
    ASSERT_TRUE(nlohmann::json::accept(r.out)) << c.arguments << ": " << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "error") << c.arguments;
    EXPECT_EQ(j["error"]["class"], c.error_class) << c.arguments;
    EXPECT_EQ(j["error"]["exit_status"], c.status) << c.arguments;
    EXPECT_FALSE(j["error"]["message"].get<std::string>().empty()) << c.arguments;
    if (c.option) {
      EXPECT_EQ(j["error"]["option"], c.option) << c.arguments << ": " << r.out;
    }
  }
}

// Ipopt's own output goes to stderr: stdout under --json is JSON only (it was Ipopt's text, three
// times, for a bad options file, and the iteration log with --ipopt-print-level 3).
TEST(ExitStatusCli, IpoptWritesToStderrAndABadOptionsFileIsBadInput) {
  const std::string options = scratch_dir().string() + "/bad.opt";
  std::ofstream(options) << "nonsense_option 3\n";
  Outcome r = mintime("solve --json --ipopt-options '" + options + "'");
  EXPECT_EQ(r.status, 2) << r.err;
  ASSERT_TRUE(nlohmann::json::accept(r.out)) << r.out;  // the failure's JSON object, and nothing of Ipopt's
  EXPECT_EQ(nlohmann::json::parse(r.out)["error"]["option"], "--ipopt-options") << r.out;
  EXPECT_NE(r.err.find("--ipopt-options"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nonsense_option"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("nonsense_option"), r.err.rfind("nonsense_option")) << "said more than once:\n" << r.err;
  // The line Ipopt refuses is named, with its number, after lines it takes and comments.
  std::ofstream(options) << "# mine\nmax_iter 50  # fifty\n\ntol -5\n";
  r = mintime("solve --ipopt-options '" + options + "'");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--ipopt-options = '" + options + "' line 4: 'tol -5': Ipopt refuses it"), std::string::npos)
      << r.err;
  r = mintime("solve --json --intervals 10 --ipopt-print-level 3");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out.substr(0, 200);
  EXPECT_NE(r.err.find("Number of Iterations"), std::string::npos);  // the log is there, on stderr
}

TEST(ExitStatusCli, AShardThatVerifiesNothingIsNotAPass) {
  const std::string d = scratch_dir().string();
  const Outcome r =
      mintime("verify --sweep --x1-points 2 --x2-points 2 --shard 10/100 --no-plot --output '" + d + "/none'");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.out.find("verdict: unverified"), std::string::npos) << r.out;
}

}  // namespace
