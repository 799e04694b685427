#include "check_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "mintime/error.hpp"

namespace mintime::detail {

nlohmann::json exact_json(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double exact_number(const nlohmann::json& j, const std::string& field) {
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (j.is_number()) return j.get<double>();
  if (j == "inf") return std::numeric_limits<double>::infinity();
  if (j == "-inf") return -std::numeric_limits<double>::infinity();
  throw InvalidInput(field, j.dump(), "is not a number, null, \"inf\" or \"-inf\"");
}

std::string csv_number(double value) { return std::isnan(value) ? "" : format_value(value); }

std::optional<double> csv_field_number(const std::string& s) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  // from_chars reads the "inf", "-inf" and "nan" format_value writes.
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string format_state(const Eigen::VectorXd& x) {
  std::string out = "(";
  for (Eigen::Index i = 0; i < x.size(); ++i) out += (i ? ", " : "") + format_value(x(i));
  return out + ")";
}

std::string quoted_bytes(std::string_view text, std::size_t limit) {
  std::string out = "'";
  for (std::size_t k = 0; k < text.size() && k < limit; ++k) {
    const auto byte = static_cast<unsigned char>(text[k]);
    if (byte >= 0x20 && byte < 0x7f && byte != '\\') {
      out += static_cast<char>(byte);
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      out += escaped;
    }
  }
  out += text.size() > limit ? "'…" : "'";
  return out;
}

}  // namespace mintime::detail
