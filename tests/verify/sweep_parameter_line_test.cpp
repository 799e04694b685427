// The first line of a sweep CSV: the text each kind of sweep writes, stated here from the format
// documented in docs/verification.md; any parameters read back exactly (to_chars's shortest form
// reads back to the same double); every malformed item refused by name.

#include "mintime/sweep_parameter_line.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mintime/error.hpp"
#include "mintime/random.hpp"

namespace mintime {
namespace {

PaperSweepParameters paper_defaults() {
  return {.law = "switching-curve",
          .bounds = {-1.0, 1.0},
          .grid = {},
          .trapezoidal_meshes = {50, 100, 200, 400},
          .hermite_simpson_intervals = 50,
          .closed_loop_step = 1e-5,
          .version = "0.0-test"};
}

ProblemSweepParameters problem_grid() {
  ProblemSweepParameters p;
  p.problem = "double-integrator";
  p.law = "switching-curve";
  p.lower = Eigen::Vector2d(-1.0, -0.5);
  p.upper = Eigen::Vector2d(1.0, 0.5);
  p.points = 3;
  p.states = 9;
  p.n = 2;
  p.sample_period = 0.001;
  p.substeps = 4;
  p.hermite_simpson_intervals = 60;
  p.trapezoidal_meshes = {50, 100, 200};
  p.version = "0.0-test";
  return p;
}

void expect_same(const PaperSweepParameters& a, const PaperSweepParameters& b) {
  EXPECT_EQ(a.law, b.law);
  EXPECT_EQ(a.bounds.lower, b.bounds.lower);
  EXPECT_EQ(a.bounds.upper, b.bounds.upper);
  EXPECT_EQ(a.grid.x1_min, b.grid.x1_min);
  EXPECT_EQ(a.grid.x1_max, b.grid.x1_max);
  EXPECT_EQ(a.grid.x1_points, b.grid.x1_points);
  EXPECT_EQ(a.grid.x2_min, b.grid.x2_min);
  EXPECT_EQ(a.grid.x2_max, b.grid.x2_max);
  EXPECT_EQ(a.grid.x2_points, b.grid.x2_points);
  EXPECT_EQ(a.trapezoidal_meshes, b.trapezoidal_meshes);
  EXPECT_EQ(a.hermite_simpson_intervals, b.hermite_simpson_intervals);
  EXPECT_EQ(a.closed_loop_step, b.closed_loop_step);
  EXPECT_EQ(a.version, b.version);
}

void expect_same(const ProblemSweepParameters& a, const ProblemSweepParameters& b) {
  EXPECT_EQ(a.problem, b.problem);
  EXPECT_EQ(a.law, b.law);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  EXPECT_EQ(a.samples, b.samples);
  if (a.samples > 0) {
    EXPECT_EQ(a.seed, b.seed);  // written for a sample only
  } else {
    EXPECT_EQ(a.points, b.points);  // written for a grid only
  }
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.n, b.n);
  EXPECT_EQ(a.sample_period, b.sample_period);
  EXPECT_EQ(a.substeps, b.substeps);
  EXPECT_EQ(a.hermite_simpson_intervals, b.hermite_simpson_intervals);
  EXPECT_EQ(a.trapezoidal_meshes, b.trapezoidal_meshes);
  EXPECT_EQ(a.version, b.version);
}

TEST(SweepParameterLine, ThePaperSweepWritesItsDocumentedLine) {
  EXPECT_EQ(sweep_parameter_line(paper_defaults()),
            "# mintime sweep: law switching-curve; bounds [-1, 1]; x1 [-4, 4] x 21; x2 [-2, 2] x 21; "
            "trapezoidal meshes 50 100 200 400; hermite-simpson 50; closed-loop step 1e-05; mintime 0.0-test; "
            "deterministic grid, no random draws");
}

TEST(SweepParameterLine, AProblemSweepWritesItsDocumentedLine) {
  ProblemSweepParameters p = problem_grid();
  EXPECT_EQ(sweep_parameter_line(p),
            "# mintime sweep: problem double-integrator; law switching-curve; box (-1 -0.5) to (1 0.5); "
            "grid 3 per component; states 9; n 2; sample period 0.001; substeps 4; hermite-simpson 60; "
            "trapezoidal meshes 50 100 200; mintime 0.0-test");
  p.samples = 40;
  p.seed = 7;
  p.states = 40;
  EXPECT_EQ(sweep_parameter_line(p),
            "# mintime sweep: problem double-integrator; law switching-curve; box (-1 -0.5) to (1 0.5); "
            "sample of 40 from seed 7; states 40; n 2; sample period 0.001; substeps 4; hermite-simpson 60; "
            "trapezoidal meshes 50 100 200; mintime 0.0-test");
}

TEST(SweepParameterLine, RandomParametersReadBackExactly) {
  // Seed 20261215: doubles over 40 binary orders of magnitude, both signs; names with "; " inside.
  RandomEngine engine(20261215);
  auto any = [&] { return (uniform(engine, 0.0, 1.0) < 0.5 ? -1.0 : 1.0) * std::exp2(uniform(engine, -20, 20)); };
  auto count = [&](int lo, int hi) { return static_cast<int>(std::floor(uniform(engine, lo, hi + 1.0))); };
  for (int k = 0; k < 2000; ++k) {
    PaperSweepParameters p = paper_defaults();
    p.law = k % 3 == 0 ? "a; law" : "law-" + std::to_string(k);
    p.bounds = {-std::abs(any()), std::abs(any())};
    p.grid = {any(), any(), count(2, 1001), any(), any(), count(2, 1001)};
    p.trapezoidal_meshes = {count(1, 100), count(1, 1000), count(1, 100000)};
    p.hermite_simpson_intervals = count(1, 1000000);
    p.closed_loop_step = std::abs(any());
    const std::string line = sweep_parameter_line(p);
    const SweepParameters back = parse_sweep_parameter_line(line, "case");
    ASSERT_TRUE(std::holds_alternative<PaperSweepParameters>(back)) << line;
    expect_same(std::get<PaperSweepParameters>(back), p);
    EXPECT_EQ(sweep_state_count(back), static_cast<std::size_t>(p.grid.x1_points * p.grid.x2_points));

    ProblemSweepParameters q = problem_grid();
    q.law = p.law;
    q.n = count(1, 6);
    q.lower.resize(q.n);
    q.upper.resize(q.n);
    for (int i = 0; i < q.n; ++i) {
      q.lower(i) = any();
      q.upper(i) = any();
    }
    q.samples = k % 2 == 0 ? 0 : count(1, 1000000);
    q.seed = static_cast<std::uint64_t>(engine());
    q.points = count(2, 1001);
    q.states = static_cast<std::size_t>(count(1, 1000000));
    q.sample_period = std::abs(any());
    const SweepParameters back_q = parse_sweep_parameter_line(sweep_parameter_line(q), "case");
    ASSERT_TRUE(std::holds_alternative<ProblemSweepParameters>(back_q)) << sweep_parameter_line(q);
    expect_same(std::get<ProblemSweepParameters>(back_q), q);
    EXPECT_EQ(sweep_state_count(back_q), q.states);
  }
}

// The message of the InvalidInput that parsing `line` throws ("" if none).
std::string refusal(const std::string& line) {
  try {
    parse_sweep_parameter_line(line, "input 2 line 1");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(SweepParameterLine, EveryMalformedItemIsRefusedByName) {
  const std::string paper = sweep_parameter_line(paper_defaults());
  const std::string problem = sweep_parameter_line(problem_grid());
  auto with = [](std::string line, const std::string& from, const std::string& to) {
    const std::size_t at = line.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return line.replace(at, from.size(), to);
  };
  struct Case {
    std::string line, named;
  };
  const Case cases[] = {
      {"mintime sweep: law x", "not a mintime sweep CSV"},
      {"# mintime sweep: rule x; bounds [-1, 1]", "neither 'law' nor 'problem'"},
      {with(paper, "bounds [-1, 1]", "bounds [-1]"), "'bounds'"},
      {with(paper, "bounds [-1, 1]", "bounds [-1, nan]"), "'nan' for its bounds"},
      {with(paper, "bounds [-1, 1]", "bounds [-1, inf]"), "'inf' for its bounds"},
      {with(paper, "x1 [-4, 4] x 21", "x1 [-4, 4] x twenty"), "x1 grid"},
      {with(paper, "x2 [-2, 2] x 21", "x2 [-2, 2] x 0"), "0 points in its x2 grid"},
      {with(paper, "x2 [-2, 2] x 21", "x2 [-2 2] x 21"), "x2 grid"},
      {with(paper, "meshes 50 100", "meshes 50 1e2"), "trapezoidal meshes"},
      {with(paper, "hermite-simpson 50", "hermite-simpson -"), "hermite-simpson"},
      {with(paper, "hermite-simpson 50", "simpson 50"), "nothing after 'trapezoidal meshes'"},
      {with(paper, "closed-loop step 1e-05", "closed-loop step 1e-05x"), "closed-loop step"},
      {paper + "; more", "text after 'deterministic grid"},
      {with(paper, "bounds [-1, 1]", "bounds [-1.0, 1]"), "not as its parameters would write it"},
      {with(problem, "box (-1 -0.5) to", "box (-1 -0.5) from"), "for its box"},
      {with(problem, "box (-1 -0.5) to (1 0.5)", "box (-1) to (1 0.5)"), "malformed box"},
      {with(problem, "grid 3 per component", "grid 3 per side"), "'grid 3 per side'"},
      {with(problem, "grid 3 per component", "grid 0 per component"), "0 points per component"},
      {with(problem, "grid 3 per component", "sample of 3"), "'sample of 3'"},
      {with(problem, "states 9", "states -9"), "states"},
      {with(problem, "n 2", "n 3"), "n 3 for a box of 2"},
      {with(problem, "sample period 0.001", "sample period nan"), "sample period"},
      {with(problem, "substeps 4", "substeps 4.5"), "substeps"},
  };
  for (const Case& c : cases) {
    const std::string message = refusal(c.line);
    EXPECT_NE(message.find("input 2 line 1"), std::string::npos) << c.line << " -> " << message;
    EXPECT_NE(message.find(c.named), std::string::npos)
        << c.line << " -> '" << message << "' lacks '" << c.named << "'";
  }
}

}  // namespace
}  // namespace mintime
