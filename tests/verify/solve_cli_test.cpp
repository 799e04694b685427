// `mintime solve` end to end: JSON fields, the closed-form figures, solver failure and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <vector>

#include "cli_runner.hpp"

namespace {

using mintime::testing::expect_bad_input;
using mintime::testing::mintime;
using mintime::testing::Outcome;
using mintime::testing::read_file;
using mintime::testing::scratch_dir;

const double t2_closed = 2.0 * std::sqrt(std::numbers::pi);

TEST(SolveCli, DoubleIntegratorJsonHasTheIssueFields) {
  // From (π, 0): tf = 2√π; trapezoidal at N = 100 within 2T/N², one switch near √π.
  const Outcome r = mintime("solve --problem double-integrator --x1 pi --method trapezoidal --intervals 100 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* field : {"status", "final_time", "iterations", "solve_seconds", "max_violation", "switch_times"})
    EXPECT_TRUE(j.contains(field)) << field;
  EXPECT_EQ(j["status"], "converged");
  EXPECT_NEAR(j["final_time"].get<double>(), t2_closed, 2 * t2_closed / 1e4);
  ASSERT_EQ(j["switch_times"]["u"].size(), 1u);
  EXPECT_NEAR(j["switch_times"]["u"][0].get<double>(), t2_closed / 2, t2_closed / 100);
}

TEST(SolveCli, JsonCountsTheLinearSolversWork) {
  // With mintime's multifrontal solver (the default): one symbolic analysis of the KKT pattern
  // at least, and a factorization per iteration at least (more where Ipopt corrects the
  // inertia); through MUMPS neither is counted. Per attempt (the double integrator makes one).
  const Outcome ours = mintime("solve --intervals 40 --json");
  ASSERT_EQ(ours.status, 0) << ours.err;
  const auto j = nlohmann::json::parse(ours.out)["attempts"][0];
  EXPECT_GE(j["analyses"].get<int>(), 1);
  EXPECT_LE(j["reused_analyses"].get<int>(), j["analyses"].get<int>());
  EXPECT_GE(j["factorizations"].get<int>(), j["iterations"].get<int>());
  const Outcome mumps = mintime("solve --intervals 40 --linear-solver mumps --json");
  ASSERT_EQ(mumps.status, 0) << mumps.err;
  const auto k = nlohmann::json::parse(mumps.out)["attempts"][0];
  EXPECT_EQ(k["analyses"].get<int>(), 0);
  EXPECT_EQ(k["factorizations"].get<int>(), 0);
}

// A collocation optimum is local: from this state of the torque-limited arm, Hermite-Simpson
// from tf = 2 ends 10 % above the best of the four default starts, which solve runs and reports
// by default where there is no closed form.
TEST(SolveCli, ProblemsWithoutAClosedFormStartFromSeveralGuessesByDefault) {
  const std::string state =
      "solve --problem arm-torque --method hermite-simpson --theta1-start=2.006094 --theta2-start=2.286982 "
      "--theta1-target=-1.392222 --theta2-target=-0.532208 --json";
  const Outcome best = mintime(state);
  ASSERT_EQ(best.status, 0) << best.err;
  const auto j = nlohmann::json::parse(best.out);
  ASSERT_EQ(j["attempts"].size(), 4u);
  std::vector<double> guesses;
  double least = 1e300;
  for (const auto& a : j["attempts"]) {
    guesses.push_back(a["final_time_guess"].get<double>());
    if (a["status"] == "converged") least = std::min(least, a["final_time"].get<double>());
  }
  EXPECT_EQ(guesses, (std::vector<double>{1.0, 0.5, 0.25, 2.0}));
  EXPECT_EQ(j["final_time"].get<double>(), least);
  const Outcome one = mintime(state + " --tf-guess 2");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_GT(nlohmann::json::parse(one.out)["final_time"].get<double>(), 1.05 * least);  // a local optimum
}

TEST(SolveCli, HermiteSimpsonAtFiftyIntervalsIsWithin1e5) {
  const Outcome r = mintime("solve --x1 pi --method hermite-simpson --intervals 50 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["final_time"].get<double>(), t2_closed, 1e-5);
}

TEST(SolveCli, ArmAccelerationJointTwo) {
  const Outcome r = mintime("solve --problem arm-acceleration --joints 2 --method hermite-simpson --intervals 50 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["final_time"].get<double>(), t2_closed, 1e-5);
  EXPECT_EQ(j["switch_times"]["theta2_ddot"].size(), 1u);
}

TEST(SolveCli, InfeasibleExitsThreeNamingIpoptsStatus) {
  // The minimum is 3.545 s; no trajectory reaches the origin by tf_max = 2.
  const Outcome r = mintime("solve --x1 pi --tf-max 2 --json");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("Infeasible_Problem_Detected"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_EQ(j["solver_status"], "Infeasible_Problem_Detected");
}

TEST(SolveCli, CsvOnlyWhenConverged) {
  const auto good = scratch_dir() / "good.csv", bad = scratch_dir() / "bad.csv";
  ASSERT_EQ(mintime("solve --intervals 20 --csv '" + good.string() + "'").status, 0);
  const std::string text = read_file(good);
  EXPECT_EQ(text.substr(0, text.find('\n')), "kind,t,x1,x2,u,lambda_x1,lambda_x2");
  EXPECT_NE(text.find("\ncostate,"), std::string::npos);
  EXPECT_EQ(mintime("solve --tf-max 2 --csv '" + bad.string() + "'").status, 3);
  EXPECT_FALSE(std::filesystem::exists(bad));
}

TEST(SolveCli, RefineGivesTheDoubleIntegratorToRounding) {
  // Refined from Hermite–Simpson at N = 20: tf = 2√π and the switch at √π to 1e-12 (the arc NLP's
  // tolerance is 1e-13 and the arcs are integrated exactly), the certificate passes, exit 0.
  const Outcome r = mintime("solve --x1 pi --method hermite-simpson --intervals 20 --refine --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& f = j["refinement"];
  EXPECT_EQ(f["status"], "refined");
  EXPECT_NEAR(f["final_time"].get<double>(), t2_closed, 1e-12);
  ASSERT_EQ(f["switch_times"]["u"].size(), 1u);
  EXPECT_NEAR(f["switch_times"]["u"][0].get<double>(), t2_closed / 2, 1e-12);
  EXPECT_EQ(f["certificate"]["passed"], true);
  for (const char* field : {"terminal_defect", "integrator_error", "final_time_error", "iterations", "seconds",
                            "arcs", "terminal_multipliers", "structure", "collocation_final_time"})
    EXPECT_TRUE(f.contains(field) && !f[field].is_null()) << field;
  EXPECT_DOUBLE_EQ(f["collocation_final_time"].get<double>(), j["final_time"].get<double>());
  // Without --refine there is none.
  EXPECT_TRUE(nlohmann::json::parse(mintime("solve --x1 pi --intervals 20 --json").out)["refinement"].is_null());
}

TEST(SolveCli, RefineAgreesOnTheTorqueLimitedArmFromTwoMeshes) {
  // tf and switches of the torque-limited arm refined from trapezoidal N = 50 and Hermite–Simpson
  // N = 100 (each the best of three tf guesses) agree to 1e-10.
  std::vector<nlohmann::json> refined;
  for (const char* mesh : {"--method trapezoidal --intervals 50", "--method hermite-simpson --intervals 100"}) {
    const Outcome r = mintime(std::string("solve --problem arm-torque --tf-guess 0.5,1,2 --refine --json ") + mesh);
    ASSERT_EQ(r.status, 0) << r.err;
    refined.push_back(nlohmann::json::parse(r.out)["refinement"]);
    EXPECT_EQ(refined.back()["certificate"]["passed"], true) << mesh;
  }
  EXPECT_NEAR(refined[0]["final_time"].get<double>(), refined[1]["final_time"].get<double>(), 1e-10);
  for (const char* control : {"tau1", "tau2"})
    for (std::size_t s = 0; s < refined[0]["switch_times"][control].size(); ++s)
      EXPECT_NEAR(refined[0]["switch_times"][control][s].get<double>(),
                  refined[1]["switch_times"][control][s].get<double>(), 1e-10)
          << control;
}

TEST(SolveCli, RefineDeclinesTheDubinsCarsSingularArc) {
  // Exit 3 with the reason; the JSON keeps collocation's tf (2 + atan(4/3) within 1e-5) and says
  // the refinement did not apply.
  const Outcome r = mintime("solve --problem dubins-car --method hermite-simpson --intervals 40 --refine --json");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("does not apply: an interior (singular or smooth) arc"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_NEAR(j["final_time"].get<double>(), 2.0 + std::atan(4.0 / 3.0), 1e-5);
  EXPECT_EQ(j["refinement"]["status"], "not-applicable");
  EXPECT_TRUE(j["refinement"]["final_time"].is_null());
  EXPECT_EQ(j["refinement"]["structure"]["omega"]["arcs"][1]["kind"], "interior");
}

TEST(SolveCli, BadInputExitsTwoNamingTheOption) {
  expect_bad_input("solve",
                   {{"--intervals 0", "--intervals"}, {"--tf-guess -1", "--tf-guess"},
                    {"--tf-guess 1,abc", "--tf-guess"}, {"--problem bogus", "--problem"},
                    {"--x1 nan", "--x1"}, {"--v-max 0", "--v-max"},
                    {"--problem arm-torque --tau1-max -5", "--tau1-max"},
                    {"--problem arm-torque --m2 0", "--m2"}, {"--tf-guess 200", "--tf-guess"},
                    {"--mu-oracle fastest", "--mu-oracle"}, {"--linear-solver ma57", "--linear-solver"},
                    {"--ipopt-options /nonexistent/ipopt.opt", "--ipopt-options"},
                    {"--bound-relax-factor -1", "--bound-relax-factor"},
                    {"--problem dubins-car --turning-rate-max 0", "--turning-rate-max"},
                    {"--problem dubins-car --target-x nan", "--target-x"}});
}

TEST(SolveCli, IpoptOptionsFileReachesIpopt) {
  // max_iter 0 from the file: the solve stops at its guess and exits 3 (not converged).
  const auto file = scratch_dir() / "ipopt-options.txt";
  std::ofstream(file) << "max_iter 0\n";
  EXPECT_EQ(mintime("solve --intervals 20 --start direct --ipopt-options '" + file.string() + "'").status, 3);
  EXPECT_EQ(mintime("solve --intervals 20 --mu-oracle quality-function").status, 0);
}

TEST(SolveCli, EitherLinearSolverGivesTheSameFinalTime) {
  // The double integrator from (π, 0) at N = 20: the same optimum through MUMPS as through the
  // default multifrontal solver, to the 7 digits the table prints.
  const Outcome ours = mintime("solve --intervals 20");
  const Outcome theirs = mintime("solve --intervals 20 --linear-solver mumps");
  ASSERT_EQ(ours.status, 0) << ours.err;
  ASSERT_EQ(theirs.status, 0) << theirs.err;
  const auto final_time_line = [](const std::string& out) {
    const std::size_t at = out.find("final time");
    return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
  };
  EXPECT_FALSE(final_time_line(ours.out).empty()) << ours.out;
  EXPECT_EQ(final_time_line(ours.out), final_time_line(theirs.out));
}

}  // namespace

namespace {

// Ipopt's timer calls resolve to the executable's own getrusage (verify/app/cached_getrusage.hpp)
// only if the executable exports a definition of it: without one they reach glibc's system call.
TEST(SolveCli, TheExecutableDefinesTheGetrusageIpoptsTimersCall) {
  const auto listing = mintime::testing::scratch_dir() / "dynamic-symbols";
  const std::string command =
      std::string("nm -D --defined-only '") + MINTIME_CLI + "' >'" + listing.string() + "' 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::istringstream symbols(mintime::testing::read_file(listing));
  bool defined = false;
  for (std::string address, kind, name; symbols >> address >> kind >> name;) defined |= name == "getrusage";
  EXPECT_TRUE(defined) << "no getrusage among the executable's exported definitions";
}

}  // namespace
