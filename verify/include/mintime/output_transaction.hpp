#pragma once
// The output files of one command, put in place together at its end or not at all: a command
// that fails half-way (a figure gnuplot cannot draw, a sweep that stops) leaves every earlier
// output as it was, never new files beside stale ones.

#include <filesystem>
#include <string>
#include <vector>

namespace mintime {

/// What a producer (gnuplot) must have written for commit() to put a reserved file in place: any
/// bytes, or a whole PNG (its signature and its IEND chunk last) or a whole SVG (from `<svg` to
/// `</svg>`), so that a figure cut short by a full disk is an error, never an empty or truncated file.
enum class FileFormat { Any, Png, Svg };

/// Stages outputs as temporary files beside their targets; commit() puts them in place in
/// staging order, and a transaction destroyed uncommitted removes what it staged and the
/// directories it created. In place means: renamed over a regular file (which keeps its
/// permissions) or a new one, written through to an existing device or FIFO, and through a
/// symbolic link to the file it names; a directory is refused. Errors are OutputError naming the
/// target, never the temporary, with the system's reason (`No space left on device`).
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
  /// puts it in place. Producing no file there, or not a whole one of `format`, is an OutputError
  /// at commit().
  std::filesystem::path reserve(const std::filesystem::path& path, FileFormat format = FileFormat::Any);

  /// Creates `directory` and its missing parents; those it created are removed again (if empty)
  /// when the transaction is discarded.
  void create_directories(const std::filesystem::path& directory);

  /// Puts every staged and reserved file in place once each is whole (else OutputError, and none
  /// is); throws OutputError at the first that cannot be put in place (those before it are in
  /// place, the rest are removed).
  void commit();

 private:
  struct Staged {
    std::filesystem::path temporary;
    std::filesystem::path target;  // links resolved
    FileFormat format = FileFormat::Any;
  };
  void discard();
  // OutputError where a staged file is missing or not whole of its format.
  static void require_whole(const Staged& staged);
  std::vector<Staged> staged_;
  std::vector<std::filesystem::path> created_;  // directories this transaction made, parents first
};

}  // namespace mintime
