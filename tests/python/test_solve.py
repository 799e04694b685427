"""mintime.solve: the command line's solve in-process, its JSON and its arrays."""

import inspect
import math
import subprocess
import threading

import numpy as np
import pytest

import mintime
from conftest import CLI, without_timings


def test_the_version_is_the_command_lines():
    done = subprocess.run([CLI, "--version"], capture_output=True, text=True, check=True)
    assert mintime.__version__ == done.stdout.strip()


def test_solve_has_a_real_signature_with_every_option():
    import typing
    parameters = inspect.signature(mintime.solve).parameters
    assert list(parameters)[0] == "problem" and parameters["problem"].default == "double-integrator"
    # The documented defaults (docs/options.md), as Python values; None where the problem decides.
    expected = dict(method="trapezoidal", intervals=100, x1=math.pi, theta1_start=-math.pi / 3, tolerance=1e-10,
                    tau1_max=30.0, refine=False, tf_guess=None, csv=None)
    for name, default in expected.items():
        assert parameters[name].default == default, name
        assert parameters[name].kind == inspect.Parameter.KEYWORD_ONLY, name
    assert typing.get_args(parameters["method"].annotation) == ("trapezoidal", "hermite-simpson")
    assert parameters["intervals"].annotation is int and parameters["refine"].annotation is bool
    assert "json" not in parameters  # a result is always an object
    assert "tf_guess" in mintime.solve.__doc__ and "[trapezoidal, hermite-simpson]" in mintime.solve.__doc__


def test_the_signatures_defaults_given_explicitly_solve_as_left_out():
    defaults = {name: p.default for name, p in inspect.signature(mintime.solve).parameters.items()
                if p.default is not None and name in ("method", "intervals", "x1", "x2", "v_min", "v_max", "tolerance")}
    implicit, explicit = mintime.solve(), mintime.solve(**defaults)
    assert (explicit.final_time, explicit.iterations) == (implicit.final_time, implicit.iterations)


def test_json_equals_the_command_lines(cli):
    # Same arguments, same process-independent results: every field but the timings.
    status, expected = cli("solve", "--problem", "double-integrator", "--intervals", "60", "--x2", "0.5")
    result = mintime.solve("double-integrator", intervals=60, x2=0.5)
    assert status == 0
    assert without_timings(result.json) == without_timings(expected)
    assert result.final_time == expected["final_time"]
    assert result.iterations == expected["iterations"]


def test_arm_and_hermite_simpson_json_equal_the_command_lines(cli):
    status, expected = cli("solve", "--problem", "arm-torque", "--method", "hermite-simpson", "--intervals", "20",
                           "--tau1-max", "20")
    result = mintime.solve("arm-torque", method="hermite-simpson", intervals=20, tau1_max=20)
    assert status == 0
    assert without_timings(result.json) == without_timings(expected)
    assert result.states.shape == (len(result.times), 4)
    assert result.controls.shape == (len(result.times), 2)
    assert not result.is_node.all()  # Hermite–Simpson's midpoints


def test_arrays_are_the_double_integrators_optimum():
    # From (π, 0) with |u| <= 1: tf = 2√π, one switch at √π; trapezoidal at N = 100 overestimates
    # tf by about T/N², twice that is the bound (tests/solvers/double_integrator_solve_test.cpp).
    n = 100
    result = mintime.solve("double-integrator", intervals=n, x1=math.pi)
    exact = 2.0 * math.sqrt(math.pi)
    assert result.final_time == pytest.approx(exact, abs=2.0 * exact / n**2)
    assert result.times[0] == 0.0 and result.times[-1] == pytest.approx(result.final_time, rel=1e-12)
    assert result.states.shape == (n + 1, 2) and result.controls.shape == (n + 1, 1)
    np.testing.assert_allclose(result.states[0], [math.pi, 0.0], atol=1e-8)  # Ipopt's constraint tolerance
    np.testing.assert_allclose(result.states[-1], [0.0, 0.0], atol=1e-8)
    # The costates, a row per interval: λ1 is constant (ẋ1 = x2 has no x1 in it).
    assert result.costates.shape == (n, 2)
    assert np.ptp(result.costates[:, 0]) < 1e-3 * abs(result.costates[0, 0])
    assert len(result.switch_times["u"]) == 1
    assert result.switch_times["u"][0] == pytest.approx(math.sqrt(math.pi), abs=result.final_time / n)


def test_refine_gives_the_switch_to_rounding():
    result = mintime.solve("double-integrator", intervals=50, refine=True)
    assert result.refinement.status == "refined" and result.refinement.certificate.passed
    assert result.refinement.final_time == pytest.approx(2.0 * math.sqrt(math.pi), abs=1e-12)
    assert result.refinement.switch_times["u"] == pytest.approx([math.sqrt(math.pi)], abs=1e-12)


@pytest.mark.parametrize(
    "keywords, parameter",
    [
        (dict(intervals=0), "intervals"),
        (dict(intervals=1.5), "intervals"),
        (dict(x1=float("nan")), "x1"),
        (dict(v_max=float("inf")), "v_max"),
        (dict(v_min=1.0), "v_min"),
        (dict(problem="no-such-problem"), "problem"),
        (dict(method="euler"), "method"),
        (dict(tau1_max=10.0), "tau1_max"),  # not a double integrator's option
        (dict(tf_guess=[1.0, -1.0]), "tf_guess"),
        (dict(refine="yes"), "refine"),
        (dict(no_such_option=1), "no_such_option"),
        (dict(csv=""), "csv"),
    ],
)
def test_bad_arguments_raise_value_error_naming_the_parameter(keywords, parameter):
    with pytest.raises(ValueError) as raised:
        mintime.solve(**keywords)
    assert isinstance(raised.value, mintime.InvalidArgument)
    assert raised.value.parameter == parameter
    assert parameter in str(raised.value)
    assert "--" not in str(raised.value)  # keywords, not the command line's flags


def test_unconverged_solve_raises_solver_error_with_ipopts_status(cli):
    status, expected = cli("solve", "--intervals", "50", "--max-iterations", "2")
    with pytest.raises(mintime.SolverError) as raised:
        mintime.solve(intervals=50, max_iterations=2)
    assert status == 3
    assert raised.value.solver_status == expected["solver_status"] == "Maximum_Iterations_Exceeded"
    assert raised.value.result.status == expected["status"]
    assert "did not converge" in str(raised.value)
    # It has no final time nor objective: NaN in Python, null in the JSON (not 0, which looks like one).
    assert expected["final_time"] is None and expected["objective"] is None
    assert math.isnan(raised.value.result.final_time) and math.isnan(raised.value.result.objective)
    assert all(a["final_time"] is None for a in expected["attempts"])


def test_csv_is_the_command_lines(tmp_path, cli):
    # The same file, byte for byte: it holds no timings.
    status, _ = cli("solve", "--intervals", "30", "--csv", str(tmp_path / "cli.csv"))
    result = mintime.solve(intervals=30, csv=str(tmp_path / "python.csv"))
    assert status == 0 and result.status == "converged"
    assert (tmp_path / "python.csv").read_text() == (tmp_path / "cli.csv").read_text()


def test_the_gil_is_released_during_a_solve():
    # A Python thread counts while the solve runs: with the GIL held throughout, it could not.
    counts, stop = [0], threading.Event()

    def count():
        while not stop.is_set():
            counts[0] += 1

    thread = threading.Thread(target=count)
    thread.start()
    try:
        before = counts[0]
        mintime.solve("arm-torque", intervals=40)
        during = counts[0] - before
    finally:
        stop.set()
        thread.join()
    assert during > 1000


def test_solves_on_several_threads_at_once_equal_the_same_solves_one_after_the_other():
    # The GIL released, two commands run in one process at once (the solvers' caches are per thread).
    arguments = [dict(problem="arm-torque", intervals=30), dict(problem="double-integrator", intervals=80, x2=0.3),
                 dict(problem="arm-acceleration", intervals=30), dict(problem="dubins-car", intervals=40)]
    alone = [without_timings(mintime.solve(**a).json) for a in arguments]
    together = [None] * len(arguments)

    def solve(k):
        together[k] = without_timings(mintime.solve(**arguments[k]).json)

    threads = [threading.Thread(target=solve, args=(k,)) for k in range(len(arguments))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert together == alone
