#include "mintime/output_transaction.hpp"

#include <unistd.h>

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

void write(const std::filesystem::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw OutputError("cannot open '" + path.string() + "' for writing");
  out << content;
  out.flush();
  if (!out) throw OutputError("cannot write '" + path.string() + "'");
}

// An existing file that is not a regular one (a character device, a FIFO) is written through:
// renaming over it would replace the device with a file.
void put_in_place(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(target, error);
  if (!std::filesystem::exists(std::filesystem::symlink_status(temporary, error)))
    throw OutputError("nothing was written for '" + target.string() + "'");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    if (std::filesystem::is_directory(status)) throw OutputError("'" + target.string() + "' is a directory");
    std::ifstream in(temporary, std::ios::binary);
    write(target, std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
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

OutputTransaction::~OutputTransaction() { discard(); }

void OutputTransaction::discard() {
  std::error_code ignored;
  for (const Staged& s : staged_) std::filesystem::remove(s.temporary, ignored);
  staged_.clear();
}

std::filesystem::path OutputTransaction::reserve(const std::filesystem::path& path) {
  const std::filesystem::path target = resolved(path);
  refuse_directory(target);
  staged_.push_back({temporary_beside(target, staged_.size()), target});
  return staged_.back().temporary;
}

std::filesystem::path OutputTransaction::stage(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path temporary = reserve(path);
  try {
    write(temporary, content);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    staged_.pop_back();
    throw;
  }
  return temporary;
}

void OutputTransaction::commit() {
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
}

}  // namespace mintime
