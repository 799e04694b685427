#include "flag_names.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>

namespace mintime::cli {
namespace {

// '-' counts, so that a field inside a flag already substituted ("samples" in "--coverage-samples")
// is not a word of its own.
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
}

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
      std::size_t replaced = end;
      std::string name = flag;
      if (end < text.size() && text[end] == '[') {
        const std::size_t close = text.find(']', end);
        if (close != std::string::npos) {
          const std::string index = text.substr(end + 1, close - end - 1);
          if (!index.empty() && index.find_first_not_of("0123456789") == std::string::npos) {
            name += " (component " + std::to_string(std::stoul(index) + 1) + ")";
            replaced = close + 1;
          }
        }
      }
      text.replace(at, replaced - at, name);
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
    const std::string_view rest = std::string_view(field).substr(std::min(name.size(), field.size()));
    if (field.compare(0, name.size(), name) == 0 && rest.size() > 2 && rest.front() == '[' && rest.back() == ']' &&
        rest.substr(1, rest.size() - 2).find_first_not_of("0123456789") == std::string_view::npos) {
      const std::string component =
          " (component " + std::to_string(std::stoul(std::string(rest.substr(1, rest.size() - 2))) + 1) + ")";
      std::string requirement = with_flags(error.requirement(), flags);
      // "must be below --sample-upper (component 1)" names the component already.
      if (requirement.find(component) == std::string::npos) requirement += component;
      return {flag, error.value(), requirement};
    }
  }
  return {field, error.value(), with_flags(error.requirement(), flags)};
}

}  // namespace mintime::cli
