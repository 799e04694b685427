#include "arm_options.hpp"

#include "angle_parse.hpp"
#include "flag_names.hpp"
#include "mintime/error.hpp"
#include "mintime/request_options.hpp"
#include "request_options_cli.hpp"

namespace mintime::cli {

void add_arm_options(CLI::App& cmd, ArmArguments& a) {
  cmd.add_option("--m1", a.arm.m1, "mass at the elbow, kg")->capture_default_str();
  cmd.add_option("--m2", a.arm.m2, "mass at the end effector, kg")->capture_default_str();
  cmd.add_option("--l1", a.arm.l1, "length of link 1, m")->capture_default_str();
  cmd.add_option("--l2", a.arm.l2, "length of link 2, m")->capture_default_str();
  cmd.add_option("--g", a.arm.g, "gravity, m/s^2 (0: horizontal arm)")->capture_default_str();
  const char* names[] = {"--theta1-start", "--theta2-start", "--theta1-target", "--theta2-target"};
  for (std::size_t k = 0; k < 4; ++k)
    cmd.add_option(names[k], a.angles[k], "rad, a number or a multiple of pi such as -pi/3")
        ->capture_default_str();
}

ArmCaseValues to_values(const ArmArguments& a) {
  under_flags([&] { require_arm_scales(a.arm); });
  // Parsed one at a time: a throw inside an Eigen comma initializer trips its assertion.
  const double theta1_start = parse_angle("--theta1-start", a.angles[0]);
  const double theta2_start = parse_angle("--theta2-start", a.angles[1]);
  const double theta1_target = parse_angle("--theta1-target", a.angles[2]);
  const double theta2_target = parse_angle("--theta2-target", a.angles[3]);
  const Eigen::Vector2d start(theta1_start, theta2_start), target(theta1_target, theta2_target);
  under_flags([&] { require_angle_scales(start, target); });
  return {a.arm, start, target};
}

ControlBounds checked_bounds(double v_min, double v_max) {
  const ControlBounds bounds{v_min, v_max};
  validate_under_flags({{"lower", "--v-min"}, {"upper", "--v-max"}}, [&] { validate(bounds); });
  return bounds;
}

CLI::Validator whole_number() {
  return CLI::Validator(
      [](std::string& value) {
        return !value.empty() && value.size() <= 19 && value.find_first_not_of("0123456789") == std::string::npos
                   ? std::string()
                   : std::string("must be a whole number from 0 to 9999999999999999999");
      },
      "");
}

std::vector<std::string> list_items(const std::string& flag, const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (items.back().empty() || items.back().find_first_of(" \t\n") != std::string::npos)
      throw InvalidInput(flag, "'" + text + "'", "must be values separated by single commas, without spaces");
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

}  // namespace mintime::cli
