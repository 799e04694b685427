#include "verify_outcome_wire.hpp"

#include "check_text.hpp"
#include "mintime/error.hpp"

namespace mintime::detail {
namespace {

using json = nlohmann::json;

json checks_json(const std::vector<Check>& checks) {
  json a = json::array();
  for (const Check& c : checks) a.push_back(to_json(c));
  return a;
}

std::vector<Check> checks_from(const json& a) {
  std::vector<Check> checks;
  for (const json& c : a) checks.push_back(check_from_json(c));
  return checks;
}

json numbers_json(const double* v, Eigen::Index size) {
  json a = json::array();
  for (Eigen::Index k = 0; k < size; ++k) a.push_back(exact_json(v[k]));
  return a;
}

json vector_json(const Eigen::VectorXd& v) { return numbers_json(v.data(), v.size()); }

Eigen::VectorXd vector_from(const json& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (std::size_t k = 0; k < a.size(); ++k) v(static_cast<Eigen::Index>(k)) = exact_number(a[k], "outcome");
  return v;
}

// Column-major, as Eigen stores it.
json matrix_json(const Eigen::MatrixXd& m) {
  return {{"rows", m.rows()}, {"cols", m.cols()}, {"data", numbers_json(m.data(), m.size())}};
}

Eigen::MatrixXd matrix_from(const json& j) {
  const Eigen::VectorXd data = vector_from(j.at("data"));
  const auto rows = j.at("rows").get<Eigen::Index>(), cols = j.at("cols").get<Eigen::Index>();
  if (rows * cols != data.size()) throw NumericalFailure("a matrix of the law host's outcome is malformed");
  return Eigen::Map<const Eigen::MatrixXd>(data.data(), rows, cols);
}

json optional_json(const std::optional<double>& v) { return v ? exact_json(*v) : json(nullptr); }

std::optional<double> optional_from(const json& j) {
  return j.is_null() ? std::nullopt : std::optional<double>(exact_number(j, "outcome"));
}

json paper_json(const VerificationReport& r) {
  json joints = json::array();
  for (const JointVerification& j : r.joints)
    joints.push_back({{"joint", j.joint},
                      {"initial_state", vector_json(j.initial_state)},
                      {"closed_form_time", exact_json(j.closed_form_time)},
                      {"closed_form_switch_time", exact_json(j.closed_form_switch_time)},
                      {"checks", checks_json(j.checks)},
                      {"general_checks", checks_json(j.general_checks)}});
  return {{"law", r.options.law.name}, {"joints", joints}, {"shared_checks", checks_json(r.shared_checks)},
          {"verdict", to_string(r.verdict)}};
}

// The report, its options the request's as the host validated them (the law by name only).
VerificationReport paper_from(const json& j, const VerifyRequest& request) {
  VerificationReport r{request.paper, {}, checks_from(j.at("shared_checks")), parse_check_status(j.at("verdict"))};
  r.options.law = {j.at("law").get<std::string>(), {}, {}};
  r.options.torque_budget = !request.no_torque_budget;
  for (const json& joint : j.at("joints"))
    r.joints.push_back({joint.at("joint").get<int>(), vector_from(joint.at("initial_state")),
                        exact_number(joint.at("closed_form_time"), "outcome"),
                        exact_number(joint.at("closed_form_switch_time"), "outcome"),
                        checks_from(joint.at("checks")), checks_from(joint.at("general_checks"))});
  return r;
}

json options_json(const ProblemVerificationOptions& o) {
  return {{"sample_period", exact_json(o.closed_loop.sample_period)},
          {"substeps", o.closed_loop.substeps},
          {"horizon", exact_json(o.closed_loop.horizon)},
          {"trapezoidal_meshes", o.optimum.trapezoidal_meshes},
          {"hermite_simpson_intervals", o.optimum.hermite_simpson_intervals},
          {"final_time_factors", numbers_json(o.optimum.final_time_factors.data(),
                                              static_cast<Eigen::Index>(o.optimum.final_time_factors.size()))},
          {"gap_tolerance", exact_json(o.gap_tolerance)},
          {"sample_lower", vector_json(o.sample_lower)},
          {"sample_upper", vector_json(o.sample_upper)},
          {"coverage_samples", o.coverage_samples},
          {"hjb_samples", o.hjb_samples},
          {"seed", o.seed}};
}

ProblemVerificationOptions options_from(const json& j, ProblemVerificationOptions o) {
  o.closed_loop.sample_period = exact_number(j.at("sample_period"), "outcome");
  o.closed_loop.substeps = j.at("substeps").get<int>();
  o.closed_loop.horizon = exact_number(j.at("horizon"), "outcome");
  o.optimum.trapezoidal_meshes = j.at("trapezoidal_meshes").get<std::vector<int>>();
  o.optimum.hermite_simpson_intervals = j.at("hermite_simpson_intervals").get<int>();
  const Eigen::VectorXd factors = vector_from(j.at("final_time_factors"));
  o.optimum.final_time_factors.assign(factors.data(), factors.data() + factors.size());
  o.gap_tolerance = exact_number(j.at("gap_tolerance"), "outcome");
  o.sample_lower = vector_from(j.at("sample_lower"));
  o.sample_upper = vector_from(j.at("sample_upper"));
  o.coverage_samples = j.at("coverage_samples").get<int>();
  o.hjb_samples = j.at("hjb_samples").get<int>();
  o.seed = j.at("seed").get<std::uint64_t>();
  return o;
}

json coverage_json(const std::vector<CoverageState>& states) {
  json a = json::array();
  for (const CoverageState& s : states)
    a.push_back({{"x0", vector_json(s.x0)}, {"law_arrival", optional_json(s.law_arrival)},
                 {"optimum_arrival", optional_json(s.optimum_arrival)}, {"gap", exact_json(s.gap)},
                 {"tolerance", exact_json(s.tolerance)}, {"status", to_string(s.status)}, {"reason", s.reason}});
  return a;
}

std::vector<CoverageState> coverage_from(const json& a) {
  std::vector<CoverageState> states;
  for (const json& s : a)
    states.push_back({vector_from(s.at("x0")), optional_from(s.at("law_arrival")),
                      optional_from(s.at("optimum_arrival")), exact_number(s.at("gap"), "outcome"),
                      exact_number(s.at("tolerance"), "outcome"), parse_check_status(s.at("status")),
                      s.at("reason").get<std::string>()});
  return states;
}

json problem_json(const ProblemVerification& r) {
  return {{"problem_name", r.problem_name},
          {"law_name", r.law_name},
          {"options", options_json(r.options)},
          {"initial_state", vector_json(r.initial_state)},
          {"law_arrival", optional_json(r.law_arrival)},
          {"times", vector_json(r.closed_loop.times)},
          {"states", matrix_json(r.closed_loop.states)},
          {"controls", matrix_json(r.closed_loop.controls)},
          {"optimum_time", exact_json(r.optimum_time)},
          {"optimum_arrival", optional_json(r.optimum_arrival)},
          {"gap_tolerance", exact_json(r.gap_tolerance)},
          {"arrival_band", vector_json(r.arrival_band)},
          {"coverage", r.coverage},
          {"coverage_states", coverage_json(r.coverage_states)},
          {"checks", checks_json(r.checks)},
          {"verdict", to_string(r.verdict)}};
}

ProblemVerification problem_from(const json& j, const VerifyRequest& request) {
  ProblemVerification r;
  r.problem_name = j.at("problem_name").get<std::string>();
  r.law_name = j.at("law_name").get<std::string>();
  r.options = options_from(j.at("options"), request.general);
  r.initial_state = vector_from(j.at("initial_state"));
  r.law_arrival = optional_from(j.at("law_arrival"));
  r.closed_loop = {vector_from(j.at("times")), matrix_from(j.at("states")), matrix_from(j.at("controls"))};
  r.optimum_time = exact_number(j.at("optimum_time"), "outcome");
  r.optimum_arrival = optional_from(j.at("optimum_arrival"));
  r.gap_tolerance = exact_number(j.at("gap_tolerance"), "outcome");
  r.arrival_band = vector_from(j.at("arrival_band"));
  r.coverage = j.at("coverage").get<std::string>();
  r.coverage_states = coverage_from(j.at("coverage_states"));
  r.checks = checks_from(j.at("checks"));
  r.verdict = parse_check_status(j.at("verdict"));
  return r;
}

// The notes of a sweep's rows, which its CSV does not carry: {row number: note}.
json notes_json(const SweepTable& table) {
  json notes = json::object();
  for (std::size_t k = 0; k < table.rows.size(); ++k)
    if (!table.rows[k].note.empty()) notes[std::to_string(k)] = table.rows[k].note;
  return notes;
}

void take_notes(const json& notes, SweepTable& table) {
  for (const auto& [row, note] : notes.items()) table.rows.at(std::stoul(row)).note = note.get<std::string>();
}

}  // namespace

std::string encode_verify_outcome(const VerifyOutcome& o) {
  return json{{"paper", o.paper ? paper_json(*o.paper) : json(nullptr)},
              {"problem", o.problem ? problem_json(*o.problem) : json(nullptr)},
              {"law_note", o.law_note},
              {"sweep_csv", o.sweep ? json(write_sweep_csv(*o.sweep)) : json(nullptr)},
              {"sweep_notes", o.sweep ? notes_json(*o.sweep) : json::object()},
              {"whole_sweep", o.whole_sweep},
              {"heat_maps", o.heat_maps}}
      .dump();
}

VerifyOutcome decode_verify_outcome(const std::string& text, const VerifyRequest& request) {
  try {
    const json j = json::parse(text);
    VerifyOutcome o;
    if (!j.at("paper").is_null()) o.paper = paper_from(j.at("paper"), request);
    if (!j.at("problem").is_null()) o.problem = problem_from(j.at("problem"), request);
    o.law_note = j.at("law_note").get<std::string>();
    if (!j.at("sweep_csv").is_null()) {
      o.sweep = parse_sweep_csv(j.at("sweep_csv").get<std::string>(), "the law host");
      take_notes(j.at("sweep_notes"), *o.sweep);
    }
    o.whole_sweep = j.at("whole_sweep").get<bool>();
    o.heat_maps = j.at("heat_maps").get<bool>();
    return o;
  } catch (const std::exception& e) {
    throw NumericalFailure(std::string("the law host's outcome is malformed: ") + e.what());
  }
}

}  // namespace mintime::detail
