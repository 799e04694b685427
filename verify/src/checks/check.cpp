#include "mintime/check.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "check_text.hpp"
#include "mintime/error.hpp"
#include "mintime/printf_string.hpp"

namespace mintime {

CheckStatus parse_check_status(const std::string& text) {
  return parse_enum<CheckStatus>(text).value_or(CheckStatus::Unverified);
}

Check catalog_check(Verifier verifier, std::string name, CheckStatus status, double value, double tolerance,
                    std::string detail) {
  const CheckDefinition* definition = find_check_definition(verifier, name);
  if (definition == nullptr)
    throw std::logic_error("check " + name + " is not in the " + std::string(to_string(verifier)) + " catalog");
  // A fixed tolerance is the catalog's: an unverified check that applied none states it too.
  const double fixed = definition->tolerance_value;
  if (!std::isnan(fixed) && std::isnan(tolerance)) tolerance = fixed;
  if (!std::isnan(fixed) && tolerance != fixed)
    throw std::logic_error("check " + name + " is made with tolerance " + format_value(tolerance) +
                           " against its catalog row's " + format_value(fixed));
  return {std::move(name), status, value, tolerance, std::string(definition->tolerance), std::move(detail)};
}

Check judged_check(Verifier verifier, std::string name, bool ok, double value, double tolerance, std::string detail) {
  return catalog_check(verifier, std::move(name), ok ? CheckStatus::Pass : CheckStatus::Fail, value, tolerance,
                       std::move(detail));
}

Check fixed_tolerance_check(Verifier verifier, std::string name, double value, std::string detail) {
  const double tolerance = catalog_tolerance(verifier, name);
  return judged_check(verifier, std::move(name), std::abs(value) <= tolerance, value, tolerance, std::move(detail));
}

Check unverified_check(Verifier verifier, std::string name, double tolerance, std::string detail) {
  return catalog_check(verifier, std::move(name), CheckStatus::Unverified, std::numeric_limits<double>::quiet_NaN(),
                       tolerance, std::move(detail));
}

const Check* find_check(const std::vector<Check>& checks, const std::string& name) {
  for (const Check& c : checks)
    if (c.name == name) return &c;
  return nullptr;
}

CheckStatus verdict_of(const std::vector<Check>& checks) {
  CheckStatus v = CheckStatus::Pass;
  for (const Check& c : checks) {
    if (c.status == CheckStatus::Fail) return CheckStatus::Fail;
    if (c.status == CheckStatus::Unverified) v = CheckStatus::Unverified;
  }
  return v;
}


nlohmann::json to_json(const Check& c) {
  return {{"name", c.name},
          {"status", to_string(c.status)},
          {"value", detail::exact_json(c.value)},
          {"tolerance", detail::exact_json(c.tolerance)},
          {"tolerance_source", c.tolerance_source},
          {"detail", c.detail}};
}

Check check_from_json(const nlohmann::json& j) {
  for (const char* key : {"name", "status", "value", "tolerance", "tolerance_source", "detail"})
    if (!j.is_object() || !j.contains(key)) throw InvalidInput("check", j.dump(), std::string("has no ") + key);
  return {j["name"].get<std::string>(), parse_check_status(j["status"].get<std::string>()), detail::exact_number(j["value"], "check"),
          detail::exact_number(j["tolerance"], "check"), j["tolerance_source"].get<std::string>(), j["detail"].get<std::string>()};
}

std::string markdown_table(const std::vector<Check>& checks) {
  const auto cell = [](const std::string& text) {
    std::string escaped;
    for (const char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
    return escaped;
  };
  const auto number = [](double v) {
    std::string buffer;
    buffer = printf_string("%.6g", v);
    return std::isfinite(v) ? std::string(buffer) : std::string("-");
  };
  std::ostringstream out;
  out << "| check | status | value | tolerance | tolerance from | detail |\n|---|---|---|---|---|---|\n";
  for (const Check& c : checks)
    out << "| `" << c.name << "` | " << to_string(c.status) << " | " << number(c.value) << " | " << number(c.tolerance)
        << " | " << cell(c.tolerance_source) << " | " << cell(c.detail) << " |\n";
  return out.str();
}

}  // namespace mintime
