#pragma once
// `mintime verify` as a typed request: a law checked against the optimum, on the paper's case
// (problem "paper") or on another problem by the general verifier, once or as a sweep over
// initial states. The command line and Python are front ends over verify_options() and
// run_verify(); write_verify_files and to_json give each the same files and the same JSON.

#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "mintime/front_end_law.hpp"
#include "mintime/front_end_problem.hpp"
#include "mintime/parallel_for.hpp"
#include "mintime/problem_verification.hpp"
#include "mintime/request_options.hpp"
#include "mintime/sweep.hpp"
#include "mintime/sweep_table.hpp"
#include "mintime/verification.hpp"

namespace mintime {

/// Everything a verification is given; each field is the option of its name (verify_options),
/// but for front_end_law and front_end_problem, which only a front end in the same process can give.
struct VerifyRequest {
  std::string problem = "paper";  ///< "paper", "double-integrator" or "arm-torque"
  std::string law = "switching-curve";
  std::string law_library;                  ///< a shared library of the C ABI (law_abi.h) instead of `law`
  /// With law_library: the CPU time one call of it may take, s; 0: derived, the sample period and
  /// at least 1 ms. A call in progress for max(1 s, twice that) of wall time is hung.
  double law_timeout = 0.0;
  /// With law_library: load and call it in this process (trusted), not in a law host process.
  bool law_in_process = false;
  std::optional<FrontEndLaw> front_end_law;  ///< instead of `law`; not for a sweep
  std::string mutant = "none";               ///< a MutantKind's name (law_mutants.hpp): a wrong version of the law
  /// Instead of `problem` (a Python mintime.Problem), verified by the general verifier; only a
  /// front end in the same process gives it. Without sample_lower and sample_upper its coverage
  /// box is derived from its optimum.
  std::optional<FrontEndProblem> front_end_problem;
  /// The paper's case: its arm, start and target, bounds, steps, meshes, grids, coverage and seed;
  /// the general verifier takes its seed, and its meshes, intervals and coverage where given.
  VerificationOptions paper;
  bool no_torque_budget = false;
  std::string report;  ///< a file for the Markdown report; empty: none
  // A sweep over initial states.
  bool sweep = false;
  SweepGrid grid;  ///< the paper's sweep
  std::string shard = "1/1";
  std::string output = "sweep";  ///< the directory of sweep.csv and its heat maps
  unsigned workers = 0;
  double state_timeout = 300.0;
  bool no_plot = false;
  // The general verifier (problem other than "paper").
  double x1 = -5.0 * std::numbers::pi / 6.0, x2 = 0.0;  ///< double-integrator: the start
  double tau1_max = 30.0, tau2_max = 30.0;                ///< arm-torque: the torque limits
  ProblemVerificationOptions general;  ///< its closed loop, gap tolerance and HJB samples
  std::vector<double> sample_lower, sample_upper;  ///< the sample box; empty: the problem's
  int sweep_points = 11, sweep_samples = 0;
  std::vector<std::string> given;  ///< the options a front end set, in order (set_verify_option)
};

/// The group of the options that need `sweep`, and of those of a problem other than the paper's.
inline constexpr const char* verify_sweep_group = "Sweeps over the phase plane";
inline constexpr const char* verify_problem_group = "Other problems (--problem)";

/// The options of a verification, in --help order and in their groups.
const std::vector<RequestOption<VerifyRequest>>& verify_options();

/// Sets option `name` of `request` to `value` and records it as given; InvalidInput naming it.
void set_verify_option(VerifyRequest& request, const std::string& name, const OptionValue& value);

/// What a verification found: the report of the one asked for.
struct VerifyOutcome {
  std::optional<VerificationReport> paper;     ///< the paper's case
  std::optional<ProblemVerification> problem;  ///< another problem, by the general verifier
  std::string law_note;                        ///< how a built-in law was fitted to that problem
  std::optional<SweepTable> sweep;             ///< a sweep, or one shard of it
  bool whole_sweep = true;                     ///< not one shard of several
  bool heat_maps = false;                      ///< the sweep's heat maps are to be drawn
};

/// Validates the request (InvalidInput naming the option) and runs it; `progress` follows a sweep.
VerifyOutcome run_verify(const VerifyRequest& request, const ProgressCallback& progress = {});

/// The outcome's verdict.
CheckStatus verdict(const VerifyOutcome& outcome);

/// Writes what the request asks for beside the outcome: its Markdown report, or a sweep's CSV and
/// heat maps (sweep_table.hpp, write_sweep_files). Returns the sweep's CSV path, else "".
std::string write_verify_files(const VerifyOutcome& outcome, const VerifyRequest& request);

/// What `verify --json` prints: the report's JSON (with law_note for another problem), or a sweep's
/// summary with `sweep_csv`, the path write_verify_files returned.
nlohmann::json to_json(const VerifyOutcome& outcome, const std::string& sweep_csv);

}  // namespace mintime
