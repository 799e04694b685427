#include "mintime/solve_report.hpp"

#include <cstdio>
#include <sstream>

#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"
#include "mintime/refinement_report.hpp"
#include "version.hpp"

namespace mintime {
namespace {

// A converged solve's figure; null for one that did not converge, which has none.
nlohmann::json if_converged(const SolveResult& r, double value) {
  return r.converged() ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json attempt_json(double guess, const SolveResult& r) {
  return {{"final_time_guess", guess},
          {"status", to_string(r.status)},
          {"solver_status", r.solver_status},
          {"direct_attempt_status", r.direct_attempt_status},
          {"final_time", if_converged(r, r.final_time)},
          {"iterations", r.iterations},
          {"feasibility_iterations", r.feasibility_iterations},
          {"regularized_iterations", r.regularized_iterations},
          {"analyses", r.analyses},
          {"reused_analyses", r.reused_analyses},
          {"factorizations", r.factorizations},
          {"solve_seconds", r.solve_seconds},
          {"linear_solver_fallback", r.linear_solver_fallback},
          {"max_violation", r.max_violation}};
}

}  // namespace

nlohmann::json switch_times_json(const SolveReport& report) {
  const SolveResult& r = report.run.result();
  nlohmann::json out = nlohmann::json::object();
  for (const SwitchingSignal& s : report.signals) {
    if (r.times.size() == 0) {
      out[s.name] = nlohmann::json::array();
      continue;
    }
    const Eigen::VectorXd values = s.is_path ? Eigen::VectorXd(r.path_values.col(s.column))
                                             : Eigen::VectorXd(r.controls.col(s.column));
    // Values within 1e-6 of zero are skipped: a bang-bang signal only changes sign at a switch.
    out[s.name] = sign_change_times(r.times, values, 1e-6);
  }
  return out;
}

nlohmann::json to_json(const SolveReport& report) {
  const SolveResult& r = report.run.result();
  nlohmann::json attempts = nlohmann::json::array();
  for (std::size_t i = 0; i < report.run.attempts.size(); ++i)
    attempts.push_back(attempt_json(report.run.final_time_guesses[i], report.run.attempts[i]));
  return {
      {"command", "solve"},
      {"problem", report.problem},
      {"method", std::string(to_string(report.mesh.method))},
      {"intervals", report.mesh.intervals},
      {"parameters", report.parameters},
      {"software", {{"mintime", mintime_version()}, {"eigen", eigen_version()}, {"compiler", compiler_version()}}},
      {"status", report.run.best >= 0 ? "converged" : to_string(r.status)},
      {"solver_status", r.solver_status},
      {"final_time", if_converged(r, r.final_time)},
      {"objective", if_converged(r, r.objective)},
      {"iterations", r.iterations},
      {"solve_seconds", r.solve_seconds},
      {"max_violation", r.max_violation},
      {"switch_times", switch_times_json(report)},
      {"attempts", attempts},
      {"refinement", report.refinement ? to_json(*report.refinement, {report.state_names, report.control_names})
                                       : nlohmann::json(nullptr)},
  };
}

std::string format_table(const SolveReport& report) {
  const SolveResult& r = report.run.result();
  std::ostringstream out;
  out << printf_string("mintime solve: %s, %s, %d intervals\n", report.problem.c_str(),
                       std::string(to_string(report.mesh.method)).c_str(), report.mesh.intervals);
  for (std::size_t i = 0; i < report.run.attempts.size(); ++i) {
    const SolveResult& a = report.run.attempts[i];
    const std::string tf = a.converged() ? printf_string("%.9f", a.final_time) : std::string("-");
    out << printf_string("  guess tf = %-8g %-28s tf = %-11s  %4d iterations  %8.1f ms%s\n",
                         report.run.final_time_guesses[i], a.solver_status.c_str(), tf.c_str(), a.iterations,
                         a.solve_seconds * 1e3, static_cast<int>(i) == report.run.best ? "  <- kept" : "");
  }
  if (report.run.best < 0) {
    out << "no attempt converged: the result is unverified\n";
    return out.str();
  }
  out << printf_string("final time   %.9f s\nmax violation %.2e\n", r.final_time, r.max_violation);
  // What a user should know of how the kept solve got there: a degenerate start or a fallback.
  if (r.iterations > 0 && r.regularized_iterations == r.iterations)
    out << "note: Ipopt regularized the KKT matrix at every iteration (a degenerate start?)\n";
  if (r.linear_solver_fallback)
    out << "note: the multifrontal solver's fronts grew past the limit; the solve was redone with MUMPS\n";
  const nlohmann::json switches = switch_times_json(report);
  for (const SwitchingSignal& s : report.signals) {
    out << "switches of " << s.name << ":";
    for (const auto& t : switches[s.name]) {
      out << printf_string(" %.6f", t.get<double>());
    }
    out << "\n";
  }
  if (report.refinement) out << format_refinement(*report.refinement, {report.state_names, report.control_names});
  return out.str();
}

std::string solution_csv(const SolveReport& report) {
  const SolveResult& r = report.run.result();
  std::string csv = "kind,t";
  for (const auto& n : report.state_names) csv.append(",").append(n);
  for (const auto& n : report.control_names) csv.append(",").append(n);
  for (const auto& n : report.path_names) csv.append(",").append(n);
  for (const auto& n : report.state_names) csv.append(",lambda_").append(n);
  csv += "\n";
  const std::size_t blanks_after_t = report.state_names.size() + report.control_names.size() + report.path_names.size();
  for (Eigen::Index p = 0; p < r.times.size(); ++p) {
    csv += r.is_node[static_cast<std::size_t>(p)] ? "node," : "midpoint,";
    csv += format_value(r.times(p));
    for (Eigen::Index i = 0; i < r.states.cols(); ++i) csv.append(",").append(format_value(r.states(p, i)));
    for (Eigen::Index j = 0; j < r.controls.cols(); ++j) csv.append(",").append(format_value(r.controls(p, j)));
    for (Eigen::Index j = 0; j < r.path_values.cols(); ++j) csv.append(",").append(format_value(r.path_values(p, j)));
    csv.append(report.state_names.size(), ',').append("\n");
  }
  for (Eigen::Index k = 0; k < r.costate_times.size(); ++k) {
    csv.append("costate,").append(format_value(r.costate_times(k))).append(blanks_after_t, ',');
    for (Eigen::Index i = 0; i < r.costates.cols(); ++i) csv.append(",").append(format_value(r.costates(k, i)));
    csv += "\n";
  }
  return csv;
}

}  // namespace mintime
