#pragma once
// One table of names per enum: each enum E beside its declaration defines
//   constexpr std::array<EnumName<E>, n> enum_names(E);
// (found by argument-dependent lookup), and its to_string, its parsing and the command line's
// list of choices all come from that table, so a name cannot be spelled two ways.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mintime {

/// An enum value and its name (the command line's spelling, also used in reports).
template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

/// An enum with a name table: `enum_names(E{})` iterates over EnumName<E>.
template <class E>
concept NamedEnum = requires {
  enum_names(E{}).begin()->name;
};

/// The name of `value` in its table; "unknown" for a value the table lacks (a cast integer).
template <NamedEnum E>
constexpr std::string_view enum_name(E value) {
  for (const EnumName<E>& entry : enum_names(E{}))
    if (entry.value == value) return entry.name;
  return "unknown";
}

/// The value named `name`; nullopt for a name the table lacks.
template <NamedEnum E>
constexpr std::optional<E> parse_enum(std::string_view name) {
  for (const EnumName<E>& entry : enum_names(E{}))
    if (entry.name == name) return entry.value;
  return std::nullopt;
}

/// Every name in table order (the command line's choices, its default first where it has one).
template <NamedEnum E>
std::vector<std::string> enum_name_list() {
  std::vector<std::string> names;
  for (const EnumName<E>& entry : enum_names(E{})) names.emplace_back(entry.name);
  return names;
}

}  // namespace mintime
