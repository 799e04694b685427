#pragma once
// Output files that are either complete or absent.

#include <filesystem>
#include <string>

namespace mintime {

/// Writes `content` to a temporary file beside `path`, then puts it in place as an
/// OutputTransaction of one file does (output_transaction.hpp), so that no reader sees a partial
/// file: a replaced file keeps its permissions, a symbolic link is followed, an existing device
/// or FIFO is written through. Throws OutputError naming the path when it cannot.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace mintime
