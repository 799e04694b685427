#include <cmath>
#include <cstdio>
#include <sstream>

#include "check_text.hpp"
#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/problem_verification.hpp"
#include "mintime/verification.hpp"
#include "version.hpp"

namespace mintime {

nlohmann::json to_json(const VerificationReport& r) {
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& j : r.joints) {
    for (const Check& c : j.checks) {
      nlohmann::json item = to_json(c);
      item["joint"] = j.joint;
      checks.push_back(item);
    }
    for (const Check& c : j.general_checks) {
      nlohmann::json item = to_json(c);
      item["joint"] = j.joint;
      item["verifier"] = to_string(Verifier::General);
      checks.push_back(item);
    }
  }
  for (const Check& c : r.shared_checks) checks.push_back(to_json(c));
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& j : r.joints)
    joints.push_back({{"joint", j.joint},
                      {"initial_state", {j.initial_state(0), j.initial_state(1)}},
                      {"closed_form_time", j.closed_form_time},
                      {"closed_form_switch_time", j.closed_form_switch_time}});
  const VerificationOptions& o = r.options;
  return {{"command", "verify"},
          {"verdict", to_string(r.verdict)},
          {"law", o.law.name},
          {"seed", o.seed},
          {"parameters",
           {{"m1", o.arm_case.arm.m1}, {"m2", o.arm_case.arm.m2}, {"l1", o.arm_case.arm.l1}, {"l2", o.arm_case.arm.l2},
            {"g", o.arm_case.arm.g}, {"start", {o.arm_case.start(0), o.arm_case.start(1)}},
            {"target", {o.arm_case.target(0), o.arm_case.target(1)}},
            {"bounds", {{"lower", o.bounds.lower}, {"upper", o.bounds.upper}}},
            {"closed_loop_step", o.closed_loop_step}, {"arm_sample_period", o.arm_sample_period},
            {"trapezoidal_meshes", o.trapezoidal_meshes}, {"hermite_simpson_intervals", o.hermite_simpson_intervals},
            {"hjb_grid", o.hjb_grid}}},
          {"software", {{"mintime", mintime_version()}, {"eigen", eigen_version()}, {"compiler", compiler_version()}}},
          {"joints", joints},
          {"checks", checks}};
}

std::string format_table(const VerificationReport& r) {
  std::ostringstream out;
  out << printf_string("mintime verify: law %s, |v| in [%g, %g], seed %llu\n", r.options.law.name.c_str(),
                       r.options.bounds.lower, r.options.bounds.upper, static_cast<unsigned long long>(r.options.seed));
  const auto row = [&](const std::string& joint, const Check& c) {
    out << printf_string(
        "  %-6s %-40s %-10s %11s  tol %-11s %s\n", joint.c_str(), c.name.c_str(), to_string(c.status).c_str(),
        std::isfinite(c.value) ? printf_string("%+.3e", c.value).c_str() : "-",
        std::isfinite(c.tolerance) ? printf_string("%.4g", c.tolerance).c_str() : "-", c.detail.c_str());
  };
  for (const auto& j : r.joints) {
    out << printf_string("joint %d: e0 = %.6f rad, closed form T = %.6f s, switch at %.6f s\n", j.joint,
                         j.initial_state(0), j.closed_form_time, j.closed_form_switch_time);
    for (const Check& c : j.checks) row("theta" + std::to_string(j.joint), c);
    for (const Check& c : j.general_checks) row("theta" + std::to_string(j.joint), c);
  }
  for (const Check& c : r.shared_checks) row("both", c);
  out << "verdict: " << to_string(r.verdict) << "\n";
  return out.str();
}

std::string markdown_report(const VerificationReport& r) {
  const VerificationOptions& o = r.options;
  std::ostringstream out;
  out << "# mintime verify: " << to_string(r.verdict) << "\n\n";
  out << "Law under test: `" << o.law.name << "`. Arm m1 = " << o.arm_case.arm.m1 << " kg, m2 = " << o.arm_case.arm.m2
      << " kg, l1 = " << o.arm_case.arm.l1 << " m, l2 = " << o.arm_case.arm.l2 << " m, g = " << o.arm_case.arm.g
      << " m/s², " << to_string(o.arm_case.coriolis) << " Coriolis; v in [" << o.bounds.lower << ", " << o.bounds.upper
      << "] rad/s². mintime " << mintime_version() << ", Eigen " << eigen_version() << ", " << compiler_version()
      << ". Random draws from seed " << o.seed << ".\n\n";
  const auto table = [&](const std::string& heading, const std::vector<Check>& checks) {
    out << "## " << heading << "\n\n" << markdown_table(checks) << "\n";
  };
  for (const auto& j : r.joints)
    table(printf_string("Joint %d: e0 = %.6f rad, closed form T = %.6f s", j.joint, j.initial_state(0),
                        j.closed_form_time) +
              printf_string(", switch at %.6f s", j.closed_form_switch_time),
          j.checks);
  for (const auto& j : r.joints)
    if (!j.general_checks.empty())
      table(printf_string("Joint %d: the general verifier on its double integrator", j.joint), j.general_checks);
  table("Shared", r.shared_checks);
  return out.str();
}

namespace {

// The coverage states as a Markdown table, failing first (ProblemVerification::coverage_states).
std::string coverage_markdown(const ProblemVerification& r) {
  std::ostringstream out;
  out << "\n## Coverage\n\n" << r.coverage << ".\n";
  if (r.coverage_states.empty()) return out.str();
  const auto time = [](const std::optional<double>& t) { return t ? printf_string("%.6f", *t) : std::string("never"); };
  out << "\n| status | x0 | law arrives, s | optimum arrives, s | gap, s | tolerance, s | why |\n"
         "|---|---|---|---|---|---|---|\n";
  for (const CoverageState& s : r.coverage_states)
    out << "| " << to_string(s.status) << " | " << detail::format_state(s.x0) << " | " << time(s.law_arrival) << " | "
        << time(s.optimum_arrival) << " | " << (std::isfinite(s.gap) ? printf_string("%+.3e", s.gap) : "-") << " | "
        << printf_string("%.4g", s.tolerance) << " | " << s.reason << " |\n";
  return out.str();
}

}  // namespace

std::string markdown_report(const ProblemVerification& r, const std::string& law_note) {
  std::ostringstream out;
  out << "# mintime verify: " << to_string(r.verdict) << "\n\nProblem `" << r.problem_name << "`, law under test `"
      << r.law_name << "`" << (law_note.empty() ? "" : " (" + law_note + ")") << ". Random draws from seed "
      << r.options.seed << ". mintime " << mintime_version() << ", Eigen " << eigen_version() << ", "
      << compiler_version() << ".\n\n```\n"
      << format_table(r) << "```\n\n## Checks\n\n"
      << markdown_table(r.checks) << coverage_markdown(r);
  return out.str();
}

}  // namespace mintime
