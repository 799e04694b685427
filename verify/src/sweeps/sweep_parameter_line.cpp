#include "mintime/sweep_parameter_line.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <type_traits>

#include "mintime/error.hpp"

namespace mintime {

namespace {

constexpr std::string_view prefix = sweep_parameter_line_prefix;
constexpr std::string_view paper_tail = "deterministic grid, no random draws";

std::string join(const std::vector<int>& values) {
  std::string s;
  for (const int v : values) {
    if (!s.empty()) s += ' ';
    s += std::to_string(v);
  }
  return s;
}

std::string vector_text(const Eigen::VectorXd& v) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i > 0) s += ' ';
    s += format_value(v(i));
  }
  return s + ")";
}

std::string paper_line(const PaperSweepParameters& p) {
  const SweepGrid& g = p.grid;
  std::ostringstream line;
  line << prefix << "law " << p.law << "; bounds [" << format_value(p.bounds.lower) << ", "
       << format_value(p.bounds.upper) << "]; x1 [" << format_value(g.x1_min) << ", " << format_value(g.x1_max)
       << "] x " << g.x1_points << "; x2 [" << format_value(g.x2_min) << ", " << format_value(g.x2_max) << "] x "
       << g.x2_points << "; trapezoidal meshes " << join(p.trapezoidal_meshes) << "; hermite-simpson "
       << p.hermite_simpson_intervals << "; closed-loop step " << format_value(p.closed_loop_step) << "; mintime "
       << p.version << "; " << paper_tail;
  return line.str();
}

std::string problem_line(const ProblemSweepParameters& p) {
  std::ostringstream line;
  line << prefix << "problem " << p.problem << "; law " << p.law << "; box " << vector_text(p.lower) << " to "
       << vector_text(p.upper) << "; ";
  if (p.samples > 0)
    line << "sample of " << p.samples << " from seed " << p.seed;
  else
    line << "grid " << p.points << " per component";
  line << "; states " << p.states << "; n " << p.n << "; sample period " << format_value(p.sample_period)
       << "; substeps " << p.substeps << "; hermite-simpson " << p.hermite_simpson_intervals << "; trapezoidal meshes";
  for (const int m : p.trapezoidal_meshes) line << " " << m;
  line << "; mintime " << p.version;
  return line.str();
}

// The line's items in order: take(key, nexts) is the text after `key` up to "; " and the first
// of `nexts` found (to the end when nexts is empty), so a value may hold "; " but not "; next".
class ItemReader {
 public:
  ItemReader(std::string_view rest, const std::string& where) : rest_(rest), where_(where) {}

  std::string_view take(std::string_view key, std::initializer_list<std::string_view> nexts) {
    if (rest_.substr(0, key.size()) != key) fail("has no '" + std::string(key) + "' where it belongs");
    rest_.remove_prefix(key.size());
    std::size_t end = nexts.size() == 0 ? rest_.size() : std::string_view::npos;
    for (const std::string_view next : nexts) end = std::min(end, rest_.find("; " + std::string(next)));
    if (end == std::string_view::npos) fail("has nothing after '" + std::string(key) + "'");
    const std::string_view value = rest_.substr(0, end);
    rest_.remove_prefix(end == rest_.size() ? end : end + 2);
    return value;
  }

  [[nodiscard]] bool starts_with(std::string_view key) const { return rest_.substr(0, key.size()) == key; }

  [[noreturn]] void fail(const std::string& message) const {
    throw InvalidInput("inputs", where_, message + " in its first line");
  }

  // A number written whole, as format_value or operator<< wrote it.
  template <typename T>
  T number(std::string_view text, std::string_view what) const {
    T value{};
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    bool ok = ec == std::errc() && ptr == text.data() + text.size() && !text.empty();
    if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(value);  // every parameter is finite
    if (!ok) fail("has '" + std::string(text) + "' for its " + std::string(what));
    return value;
  }

  // "[a, b]" (pair) or "(a b …)" (vector).
  std::vector<double> numbers(std::string_view text, char open, char close, std::string_view separator,
                              std::string_view what) const {
    if (text.size() < 2 || text.front() != open || text.back() != close)
      fail("has '" + std::string(text) + "' for its " + std::string(what));
    text = text.substr(1, text.size() - 2);
    std::vector<double> values;
    while (!text.empty()) {
      const std::size_t at = text.find(separator);
      values.push_back(number<double>(text.substr(0, at), what));
      text.remove_prefix(at == std::string_view::npos ? text.size() : at + separator.size());
    }
    return values;
  }

  std::vector<int> whole_numbers(std::string_view text, std::string_view what) const {
    std::vector<int> values;
    std::istringstream in{std::string(text)};
    for (std::string item; in >> item;) values.push_back(number<int>(item, what));
    return values;
  }

  // "[a, b] x N": an interval of the grid and its points.
  void interval(std::string_view text, double& low, double& high, int& points, std::string_view what) const {
    const std::size_t at = text.find("] x ");
    if (at == std::string_view::npos) fail("has '" + std::string(text) + "' for its " + std::string(what));
    const std::vector<double> ends = numbers(text.substr(0, at + 1), '[', ']', ", ", what);
    if (ends.size() != 2) fail("has '" + std::string(text) + "' for its " + std::string(what));
    low = ends[0];
    high = ends[1];
    points = number<int>(text.substr(at + 4), what);
    if (points < 1) fail("has " + std::to_string(points) + " points in its " + std::string(what));
  }

 private:
  std::string_view rest_;
  const std::string& where_;
};

PaperSweepParameters parse_paper(ItemReader& in) {
  PaperSweepParameters p;
  p.law = in.take("law ", {"bounds ["});
  const std::vector<double> bounds = in.numbers(in.take("bounds ", {"x1 ["}), '[', ']', ", ", "bounds");
  if (bounds.size() != 2) in.fail("has a malformed 'bounds'");
  p.bounds = ControlBounds{bounds[0], bounds[1]};
  in.interval(in.take("x1 ", {"x2 ["}), p.grid.x1_min, p.grid.x1_max, p.grid.x1_points, "x1 grid");
  in.interval(in.take("x2 ", {"trapezoidal meshes"}), p.grid.x2_min, p.grid.x2_max, p.grid.x2_points, "x2 grid");
  p.trapezoidal_meshes = in.whole_numbers(in.take("trapezoidal meshes", {"hermite-simpson "}), "trapezoidal meshes");
  p.hermite_simpson_intervals = in.number<int>(in.take("hermite-simpson ", {"closed-loop step "}), "hermite-simpson");
  p.closed_loop_step = in.number<double>(in.take("closed-loop step ", {"mintime "}), "closed-loop step");
  p.version = in.take("mintime ", {paper_tail});
  if (!in.take(paper_tail, {}).empty()) in.fail("has text after '" + std::string(paper_tail) + "'");
  return p;
}

ProblemSweepParameters parse_problem(ItemReader& in) {
  ProblemSweepParameters p;
  p.problem = in.take("problem ", {"law "});
  p.law = in.take("law ", {"box ("});
  const std::string_view box = in.take("box ", {"grid ", "sample of "});
  const std::size_t to = box.find(") to (");
  if (to == std::string_view::npos) in.fail("has '" + std::string(box) + "' for its box");
  const std::vector<double> lower = in.numbers(box.substr(0, to + 1), '(', ')', " ", "box");
  const std::vector<double> upper = in.numbers(box.substr(to + 5), '(', ')', " ", "box");
  if (lower.size() != upper.size() || lower.empty()) in.fail("has a malformed box");
  p.lower = Eigen::Map<const Eigen::VectorXd>(lower.data(), static_cast<Eigen::Index>(lower.size()));
  p.upper = Eigen::Map<const Eigen::VectorXd>(upper.data(), static_cast<Eigen::Index>(upper.size()));
  if (in.starts_with("grid ")) {
    std::string_view grid = in.take("grid ", {"states "});
    constexpr std::string_view tail = " per component";
    if (grid.size() <= tail.size() || grid.substr(grid.size() - tail.size()) != tail)
      in.fail("has 'grid " + std::string(grid) + "'");
    p.points = in.number<int>(grid.substr(0, grid.size() - tail.size()), "grid");
    if (p.points < 1) in.fail("has " + std::to_string(p.points) + " points per component");
  } else {
    const std::string_view sample = in.take("sample of ", {"states "});
    const std::size_t from = sample.find(" from seed ");
    if (from == std::string_view::npos) in.fail("has 'sample of " + std::string(sample) + "'");
    p.samples = in.number<int>(sample.substr(0, from), "sample");
    p.seed = in.number<std::uint64_t>(sample.substr(from + 11), "seed");
  }
  p.states = in.number<std::size_t>(in.take("states ", {"n "}), "states");
  p.n = in.number<int>(in.take("n ", {"sample period "}), "n");
  if (p.n != p.lower.size())
    in.fail("has n " + std::to_string(p.n) + " for a box of " + std::to_string(p.lower.size()));
  p.sample_period = in.number<double>(in.take("sample period ", {"substeps "}), "sample period");
  p.substeps = in.number<int>(in.take("substeps ", {"hermite-simpson "}), "substeps");
  p.hermite_simpson_intervals = in.number<int>(in.take("hermite-simpson ", {"trapezoidal meshes"}), "hermite-simpson");
  p.trapezoidal_meshes = in.whole_numbers(in.take("trapezoidal meshes", {"mintime "}), "trapezoidal meshes");
  p.version = in.take("mintime ", {});
  return p;
}

}  // namespace

std::string sweep_parameter_line(const SweepParameters& parameters) {
  if (const auto* paper = std::get_if<PaperSweepParameters>(&parameters)) return paper_line(*paper);
  return problem_line(std::get<ProblemSweepParameters>(parameters));
}

SweepParameters parse_sweep_parameter_line(std::string_view line, const std::string& where) {
  if (line.substr(0, prefix.size()) != prefix) throw InvalidInput("inputs", where, "is not a mintime sweep CSV");
  ItemReader in(line.substr(prefix.size()), where);
  SweepParameters parameters;
  if (in.starts_with("law "))
    parameters = parse_paper(in);
  else if (in.starts_with("problem "))
    parameters = parse_problem(in);
  else
    in.fail("has neither 'law' nor 'problem' first");
  if (sweep_parameter_line(parameters) != line) in.fail("is not as its parameters would write it");
  return parameters;
}

std::size_t sweep_state_count(const SweepParameters& parameters) {
  if (const auto* paper = std::get_if<PaperSweepParameters>(&parameters))
    return static_cast<std::size_t>(paper->grid.x1_points) * static_cast<std::size_t>(paper->grid.x2_points);
  return std::get<ProblemSweepParameters>(parameters).states;
}

}  // namespace mintime
