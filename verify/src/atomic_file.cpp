#include "mintime/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

#include "mintime/error.hpp"

namespace mintime {
namespace {

// Writes `content` straight to an existing file that is not a regular one (a character device,
// a FIFO): renaming over it would replace the device with a file.
void write_through(const std::filesystem::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw OutputError("cannot open '" + path.string() + "' for writing");
  out << content;
  out.flush();
  if (!out) throw OutputError("cannot write '" + path.string() + "'");
}

}  // namespace

void write_file_atomically(const std::filesystem::path& requested, const std::string& content) {
  std::error_code error;
  // A symbolic link is followed: the file it names is replaced, not the link.
  std::filesystem::path path = requested;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(requested, error))) {
    path = std::filesystem::weakly_canonical(requested, error);
    if (error) throw OutputError("cannot resolve the link '" + requested.string() + "': " + error.message());
  }
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    if (std::filesystem::is_directory(status)) throw OutputError("'" + path.string() + "' is a directory");
    write_through(path, content);
    return;
  }
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError("cannot open '" + temporary.string() + "' for writing");
    out << content;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw OutputError("cannot write '" + temporary.string() + "'");
    }
  }
  // A file that is replaced keeps its permissions (a 0600 file stays 0600).
  if (std::filesystem::exists(status)) {
    std::error_code ignored;
    std::filesystem::permissions(temporary, status.permissions(), std::filesystem::perm_options::replace, ignored);
  }
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw OutputError("cannot rename '" + temporary.string() + "' to '" + path.string() + "': " + error.message());
  }
}

}  // namespace mintime
