#include "angle_parse.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string_view>

#include "mintime/error.hpp"

namespace mintime {
namespace {

// The whole of `text` as a double, or nullopt; accepts a leading '+', which from_chars does not.
std::optional<double> parse_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// "[coefficient[*]]pi[/denominator]" with an optional sign; nullopt when the text is not that form.
std::optional<double> parse_pi_multiple(std::string_view text) {
  const std::size_t at = text.find("pi");
  if (at == std::string_view::npos) return std::nullopt;
  std::string_view coefficient = text.substr(0, at);
  std::string_view rest = text.substr(at + 2);
  if (!coefficient.empty() && coefficient.back() == '*') coefficient.remove_suffix(1);
  double factor = 1.0;
  if (coefficient == "-") {
    factor = -1.0;
  } else if (!coefficient.empty() && coefficient != "+") {
    const auto c = parse_number(coefficient);
    if (!c) return std::nullopt;
    factor = *c;
  }
  if (!rest.empty()) {
    if (rest.front() != '/') return std::nullopt;
    const auto d = parse_number(rest.substr(1));
    if (!d || *d == 0.0) return std::nullopt;
    factor /= *d;
  }
  return factor * std::numbers::pi;
}

}  // namespace

double parse_angle(const std::string& field, const std::string& text) {
  std::string lowered;
  for (const char ch : text)
    if (!std::isspace(static_cast<unsigned char>(ch)))
      lowered.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(ch))));
  std::optional<double> value = parse_number(lowered);
  if (!value) value = parse_pi_multiple(lowered);
  if (!value)
    throw InvalidInput(field, "'" + text + "'",
                       "is not an angle in radians (a number, or a multiple of pi such as -pi/3)");
  require_finite(field, *value);
  return *value;
}

}  // namespace mintime
