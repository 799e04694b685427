#pragma once
// Output files that are either complete or absent.

#include <filesystem>
#include <string>

namespace mintime {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so that no
/// reader sees a partial file; throws std::runtime_error naming the path when it cannot.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace mintime
