"""mintime.verify: the verifiers with the law under test in Python, against the same laws in C++."""

import math

import numpy as np
import pytest

import mintime
from conftest import without_timings

# The paper's case, lighter than its defaults so that a Python law (called at every sample of
# every closed-loop run) stays a few seconds: the same options go to the command line.
LIGHT = dict(closed_loop_step=1e-4, coverage_samples=8, meshes="50,100,200",
             no_torque_budget=True)
LIGHT_FLAGS = ["--closed-loop-step", "1e-4", "--coverage-samples", "8",
               "--meshes", "50,100,200", "--no-torque-budget"]


def sign(value):
    return 1.0 if value > 0 else (-1.0 if value < 0 else 0.0)


# Python implementations of the built-in joint laws for |v| <= 1 (lib/src/joint_laws.cpp).
def switching_curve(t, x):
    """The paper's law (22): v = -sgn(e + de/dt |de/dt| / 2)."""
    return -sign(x[0] + x[1] * abs(x[1]) / 2.0)


def scaled_curve(t, x):
    return -sign(x[0] + 1.3 * x[1] * abs(x[1]) / 2.0)


def sign_error(t, x):
    return sign(x[0] + x[1] * abs(x[1]) / 2.0)


def saturated_pd(t, x):
    return min(1.0, max(-1.0, -1.0 * x[0] - 2.0 * x[1]))


def statuses(report):
    return {(c.name, c.joint): c.status for c in report.checks}


def test_builtin_law_json_equals_the_command_lines(cli):
    status, expected = cli("verify", "--law", "sign-error", *LIGHT_FLAGS)
    report = mintime.verify("sign-error", **LIGHT)
    assert status == 1
    assert without_timings(report.json) == without_timings(expected)
    assert report.verdict == "fail"


def test_a_python_implementation_of_the_papers_law_passes(cli):
    status, expected = cli("verify", *LIGHT_FLAGS)
    report = mintime.verify(switching_curve, **LIGHT)
    assert status == 0 and expected["verdict"] == "pass"
    assert report.verdict == "pass", [c for c in report.checks if c.status != "pass"]
    # Every check of the C++ law, with the same status.
    cpp = mintime.VerificationReport(expected)
    assert statuses(report) == statuses(cpp)


@pytest.mark.parametrize("name, law", [("scaled-curve", scaled_curve), ("sign-error", sign_error),
                                       ("saturated-pd", saturated_pd)])
def test_each_wrong_law_fails_by_the_same_named_checks_as_in_cpp(cli, name, law):
    status, expected = cli("verify", "--law", name, *LIGHT_FLAGS)
    report = mintime.verify(law, **LIGHT)
    cpp = mintime.VerificationReport(expected)
    assert status == 1 and cpp.failed
    assert report.verdict == "fail"
    assert report.failed == cpp.failed
    assert statuses(report) == statuses(cpp)


def test_a_builtin_law_object_is_the_law_of_that_name(cli):
    by_name = mintime.verify("scaled-curve", **LIGHT)
    by_object = mintime.verify(mintime.laws.scaled_curve(), **LIGHT)
    assert without_timings(by_object.json) == without_timings(by_name.json)
    law = mintime.laws.switching_curve(-1.0, 1.0)
    assert law(0.0, [1.0, 0.0]) == -1.0 and law(0.0, [-1.0, 0.0]) == 1.0


@pytest.mark.parametrize("keywords, parameter", [(dict(v_min=1.0), "v_min"), (dict(v_max=float("nan")), "v_max"),
                                                 (dict(v_min="-1"), "v_min"), (dict(v_max=True), "v_max")])
def test_a_builtin_law_with_bad_bounds_raises_value_error_naming_them(keywords, parameter):
    with pytest.raises(mintime.InvalidArgument) as raised:
        mintime.laws.sign_error(**keywords)
    assert raised.value.parameter == parameter, str(raised.value)
    assert repr(mintime.laws.sign_error(-2.0, 1.0)) == "mintime.laws.sign_error(v_min=-2, v_max=1)"


def test_general_verifier_with_a_python_law_and_its_time_to_go(cli):
    # The double integrator from (-5π/6, 0): the paper's law with its time-to-go, the closed form
    # T(x) of docs/math.md for |u| <= 1 (σ = x1 + x2|x2|/2; on σ > 0, T = x2 + 2√(x1 + x2²/2)):
    # 0 at the target, not differentiable elsewhere on the switching curve.
    def time_to_go(x):
        x1, x2 = x
        s = x1 + x2 * abs(x2) / 2.0
        if x1 == 0.0 and x2 == 0.0:
            return 0.0, np.zeros(2)
        if s == 0.0:
            return None
        if s > 0:
            r = math.sqrt(x1 + x2 * x2 / 2.0)
            return x2 + 2.0 * r, np.array([1.0 / r, 1.0 + x2 / r])
        r = math.sqrt(-x1 + x2 * x2 / 2.0)
        return -x2 + 2.0 * r, np.array([-1.0 / r, -1.0 + x2 / r])

    options = dict(problem="double-integrator", coverage_samples=4, hjb_samples=16)
    status, expected = cli("verify", "--problem", "double-integrator", "--coverage-samples", "4",
                           "--hjb-samples", "16")
    report = mintime.verify(switching_curve, time_to_go=time_to_go, **options)
    assert status == 0
    assert report.verdict == "pass", [c for c in report.checks if c.status != "pass"]
    hjb = [c for c in report.checks if c.name.startswith("hjb")]
    assert hjb and all(c.status == "pass" for c in hjb)
    # A wrong claimed time-to-go (twice the true one) fails the HJB checks; the law still passes.
    doubled = mintime.verify(switching_curve, time_to_go=lambda x: tuple(2 * v for v in time_to_go(x)), **options)
    assert doubled.verdict == "fail"
    assert all(name.startswith("hjb") for name in doubled.failed)


def test_a_law_class_gets_a_fresh_instance_per_run():
    class Remembering:
        """The paper's law, counting its calls since reset()."""

        instances = 0

        def __init__(self):
            Remembering.instances += 1
            self.calls = 0

        def reset(self):
            self.calls = 0

        def __call__(self, t, x):
            self.calls += 1
            return switching_curve(t, x)

    report = mintime.verify(Remembering, **LIGHT)
    assert report.verdict == "pass"
    assert Remembering.instances > 2  # both joints and every coverage run


class RaisingInInit:
    def __init__(self):
        raise ValueError("cannot be made")

    def __call__(self, t, x):
        return switching_curve(t, x)


class RaisingInReset:
    def reset(self):
        raise ValueError("cannot be reset")

    def __call__(self, t, x):
        return switching_curve(t, x)


@pytest.mark.parametrize(
    "law, keywords, parameter",
    [
        (lambda t, x: 1 / 0, {}, "law"),             # raises at the first state
        (lambda t, x: [1.0, 2.0], {}, "law"),        # two controls for a joint
        (lambda t, x: "up", {}, "law"),
        (lambda t, x: "-1", {}, "law"),              # text NumPy would read as a number
        (lambda t, x: True, {}, "law"),              # a bool is not a control
        (lambda t, x: [True], {}, "law"),
        (lambda t, x: float("nan"), {}, "law"),
        (RaisingInInit, {}, "law"),                  # a law class that cannot be made
        (RaisingInReset, {}, "law"),                 # nor reset before the first run
        (RaisingInReset(), {}, "law"),
        ("switching\0curve", {}, "law"),              # a NUL would cut the text there
        (switching_curve, dict(report="report\0.md"), "report"),
        (42, {}, "law"),
        ("no-such-law", {}, "law"),
        (switching_curve, dict(problem="dubins-car"), "problem"),
        (switching_curve, dict(meshes="50,99"), "meshes"),
        (switching_curve, dict(seed=-1), "seed"),
        (switching_curve, dict(time_to_go=3.0), "time_to_go"),
        ("switching-curve", dict(time_to_go=lambda x: None), "time_to_go"),
    ],
)
def test_bad_arguments_raise_value_error_naming_the_parameter(law, keywords, parameter):
    with pytest.raises(ValueError) as raised:
        mintime.verify(law, **keywords)
    assert isinstance(raised.value, mintime.InvalidArgument)
    assert raised.value.parameter == parameter, str(raised.value)


def test_a_law_that_fails_mid_run_is_a_failed_check():
    # Good at the start, raising later: a failed check (as a C++ LawFailure), not an exception.
    def breaks_late(t, x):
        if t > 1.0:
            raise RuntimeError("broke")
        return switching_curve(t, x)

    report = mintime.verify(breaks_late, **LIGHT)
    assert report.verdict == "fail"
    assert any("broke" in str(c.json) for c in report.checks if c.status == "fail")


def test_sweep_of_a_builtin_law(tmp_path, cli):
    grid = dict(x1_points=3, x2_points=3, no_plot=True, workers=2)
    flags = ["--x1-points", "3", "--x2-points", "3", "--no-plot", "--workers", "2"]
    status, expected = cli("verify", "--sweep", "--output", str(tmp_path / "cli"), *flags)
    report = mintime.verify(sweep=True, output=str(tmp_path / "python"), **grid)
    assert status == 0 and report.verdict == expected["verdict"] == "pass"
    assert report.states == expected["states"] == 9
    assert (tmp_path / "python" / "sweep.csv").read_text() == (tmp_path / "cli" / "sweep.csv").read_text()
    assert len(report.table()) == 9


def test_a_python_law_sweeps_in_worker_processes_as_the_same_built_in_law(tmp_path):
    # The paper's law in Python makes the built-in law's decisions at every state: the same table,
    # row for row (its first line names the law), from forked workers that call Python.
    grid = dict(sweep=True, x1_points=4, x2_points=3, no_plot=True, workers=2)
    ours = mintime.verify(switching_curve, output=str(tmp_path / "python"), **grid)
    built_in = mintime.verify("switching-curve", output=str(tmp_path / "cpp"), **grid)
    assert ours.verdict == built_in.verdict == "pass" and ours.states == 12
    rows = [open(r.csv).read().splitlines() for r in (ours, built_in)]
    assert "law python:switching_curve" in rows[0][0] and rows[0][1:] == rows[1][1:]


def test_a_python_laws_coverage_in_worker_processes_equals_this_processs():
    reports = [mintime.verify(switching_curve, problem="double-integrator", coverage_samples=8, workers=w).json
               for w in (1, 2)]
    assert without_timings(reports[0]) == without_timings(reports[1])


def test_a_python_law_on_the_arm_sees_four_states_and_gives_two_torques():
    # Zero torque leaves the arm to gravity: it never arrives, a failed check, not an error.
    seen = []

    def no_torque(t, x):
        seen.append(x.shape)
        return [0.0, 0.0]

    report = mintime.verify(no_torque, problem="arm-torque", coverage_samples=0)
    assert set(seen) == {(4,)}
    assert report.verdict == "fail"
    assert "closed_loop.arrives" in report.failed


def test_keyboard_interrupt_inside_a_law_stops_the_verification():
    # Ctrl-C while the law runs is not the law's failure: it stops the command, as in Python.
    def interrupted(t, x):
        if t > 0.5:
            raise KeyboardInterrupt
        return switching_curve(t, x)

    with pytest.raises(KeyboardInterrupt):
        mintime.verify(interrupted, **LIGHT)


def test_verify_has_a_real_signature_with_every_option():
    import inspect
    parameters = inspect.signature(mintime.verify).parameters
    assert list(parameters)[:3] == ["law", "problem", "time_to_go"]
    assert parameters["law"].default == "switching-curve" and parameters["problem"].default == "paper"
    # The documented defaults (docs/options.md) as Python values; None where the request decides.
    expected = dict(meshes=[50.0, 100.0, 200.0, 400.0], coverage_samples=64, seed=1, sweep=False, x1_points=21,
                    x1=-5 * math.pi / 6, sample_lower=None, report=None, workers=0)
    for name, default in expected.items():
        assert parameters[name].default == pytest.approx(default) if isinstance(default, float) else \
            parameters[name].default == default, name
    assert "json" not in parameters and "list_checks" not in parameters  # the command line's own
    assert "with sweep: do not draw the heat maps" in mintime.verify.__doc__  # keywords, not flags


def test_an_option_that_needs_sweep_is_refused_by_its_keyword():
    with pytest.raises(mintime.InvalidArgument) as raised:
        mintime.verify(x1_points=3)
    assert raised.value.parameter == "x1_points"
    assert raised.value.requirement == "needs sweep"
    assert raised.value.value == "3"  # the keyword's value, not the library's "given"


def test_merge_joins_the_shards_into_the_whole_sweep(tmp_path, cli):
    # The shards of a 3 x 3 sweep, merged by mintime.merge, are the whole sweep the command line
    # writes, byte for byte, with the same summary.
    grid = dict(x1_points=3, x2_points=3, no_plot=True, workers=2)
    parts = []
    for k in (1, 2):
        part = mintime.verify(sweep=True, shard=f"{k}/2", output=str(tmp_path / f"part{k}"), **grid)
        parts.append(part.csv)
    merged = mintime.merge(parts, output=str(tmp_path / "merged"), no_plot=True)
    status, expected = cli("verify", "--sweep", "--output", str(tmp_path / "whole"), "--x1-points", "3",
                           "--x2-points", "3", "--no-plot", "--workers", "2")
    assert status == 0 and merged.verdict == expected["verdict"] == "pass"
    assert merged.states == 9 and merged.command == "merge"
    assert (tmp_path / "merged" / "sweep.csv").read_text() == (tmp_path / "whole" / "sweep.csv").read_text()
    with pytest.raises(mintime.InvalidArgument) as raised:
        mintime.merge([parts[0], str(tmp_path / "missing.csv")])
    assert raised.value.parameter == "inputs"
    assert list(inspect_signature(mintime.merge))[:2] == ["inputs", "output"]


def inspect_signature(function):
    import inspect
    return inspect.signature(function).parameters
