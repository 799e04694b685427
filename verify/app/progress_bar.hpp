#pragma once
// A progress bar on stderr when it is a terminal and the command prints; silent otherwise (logs,
// CI, pipes, the Python module).

#include <cstddef>
#include <string>

#include "commands.hpp"
#include "mintime/parallel_for.hpp"

namespace mintime::cli {

/// A ProgressCallback that redraws "label [#####     ] done/total" on a terminal, and a final
/// newline when done == total; a no-op callback when stderr is not a terminal or the context
/// does not print.
ProgressCallback terminal_progress(std::string label, const CommandContext& context);

}  // namespace mintime::cli
