#include "mintime/output_transaction.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

#include "mintime/error.hpp"

namespace mintime {
namespace {

// The file a path names: a symbolic link is followed, so that the file it names is replaced and
// not the link.
std::filesystem::path resolved(const std::filesystem::path& requested) {
  std::error_code error;
  if (!std::filesystem::is_symlink(std::filesystem::symlink_status(requested, error))) return requested;
  std::filesystem::path path = std::filesystem::weakly_canonical(requested, error);
  if (error) throw OutputError("cannot resolve the link '" + requested.string() + "': " + error.message());
  return path;
}

void refuse_directory(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(std::filesystem::status(path, error)))
    throw OutputError("'" + path.string() + "' is a directory");
}

// Distinct per process and per staged file: two outputs of one command may share a folder.
std::filesystem::path temporary_beside(const std::filesystem::path& target, std::size_t index) {
  std::filesystem::path temporary = target;
  temporary += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(index);
  return temporary;
}

// `content` into `path` (a temporary of `target`, which errors name), through POSIX calls so that
// the system's reason (a full disk: ENOSPC at a write or at close) is the message's.
void write(const std::filesystem::path& path, const std::string& content, const std::filesystem::path& target) {
  const auto fail = [&](const char* what) {
    throw OutputError("cannot " + std::string(what) + " '" + target.string() + "': " + std::strerror(errno));
  };
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail("open for writing");
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      const int saved = errno;
      ::close(fd);
      errno = saved;
      fail("write");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail("write");
}

// Whether `bytes` are a whole file of `format`.
bool is_whole(const std::string& bytes, FileFormat format) {
  if (bytes.empty()) return false;
  if (format == FileFormat::Png) {
    static const std::string signature = "\x89PNG\r\n\x1a\n", end = std::string("IEND\xae\x42\x60\x82");
    return bytes.size() >= signature.size() + end.size() && bytes.compare(0, signature.size(), signature) == 0 &&
           bytes.compare(bytes.size() - end.size(), end.size(), end) == 0;
  }
  if (format == FileFormat::Svg) {
    const std::size_t last = bytes.find_last_not_of(" \t\r\n");
    return bytes.find("<svg") != std::string::npos && last != std::string::npos && last + 1 >= 6 &&
           bytes.compare(last + 1 - 6, 6, "</svg>") == 0;
  }
  return true;
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// An existing file that is not a regular one (a character device, a FIFO) is written through:
// renaming over it would replace the device with a file.
void put_in_place(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(target, error);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    if (std::filesystem::is_directory(status)) throw OutputError("'" + target.string() + "' is a directory");
    write(target, read_all(temporary), target);
    std::filesystem::remove(temporary, error);
    return;
  }
  // A file that is replaced keeps its permissions (a 0600 file stays 0600).
  if (std::filesystem::exists(status))
    std::filesystem::permissions(temporary, status.permissions(), std::filesystem::perm_options::replace, error);
  std::filesystem::rename(temporary, target, error);
  if (error)
    throw OutputError("cannot rename '" + temporary.string() + "' to '" + target.string() + "': " + error.message());
}

}  // namespace

void OutputTransaction::require_whole(const Staged& staged) {
  std::error_code error;
  if (!std::filesystem::exists(std::filesystem::symlink_status(staged.temporary, error)))
    throw OutputError("nothing was written for '" + staged.target.string() + "'");
  if (staged.format != FileFormat::Any && !is_whole(read_all(staged.temporary), staged.format))
    throw OutputError("'" + staged.target.string() + "' was not written whole (" +
                      (staged.format == FileFormat::Png ? "a PNG without its end" : "an SVG without its end") +
                      "): is the disk full?");
}

OutputTransaction::~OutputTransaction() { discard(); }

void OutputTransaction::discard() {
  std::error_code ignored;
  for (const Staged& s : staged_) std::filesystem::remove(s.temporary, ignored);
  staged_.clear();
  // Innermost first; remove() leaves a directory that is not empty.
  for (auto d = created_.rbegin(); d != created_.rend(); ++d) std::filesystem::remove(*d, ignored);
  created_.clear();
}

std::filesystem::path OutputTransaction::reserve(const std::filesystem::path& path, FileFormat format) {
  const std::filesystem::path target = resolved(path);
  refuse_directory(target);
  staged_.push_back({temporary_beside(target, staged_.size()), target, format});
  return staged_.back().temporary;
}

void OutputTransaction::create_directories(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> missing;
  std::error_code error;
  for (std::filesystem::path d = directory; !d.empty() && !std::filesystem::exists(d, error); d = d.parent_path()) {
    missing.push_back(d);
    if (d == d.parent_path()) break;
  }
  for (auto d = missing.rbegin(); d != missing.rend(); ++d) {
    if (!std::filesystem::create_directory(*d, error) && error)
      throw OutputError("cannot create the directory '" + d->string() + "': " + error.message());
    created_.push_back(*d);
  }
}

std::filesystem::path OutputTransaction::stage(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path temporary = reserve(path);
  try {
    write(temporary, content, staged_.back().target);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    staged_.pop_back();
    throw;
  }
  return temporary;
}

void OutputTransaction::commit() {
  // Every file whole before any is put in place: a figure cut short leaves all outputs as they were.
  for (const Staged& staged : staged_) {
    try {
      require_whole(staged);
    } catch (...) {
      discard();
      throw;
    }
  }
  for (std::size_t k = 0; k < staged_.size(); ++k) {
    try {
      put_in_place(staged_[k].temporary, staged_[k].target);
    } catch (...) {
      staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(k));
      discard();
      throw;
    }
  }
  staged_.clear();
  created_.clear();  // committed: the directories hold the outputs
}

}  // namespace mintime
