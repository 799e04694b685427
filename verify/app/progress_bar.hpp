#pragma once
// A progress bar on stderr when it is a terminal; silent otherwise (logs, CI, pipes).

#include <cstddef>
#include <string>

#include "mintime/parallel_for.hpp"

namespace mintime::cli {

/// A ProgressCallback that redraws "label [#####     ] done/total" on a terminal, and a final
/// newline when done == total; a no-op callback when stderr is not a terminal.
ProgressCallback terminal_progress(std::string label);

}  // namespace mintime::cli
