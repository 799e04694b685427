#include "gnuplot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <system_error>

#include "atomic_file.hpp"
#include "mintime/error.hpp"

extern char** environ;

namespace mintime {

std::string gnuplot_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    quoted += c;
    if (c == '\'') quoted += '\'';
  }
  return quoted + "'";
}

void render_figure(const std::string& commands, const std::filesystem::path& stem, OutputTransaction& outputs) {
  struct Output {
    const char* extension;
    const char* terminal;
    FileFormat format;
  };
  const Output formats[] = {
      {".png", "set terminal pngcairo size 1100,750 enhanced font 'DejaVu Sans,11'", FileFormat::Png},
      {".svg", "set terminal svg size 1100,750 dynamic enhanced font 'DejaVu Sans,11'", FileFormat::Svg}};
  std::string script;
  for (const Output& o : formats) {
    std::filesystem::path final_path = stem;
    final_path += o.extension;
    script += "reset\n" + std::string(o.terminal) + "\nset output " + gnuplot_quote(outputs.reserve(final_path, o.format).string()) +
              "\n" + commands + "\nunset output\n";
  }
  // The script goes to a file of its own and gnuplot is spawned without a shell: no quoting of
  // paths, and no SIGPIPE if gnuplot stops reading early.
  std::filesystem::path script_path = stem;
  script_path += ".gp.tmp-" + std::to_string(::getpid());
  write_file_atomically(script_path, script);
  const std::string program = "gnuplot", argument = script_path.string();
  char* argv[] = {const_cast<char*>(program.c_str()), const_cast<char*>(argument.c_str()), nullptr};
  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv, environ);
  int status = 0;
  if (spawned == 0 && ::waitpid(pid, &status, 0) == -1) status = -1;
  std::error_code ignored;
  std::filesystem::remove(script_path, ignored);
  if (spawned != 0)
    throw OutputError("cannot run gnuplot (" + std::string(std::strerror(spawned)) + "); ./setup installs gnuplot-nox");
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw OutputError("gnuplot failed drawing '" + stem.string() + "' (status " +
                      std::to_string(status == -1 || !WIFEXITED(status) ? -1 : WEXITSTATUS(status)) + ")");
}

}  // namespace mintime
