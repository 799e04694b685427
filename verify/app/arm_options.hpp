#pragma once
// Command-line options shared by the subcommands: the arm's case, and the bounds on v.

#include <CLI/CLI.hpp>
#include <array>
#include <initializer_list>
#include <string>
#include <vector>

#include "mintime/arm_parameters.hpp"
#include "mintime/double_integrator.hpp"
#include "mintime/paper_case.hpp"

namespace mintime::cli {

/// The arm and its start and target, as typed on the command line.
struct ArmArguments {
  ArmParameters arm = paper::arm();
  std::array<std::string, 4> angles = {"-pi/3", "pi/2", "pi/2", "-pi/2"};
};

/// The validated values.
struct ArmCaseValues {
  ArmParameters arm;
  Eigen::Vector2d start;
  Eigen::Vector2d target;
};

/// Adds --m1 --m2 --l1 --l2 --g and --theta{1,2}-{start,target}.
void add_arm_options(CLI::App& command, ArmArguments& arguments);

/// Checks each value under its flag's name (InvalidInput) and parses the angles.
ArmCaseValues to_values(const ArmArguments& arguments);

/// The items of a comma-separated list, each non-empty and without white space ("1,", " 1" and
/// "" are refused); InvalidInput naming `flag` otherwise.
std::vector<std::string> list_items(const std::string& flag, const std::string& text);

/// Accepts digits only: a seed (CLI11 would wrap "-1" to 2^64 - 1 for an unsigned option).
CLI::Validator whole_number();

/// The bounds given by --v-min and --v-max, validated by the library under those names.
ControlBounds checked_bounds(double v_min, double v_max);

}  // namespace mintime::cli
