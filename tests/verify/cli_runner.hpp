#pragma once
// Runs the built `mintime` binary (MINTIME_CLI, set by CMake) for the command-line tests.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

namespace mintime::testing {

/// Exit status and both output streams of one run.
struct Outcome {
  int status;
  std::string out;
  std::string err;
};

/// The whole content of a file ("" when it cannot be read).
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  return content.str();
}

/// A folder of this test process's own under the temporary directory.
inline std::filesystem::path scratch_dir() {
  static const auto dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("mintime-cli-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Runs `mintime ARGUMENTS` (shell words) with no standard input; `environment` (shell words such
/// as PATH=…) is set for it alone.
inline Outcome mintime(const std::string& arguments, const std::string& environment = "") {
  const auto out = scratch_dir() / "stdout", err = scratch_dir() / "stderr";
  const std::string command = environment + " '" + MINTIME_CLI + "' " + arguments + " >'" + out.string() + "' 2>'" +
                              err.string() + "' </dev/null";
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(out), read_file(err)};
}

/// A command line that must be refused: its arguments and the name its error must contain.
struct BadInput {
  const char* arguments;
  const char* field;
};

/// Runs `mintime COMMAND ARGUMENTS` for each case and expects exit status 2 with the field named
/// on stderr, and with `nothing_on_stdout` no output on stdout.
inline void expect_bad_input(const std::string& command, std::initializer_list<BadInput> cases,
                             bool nothing_on_stdout = false) {
  for (const BadInput& c : cases) {
    const Outcome r = mintime(command + " " + c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.err;
    EXPECT_NE(r.err.find(c.field), std::string::npos) << c.arguments << "\n" << r.err;
    if (nothing_on_stdout) {
      EXPECT_TRUE(r.out.empty()) << c.arguments;
    }
  }
}

}  // namespace mintime::testing
