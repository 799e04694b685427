#include "flag_names.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>

#include "mintime/request_options.hpp"

namespace mintime {
namespace {

// '-' counts, so that a field inside a flag already substituted ("samples" in "--coverage-samples")
// is not a word of its own.
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
}

// The length of a leading index "[k]" of `text` (0 when there is none), and k in `index`.
std::size_t leading_index(std::string_view text, std::size_t& index) {
  if (text.size() < 3 || text.front() != '[') return 0;
  const std::size_t close = text.find(']');
  if (close == std::string_view::npos || close == 1) return 0;
  const std::string_view digits = text.substr(1, close - 1);
  if (digits.find_first_not_of("0123456789") != std::string_view::npos) return 0;
  index = std::stoul(std::string(digits));
  return close + 1;
}

// How a message names element k of a flag's list.
std::string component(std::size_t index) { return " (component " + std::to_string(index + 1) + ")"; }

// `text` with every whole-word occurrence of a listed field (optionally indexed) replaced by its flag.
std::string with_flags(std::string text, const FlagNames& flags) {
  for (const auto& [field, flag] : flags) {
    for (std::size_t at = text.find(field); at != std::string::npos; at = text.find(field, at)) {
      const std::size_t end = at + field.size();
      const bool word = (at == 0 || !is_name_char(text[at - 1])) && (end == text.size() || !is_name_char(text[end]));
      if (!word) {
        at = end;
        continue;
      }
      std::size_t index = 0;
      const std::size_t indexed = leading_index(std::string_view(text).substr(end), index);
      const std::string name = indexed > 0 ? flag + component(index) : flag;
      text.replace(at, end + indexed - at, name);
      at += name.size();
    }
  }
  return text;
}

}  // namespace

InvalidInput under_flag_names(const InvalidInput& error, const FlagNames& flags) {
  const std::string& field = error.field();
  for (const auto& [name, flag] : flags) {
    if (field == name) return {flag, error.value(), with_flags(error.requirement(), flags)};
    std::size_t index = 0;
    if (field.compare(0, name.size(), name) != 0 || field.size() <= name.size() ||
        leading_index(std::string_view(field).substr(name.size()), index) != field.size() - name.size())
      continue;
    std::string requirement = with_flags(error.requirement(), flags);
    // "must be below --sample-upper (component 1)" names the component already.
    if (requirement.find(component(index)) == std::string::npos) requirement += component(index);
    return {flag, error.value(), requirement};
  }
  return {field, error.value(), with_flags(error.requirement(), flags)};
}

InvalidInput under_option_names(const InvalidInput& error, const FlagNames& options) {
  FlagNames references;
  for (const auto& [field, name] : options) references.emplace_back(field, option_reference(name));
  const InvalidInput named = under_flag_names(error, references);
  std::string field = named.field();
  if (const std::size_t close = field.find('}'); field.front() == '{' && close != std::string::npos)
    field = field.substr(1, close - 1) + field.substr(close + 1);  // the option's bare name
  return {field, named.value(), named.requirement()};
}

}  // namespace mintime
