#include "mintime/merge_request.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "check_text.hpp"
#include "mintime/error.hpp"
#include "mintime/sweep_parameter_line.hpp"

namespace mintime {
namespace {

using R = MergeRequest;
using Option = RequestOption<R>;

}  // namespace

const std::vector<RequestOption<MergeRequest>>& merge_options() {
  static const std::vector<Option> table = {
      options::text<R>("output", "directory for the merged sweep.csv and heat maps", "sweep",
                       [](auto& r) -> auto& { return r.output; }),
      options::flag<R>("no_plot", "do not draw the heat maps", [](auto& r) -> auto& { return r.no_plot; })};
  return table;
}

void set_merge_option(MergeRequest& request, const std::string& name, const OptionValue& value) {
  set_option(merge_options(), request, name, value, "merge");
}

namespace {

// The longest line a sweep CSV has: its parameter line, its header and its rows are far shorter.
constexpr std::size_t max_sweep_line = std::size_t{1} << 20;

// The sweep CSV at `path` as text, read in chunks and refused (InvalidInput naming inputs, the
// bytes quoted) as soon as it is not one: its first bytes not a sweep's parameter line, or a line
// longer than max_sweep_line; so what is not a sweep CSV (/dev/zero, a binary) costs at most one
// line's reading.
std::string read_sweep_text(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InvalidInput("inputs", "'" + path + "'", "is a directory: give its sweep.csv");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput("inputs", "'" + path + "'", "cannot be read");
  const std::string_view magic = sweep_parameter_line_prefix;
  std::string text;
  std::vector<char> chunk(65536);
  std::size_t line_start = 0;
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
    const std::size_t scanned = text.size();
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    const std::size_t head = std::min(text.size(), magic.size());
    if (std::string_view(text).substr(0, head) != magic.substr(0, head))
      throw InvalidInput("inputs", "'" + path + "'", "is not a mintime sweep CSV: it begins " +
                                                        detail::quoted_bytes(text, 40));
    for (std::size_t k = text.find('\n', scanned); k != std::string::npos; k = text.find('\n', k + 1))
      line_start = k + 1;
    if (text.size() - line_start > max_sweep_line)
      throw InvalidInput("inputs", "'" + path + "'", "is not a mintime sweep CSV: it has a line longer than " +
                                                        std::to_string(max_sweep_line) + " bytes");
  }
  if (in.bad()) throw InvalidInput("inputs", "'" + path + "'", "cannot be read");
  return text;
}

}  // namespace

SweepTable run_merge(const MergeRequest& request) {
  if (request.inputs.empty()) throw InvalidInput("inputs", "none", "needs the shards' sweep.csv files");
  std::vector<SweepTable> shards;
  for (std::size_t k = 0; k < request.inputs.size(); ++k)
    shards.push_back(parse_sweep_csv(read_sweep_text(request.inputs[k]), "input " + std::to_string(k + 1)));
  return merge_sweep_tables(shards);
}

std::string write_merge_files(const SweepTable& merged, const MergeRequest& request) {
  return write_sweep_files(merged, request.output, !request.no_plot);
}

}  // namespace mintime
