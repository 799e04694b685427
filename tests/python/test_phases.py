"""mintime.Phases: phases written in Python joined into one Problem, as the C++
make_multiphase_problem joins them (docs/solvers.md, "Phases"). Each test states its known answer."""

import math

import pytest

import mintime

INF = math.inf


def cart():
    """Example 07's cart: a motor (ẍ = u, |u| ≤ 1) then a brake (ẍ = −b, 0 ≤ b ≤ 2) from rest at 0 to
    rest at 3/4, the hand-over continuous in position and velocity."""
    motor = mintime.Phase(lambda x, u: [x[1], u[0]], initial_state=[0, 0], control_lower=[-1], control_upper=[1],
                          final_time_max=10)
    brake = mintime.Phase(lambda x, b: [x[1], -b[0]], final_state=[0.75, 0], control_lower=[0], control_upper=[2],
                          final_time_max=10)
    return mintime.Phases([motor, brake], linkage=lambda x0, xf, d: [x0[2] - xf[0], x0[3] - xf[1]])


@pytest.mark.parametrize("intervals", [20, 80])
def test_the_cart_hands_over_at_its_closed_form(intervals):
    # Full push for T1, full braking (b = 2) for T2 = T1/2 over D = 3 T1²/4: T1 = 1, T2 = 1/2,
    # tf = 3/2, hand-over at x = 1/2 with speed 1. Each phase is one arc of constant control,
    # which the trapezoidal rule integrates exactly: to the NLP's tolerance at any N (1e-6, as
    # example 07's test).
    phases = cart()
    result = mintime.solve(phases.problem, intervals=intervals)
    motor, brake = phases.trajectories(result)
    assert motor.duration == pytest.approx(1.0, abs=1e-6) and brake.duration == pytest.approx(0.5, abs=1e-6)
    assert result.objective == pytest.approx(1.5, abs=1e-6)
    assert list(motor.states[-1]) == pytest.approx([0.5, 1.0], abs=1e-6)
    assert brake.start_time == motor.duration and brake.times[-1] == pytest.approx(1.5, abs=1e-6)


def test_running_costs_and_time_carry_across_phases():
    # Minimum energy ∫ u² from rest at 0 to rest at 1 in two phases of fixed duration 1, the
    # second's dynamics taking t (as 0·t): the one-phase answer over tf = 2, J = 12 Δ²/tf³ = 1.5,
    # which Hermite–Simpson integrates exactly (u linear, x cubic).
    first = mintime.Phase(lambda x, u: [x[1], u[0]], initial_state=[0, 0], control_lower=[-INF], control_upper=[INF],
                          running_cost=lambda x, u: u[0] ** 2, final_time_min=1, final_time_max=1,
                          final_time_weight=0.0)
    second = mintime.Phase(lambda t, x, u: [x[1], u[0] + 0.0 * t], final_state=[1, 0], control_lower=[-INF],
                           control_upper=[INF], running_cost=lambda x, u: u[0] ** 2, final_time_min=1,
                           final_time_max=1, final_time_weight=0.0)
    phases = mintime.Phases([first, second], linkage=lambda x0, xf, d: [x0[2] - xf[0], x0[3] - xf[1]])
    assert phases.problem.time_dependent
    result = mintime.solve(phases.problem, method="hermite-simpson", intervals=20)
    assert result.objective == pytest.approx(1.5, abs=1e-7)


def test_bad_phases_are_refused_by_name():
    with pytest.raises(mintime.InvalidArgument) as error:
        mintime.Phases([])
    assert error.value.parameter == "phases"
    with pytest.raises(mintime.InvalidArgument) as error:
        mintime.Phases(cart().phases, linkage=lambda x0, xf, d: [x0[2] - xf[0]], linkage_lower=[0, 0])
    assert error.value.parameter == "linkage_lower"
    with pytest.raises(mintime.InvalidArgument) as error:
        mintime.Phase(lambda x, u: [x[1], u[0]], control_lower=[-1])
    assert error.value.parameter == "initial_state"
