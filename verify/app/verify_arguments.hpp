#pragma once
// The arguments of `mintime verify`, shared by the paper's case (verify_command.cpp) and the
// general problems of --problem (verify_problem_command.cpp).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "arm_options.hpp"
#include "commands.hpp"
#include "mintime/problem_verification.hpp"
#include "mintime/sweep.hpp"
#include "mintime/verification.hpp"

namespace mintime::cli {

/// Everything `mintime verify` accepts, as typed.
struct VerifyArguments {
  std::string law = "switching-curve";
  std::string law_library;
  ArmArguments arm;
  CoriolisModel coriolis = CoriolisModel::EulerLagrange;
  VerificationOptions options;
  std::string meshes = "50,100,200,400";
  bool no_torque_budget = false;
  bool json = false;
  std::string report;
  // --sweep
  bool sweep = false;
  SweepGrid grid;
  std::string shard = "1/1";
  std::string output = "sweep";
  unsigned workers = 0;
  double state_seconds = 300.0;
  bool no_plot = false;
  // --problem other than the paper's case
  std::string problem = "paper";
  std::string x1 = "-5pi/6";
  double x2 = 0.0;
  double tau1_max = 30.0, tau2_max = 30.0;
  ProblemVerificationOptions general;
  std::string sample_lower, sample_upper;
  int sweep_points = 11;   ///< --problem --sweep: grid points per state component
  int sweep_samples = 0;   ///< --problem --sweep: seeded states instead of a grid
  bool list_checks = false;
};

/// The --meshes sequence: whole numbers, each twice the last; InvalidInput naming --meshes.
std::vector<int> parse_meshes(const std::string& text);

/// Adds --problem and the options only it uses to `verify`.
void add_problem_verify_options(CLI::App& command, VerifyArguments& arguments);

/// `mintime verify --problem NAME` for NAME other than "paper": the general verifier.
/// The context's law, when it has one, replaces --law.
int run_problem_verify(const VerifyArguments& arguments, const CLI::App& command, CommandContext& context);

/// Throws InvalidInput naming the first option given that only --problem uses (the paper's case).
void refuse_general_options(const CLI::App& command);

}  // namespace mintime::cli
