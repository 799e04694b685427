#pragma once
// Every problem the solver tests run through the same checks (derivatives, sparsity, Ipopt's
// derivative checker), built here by name.

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "mintime/arm_problems.hpp"
#include "mintime/autodiff_point_functions.hpp"
#include "mintime/double_integrator_problem.hpp"
#include "mintime/problem.hpp"

namespace mintime::testing {

/// A model with no physical meaning whose f, c and L exercise every derivative path: products,
/// trigonometry, a path constraint and a running cost.
struct NonlinearTestModel {
  static constexpr int state_count = 3;
  static constexpr int control_count = 2;
  static constexpr int path_count = 1;
  template <class S>
  Eigen::Matrix<S, 3, 1> dynamics(const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 2, 1>& u) const {
    using std::cos;
    using std::sin;
    return {x(1) * cos(x(2)) + u(0), sin(x(0)) * u(1) - x(1) * x(1), x(0) * x(2) + u(0) * u(1)};
  }
  template <class S>
  Eigen::Matrix<S, 1, 1> path(const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 2, 1>& u) const {
    return Eigen::Matrix<S, 1, 1>(x(0) * x(0) + u(1) * u(1));
  }
  template <class S>
  S running_cost(const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 2, 1>& u) const {
    return u(0) * u(0) + x(2) * u(1);
  }
};

inline Problem nonlinear_test_problem() {
  ProblemBounds b;
  b.states = {Bound{-5, 5}, Bound{-5, 5}, Bound{}};
  b.controls = {Bound{-1, 1}, Bound{-2, 2}};
  b.path = {Bound{0, 4}};
  b.initial = {BoundaryCondition::fixed(0.1), BoundaryCondition::fixed(0.0), BoundaryCondition::free(-1, 1)};
  b.final = {BoundaryCondition::fixed(1.0), BoundaryCondition::free(), BoundaryCondition::free()};
  b.running_cost_weight = 0.1;
  return make_problem("nonlinear-test", NonlinearTestModel{}, b);
}

/// The nonlinear test model with endpoint functions that couple x(0), x(tf) and tf nonlinearly:
/// two endpoint constraints and a Mayer cost, so that every entry of their derivatives is used.
struct EndpointTestModel : NonlinearTestModel {
  static constexpr int endpoint_count = 2;
  template <class S>
  Eigen::Matrix<S, 2, 1> endpoint(const Eigen::Matrix<S, 3, 1>& x0, const Eigen::Matrix<S, 3, 1>& xf,
                                  const S& tf) const {
    using std::sin;
    return {x0(2) * xf(2) + xf(1) * xf(1), sin(xf(2)) * tf - x0(2) * xf(1)};
  }
  template <class S>
  S mayer_cost(const Eigen::Matrix<S, 3, 1>& x0, const Eigen::Matrix<S, 3, 1>& xf, const S& tf) const {
    using std::cos;
    return 0.1 * (xf(1) - 0.5) * (xf(1) - 0.5) * tf + 0.05 * cos(x0(2) + xf(2));
  }
};

inline Problem endpoint_test_problem() {
  Problem p = nonlinear_test_problem();
  ProblemBounds b = p.bounds;
  b.endpoint = {Bound{-1.0, 1.0}, Bound{-infinity, 3.0}};
  return make_problem("endpoint-test", EndpointTestModel{}, b);
}

/// The nonlinear test model with two static parameters and the time in its functions, each
/// function taking a different selection of (t, x, u, p), so that every chain-rule term of the
/// transcription (parameters, t = s·tf) and every signature a model may use are exercised.
struct ParameterTimeTestModel {
  static constexpr int state_count = 3;
  static constexpr int control_count = 2;
  static constexpr int path_count = 1;
  static constexpr int parameter_count = 2;
  static constexpr int endpoint_count = 1;
  template <class S>
  Eigen::Matrix<S, 3, 1> dynamics(const S& t, const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 2, 1>& u,
                                  const Eigen::Matrix<S, 2, 1>& p) const {
    using std::cos;
    using std::sin;
    return {x(1) * cos(x(2) * p(1)) + u(0) * p(0), sin(x(0) + t) * u(1) - x(1) * x(1) * p(1),
            x(0) * x(2) * t + u(0) * u(1) + p(0) * p(1) * t};
  }
  template <class S>
  Eigen::Matrix<S, 1, 1> path(const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 2, 1>& u,
                              const Eigen::Matrix<S, 2, 1>& p) const {
    return Eigen::Matrix<S, 1, 1>(x(0) * x(0) * p(0) + u(1) * u(1));
  }
  template <class S>
  S running_cost(const S& t, const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 2, 1>& u) const {
    using std::cos;
    return u(0) * u(0) * cos(t) + x(2) * u(1) * t;
  }
  template <class S>
  Eigen::Matrix<S, 1, 1> endpoint(const Eigen::Matrix<S, 3, 1>& x0, const Eigen::Matrix<S, 3, 1>& xf, const S& tf,
                                  const Eigen::Matrix<S, 2, 1>& p) const {
    return Eigen::Matrix<S, 1, 1>(x0(2) * xf(2) * p(1) + xf(1) * tf);
  }
  template <class S>
  S mayer_cost(const Eigen::Matrix<S, 3, 1>& x0, const Eigen::Matrix<S, 3, 1>& xf, const S& tf,
               const Eigen::Matrix<S, 2, 1>& p) const {
    return 0.1 * (p(0) - 0.3) * (p(0) - 0.3) * tf + 0.05 * p(1) * xf(1) * x0(2);
  }
};

inline Problem parameter_time_test_problem() {
  ProblemBounds b = nonlinear_test_problem().bounds;
  b.parameters = {Bound{0.5, 2.0}, Bound{-1.0, 1.0}};
  b.endpoint = {Bound{-2.0, 2.0}};
  return make_problem("parameter-time-test", ParameterTimeTestModel{}, b);
}

/// The nonlinear test model with only its dynamics depending on t (no parameters), so that t is
/// the point functions' input right after u.
struct TimeTestModel : NonlinearTestModel {
  template <class S>
  Eigen::Matrix<S, 3, 1> dynamics(const S& t, const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 2, 1>& u) const {
    using std::sin;
    return NonlinearTestModel::dynamics<S>(x, u) + Eigen::Matrix<S, 3, 1>(sin(t) * x(1), t * u(0), t * x(0));
  }
};

inline Problem time_test_problem() {
  return make_problem("time-test", TimeTestModel{}, nonlinear_test_problem().bounds);
}

/// x''' = u, |u| ≤ 1.
struct TripleIntegratorModel {
  static constexpr int state_count = 3;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 3, 1> dynamics(const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), x(2), u(0)};
  }
};

/// Rest to rest from position 2 to 0 with |u| ≤ 1: arcs of 1, 2 and 1 s, switches at 1 and 3,
/// tf = 4 (Athans & Falb 1966, §7.3: 2τ³ = 2 for arcs τ, 2τ, τ).
inline Problem triple_integrator_problem(double final_time_guess = 1.0) {
  ProblemBounds b;
  b.states = {Bound{}, Bound{}, Bound{}};
  b.controls = {Bound{-1.0, 1.0}};
  b.initial = {BoundaryCondition::fixed(2.0), BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  b.final = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  return make_problem("triple-integrator", TripleIntegratorModel{}, b, {.final_time = final_time_guess});
}

/// ẍ = t·u, |u| ≤ 1, with the clock t as a third state, ẋ₃ = 1, x₃(0) = 0, x₃(tf) free.
struct ClockGainModel {
  static constexpr int state_count = 3;
  static constexpr int control_count = 1;
  template <class S>
  Eigen::Matrix<S, 3, 1> dynamics(const Eigen::Matrix<S, 3, 1>& x, const Eigen::Matrix<S, 1, 1>& u) const {
    return {x(1), x(2) * u(0), S(1.0)};
  }
};

/// From rest at 0 to rest at 1, the clock's final value free and unbounded, tf guessed at 1.5:
/// a clock guessed as 0 makes ∂f/∂u vanish at every point. Optimum tf = (6 + 3√2)^(1/3)
/// (Transcription.DefaultGuessFollowsTheDynamicsOfAFreeFinalState derives it); also solved by
/// bench/solve_benchmark.cpp's Guess/… rows.
inline Problem clock_gain_problem() {
  ProblemBounds b;
  b.states = {Bound{}, Bound{}, Bound{}};
  b.controls = {Bound{-1.0, 1.0}};
  b.initial = {BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0), BoundaryCondition::fixed(0.0)};
  b.final = {BoundaryCondition::fixed(1.0), BoundaryCondition::fixed(0.0), BoundaryCondition::free()};
  return make_problem("clock-gain", ClockGainModel{}, b, {.final_time = 1.5});
}

/// The names below, each a problem that every transcription check runs on.
inline std::vector<std::string> factory_problem_names() {
  return {"double-integrator", "double-integrator-asymmetric", "nonlinear-test",
          "endpoint-test",     "parameter-time-test",          "time-test",
          "arm-acceleration",  "arm-acceleration-joint2",      "arm-torque"};
}

inline Problem factory_problem(const std::string& name) {
  if (name == "double-integrator") {
    DoubleIntegratorProblemOptions o;
    o.start = {std::acos(-1.0), 0.0};
    return double_integrator_problem(o);
  }
  if (name == "double-integrator-asymmetric") {
    DoubleIntegratorProblemOptions o;
    o.start = {-3.0, 0.5};
    o.bounds = {-2.0, 0.5};
    return double_integrator_problem(o);
  }
  if (name == "arm-acceleration") return arm_acceleration_problem(ArmCase{});
  if (name == "arm-acceleration-joint2") return arm_acceleration_problem(ArmCase{}, {}, ArmJoints::Joint2);
  if (name == "arm-torque") return arm_torque_problem(ArmCase{}, Eigen::Vector2d(30.0, 30.0));
  if (name == "endpoint-test") return endpoint_test_problem();
  if (name == "parameter-time-test") return parameter_time_test_problem();
  if (name == "time-test") return time_test_problem();
  return nonlinear_test_problem();
}

}  // namespace mintime::testing
