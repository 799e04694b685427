#include "mintime/request_options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "angle_parse.hpp"

namespace mintime {

std::string option_flag(std::string_view name) {
  std::string flag = "--";
  for (const char c : name) flag += c == '_' ? '-' : c;
  return flag;
}

std::string option_reference(std::string_view name) {
  std::string reference = "{";
  reference += name;
  reference += '}';
  return reference;
}

namespace {

// Whether `name` is spelled as an option's name is: snake_case.
bool is_option_name(std::string_view name) {
  return !name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string_view::npos;
}

}  // namespace

std::string rendered(std::string_view text, bool as_flags) {
  std::string out;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const std::size_t close = text[k] == '{' ? text.find('}', k) : std::string_view::npos;
    const std::string_view name = close == std::string_view::npos ? std::string_view() : text.substr(k + 1, close - k - 1);
    if (!is_option_name(name)) {
      out += text[k];
      continue;
    }
    out += as_flags ? option_flag(name) : std::string(name);
    k = close;
  }
  return out;
}

InvalidInput rendered(const InvalidInput& error, bool as_flags) {
  const std::string& field = error.field();
  const std::string named = !is_option_name(field) ? rendered(field, as_flags) : as_flags ? option_flag(field) : field;
  return {named, error.value(), rendered(error.requirement(), as_flags)};
}

std::string options_markdown_row(const std::string& name, OptionKind kind, const std::vector<std::string>& choices,
                                 const std::string& default_text, const std::string& doc) {
  std::string takes(enum_name(kind));
  for (std::size_t k = 0; k < choices.size(); ++k) takes += (k == 0 ? ": `" : "`, `") + choices[k];
  if (!choices.empty()) takes += "`";
  std::string described;
  for (const char c : rendered(doc, true)) described += c == '|' ? std::string("\\|") : std::string(1, c);
  const std::string shown = kind == OptionKind::Flag ? "off" : default_text.empty() ? "-" : "`" + default_text + "`";
  return "| `" + option_flag(name) + "` (`" + name + "`) | " + takes + " | " + shown + " | " + described + " |\n";
}

void require_arm_scales(const ArmParameters& arm) {
  require_between("m1", arm.m1, 1e-3, 1e3, "kg");
  require_between("m2", arm.m2, 1e-3, 1e3, "kg");
  require_between("l1", arm.l1, 1e-3, 1e3, "m");
  require_between("l2", arm.l2, 1e-3, 1e3, "m");
  require_between("g", arm.g, 0.0, 1e3, "m/s^2");
}

void require_acceleration_scales(const ControlBounds& bounds) {
  require_between("v_min", bounds.lower, -1e6, 0.0, "rad/s^2");
  require_between("v_max", bounds.upper, 0.0, 1e6, "rad/s^2");
}

void require_angle_scales(const Eigen::Vector2d& start, const Eigen::Vector2d& target) {
  const char* names[] = {"theta1_start", "theta2_start", "theta1_target", "theta2_target"};
  const double angles[] = {start(0), start(1), target(0), target(1)};
  for (std::size_t k = 0; k < 4; ++k) require_between(names[k], angles[k], -1e3, 1e3, "rad");
}

namespace option_value {

std::string shown(const OptionValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "True" : "False";
  if (const auto* i = std::get_if<long long>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) return format_value(*d);
  if (const auto* s = std::get_if<std::string>(&value)) return "'" + *s + "'";
  std::string list = "[";
  for (const double v : std::get<std::vector<double>>(value)) list += (list.size() > 1 ? ", " : "") + format_value(v);
  return list + "]";
}

namespace {

// A whole text as a double; nullopt for anything else.
std::optional<double> parsed(const std::string& text) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

double finite(const std::string& name, double v, const OptionValue& value) {
  if (!std::isfinite(v)) throw InvalidInput(name, shown(value), "must be finite");
  return v;
}

}  // namespace

double number(const std::string& name, const OptionValue& value) {
  if (const auto* d = std::get_if<double>(&value)) return finite(name, *d, value);
  if (const auto* i = std::get_if<long long>(&value)) return static_cast<double>(*i);
  if (const auto* s = std::get_if<std::string>(&value))
    if (const std::optional<double> v = parsed(*s)) return finite(name, *v, value);
  throw InvalidInput(name, shown(value), "must be a number");
}

long long integer(const std::string& name, const OptionValue& value) {
  if (const auto* i = std::get_if<long long>(&value)) return *i;
  if (const auto* d = std::get_if<double>(&value))
    if (std::isfinite(*d) && std::trunc(*d) == *d && std::abs(*d) < 9e15) return static_cast<long long>(*d);
  if (const auto* s = std::get_if<std::string>(&value)) {
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(s->data(), s->data() + s->size(), v);
    if (!s->empty() && ec == std::errc() && ptr == s->data() + s->size()) return v;
  }
  throw InvalidInput(name, shown(value), "must be a whole number");
}

bool flag(const std::string& name, const OptionValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b;
  throw InvalidInput(name, shown(value), "must be True or False");
}

std::string text(const std::string& name, const OptionValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  throw InvalidInput(name, shown(value), "must be text");
}

std::uint64_t seed(const std::string& name, const OptionValue& value) {
  const char* const requirement = "must be a whole number from 0 to 18446744073709551615";
  if (const auto* text = std::get_if<std::string>(&value)) {
    std::uint64_t seed = 0;
    const auto [ptr, ec] = std::from_chars(text->data(), text->data() + text->size(), seed);
    if (text->empty() || ec != std::errc() || ptr != text->data() + text->size())
      throw InvalidInput(name, "'" + *text + "'", requirement);
    return seed;
  }
  const long long given = integer(name, value);
  if (given < 0) throw InvalidInput(name, std::to_string(given), requirement);
  return static_cast<std::uint64_t>(given);
}

std::string one_of(const std::string& name, const OptionValue& value, const std::vector<std::string>& choices) {
  std::string given = text(name, value);
  if (std::find(choices.begin(), choices.end(), given) != choices.end()) return given;
  std::string names;
  for (const std::string& n : choices) names += (names.empty() ? "" : ", ") + n;
  throw InvalidInput(name, "'" + given + "'", "must be one of " + names);
}

double angle(const std::string& name, const OptionValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) return parse_angle(name, *s);
  if (std::holds_alternative<bool>(value)) throw InvalidInput(name, shown(value), "must be a number or text");
  return number(name, value);
}

std::vector<double> numbers(const std::string& name, const OptionValue& value) {
  if (const auto* list = std::get_if<std::vector<double>>(&value)) {
    for (const double v : *list) finite(name, v, value);
    return *list;
  }
  const auto* s = std::get_if<std::string>(&value);
  if (s == nullptr) return {number(name, value)};
  std::vector<double> values;
  std::size_t start = 0;
  for (;;) {  // single commas, no spaces, no empty item
    const std::size_t comma = s->find(',', start);
    const std::optional<double> v = parsed(s->substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (!v) throw InvalidInput(name, shown(value), "must be numbers separated by single commas, without spaces");
    values.push_back(finite(name, *v, value));
    if (comma == std::string::npos) return values;
    start = comma + 1;
  }
}

}  // namespace option_value

void refuse_nul(const std::string& name, const OptionValue& value) {
  const auto* text = std::get_if<std::string>(&value);
  if (text == nullptr || text->find('\0') == std::string::npos) return;
  std::string escaped;
  for (const char c : *text) escaped += c == '\0' ? std::string("\\0") : std::string(1, c);
  throw InvalidInput(name, "'" + escaped + "'", "must not contain a NUL character");
}

}  // namespace mintime
