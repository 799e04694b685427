#pragma once
// The library validates every field of its option structs once, under the field's name; a typed
// request reports the same error under the option that set the field. This is that mapping.

#include <string>
#include <utility>
#include <vector>

#include "mintime/error.hpp"

namespace mintime {

/// Pairs (library field, option) of one request, e.g. {"trapezoidal_meshes", "meshes"}.
using FlagNames = std::vector<std::pair<std::string, std::string>>;

/// `error` under the flags' names: its field (exactly a listed field, or one with an index
/// "[k]", reported as component k + 1) and every listed field its requirement mentions. Fields
/// without a flag keep their names.
InvalidInput under_flag_names(const InvalidInput& error, const FlagNames& flags);

/// `error` under a request's option names (request_options.hpp): its field an option's name, and
/// every listed field its requirement mentions as a reference "{name}", for a front end to render.
InvalidInput under_option_names(const InvalidInput& error, const FlagNames& options);

/// Runs `check` (a library validation, or a call that validates) and returns its result; its
/// InvalidInput is rethrown under the options' names.
template <class Check>
decltype(auto) validate_under_options(const FlagNames& options, Check&& check) {
  try {
    return std::forward<Check>(check)();
  } catch (const InvalidInput& e) {
    throw under_option_names(e, options);
  }
}

}  // namespace mintime
