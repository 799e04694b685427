"""mintime.Problem: problems written in Python, recorded into expression graphs, solved and verified
by the C++ core. Each test states the known solution it checks."""

import math

import numpy as np
import pytest

import mintime
import mintime.examples

INF = math.inf


def oscillator():
    """ẍ = −x + u, |u| ≤ 1, from (1, 0) to rest at the origin, written as a user would."""
    def f(x, u):
        return [x[1], -x[0] + u[0]]
    return mintime.Problem(dynamics=f, initial_state=[1, 0], final_state=[0, 0], control_lower=[-1], control_upper=[1])


# The oscillator's optimum from (1, 0) (Pontryagin et al. 1962, §I.6): u = −1 on the circle about
# (−1, 0) of radius 2 until it meets the circle about (1, 0) of radius 1 through the origin, at
# x1 = 3/4, x2 = −√15/4; then u = +1 to the origin. The arcs turn through atan(√15/7) and atan(√15).
OSCILLATOR_SWITCH = math.atan(math.sqrt(15.0) / 7.0)
OSCILLATOR_TIME = OSCILLATOR_SWITCH + math.atan(math.sqrt(15.0))


def semicircle_law(t, x):
    """The oscillator's time-optimal feedback for |u| ≤ 1: −1 above the switching curve of unit
    semicircles about (±1, 0), (±3, 0), …, +1 below it (lib's make_semicircle_law)."""
    a = abs(x[0])
    centre = 2.0 * math.floor(a / 2.0) + 1.0
    height = math.sqrt(max(0.0, 1.0 - (a - centre) ** 2))
    above = x[1] - (-height if x[0] > 0 else height)
    return -1.0 if above > 0 else 1.0 if above < 0 else (1.0 if x[0] > 0 else -1.0)


def test_the_oscillator_solves_refines_to_its_closed_form_and_returns_arrays():
    p = oscillator()
    r = mintime.solve(p, method="hermite-simpson", intervals=100, refine=True)
    # A switch between mesh points moves collocation's tf by at most about one interval, tf/N.
    assert abs(r.final_time - OSCILLATOR_TIME) < OSCILLATOR_TIME / 100
    assert abs(r.switch_times["u1"][0] - OSCILLATOR_SWITCH) < OSCILLATOR_TIME / 100
    # The refinement integrates the arcs to rounding: 1e-10 leaves two orders above its error.
    assert r.refinement.status == "refined" and r.refinement.certificate.passed
    assert abs(r.refinement.final_time - OSCILLATOR_TIME) < 1e-10
    assert abs(r.refinement.switch_times["u1"][0] - OSCILLATOR_SWITCH) < 1e-10
    assert [a.control["u1"] for a in r.refinement.arcs] == [-1.0, 1.0]
    assert isinstance(r.states, np.ndarray) and r.states.shape == (201, 2) and r.controls.shape == (201, 1)
    assert list(r.states[0]) == [1.0, 0.0]
    assert p.state_names == ["x1", "x2"] and p.control_names == ["u1"]


def test_a_python_law_on_a_python_problem_passes_and_a_slow_one_fails_by_the_gap():
    p = oscillator()
    report = mintime.verify(semicircle_law, problem=p)
    assert report.verdict == "pass", report.failed
    loop = report.closed_loop
    assert loop.states.shape == (len(loop.times), 2) and loop.controls.shape == (len(loop.times), 1)
    assert list(loop.states[0]) == [1.0, 0.0] and loop.times[0] == 0.0
    assert loop.times[-1] == report.law_arrival  # the run ends at the sample it arrived at
    assert math.isnan(loop.controls[-1, 0]) and set(loop.controls[:-1, 0]) == {-1.0, 1.0}
    # 10 % less control: the same switching curve, arriving late from every state.
    slow = mintime.verify(lambda t, x: 0.9 * semicircle_law(t, x), problem=p, coverage_samples=8)
    assert slow.verdict == "fail" and "gap.arrival" in slow.failed


@pytest.mark.parametrize("method", ["trapezoidal", "hermite-simpson"])
def test_the_arm_written_in_python_solves_as_the_built_in_one(method):
    # mintime.examples.torque_arm is the C++ arm_torque_problem written in Python: the same
    # operations through the same AD scalars from the same start, so the same iterates, the same
    # iterations and tf to rounding (1e-12), from one guess and from the built-in's four.
    p = mintime.examples.torque_arm()
    for guesses in ([1.0], [1.0, 0.5, 0.25, 2.0]):
        built_in = mintime.solve("arm-torque", method=method, intervals=40, tf_guess=guesses)
        ours = mintime.solve(p, method=method, intervals=40, tf_guess=guesses)
        assert abs(ours.final_time - built_in.final_time) < 1e-12
        assert ours.iterations == built_in.iterations


def test_numpy_matrices_record_as_the_double_integrator():
    # ẋ = A x + B u written with NumPy (A @ x on the array of symbols): the built-in double
    # integrator's NLP, recognized as linear, so the same iterations and tf as its solve.
    a, b = np.array([[0.0, 1.0], [0.0, 0.0]]), np.array([0.0, 1.0])
    p = mintime.Problem(lambda x, u: a @ x + b * u[0], initial_state=[math.pi, 0], final_state=[0, 0],
                        control_lower=[-1], control_upper=[1])
    assert p._core.linear_dynamics
    built_in = mintime.solve("double-integrator", intervals=60)
    ours = mintime.solve(p, intervals=60)
    assert abs(ours.final_time - built_in.final_time) < 1e-12
    assert ours.iterations == built_in.iterations


def test_numpy_functions_record_as_mintimes():
    # A pendulum θ̈ = −sin θ + u written with np.sin and with mintime.sin: one graph, one solve.
    def problem(sin):
        return mintime.Problem(lambda x, u: [x[1], -sin(x[0]) + u[0]], initial_state=[1, 0], final_state=[0, 0],
                               control_lower=[-1], control_upper=[1])
    with_numpy = mintime.solve(problem(np.sin), intervals=40)
    with_mintime = mintime.solve(problem(mintime.sin), intervals=40)
    assert not problem(np.sin)._core.linear_dynamics
    assert with_numpy.final_time == with_mintime.final_time and with_numpy.iterations == with_mintime.iterations


def test_parameters_and_time_enter_the_dynamics():
    # ẍ = p u with the parameter fixed at 2 and |u| ≤ 1 (t enters as 0 · t) is, point for point,
    # the built-in double integrator with |v| ≤ 2 (v = 2u): the same discrete optimum, so the same
    # tf to Ipopt's tolerance (1e-8 on the scaled NLP: 1e-7 leaves an order).
    p = mintime.Problem(lambda t, x, u, p: [x[1], p[0] * u[0] + 0.0 * t], initial_state=[math.pi, 0],
                        final_state=[0, 0], control_lower=[-1], control_upper=[1], parameter_lower=[2],
                        parameter_upper=[2])
    assert p.time_dependent
    r = mintime.solve(p, intervals=50)
    built_in = mintime.solve("double-integrator", intervals=50, v_min=-2.0, v_max=2.0)
    assert abs(r.final_time - built_in.final_time) < 1e-7
    assert list(r.static_parameters) == [2.0]


def test_a_running_cost_a_mayer_cost_and_endpoint_constraints():
    # Minimum energy ∫ u² dt, ẍ = u from (1, 0) to rest in the fixed tf = 2: u linear in t,
    # J = 12 Δ² / tf³ = 1.5. Hermite–Simpson is exact for a cubic x and a linear u (to Ipopt's tol).
    energy = mintime.Problem(lambda x, u: [x[1], u[0]], initial_state=[1, 0], final_state=[0, 0],
                             control_lower=[-INF], control_upper=[INF], running_cost=lambda x, u: u[0] ** 2,
                             final_time_weight=0.0, final_time_min=2.0, final_time_max=2.0, final_time_guess=2.0)
    assert abs(mintime.solve(energy, method="hermite-simpson", intervals=20).objective - 1.5) < 1e-7
    # Maximize x(1) from rest with |u| ≤ 1 and the endpoint constraint ψ = v(1) = 0: full thrust
    # then full braking, switching at 1/2: x(1) = 1/4, Φ = −x(1) = −1/4. The node at the switch
    # holds one control for both of its intervals, which moves x(1) by O(h²): h² = 1/N².
    reach = mintime.Problem(lambda x, u: [x[1], u[0]], initial_state=[0, 0], final_state=None,
                            control_lower=[-1], control_upper=[1], mayer_cost=lambda x0, xf, tf: -xf[0],
                            endpoint=lambda x0, xf, tf: [xf[1]], final_time_weight=0.0, final_time_min=1.0,
                            final_time_max=1.0)
    r = mintime.solve(reach, intervals=50)
    assert abs(r.objective + 0.25) < 1.0 / 50**2 and abs(r.states[-1, 1]) < 1e-7
    assert r.objective == pytest.approx(-r.states[-1, 0], abs=1e-12)  # Φ is the graph's −x(1)


def test_a_path_constraint_bounds_the_velocity():
    # Minimum time from (π, 0) to rest with |u| ≤ 1 and x2 ≥ −1/2: brake to −1/2 (0.5 s, 1/8 of
    # the way), coast, stop (0.5 s, 1/8): tf = 1 + (π − 1/4)/(1/2) = 2π + 1/2. The constrained arc's
    # ends between nodes move tf by about an interval, tf/N.
    p = mintime.Problem(lambda x, u: [x[1], u[0]], initial_state=[math.pi, 0], final_state=[0, 0],
                        control_lower=[-1], control_upper=[1], path=lambda x, u: [x[1]], path_lower=[-0.5],
                        path_upper=[INF], final_time_guess=5.0)
    r = mintime.solve(p, intervals=100)
    expected = 2 * math.pi + 0.5
    assert abs(r.final_time - expected) < expected / 100
    assert r.path_values[:, 0].min() > -0.5 - 1e-7


def refused(call):
    """The parameter InvalidArgument names for the call."""
    with pytest.raises(mintime.InvalidArgument) as error:
        call()
    return error.value.parameter


def test_bad_problems_are_refused_by_the_keyword():
    f = lambda x, u: [x[1], u[0]]  # noqa: E731
    kw = dict(initial_state=[1, 0], final_state=[0, 0], control_lower=[-1], control_upper=[1])
    assert refused(lambda: mintime.Problem(lambda x, u: [x[1]], **kw)) == "dynamics"
    assert refused(lambda: mintime.Problem(lambda x, u: [x[1], u[0] if x[0] > 0 else -u[0]], **kw)) == "dynamics"
    assert refused(lambda: mintime.Problem(lambda x, u: [x[1], "u"], **kw)) == "dynamics"
    assert refused(lambda: mintime.Problem(lambda a, b, c, d, e: [a], **kw)) == "dynamics"
    assert refused(lambda: mintime.Problem("f", **kw)) == "dynamics"
    assert refused(lambda: mintime.Problem(f, initial_state=[1, 0], final_state=[0, 0])) == "control_lower"
    assert refused(lambda: mintime.Problem(f, **kw, state_lower=[0])) == "state_lower"
    assert refused(lambda: mintime.Problem(f, **kw, state_lower=[2, -1])) == "initial_state"
    assert refused(lambda: mintime.Problem(f, **{**kw, "control_upper": [-2]})) == "control_lower"
    assert refused(lambda: mintime.Problem(f, **kw, final_time_guess=200.0)) == "final_time_guess"
    assert refused(lambda: mintime.Problem(f, **kw, final_time_max=float("nan"))) == "final_time_max"
    assert refused(lambda: mintime.Problem(f, **kw, path_lower=[0])) == "path_lower"
    assert refused(lambda: mintime.Problem(f, **kw, guess=3)) == "guess"


def test_a_problems_requests_refuse_the_built_in_problems_options_and_a_bad_guess():
    f = lambda x, u: [x[1], u[0]]  # noqa: E731
    kw = dict(initial_state=[1, 0], final_state=[0, 0], control_lower=[-1], control_upper=[1])
    p = mintime.Problem(f, **kw)
    assert refused(lambda: mintime.solve(p, x1=2.0)) == "x1"
    assert refused(lambda: mintime.solve(p, tf_max=5.0)) == "tf_max"
    assert refused(lambda: mintime.verify(semicircle_law, problem=p, tau1_max=3.0)) == "tau1_max"
    raising = mintime.Problem(f, **kw, guess=lambda tf: 1 / 0)
    assert refused(lambda: mintime.solve(raising)) == "guess"
    misshapen = mintime.Problem(f, **kw, guess=lambda tf: (np.linspace(0, tf, 5), np.zeros((5, 3)), np.zeros((5, 1))))
    assert refused(lambda: mintime.solve(misshapen)) == "guess"
    energy = mintime.Problem(f, **kw, running_cost=lambda x, u: u[0] ** 2)
    assert refused(lambda: mintime.verify(semicircle_law, problem=energy)) == "problem"
