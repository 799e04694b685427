#include "sweep_state_result.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "check_text.hpp"
#include "mintime/error.hpp"

namespace mintime::detail {
namespace {

double number_from(const nlohmann::json& j) { return exact_number(j, "a sweep worker's result"); }

nlohmann::json optional_json(const std::optional<double>& v) { return v ? exact_json(*v) : nlohmann::json(nullptr); }

std::optional<double> optional_from(const nlohmann::json& j) {
  return j.is_null() ? std::nullopt : std::optional<double>(number_from(j));
}

}  // namespace

std::string encode_state_result(const StateResult& r) {
  nlohmann::json checks = nlohmann::json::array();
  for (const Check& c : r.checks) checks.push_back(to_json(c));
  return nlohmann::json{{"skipped", r.skipped},
                        {"checks", checks},
                        {"optimum_time", exact_json(r.optimum_time)},
                        {"law_arrival", optional_json(r.law_arrival)},
                        {"optimum_arrival", optional_json(r.optimum_arrival)},
                        {"gap_tolerance", exact_json(r.gap_tolerance)}}
      .dump();
}

StateResult decode_state_result(const std::string& text) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    StateResult r;
    r.skipped = j.at("skipped").get<bool>();
    for (const nlohmann::json& c : j.at("checks")) r.checks.push_back(check_from_json(c));
    r.optimum_time = number_from(j.at("optimum_time"));
    r.law_arrival = optional_from(j.at("law_arrival"));
    r.optimum_arrival = optional_from(j.at("optimum_arrival"));
    r.gap_tolerance = number_from(j.at("gap_tolerance"));
    return r;
  } catch (const std::exception& e) {  // nlohmann's, or InvalidInput from check_from_json
    throw NumericalFailure(std::string("a sweep worker's result is malformed: ") + e.what());
  }
}

}  // namespace mintime::detail
