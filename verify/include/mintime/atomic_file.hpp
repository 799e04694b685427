#pragma once
// Output files that are either complete or absent.

#include <filesystem>
#include <string>

namespace mintime {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so that no
/// reader sees a partial file; a replaced file keeps its permissions, a symbolic link is followed
/// (the file it names is replaced), and an existing device or FIFO is written through, not
/// replaced. Throws OutputError naming the path when it cannot (a directory among them).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace mintime
