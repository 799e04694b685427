#pragma once
// A sequence of phases, each with its own model (dynamics, path constraints, costs, endpoint
// functions, parameters), its own bounds and a free duration, joined by linkage constraints; made
// into one Problem on a normalized time s ∈ [0, 1] with the phases side by side:
//   dx_i/ds = d_i f_i(x_i, u_i, p_i, t_i),   t_i = d_1 + … + d_{i−1} + s d_i,
// the durations d_i static parameters bounded by each phase's [final_time_min, final_time_max]
// (started at its initial_guess.final_time), the objective Σ_i (w_t,i d_i + w_L,i d_i ∫₀¹ L_i ds + Φ_i)
// with each phase's weights, and ℓ_lo ≤ ℓ(x(0), x(1), d) ≤ ℓ_hi the linkage (continuity of
// states, a state jump, a waypoint shared by two phases), besides each phase's own ψ_i.
// Scaling each free-duration phase onto [0, 1] and posing the phases side by side makes one mesh
// serve all of them, so the transcription, its exact derivatives and every solver apply
// unchanged; the price is one mesh for all phases and per-point derivatives dense across them
// (docs/solvers.md, "Phases"). The switching-time
// refinement (switching_time_refinement.hpp) is the same construction for bang-bang arcs, with
// each arc's control fixed and its dynamics integrated rather than collocated.
//
// A linkage is a struct with
//   static constexpr int linkage_count;
//   template <class S> Eigen::Matrix<S, linkage_count, 1> linkage(x0, xf, d) const;
// with x0, xf every phase's initial and final states stacked in phase order (phase i's first
// component at PhaseLayout::state_offset) and d the durations.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "mintime/autodiff_point_functions.hpp"
#include "mintime/error.hpp"
#include "mintime/solve_result.hpp"

namespace mintime {

/// One phase: a model (autodiff_point_functions.hpp), its bounds and where it starts;
/// final_time_min/max bound its duration and initial_guess.final_time starts it,
/// final_time_weight and running_cost_weight weigh its objective.
template <class M>
struct Phase {
  M model;
  ProblemBounds bounds;
  InitialGuess initial_guess = {};
};

/// Where phase i's pieces sit in the combined problem.
struct PhaseLayout {
  int state_offset = 0, state_count = 0;
  int control_offset = 0, control_count = 0;
  int duration_parameter = 0;  ///< d_i's index among the parameters (the durations come first)
  int parameter_offset = 0, parameter_count = 0;
};

/// One phase's share of a solution, in real time.
struct PhaseTrajectory {
  double start_time = 0.0;
  double duration = 0.0;
  Eigen::VectorXd times;       ///< start_time + s d_i at every collocation point
  Eigen::MatrixXd states;      ///< the phase's own states, one row per point
  Eigen::MatrixXd controls;    ///< the phase's own controls, one row per point
  Eigen::VectorXd parameters;  ///< the phase's own static parameters
};

/// The combined problem and where each phase sits in it.
struct MultiPhaseProblem {
  Problem problem;
  std::vector<PhaseLayout> phases;
  /// Each phase's trajectory in real time from a solution of `problem`; InvalidInput when the
  /// result does not fit it.
  [[nodiscard]] std::vector<PhaseTrajectory> phase_trajectories(const SolveResult& result) const;
};

namespace detail {

template <std::size_t K>
constexpr int prefix_sum(const std::array<int, K>& a, std::size_t i) {
  int sum = 0;
  for (std::size_t j = 0; j < i; ++j) sum += a[j];
  return sum;
}

template <class L>
constexpr int linkage_count_of() {
  if constexpr (requires { L::linkage_count; }) {
    return L::linkage_count;
  } else {
    return 0;
  }
}

/// The phases as one model on s ∈ [0, 1] (see the file's comment); durations first in p.
template <class Linkage, class... M>
struct MultiPhaseModel {
  static constexpr std::size_t K = sizeof...(M);
  static constexpr std::array<int, K> n_of{M::state_count...};
  static constexpr std::array<int, K> m_of{M::control_count...};
  static constexpr std::array<int, K> nc_of{path_count_of<M>()...};
  static constexpr std::array<int, K> np_of{parameter_count_of<M>()...};
  static constexpr std::array<int, K> nk_of{endpoint_count_of<M>()...};
  static constexpr int nl = linkage_count_of<Linkage>();

  static constexpr int state_count = (M::state_count + ...);
  static constexpr int control_count = (M::control_count + ...);
  static constexpr int path_count = (path_count_of<M>() + ...);
  static constexpr int parameter_count = static_cast<int>(K) + (parameter_count_of<M>() + ...);
  static constexpr int endpoint_count = nl + (endpoint_count_of<M>() + ...);
  static constexpr bool timed = (is_time_dependent<M> || ...);
  static constexpr bool any_cost = (has_cost<M, double> || ...);

  template <class S>
  using X = Eigen::Matrix<S, state_count, 1>;
  template <class S>
  using U = Eigen::Matrix<S, control_count, 1>;
  template <class S>
  using P = Eigen::Matrix<S, parameter_count, 1>;

  std::tuple<M...> phases;
  Linkage link;
  std::array<double, K> time_weight;
  std::array<double, K> cost_weight;

  template <class S>
  X<S> dynamics(const S& s, const X<S>& x, const U<S>& u, const P<S>& p) const requires timed {
    return stacked_dynamics<S>(s, x, u, p);
  }
  template <class S>
  X<S> dynamics(const X<S>& x, const U<S>& u, const P<S>& p) const requires(!timed) {
    return stacked_dynamics<S>(S(0.0), x, u, p);
  }
  template <class S>
  Eigen::Matrix<S, path_count, 1> path(const S& s, const X<S>& x, const U<S>& u, const P<S>& p) const
      requires(timed&& path_count > 0) {
    return stacked_path<S>(s, x, u, p);
  }
  template <class S>
  Eigen::Matrix<S, path_count, 1> path(const X<S>& x, const U<S>& u, const P<S>& p) const
      requires(!timed && path_count > 0) {
    return stacked_path<S>(S(0.0), x, u, p);
  }
  template <class S>
  S running_cost(const S& s, const X<S>& x, const U<S>& u, const P<S>& p) const requires(timed&& any_cost) {
    return summed_cost<S>(s, x, u, p);
  }
  template <class S>
  S running_cost(const X<S>& x, const U<S>& u, const P<S>& p) const requires(!timed && any_cost) {
    return summed_cost<S>(S(0.0), x, u, p);
  }
  template <class S>
  Eigen::Matrix<S, endpoint_count, 1> endpoint(const X<S>& x0, const X<S>& xf, const S&, const P<S>& p) const
      requires(endpoint_count > 0) {
    Eigen::Matrix<S, endpoint_count, 1> out;
    if constexpr (nl > 0) out.template head<nl>() = link.template linkage<S>(x0, xf, p.template head<K>());
    for_each_phase([&]<std::size_t I>() {
      if constexpr (nk_of[I] > 0) {
        const auto [a0, af, pp] = phase_ends<I, S>(x0, xf, p);
        out.template segment<nk_of[I]>(nl + prefix_sum(nk_of, I)) =
            call_endpoint<S>(std::get<I>(phases), a0, af, duration<I>(p), pp);
      }
    });
    return out;
  }
  /// Σ w_t,i d_i + Φ_i: the durations' share of the objective and each phase's Mayer cost.
  template <class S>
  S mayer_cost(const X<S>& x0, const X<S>& xf, const S&, const P<S>& p) const {
    S sum = S(0.0);
    for_each_phase([&]<std::size_t I>() {
      const auto [a0, af, pp] = phase_ends<I, S>(x0, xf, p);
      sum += duration<I>(p) * time_weight[I] + call_mayer<S>(std::get<I>(phases), a0, af, duration<I>(p), pp);
    });
    return sum;
  }

 private:
  template <class F>
  static void for_each_phase(F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) { (f.template operator()<I>(), ...); }
    (std::make_index_sequence<K>{});
  }

  template <std::size_t I>
  using PhaseModel = std::tuple_element_t<I, std::tuple<M...>>;

  // d_I, the I-th parameter.
  template <std::size_t I, class S>
  static const S& duration(const P<S>& p) {
    return p(static_cast<Eigen::Index>(I));
  }

  // Phase I's own static parameters, after the K durations.
  template <std::size_t I, class S>
  static Eigen::Matrix<S, np_of[I], 1> phase_parameters(const P<S>& p) {
    Eigen::Matrix<S, np_of[I], 1> pp;
    if constexpr (np_of[I] > 0) pp = p.template segment<np_of[I]>(K + prefix_sum(np_of, I));
    return pp;
  }

  // Phase I's arguments at s: its states, controls and parameters, and, when the phase's
  // functions take it, t = d_1 + … + d_{I−1} + s d_I (0 otherwise: no AD work for a t unused).
  template <std::size_t I, class S>
  PointArguments<PhaseModel<I>, S> arguments(const S& s, const X<S>& x, const U<S>& u, const P<S>& p) const {
    PointArguments<PhaseModel<I>, S> a;
    a.x = x.template segment<n_of[I]>(prefix_sum(n_of, I));
    a.u = u.template segment<m_of[I]>(prefix_sum(m_of, I));
    a.p = phase_parameters<I, S>(p);
    a.t = S(0.0);
    if constexpr (is_time_dependent<PhaseModel<I>>) {
      for (std::size_t j = 0; j < I; ++j) a.t += p(static_cast<Eigen::Index>(j));
      a.t += s * duration<I>(p);
    }
    return a;
  }

  template <std::size_t I, class S>
  auto phase_ends(const X<S>& x0, const X<S>& xf, const P<S>& p) const {
    using V = Eigen::Matrix<S, n_of[I], 1>;
    return std::tuple<V, V, Eigen::Matrix<S, np_of[I], 1>>(x0.template segment<n_of[I]>(prefix_sum(n_of, I)),
                                                           xf.template segment<n_of[I]>(prefix_sum(n_of, I)),
                                                           phase_parameters<I, S>(p));
  }

  template <class S>
  X<S> stacked_dynamics(const S& s, const X<S>& x, const U<S>& u, const P<S>& p) const {
    X<S> f;
    for_each_phase([&]<std::size_t I>() {
      const auto a = arguments<I, S>(s, x, u, p);
      f.template segment<n_of[I]>(prefix_sum(n_of, I)) =
          duration<I>(p) * call_point<PhaseModel<I>, S>(dynamics_of<S>(std::get<I>(phases)), a);
    });
    return f;
  }

  template <class S>
  Eigen::Matrix<S, path_count, 1> stacked_path(const S& s, const X<S>& x, const U<S>& u, const P<S>& p) const {
    Eigen::Matrix<S, path_count, 1> c;
    for_each_phase([&]<std::size_t I>() {
      if constexpr (nc_of[I] > 0) {
        const auto a = arguments<I, S>(s, x, u, p);
        c.template segment<nc_of[I]>(prefix_sum(nc_of, I)) =
            call_point<PhaseModel<I>, S>(path_of<S>(std::get<I>(phases)), a);
      }
    });
    return c;
  }

  template <class S>
  S summed_cost(const S& s, const X<S>& x, const U<S>& u, const P<S>& p) const {
    S sum = S(0.0);
    for_each_phase([&]<std::size_t I>() {
      if constexpr (has_cost<PhaseModel<I>, S>) {
        const auto a = arguments<I, S>(s, x, u, p);
        sum +=
            duration<I>(p) * cost_weight[I] * call_point<PhaseModel<I>, S>(running_cost_of<S>(std::get<I>(phases)), a);
      }
    });
    return sum;
  }
};

/// The combined bounds, start and layout of `phases` (their own, in order) and the linkage's.
struct MultiPhaseBounds {
  ProblemBounds bounds;
  InitialGuess initial_guess;
  std::vector<PhaseLayout> layout;
};

/// Validates each phase (InvalidInput named `phases[i].FIELD`) and the linkage's bounds
/// (`linkage_bounds.size()`, `linkage_bounds[j]`), and stacks them.
MultiPhaseBounds combine_phase_bounds(const std::vector<Problem>& phases, int linkage_count,
                                      const std::vector<Bound>& linkage_bounds);

}  // namespace detail

/// The phases, in order, joined by `linkage` within `linkage_bounds` (one per linkage
/// component), as one Problem with exact derivatives (see the file's comment).
template <class Linkage, class... M>
MultiPhaseProblem make_multiphase_problem(std::string name, Linkage linkage, std::vector<Bound> linkage_bounds,
                                          Phase<M>... phases) {
  static_assert(sizeof...(M) >= 1, "a multi-phase problem has at least one phase");
  const std::vector<Problem> each{make_problem(name, phases.model, phases.bounds, phases.initial_guess)...};
  detail::MultiPhaseBounds combined =
      detail::combine_phase_bounds(each, detail::linkage_count_of<Linkage>(), linkage_bounds);
  using Model = detail::MultiPhaseModel<Linkage, M...>;
  Model model{std::tuple<M...>{phases.model...},
              std::move(linkage),
              {phases.bounds.final_time_weight...},
              {phases.bounds.running_cost_weight...}};
  return {
      make_problem(std::move(name), std::move(model), std::move(combined.bounds), std::move(combined.initial_guess)),
      std::move(combined.layout)};
}

}  // namespace mintime
