// Renders the Google Benchmark JSON of bench/run's suites as docs/benchmarks.md: load the results,
// aggregate each table's rows (the medians of the repetitions), render each section. The solve
// tables carry the CasADi anchors and the goal (10× faster than the anchor) for the rows that have
// an anchor, the same solves through MUMPS beside them, and as the `mintime` command line makes
// them (its own getrusage answering Ipopt's timers), with what those timers cost per solve.
// Usage: bench_report SOLVE.json COMMAND [CONTROLLER.json [VERIFY.json [PYTHON.json]]] > docs/benchmarks.md

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace {

// Google Benchmark's JSON, read whole: it writes a counter's undefined aggregate (the coefficient
// of variation of a counter that is 0 in every repetition) as the bare literal NaN, which JSON has
// not; as null here.
nlohmann::json read_benchmark_json(std::istream& in) {
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at = text.find(": NaN"); at != std::string::npos; at = text.find(": NaN", at))
    text.replace(at, 5, ": null");
  return nlohmann::json::parse(text);
}

// CasADi Opti (SX, expanded) on the same Ipopt and MUMPS, N = 200, measured on this machine
// (the anchors of docs/benchmarks.md); the performance goal is a tenth.
const std::map<std::string, double> anchors = {
    {"double-integrator/trapezoidal", 35.0}, {"double-integrator/hermite-simpson", 67.0},
    {"arm-acceleration/trapezoidal", 112.0}, {"arm-torque/trapezoidal", 203.0}};
constexpr double goal_factor = 10.0;  // the goal: that many times faster than the anchor

// "yes", or by how much a solve of `ms` misses the goal against an anchor of `anchor_ms`.
std::string goal_verdict(double ms, double anchor_ms) {
  if (anchor_ms / ms >= goal_factor) return "yes";
  char text[64];
  std::snprintf(text, sizeof text, "no: %.2f× the goal's time", ms / (anchor_ms / goal_factor));
  return text;
}

// A solve row's name after its prefix, "problem/method/N:200/real_time": its problem/method,
// its N, and "problem/method/N:200", the key that pairs rows of the same solve.
std::string row_problem(const std::string& rest) { return rest.substr(0, rest.find("/N:")); }
int row_n(const std::string& rest) { return std::stoi(rest.substr(rest.find("/N:") + 3)); }
std::string row_key(const std::string& rest) { return rest.substr(0, rest.find('/', rest.find("/N:") + 1)); }

// The medians of the benchmarks of `results` named `prefix`…, each with the rest of its name.
template <class Row>
void for_each_median(const nlohmann::json& results, const std::string& prefix, const Row& row) {
  for (const auto& b : results["benchmarks"]) {
    if (b.value("aggregate_name", "") != "median") continue;
    const std::string name = b["run_name"];
    if (name.rfind(prefix, 0) == 0) row(b, name.substr(prefix.size()));
  }
}

// A library solve row: its time, iterations and tf.
struct LibrarySolve {
  double ms, iterations, final_time;
};

// What several tables share, aggregated once from the solve suite.
struct SolveFigures {
  double getrusage_ns = 0.0, command_line_getrusage_ns = 0.0;  // one call: Overhead/getrusage[-command-line]
  std::map<std::string, std::string> through_mumps;            // problem/method/N:200 → "ms, iterations"
  std::map<std::string, LibrarySolve> library;                 // problem/method/N:200 → the Solve/… row
};

SolveFigures aggregate(const nlohmann::json& results) {
  SolveFigures f;
  for_each_median(results, "Overhead/getrusage", [&](const nlohmann::json& b, const std::string& rest) {
    (rest.empty() ? f.getrusage_ns : f.command_line_getrusage_ns) = 1e9 / b.value("items_per_second", 1.0);
  });
  for_each_median(results, "Mumps/", [&](const nlohmann::json& b, const std::string& rest) {
    char text[64];
    std::snprintf(text, sizeof text, "%.1f, %.0f", b["real_time"].get<double>(), b.value("ipopt_iterations", 0.0));
    f.through_mumps[row_key(rest)] = text;
  });
  for_each_median(results, "Solve/", [&](const nlohmann::json& b, const std::string& rest) {
    f.library[row_key(rest)] = {b["real_time"].get<double>(), b.value("ipopt_iterations", 0.0),
                                b.value("final_time", 0.0)};
  });
  return f;
}

// The machine, the command and the date.
void render_header(const nlohmann::json& results, const char* command) {
  const auto& context = results["context"];
  std::printf("# Benchmarks\n\n");
  std::printf("Recorded by `%s` on %s.\n\n", command, context.value("date", "?").c_str());
  std::printf("- machine: %s, %d CPUs at %.0f MHz, CPU scaling %s\n", context.value("host_name", "?").c_str(),
              context.value("num_cpus", 0), context.value("mhz_per_cpu", 0.0),
              context.value("cpu_scaling_enabled", false) ? "on" : "off");
  std::printf("- mintime: Release, %s; Google Benchmark: Debian's package (built as %s)\n", MINTIME_COMPILER,
              context.value("library_build_type", "?").c_str());
  std::printf("- each figure: the median of the repetitions; one repetition is as many full solves from\n"
              "  the default guess as fit in the minimum time\n\n");
}

// The library's solves beside the anchors and MUMPS, and the goal line.
void render_solves(const nlohmann::json& results, const SolveFigures& f) {
  std::printf("## Collocation solves (Ipopt 3.11 with mintime's multifrontal LDLᵀ, reference BLAS)\n\n");
  std::printf(
      "Anchor: the same transcription in CasADi's Opti (SX, expanded) on the same Ipopt with MUMPS,\n"
      "measured on this machine at N = 200 for four rows (no other CasADi figure was recorded, and\n"
      "CasADi cannot be installed here to measure more); the goal:\n"
      "10 times faster than the anchor. The last column is the same solve through MUMPS\n"
      "(`IpoptOptions::linear.solver`), measured in the same run.\n\n");
  std::printf("How the solves are made fast: [solvers.md](solvers.md), \"Performance\".\n\n");
  std::printf(
      "| problem / method | N | solve, ms | Ipopt iterations | tf, s | anchor, ms | anchor / solve | goal: 10× "
      "| through MUMPS: ms, iterations |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  int anchored_rows = 0, rows_meeting = 0;
  for_each_median(results, "Solve/", [&](const nlohmann::json& b, const std::string& rest) {  // problem/method/N:200/…
    const std::string key = row_problem(rest);
    const int n = row_n(rest);
    const double ms = b["real_time"].get<double>();
    const auto mumps = f.through_mumps.find(row_key(rest));
    const auto anchor = anchors.find(key);
    std::string anchor_text = "—", ratio_text = "—", meets = "—";
    if (anchor != anchors.end() && n == 200) {
      char text[64];
      std::snprintf(text, sizeof text, "%.0f", anchor->second);
      anchor_text = text;
      const double ratio = anchor->second / ms;
      std::snprintf(text, sizeof text, "%.1f", ratio);
      ratio_text = text;
      meets = goal_verdict(ms, anchor->second);
      ++anchored_rows;
      if (ratio >= goal_factor) ++rows_meeting;
    }
    // A solve the multifrontal solver handed to MUMPS (IpoptOptions::max_factor_growth) is marked.
    const char* fallback = b.value("linear_solver", 1.0) == 3.0 ? " (redone with MUMPS)" : "";
    std::printf("| %s | %d | %.1f%s | %.0f | %.6f | %s | %s | %s | %s |\n", key.c_str(), n, ms, fallback,
                b.value("ipopt_iterations", 0.0), b.value("final_time", 0.0), anchor_text.c_str(), ratio_text.c_str(),
                meets.c_str(), mumps == f.through_mumps.end() ? "—" : mumps->second.c_str());
  });
  std::printf(
      "\nGoal: every row at least 10 times faster than CasADi's; of the %d rows with an anchor, %d %s. Where\n"
      "a solve's time goes: Ipopt's timers below, the rest in docs/solvers.md, \"Performance\".\n",
      anchored_rows, rows_meeting, rows_meeting == 1 ? "meets it" : "meet it");
}

// The same solves as the `mintime` executable makes them, its getrusage answering Ipopt's timers.
void render_command_line(const nlohmann::json& results, const SolveFigures& f) {
  bool printed_header = false;
  int command_line_anchored = 0, command_line_meeting = 0;
  for_each_median(results, "CommandLine/", [&](const nlohmann::json& b, const std::string& rest) {
    if (!printed_header) {
      std::printf(
          "\nThe same solves as the `mintime` command line makes them, in the same run: its getrusage\n"
          "(verify/app/cached_getrusage.hpp; the libraries and the Python module keep glibc's) answers\n"
          "Ipopt 3.11's always-on timers with at most one system call per millisecond, %.0f ns a call\n"
          "against %.0f (`Overhead/getrusage-command-line`, `Overhead/getrusage`; docs/solvers.md,\n"
          "\"Ipopt's timers, and the command line's getrusage\").\n\n"
          "| problem / method | N | library, ms | command line, ms | library / command line "
          "| Ipopt iterations, library / command line | tf, s, command line | getrusage calls "
          "| of them system calls | anchor / command line | goal: 10× |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n",
          f.command_line_getrusage_ns, f.getrusage_ns);
      printed_header = true;
    }
    const std::string key = row_problem(rest);
    const int n = row_n(rest);
    const double ms = b["real_time"].get<double>();
    const auto same = f.library.find(row_key(rest));
    const auto anchor = anchors.find(key);
    std::string library_ms = "—", ratio = "—", iterations = "—", anchor_ratio = "—", meets = "—";
    char text[64];
    if (same != f.library.end()) {
      std::snprintf(text, sizeof text, "%.1f", same->second.ms);
      library_ms = text;
      std::snprintf(text, sizeof text, "%.2f", same->second.ms / ms);
      ratio = text;
      std::snprintf(text, sizeof text, "%.0f / %.0f", same->second.iterations, b.value("ipopt_iterations", 0.0));
      iterations = text;
    }
    if (anchor != anchors.end() && n == 200) {
      std::snprintf(text, sizeof text, "%.1f", anchor->second / ms);
      anchor_ratio = text;
      meets = goal_verdict(ms, anchor->second);
      ++command_line_anchored;
      if (anchor->second / ms >= goal_factor) ++command_line_meeting;
    }
    std::printf("| %s | %d | %s | %.1f | %s | %s | %.6f | %.0f | %.0f | %s | %s |\n", key.c_str(), n,
                library_ms.c_str(), ms, ratio.c_str(), iterations.c_str(), b.value("final_time", 0.0),
                b.value("getrusage_calls", 0.0), b.value("getrusage_system_calls", 0.0), anchor_ratio.c_str(),
                meets.c_str());
  });
  if (command_line_anchored > 0)
    std::printf("\nAs the command line solves them, %d of the %d anchored rows %s the goal.\n", command_line_meeting,
                command_line_anchored, command_line_meeting == 1 ? "meets" : "meet");
}

// Analyses, factorizations and timer calls per solve.
void render_counts(const nlohmann::json& results, const SolveFigures& f) {
  std::printf("\n### Counts per solve: analyses, factorizations, Ipopt's timer calls (multifrontal rows above)\n\n");
  std::printf(
      "Counted in the last solve of each benchmark (`SolveResult::analyses`, `reused_analyses`,\n"
      "`factorizations`): the KKT pattern is analysed once per pattern on a thread and copied for\n"
      "every later solve of it (the same transcription again, the next start, mesh or state of the\n"
      "same size); a factorization is Ipopt's, one per iteration and more where it corrects the\n"
      "inertia. The getrusage calls of Ipopt 3.11's always-on timers are counted per timed solve\n"
      "by the benchmark's own getrusage; their share of the solve is those calls at the\n"
      "`Overhead/getrusage` time of this run, %.2f µs a call, over the row's solve time\n"
      "(docs/solvers.md, \"Ipopt's timers, and the command line's getrusage\").\n\n",
      f.getrusage_ns / 1e3);
  std::printf(
      "| problem / method | N | Ipopt iterations | analyses | of them copies | factorizations "
      "| factorizations per iteration | getrusage calls | their share of the solve |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for_each_median(results, "Solve/", [&](const nlohmann::json& b, const std::string& rest) {
    const double iterations = b.value("ipopt_iterations", 0.0);
    const double factorizations = b.value("factorizations", 0.0);
    const double calls = b.value("getrusage_calls", 0.0);
    const double share = calls * f.getrusage_ns * 1e-6 / b["real_time"].get<double>();  // ns against ms
    std::printf("| %s | %d | %.0f | %.0f | %.0f | %.0f | %.2f | %.0f | %.0f %% |\n", row_problem(rest).c_str(),
                row_n(rest), iterations, b.value("analyses", 0.0), b.value("reused_analyses", 0.0), factorizations,
                iterations > 0 ? factorizations / iterations : 0.0, calls, 100.0 * share);
  });
}

// The switching-time refinement of the solves.
void render_refinement(const nlohmann::json& results, const SolveFigures& f) {
  std::printf("\n### Switching-time refinement of the solves above (`solve --refine`)\n\n");
  std::printf("`refine_switching_times` on the converged solve of the row above with the same problem,\n"
              "method and N: structure, arc NLP, integrator check and certificate (docs/solvers.md,\n"
              "\"Switching-time refinement\"). Its budget: at most 20 ms added to the torque-limited arm's\n"
              "solve.\n\n");
  std::printf(
      "| problem / method | N | collocation solve, ms | refinement, ms | Ipopt iterations | refined tf, s "
      "| tf change | tf error estimate |\n|---|---|---|---|---|---|---|---|\n");
  for_each_median(results, "Refine/", [&](const nlohmann::json& b, const std::string& rest) {
    const auto solve = f.library.find(row_key(rest));
    char solve_text[32] = "—";
    if (solve != f.library.end()) std::snprintf(solve_text, sizeof solve_text, "%.1f", solve->second.ms);
    std::printf("| %s | %d | %s | %.1f | %.0f | %.12f | %.1e | %.0e |\n", row_problem(rest).c_str(), row_n(rest),
                solve_text, b["real_time"].get<double>(), b.value("ipopt_iterations", 0.0), b.value("final_time", 0.0),
                b.value("final_time_change", 0.0), b.value("final_time_error", 0.0));
  });
}

// The alternative formulation and the free final state's guesses.
void render_variants(const nlohmann::json& results) {
  std::printf("\n### Another formulation, measured beside the shipped one\n\n");
  std::printf("The acceleration-bounded arm with θ̈ as controls (bounded) and the inverse dynamics\n"
              "M(θ)θ̈ + C + G − τ = 0 as path equalities, instead of the shipped θ̈ = M⁻¹(τ − C − G) as a\n"
              "bounded path constraint; same optimum, same default guess (docs/solvers.md).\n\n");
  std::printf("| method | N | solve, ms | Ipopt iterations | tf, s |\n|---|---|---|---|---|\n");
  for_each_median(results, "Variant/", [&](const nlohmann::json& b, const std::string& name) {  // problem/method/N:200/…
    const std::string rest = name.substr(name.find('/') + 1);
    std::printf("| %s | %d | %.1f | %.0f | %.6f |\n", row_problem(rest).c_str(), row_n(rest),
                b["real_time"].get<double>(), b.value("ipopt_iterations", 0.0), b.value("final_time", 0.0));
  });
  std::printf("\n### A free final state's default guess (`Guess/clock-gain/…`)\n\n");
  std::printf(
      "ẍ = t·u with the clock t as a state whose final value is free and unbounded: a clock guessed\n"
      "as 0 makes ∂f/∂u vanish at every point. The default guess rolls the clock out along the\n"
      "dynamics; beside it a plain user guess (x linear, the clock t, u = 0) and the zero clock the\n"
      "default guess used to give (docs/solvers.md, \"Start strategies\"). Same optimum in each row.\n\n");
  std::printf(
      "| method | N | guess | solve, ms | Ipopt iterations | regularized | linear solver | tf, s |\n"
      "|---|---|---|---|---|---|---|---|\n");
  for_each_median(results, "Guess/clock-gain/", [&](const nlohmann::json& b, const std::string& rest) {  // method/guess/N:400
    const std::string method = rest.substr(0, rest.find('/'));
    const std::string guess = rest.substr(rest.find('/') + 1, rest.find("/N:") - rest.find('/') - 1);
    std::printf("| %s | %d | %s | %.1f | %.0f | %.0f | %s | %.6f |\n", method.c_str(), row_n(rest), guess.c_str(),
                b["real_time"].get<double>(), b.value("ipopt_iterations", 0.0), b.value("regularized_iterations", 0.0),
                b.value("linear_solver", 1.0) == 3.0 ? "redone with MUMPS" : "multifrontal",
                b.value("final_time", 0.0));
  });
}

// One collocation point's derivatives, and the Hessian's goal.
void render_points(const nlohmann::json& results) {
  std::printf("\n### One collocation point's derivatives (median of the repetitions)\n\n");
  std::printf(
      "What the transcription evaluates at every point and iteration: the model's Jacobian (Eigen's\n"
      "AutoDiff, n + m directions) and the weighted Hessian of its outputs (second-order adjoints,\n"
      "taped_dual.hpp); beside them, measured in the same run, the arm's Hessian by one SecondOrderDual\n"
      "pass (the method before) and by a control-affine split (an experiment; docs/solvers.md).\n\n");
  std::printf("| problem | derivatives | ns per point |\n|---|---|---|\n");
  double arm_hessian_ns = 0.0;  // the shipped pass on the torque-limited arm
  for_each_median(results, "Point/", [&](const nlohmann::json& b, const std::string& rest) {  // problem/what
    const double ns = 1e9 / b.value("items_per_second", 1.0);
    if (rest == "arm-torque/weighted-hessian") arm_hessian_ns = ns;
    std::printf("| %s | %s | %.0f |\n", rest.substr(0, rest.find('/')).c_str(), rest.substr(rest.find('/') + 1).c_str(),
                ns);
  });
  // The performance goal for the arm's per-point Hessian.
  constexpr double arm_hessian_goal_ns = 300.0;
  if (arm_hessian_ns > 0.0)
    std::printf("\nGoal: the arm's weighted Hessian in at most %.0f ns per point; measured %.0f ns: %s.\n",
                arm_hessian_goal_ns, arm_hessian_ns,
                arm_hessian_ns <= arm_hessian_goal_ns
                    ? "met"
                    : ("not met, " + std::to_string(arm_hessian_ns / arm_hessian_goal_ns).substr(0, 4) +
                       "x the goal")
                          .c_str());
}

// The control laws against their targets.
void render_controllers(const nlohmann::json& controller) {
  // The goals set for the control laws, ns per call (per state for the batched ones).
  const std::map<std::string, std::pair<double, std::string>> targets = {
      {"BM_Law", {1.5, "hand-written -sgn(x1 + 0.5 x2|x2|): 1.2-1.8 ns; CasADi SX call 79 ns, generated C 3.7 ns"}},
      {"BM_TimeToGo", {3.0, "hand-written: 2.5 ns"}},
      {"BM_FeedbackLinearization<true>/coriolis:0", {20.0, "hand-written, four trig calls: 32.5 ns; CasADi generated C 35.5 ns, SX call 187 ns"}},
      {"BM_ControllerStepWithObserver", {30.0, "Ruckig's online update for the same two joints: 85-91 ns"}},
      {"BM_ControllerStepWithObserverLatency", {30.0, "the same step as a latency"}},
      {"BM_BatchedLaw", {0.5, "-"}}};
  std::printf("\n## Control laws, per call (median of 5 repetitions)\n\n");
  std::printf("Throughput: independent calls back to back. `BM_ControllerStepWithObserverLatency` chains\n"
              "each step's measurement to the last step's torque, so steps cannot overlap: the time\n"
              "from a measurement to its torque. `BM_MpcStep` is the MPC alternative: a warm-started\n"
              "trapezoidal re-solve (N intervals, Ipopt) of one joint's remaining minimum-time problem\n"
              "at every control step.\n\n");
  std::printf("| benchmark | ns per item | target, ns | meets | anchor measured here |\n|---|---|---|---|---|\n");
  for (const auto& b : controller["benchmarks"]) {
    if (b.value("aggregate_name", "") != "median") continue;
    const std::string name = b["run_name"];
    const double per_item = 1e9 / b.value("items_per_second", 1.0);
    const auto t = targets.find(name);
    std::string target = "—", meets = "—", anchor = "—";
    if (t != targets.end()) {
      char text[64];
      std::snprintf(text, sizeof text, "%.1f", t->second.first);
      target = text;
      std::snprintf(text, sizeof text, "no: %.2f× the target", per_item / t->second.first);
      meets = per_item <= t->second.first ? "yes" : text;
      anchor = t->second.second;
    }
    if (name.rfind("BM_SinCos", 0) == 0)
      anchor = "largest error " + std::to_string(static_cast<int>(b.value("max_ulp", 0.0))) + " ulp of glibc";
    if (name.rfind("BM_MpcStep", 0) == 0) {
      std::printf("| %s | %.0f (%.2f ms, %.1f Ipopt iterations) | — | — | the law's own step is the row BM_ControllerStep |\n",
                  name.c_str(), per_item, per_item * 1e-6, b.value("ipopt_iterations", 0.0));
      continue;
    }
    std::printf("| %s | %.2f | %s | %s | %s |\n", name.c_str(), per_item, target.c_str(), meets.c_str(), anchor.c_str());
  }
  std::printf("\nWhy the misses, and what each change to the kernels measured: [design.md](design.md),\n"
              "\"Benchmarks\". At this scale the machine's figures move by 10-30%% between runs.\n");
}

// A verification at default options, its 64 coverage states on 1 and 2 worker processes.
void render_coverage(const std::vector<nlohmann::json>& rows) {
  if (rows.empty()) return;
  std::printf(
      "\n### A verification's coverage sample (`BM_Coverage…`)\n\n"
      "One whole `verify_problem` at default options on a 2-state problem (docs/examples/03 and 09), its\n"
      "64 coverage states run in `workers` processes (`ProblemVerificationOptions::workers`, `--workers`),\n"
      "each state's Hermite–Simpson solve starting from x0's optimum: wall time of the whole verification,\n"
      "x0's own checks (collocation sequence, refinement, closed loop) included. The goal: 64 coverage\n"
      "states of a 2-state problem in at most 5 s on 2 cores. [verification.md](verification.md), \"Coverage\".\n\n"
      "| benchmark | s per verification | its 64 coverage states over that time, per second |\n|---|---|---|\n");
  for (const nlohmann::json& b : rows) {
    const double states_per_second = b.value("items_per_second", 0.0);
    std::printf("| %s | %.2f | %.1f |\n", b["run_name"].get<std::string>().c_str(),
                b.value("coverage_states", 64.0) / states_per_second, states_per_second);
  }
}

// A row of render_isolation rather than of the verification table.
bool is_isolation_row(const std::string& name) {
  return name.rfind("BM_LawLibraryClosedLoop", 0) == 0 || name.rfind("BM_VerifyLawLibrary", 0) == 0;
}

// What running a law library in a host process of its own costs, beside running it in process.
void render_isolation(const nlohmann::json& verifier) {
  std::map<std::string, nlohmann::json> by_name;
  for (const auto& b : verifier["benchmarks"])
    if (b.value("aggregate_name", "") == "median" && is_isolation_row(b["run_name"].get<std::string>()))
      by_name[b["run_name"].get<std::string>()] = b;
  const auto ms = [&](const std::string& name) {
    return by_name.count(name) ? by_name[name].value("real_time", 0.0) : 0.0;
  };
  const double builtin = ms("BM_LawLibraryClosedLoop/variant:0/real_time");
  const double in_process = ms("BM_LawLibraryClosedLoop/variant:1/real_time");
  const double hosted = ms("BM_LawLibraryClosedLoop/variant:2/real_time");
  const double calls = by_name.count("BM_LawLibraryClosedLoop/variant:1/real_time")
                           ? by_name["BM_LawLibraryClosedLoop/variant:1/real_time"].value("law_calls", 1.0)
                           : 1.0;
  const double verify_in_process = ms("BM_VerifyLawLibrary/hosted:0/real_time");
  const double verify_hosted = ms("BM_VerifyLawLibrary/hosted:1/real_time");
  if (hosted == 0.0 || verify_hosted == 0.0) return;
  std::printf(
      "\n### A law library in its host process (`BM_LawLibraryClosedLoop`, `BM_VerifyLawLibrary`)\n\n"
      "Law (22) compiled in C (tests/verify/laws/switching_curve_law.c), one closed-loop run on the double\n"
      "integrator from the paper's first start at Ts = 1 ms (%.0f law calls), wall time, in one run:\n"
      "[verification.md](verification.md), \"A law of your own\".\n\n"
      "| run | ms per run | beside the row above |\n|---|---|---|\n"
      "| the built-in law (22) | %.3f | |\n"
      "| the library, in process (`--law-in-process`): each call through its guards | %.3f | %+.1f ns per call |\n"
      "| the library in a host process of its own (the default): fork, load, result back | %.3f | %+.2f ms per run |\n"
      "| `verify --problem double-integrator --coverage-samples 0`, in process | %.1f | |\n"
      "| the same in its host process | %.1f | %.2fx |\n",
      calls, builtin, in_process, 1e6 * (in_process - builtin) / calls, hosted, hosted - in_process,
      verify_in_process, verify_hosted, verify_hosted / verify_in_process);
}

// Verification's rates, and where a sweep state's first mesh starts.
void render_verification(const nlohmann::json& verifier) {
  std::printf("\n## Verification (median of 3 repetitions)\n\n");
  std::printf(
      "`BM_VerifyState`: the paper-case checks of one initial state, cycling through the default\n"
      "sweep's 440 states, through the libraries; `BM_VerifyStateAsCommandLine` the same with the\n"
      "`mintime` executable's getrusage answering Ipopt's timers, so its rate is `verify --sweep`'s\n"
      "states per second per core (docs/solvers.md, \"Ipopt's timers, and the command line's getrusage\"). The goal, 4x\n"
      "the sweep's rate before the warm starts, is a ratio, measured with both binaries alternating\n"
      "in one run on this noisy machine: [verification.md](verification.md), \"Sweep throughput\"\n"
      "(4.7x). The others: one whole `verify --problem` run each, its 64 coverage states on one worker\n"
      "process, Ipopt's timers answered by glibc.\n\n");
  std::printf("| benchmark | ms per item | items per second per core |\n|---|---|---|\n");
  std::vector<nlohmann::json> starts;    // BM_SweepStart/start:K, tabled apart below
  std::vector<nlohmann::json> coverage;  // BM_Coverage…/workers:K, likewise
  for (const auto& b : verifier["benchmarks"]) {
    if (b.value("aggregate_name", "") != "median" || is_isolation_row(b["run_name"].get<std::string>())) continue;
    if (b["run_name"].get<std::string>().rfind("BM_SweepStart/", 0) == 0) {
      starts.push_back(b);
      continue;
    }
    if (b["run_name"].get<std::string>().rfind("BM_Coverage", 0) == 0) {
      coverage.push_back(b);
      continue;
    }
    const double rate = b.value("items_per_second", 0.0);
    std::printf("| %s | %.1f | %.1f |\n", b["run_name"].get<std::string>().c_str(), 1e3 / rate, rate);
  }
  render_coverage(coverage);
  render_isolation(verifier);
  if (!starts.empty()) {
    // The order of SweepStart in bench/verify_benchmark.cpp.
    const char* names[] = {"its own arcs and Pontryagin costates (verify_state's start)",
                           "the neighbour's optimum with its multipliers",
                           "the same, then primal only where it fails (verify_state's fallback)",
                           "the neighbour's optimum, primal only", "the default guess at the neighbour's tf"};
    std::printf(
        "\n### Where a sweep state's first mesh starts (`BM_SweepStart`)\n\n"
        "The goal's neighbour warm start, measured against the start the sweep uses: each of %.0f states of\n"
        "the default grid (those with a left neighbour, both with one switch inside (0, T)) solved on its\n"
        "first mesh (trapezoidal N = 50, a node on its switch) from each start; tf compared with the solve\n"
        "from its own start. %.0f%% of the states have a neighbour whose arcs switch the same way (the others\n"
        "lie across the switching curve from it). [verification.md](verification.md), \"Sweep throughput\".\n\n"
        "| start | ms per state | Ipopt iterations per state | converged | of those whose neighbour switches the "
        "same "
        "way | largest \\|tf − own start's tf\\| |\n"
        "|---|---|---|---|---|---|\n",
        starts.front().value("states", 0.0), 100.0 * starts.front().value("same_sequence", 0.0));
    for (const nlohmann::json& b : starts) {
      const std::string run = b["run_name"].get<std::string>();
      const auto k = static_cast<std::size_t>(std::stoi(run.substr(run.find("start:") + 6)));
      std::printf("| %s | %.2f | %.2f | %.1f%% | %.1f%% | %.1e |\n", k < 5 ? names[k] : run.c_str(),
                  1e3 / b.value("items_per_second", 0.0), b.value("iterations", 0.0),
                  100.0 * b.value("converged", 0.0), 100.0 * b.value("converged_same_sequence", 0.0),
                  b.value("worst_tf_difference", 0.0));
    }
  }
}

// A row of render_python_problems rather than of render_python.
bool is_python_problem_row(const std::string& name) {
  return name.rfind("BM_ArmTorqueSolve_", 0) == 0 || name.rfind("BM_PythonProblemTrace", 0) == 0;
}

// One arm-torque row of BM_ArmTorqueSolve: each side's median solve time, iterations and tf.
struct ArmTorqueRow {
  double builtin_ms = 0.0, python_ms = 0.0;
  double builtin_iterations = 0.0, python_iterations = 0.0, builtin_tf = 0.0, python_tf = 0.0;
};

// The built-in arm-torque beside mintime.examples.torque_arm, its Python twin.
void render_python_problems(const nlohmann::json& python) {
  std::map<std::pair<int, int>, ArmTorqueRow> rows;  // (method, N)
  double trace_ms = 0.0;
  for (const auto& b : python["benchmarks"]) {
    if (b.value("aggregate_name", "") != "median") continue;
    const std::string name = b["run_name"].get<std::string>();
    if (name.rfind("BM_PythonProblemTrace", 0) == 0) trace_ms = 1e3 / b.value("items_per_second", 1.0);
    if (name.rfind("BM_ArmTorqueSolve_", 0) != 0) continue;
    const std::size_t slash = name.find('/');
    const bool is_python = name.substr(0, slash) == "BM_ArmTorqueSolve_python";
    const std::string args = name.substr(slash + 1);  // "method/N"
    ArmTorqueRow& row = rows[{std::stoi(args), std::stoi(args.substr(args.find('/') + 1))}];
    (is_python ? row.python_ms : row.builtin_ms) = b.value("real_time", 0.0);
    (is_python ? row.python_iterations : row.builtin_iterations) = b.value("ipopt_iterations", 0.0);
    (is_python ? row.python_tf : row.builtin_tf) = b.value("final_time", 0.0);
  }
  if (rows.empty()) return;
  std::printf("\n## Problems written in Python (median of 3 repetitions)\n\n");
  std::printf(
      "`mintime.examples.torque_arm()`, the built-in arm-torque written in Python with `mintime.Problem`\n"
      "(recorded once into expression graphs that C++ differentiates with the same AD scalars),\n"
      "beside `mintime.solve(\"arm-torque\")`, one solve each from tf guess 1, timed by the solver's\n"
      "`solve_seconds`, row by row in one run (`BM_ArmTorqueSolve_*`). Recording the arm's\n"
      "functions (`BM_PythonProblemTrace`): %.2f ms.\n\n",
      trace_ms);
  std::printf("| method | N | built-in | Python | Python / built-in | iterations | tf built-in − Python |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& [row, r] : rows)
    std::printf("| %s | %d | %.2f ms | %.2f ms | %.2f | %.0f / %.0f | %.1e |\n",
                row.first == 0 ? "trapezoidal" : "hermite-simpson", row.second, r.builtin_ms, r.python_ms,
                r.builtin_ms > 0.0 ? r.python_ms / r.builtin_ms : 0.0, r.builtin_iterations, r.python_iterations,
                r.builtin_tf - r.python_tf);
}

// Python laws beside C++ ones.
void render_python(const nlohmann::json& python) {
  // Per benchmark (without its _cpp or _python) the median time per item in each language.
  std::map<std::string, std::map<std::string, double>> per_item;
  std::map<std::string, double> law_calls;  // per verification, counted in an untimed run
  std::map<std::string, double> parts;      // BM_PythonCallPart_*: ns
  for (const auto& b : python["benchmarks"]) {
    if (b.value("aggregate_name", "") != "median") continue;
    std::string name = b["run_name"].get<std::string>();
    if (is_python_problem_row(name)) continue;  // render_python_problems
    if (const std::size_t real = name.find("/real_time"); real != std::string::npos) name.erase(real);
    const std::size_t split = name.rfind('_');
    const double seconds = 1.0 / b.value("items_per_second", 0.0);
    if (name.rfind("BM_PythonCallPart_", 0) == 0)
      parts[name.substr(split + 1)] = seconds * 1e9;
    else
      per_item[name.substr(0, split)][name.substr(split + 1)] = seconds;
    if (b.contains("law_calls")) law_calls[name.substr(0, split)] = b["law_calls"].get<double>();
  }
  std::printf("\n## Python laws (median of 3 repetitions)\n\n");
  std::printf(
      "The paper's law written in Python (tests/python/test_verify.py's `switching_curve`), called\n"
      "through the Python module's adapter with the GIL taken for each call, beside the same law in\n"
      "C++, in one run: `BM_LawCall` one evaluation, `BM_VerifyProblem` a whole `verify(problem=\n"
      "\"double-integrator\")`, `BM_VerifyPaperDefaults` the paper's case with the defaults\n"
      "(`mintime.verify(law)`), `BM_VerifyPaper` with the Python tests' lighter options; the law's\n"
      "calls per verification counted in a run of its own. [python.md](python.md), \"Cost of a\n"
      "Python law\".\n\n");
  std::printf("| benchmark | law calls | C++ law | Python law | Python / C++ |\n|---|---|---|---|---|\n");
  for (const auto& [name, times] : per_item) {
    const double cpp = times.count("cpp") ? times.at("cpp") : 0.0;
    const double py = times.count("python") ? times.at("python") : 0.0;
    const bool call = name == "BM_LawCall";
    const double scale = call ? 1e9 : 1e3;
    const char* unit = call ? "ns" : "ms";
    const std::string calls = call                    ? "1"
                              : law_calls.count(name) ? std::to_string(std::lround(law_calls.at(name)))
                                                      : "—";
    std::printf("| %s | %s | %.1f %s | %.1f %s | %.1f |\n", name.c_str(), calls.c_str(), cpp * scale, unit,
                py * scale, unit, cpp > 0.0 ? py / cpp : 0.0);
  }
  if (!parts.empty()) {
    std::printf(
        "\nWhere one Python call's time goes, each part measured alone (`BM_PythonCallPart_*`): the\n"
        "GIL taken and given back, the NumPy array of x made, the function called and its float\n"
        "converted.\n\n| part | ns |\n|---|---|\n");
    for (const auto& [part, ns] : parts) std::printf("| %s | %.1f |\n", part.c_str(), ns);
  }
}

// The JSON file at `path`; nullopt (and a message) when it cannot be read.
std::optional<nlohmann::json> load(const char* path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "bench_report: cannot read " << path << "\n";
    return std::nullopt;
  }
  return read_benchmark_json(in);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 6) {
    std::cerr << "usage: bench_report SOLVE.json COMMAND [CONTROLLER.json [VERIFY.json [PYTHON.json]]]\n";
    return 2;
  }
  std::vector<nlohmann::json> loaded;
  for (int k = 1; k < argc; ++k) {
    if (k == 2) continue;  // the command
    std::optional<nlohmann::json> results = load(argv[k]);
    if (!results) return 2;
    loaded.push_back(std::move(*results));
  }
  const nlohmann::json& results = loaded[0];
  const SolveFigures figures = aggregate(results);
  render_header(results, argv[2]);
  render_solves(results, figures);
  render_command_line(results, figures);
  render_counts(results, figures);
  render_refinement(results, figures);
  render_variants(results);
  render_points(results);
  if (loaded.size() >= 2) render_controllers(loaded[1]);
  if (loaded.size() >= 3) render_verification(loaded[2]);
  if (loaded.size() >= 4) render_python(loaded[3]);
  if (loaded.size() >= 4) render_python_problems(loaded[3]);
  return 0;
}
