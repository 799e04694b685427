#include "mintime/multiphase_problem.hpp"

#include <string>

namespace mintime {

namespace detail {

MultiPhaseBounds combine_phase_bounds(const std::vector<Problem>& phases, int linkage_count,
                                      const std::vector<Bound>& linkage_bounds) {
  MultiPhaseBounds out;
  ProblemBounds& b = out.bounds;
  InitialGuess& guess = out.initial_guess;
  const auto count = static_cast<int>(phases.size());
  if (linkage_bounds.size() != static_cast<std::size_t>(linkage_count))
    throw InvalidInput("linkage_bounds.size()", std::to_string(linkage_bounds.size()),
                       "must equal the linkage's " + std::to_string(linkage_count));
  for (std::size_t j = 0; j < linkage_bounds.size(); ++j)
    validate_bound("linkage_bounds[" + std::to_string(j) + "]", linkage_bounds[j]);
  b.endpoint = linkage_bounds;
  int states = 0, controls = 0, parameters = count;
  for (int i = 0; i < count; ++i) {
    const Problem& phase = phases[static_cast<std::size_t>(i)];
    Problem checked = phase;
    // A phase may contribute nothing to the objective; the other rules are the problem's.
    if (checked.bounds.final_time_weight == 0.0) checked.bounds.final_time_weight = 1.0;
    try {
      validate(checked);
    } catch (const InvalidInput& e) {
      throw e.renamed("phases[" + std::to_string(i) + "]." + e.field());
    }
    const ProblemBounds& p = phase.bounds;
    out.layout.push_back(
        {states, phase.state_count(), controls, phase.control_count(), i, parameters, phase.parameter_count()});
    states += phase.state_count();
    controls += phase.control_count();
    parameters += phase.parameter_count();
    b.states.insert(b.states.end(), p.states.begin(), p.states.end());
    b.controls.insert(b.controls.end(), p.controls.begin(), p.controls.end());
    b.path.insert(b.path.end(), p.path.begin(), p.path.end());
    b.initial.insert(b.initial.end(), p.initial.begin(), p.initial.end());
    b.final.insert(b.final.end(), p.final.begin(), p.final.end());
    b.endpoint.insert(b.endpoint.end(), p.endpoint.begin(), p.endpoint.end());
  }
  // The durations, then each phase's own parameters; each started at its phase's guess.
  for (const Problem& phase : phases) {
    b.parameters.push_back(Bound{phase.bounds.final_time_min, phase.bounds.final_time_max});
    guess.parameters.push_back(phase.initial_guess.final_time);
  }
  for (const Problem& phase : phases)
    for (int k = 0; k < phase.parameter_count(); ++k) {
      b.parameters.push_back(phase.bounds.parameters[static_cast<std::size_t>(k)]);
      guess.parameters.push_back(parameter_guess(phase, k));
    }
  // s runs over [0, 1]; the objective is the phases' (durations and Φ in the Mayer term).
  b.final_time_min = b.final_time_max = guess.final_time = 1.0;
  b.final_time_weight = 0.0;
  b.running_cost_weight = 1.0;
  return out;
}

}  // namespace detail

std::vector<PhaseTrajectory> MultiPhaseProblem::phase_trajectories(const SolveResult& r) const {
  const Eigen::Index points = r.times.size();
  if (points < 2 || r.states.rows() != points || r.states.cols() != problem.state_count() ||
      r.controls.cols() != problem.control_count() || r.parameters.size() != problem.parameter_count())
    throw InvalidInput("result", std::to_string(r.states.cols()) + " state columns",
                       "must be a solution of the multi-phase problem (" + std::to_string(problem.state_count()) +
                           " states, " + std::to_string(problem.parameter_count()) + " parameters)");
  std::vector<PhaseTrajectory> out;
  double start = 0.0;
  for (const PhaseLayout& l : phases) {
    PhaseTrajectory p;
    p.start_time = start;
    p.duration = r.parameters(l.duration_parameter);
    p.times = start + (r.times.array() / r.final_time) * p.duration;  // s = t/tf with tf = 1
    p.states = r.states.middleCols(l.state_offset, l.state_count);
    p.controls = r.controls.middleCols(l.control_offset, l.control_count);
    p.parameters = r.parameters.segment(l.parameter_offset, l.parameter_count);
    start += p.duration;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace mintime
