#pragma once
// A request's option table (mintime/request_options.hpp) as a command's flags: each option's flag,
// type, choices, default and doc in --help, the values given kept as text for the request's own
// conversion, and its errors under the flags' names.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "mintime/request_options.hpp"

namespace mintime::cli {

/// The options given on the command line, in the order CLI11 reports them: (name, text), a flag's
/// value as true.
using GivenOptions = std::vector<std::pair<std::string, OptionValue>>;

/// CLI11's type name of a kind, as --help shows it: FLOAT, INT or TEXT.
const char* cli_type_name(OptionKind kind);

/// Adds --list-options to `command`: prints `markdown()` to stdout and ends parsing with exit status 0.
void add_list_options_flag(CLI::App& command, std::function<std::string()> markdown);

/// Adds every option of `table` to `command`, the values given going to `given`, and
/// --list-options, which prints the table as Markdown (options_markdown) and exits.
template <class R>
void add_request_options(CLI::App& command, const std::vector<RequestOption<R>>& table, GivenOptions& given) {
  add_list_options_flag(command, [&table] { return options_markdown(table); });
  for (const RequestOption<R>& o : table) {
    const std::string flag = option_flag(o.name), name = o.name;
    if (o.kind == OptionKind::Flag) {
      CLI::Option* option =
          command.add_flag_callback(flag, [&given, name] { given.emplace_back(name, OptionValue(true)); },
                                    rendered(o.doc, true));
      if (!o.group.empty()) option->group(o.group);
      continue;
    }
    CLI::Option* option = command.add_option_function<std::string>(
        flag, [&given, name](const std::string& text) { given.emplace_back(name, OptionValue(text)); },
        rendered(o.doc, true));
    option->type_name(cli_type_name(o.kind));
    if (!o.default_text.empty()) option->default_str(o.default_text);
    if (o.kind == OptionKind::Choice) option->check(CLI::IsMember(o.choices));
    if (o.kind == OptionKind::File) option->check(CLI::ExistingFile);
    if (!o.group.empty()) option->group(o.group);
  }
}

/// Runs `call`; an InvalidInput it throws is rethrown with the options' flags as its names.
template <class Call>
decltype(auto) under_flags(Call&& call) {
  try {
    return std::forward<Call>(call)();
  } catch (const InvalidInput& e) {
    throw rendered(e, true);
  }
}

}  // namespace mintime::cli
