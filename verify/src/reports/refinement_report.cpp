#include "mintime/refinement_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "mintime/printf_string.hpp"

namespace mintime {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json structure_json(const ArcStructure& s, const RefinementNames& names) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t j = 0; j < s.controls.size() && j < names.controls.size(); ++j) {
    nlohmann::json arcs = nlohmann::json::array();
    for (const ControlArc& a : s.controls[j].arcs) arcs.push_back({{"kind", to_string(a.kind)}, {"start", a.start}, {"end", a.end}});
    nlohmann::json switches = nlohmann::json::array();
    for (const SwitchBracket& b : s.controls[j].switches)
      switches.push_back({{"earliest", b.earliest}, {"latest", b.latest}, {"estimate", b.estimate}});
    out[names.controls[j]] = {{"arcs", arcs}, {"switches", switches}};
  }
  return out;
}

nlohmann::json certificate_json(const PontryaginCertificate& c, const RefinementNames& names) {
  nlohmann::json conditions = nlohmann::json::array();
  for (const CertificateCondition& k : c.conditions)
    conditions.push_back({{"name", k.name},
                          {"passed", k.passed},
                          {"value", number(k.value)},
                          {"tolerance", number(k.tolerance)},
                          {"tolerance_source", k.tolerance_source},
                          {"detail", k.detail}});
  nlohmann::json missing = nlohmann::json::array();
  for (const MissingSwitch& m : c.missing_switches)
    missing.push_back({{"control", names.controls.at(static_cast<std::size_t>(m.control))}, {"time", m.time}});
  return {{"passed", c.passed()}, {"conditions", conditions}, {"missing_switches", missing}};
}

}  // namespace

nlohmann::json to_json(const RefinementResult& r, const RefinementNames& names) {
  const bool refined = r.status == RefinementStatus::Refined;
  nlohmann::json out = {{"status", to_string(r.status)},
                        {"reason", r.reason},
                        {"collocation_final_time", r.collocation_final_time},
                        {"seconds", r.seconds},
                        {"structure", structure_json(r.structure, names)}};
  if (!refined) {
    for (const char* field : {"final_time", "final_time_change", "switch_times", "arcs", "terminal_defect",
                              "integrator_error", "final_time_error", "terminal_multipliers", "certificate"})
      out[field] = nullptr;
    out["iterations"] = r.iterations;
    out["solver_status"] = r.solver_status;
    return out;
  }
  nlohmann::json switches = nlohmann::json::object();
  for (std::size_t j = 0; j < r.switch_times.size() && j < names.controls.size(); ++j) switches[names.controls[j]] = r.switch_times[j];
  nlohmann::json arcs = nlohmann::json::array();
  for (std::size_t k = 0; k < r.trajectory.arcs.size(); ++k) {
    const BangBangArc& a = r.trajectory.arcs[k];
    nlohmann::json control = nlohmann::json::object();
    for (std::size_t j = 0; j < names.controls.size(); ++j) control[names.controls[j]] = a.control(static_cast<Eigen::Index>(j));
    arcs.push_back({{"start", r.trajectory.arc_start(k)}, {"duration", a.duration}, {"steps", a.steps}, {"control", control}});
  }
  nlohmann::json multipliers = nlohmann::json::object();
  for (std::size_t i = 0; i < names.states.size(); ++i) multipliers[names.states[i]] = r.terminal_multipliers(static_cast<Eigen::Index>(i));
  out["final_time"] = r.final_time;
  out["final_time_change"] = r.final_time - r.collocation_final_time;
  out["switch_times"] = switches;
  out["arcs"] = arcs;
  out["terminal_defect"] = r.terminal_defect;
  out["integrator_error"] = r.integrator_error;
  out["final_time_error"] = r.final_time_error;
  out["terminal_multipliers"] = multipliers;
  out["iterations"] = r.iterations;
  out["solves"] = r.solves;
  out["removed_arcs"] = r.removed_arcs;
  out["solver_status"] = r.solver_status;
  out["certificate"] = certificate_json(r.certificate, names);
  return out;
}

std::string format_refinement(const RefinementResult& r, const RefinementNames& names) {
  std::ostringstream out;
  if (r.status != RefinementStatus::Refined) {
    out << "refinement: " << to_string(r.status) << ": " << r.reason << "\n";
    out << printf_string("  the collocation result stands: tf = %.9f s\n", r.collocation_final_time);
    return out.str();
  }
  out << printf_string("refined final time %.15f s (%+.3e from collocation; integrator error worth %.1e s)\n",
                       r.final_time, r.final_time - r.collocation_final_time, r.final_time_error);
  for (std::size_t j = 0; j < r.switch_times.size() && j < names.controls.size(); ++j) {
    out << "  refined switches of " << names.controls[j] << ":";
    for (const double t : r.switch_times[j]) {
      out << printf_string(" %.15f", t);
    }
    out << "\n";
  }
  out << printf_string(
      "  %zu arcs (%d removed), terminal defect %.1e, integrator error %.1e, %d Ipopt iterations in %d "
      "solve(s), %.1f ms\n",
      r.trajectory.arcs.size(), r.removed_arcs, r.terminal_defect, r.integrator_error, r.iterations, r.solves,
      r.seconds * 1e3);
  out << "  Pontryagin certificate: " << (r.certificate.passed() ? "pass" : "FAIL") << "\n";
  for (const CertificateCondition& c : r.certificate.conditions) {
    out << printf_string("    %-18s %-5s %10.3e  tol %-8.3g %s\n", c.name.c_str(), c.passed ? "pass" : "fail", c.value,
                         c.tolerance, c.detail.c_str());
  }
  return out.str();
}

}  // namespace mintime
