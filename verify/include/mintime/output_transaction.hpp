#pragma once
// The output files of one command, put in place together at its end or not at all: a command
// that fails half-way (a figure gnuplot cannot draw, a sweep that stops) leaves every earlier
// output as it was, never new files beside stale ones.

#include <filesystem>
#include <string>
#include <vector>

namespace mintime {

/// Stages outputs as temporary files beside their targets; commit() puts them in place in
/// staging order, and a transaction destroyed uncommitted removes what it staged. In place means:
/// renamed over a regular file (which keeps its permissions) or a new one, written through to an
/// existing device or FIFO, and through a symbolic link to the file it names; a directory is
/// refused. Errors are OutputError naming the path.
class OutputTransaction {
 public:
  OutputTransaction() = default;
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;
  ~OutputTransaction();

  /// Writes `content` to a temporary beside `path` now; returns the temporary, readable until
  /// commit() (gnuplot plots a staged CSV from there).
  std::filesystem::path stage(const std::filesystem::path& path, const std::string& content);

  /// A temporary path beside `path` for a producer that writes the file itself (gnuplot); commit()
  /// puts it in place. Producing no file there is an OutputError at commit().
  std::filesystem::path reserve(const std::filesystem::path& path);

  /// Puts every staged and reserved file in place; throws OutputError at the first that fails
  /// (those before it are in place, the rest are removed).
  void commit();

 private:
  struct Staged {
    std::filesystem::path temporary;
    std::filesystem::path target;  // links resolved
  };
  void discard();
  std::vector<Staged> staged_;
};

}  // namespace mintime
