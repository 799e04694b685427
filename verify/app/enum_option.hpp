#pragma once
// A command-line option bound to an enum: its choices, its parsing and the default shown by
// --help all come from the enum's one name table (mintime/enum_names.hpp).

#include <CLI/CLI.hpp>
#include <string>

#include "mintime/enum_names.hpp"

namespace mintime::cli {

/// Adds `flag`, which accepts exactly the names of E and stores the named value in `value`
/// (whose current value is the default shown).
template <NamedEnum E>
CLI::Option* add_enum_option(CLI::App& app, const std::string& flag, E& value, const std::string& description) {
  return app
      .add_option_function<std::string>(
          flag, [&value](const std::string& name) { value = *parse_enum<E>(name); }, description)
      ->check(CLI::IsMember(enum_name_list<E>()))
      ->type_name("TEXT")
      ->default_str(std::string(enum_name(value)));
}

}  // namespace mintime::cli
