"""mintime.reproduce: the paper's run on the nonlinear arm, its JSON and its arrays."""

import math

import numpy as np
import pytest

import mintime
from conftest import without_timings


def test_json_equals_the_command_lines_and_the_paper_is_reproduced(cli):
    status, expected = cli("reproduce")
    run = mintime.reproduce()
    assert status == 0
    assert without_timings(run.json) == without_timings(expected)
    # The closed form (docs/math.md): 2√(5π/6) and 2√π; the paper prints 3.23 and 3.55 s, to ±0.01 s.
    first, second = run.joints
    assert first["closed_form_arrival_time"] == pytest.approx(2.0 * math.sqrt(5.0 * math.pi / 6.0), abs=1e-12)
    assert second["closed_form_arrival_time"] == pytest.approx(2.0 * math.sqrt(math.pi), abs=1e-12)
    assert first["arrival_time"] == pytest.approx(3.23, abs=0.01)
    assert second["arrival_time"] == pytest.approx(3.55, abs=0.01)


def test_arrays_are_the_runs_samples():
    run = mintime.reproduce(sample_period=1e-3)
    n = len(run.t)
    for name in ("theta", "theta_dot", "v", "tau", "measured_theta", "estimated_theta", "estimated_theta_dot"):
        assert getattr(run, name).shape == (n, 2), name
    np.testing.assert_allclose(run.theta[0], [-math.pi / 3.0, math.pi / 2.0], atol=1e-15)
    np.testing.assert_allclose(run.theta[-1], [math.pi / 2.0, -math.pi / 2.0], atol=1e-2)
    assert np.all(np.abs(run.v) <= 1.0)  # the law's bounds
    # Without noise the controller sees the true state.
    np.testing.assert_array_equal(run.measured_theta, run.theta)
    # The first switch of joint 1 in the JSON is a sample where v changes sign in the arrays.
    switch = run.joints[0]["switch_times"][0]
    k = int(np.searchsorted(run.t, switch))
    assert run.t[k] == pytest.approx(switch, abs=1e-12)
    assert np.sign(run.v[k, 0]) != np.sign(run.v[k - 1, 0])


def test_noisy_run_and_monte_carlo_equal_the_command_lines(cli):
    status, expected = cli("reproduce", "--noise", "--seed", "7")
    run = mintime.reproduce(noise=True, seed=7)
    assert status == 0 and without_timings(run.json) == without_timings(expected)
    assert not np.array_equal(run.measured_theta, run.theta)
    assert np.max(np.abs(run.measured_theta - run.theta)) <= 0.03  # the paper's uniform ±0.03 rad
    status, expected = cli("reproduce", "--noise", "--runs", "4", "--threads", "2")
    study = mintime.reproduce(noise=True, runs=4, threads=2)
    assert status == 0 and isinstance(study, mintime.MonteCarlo)
    assert without_timings(study.json) == without_timings(expected)


@pytest.mark.parametrize(
    "keywords, parameter",
    [
        (dict(m1=0.0), "m1"),
        (dict(m1=float("nan")), "m1"),
        (dict(sample_period=-1e-3), "sample_period"),
        (dict(theta1_start="pi/x"), "theta1_start"),
        (dict(law="bang"), "law"),
        (dict(runs=3), "runs"),  # needs noise=True
        (dict(noise=True, noise_bound=0.0), "noise_bound"),
        (dict(noise=1), "noise"),
    ],
)
def test_bad_arguments_raise_value_error_naming_the_parameter(keywords, parameter):
    with pytest.raises(mintime.InvalidArgument) as raised:
        mintime.reproduce(**keywords)
    assert raised.value.parameter == parameter, str(raised.value)


def test_reproduce_has_a_real_signature_with_every_option():
    import inspect
    parameters = inspect.signature(mintime.reproduce).parameters
    # The documented defaults (docs/options.md) as Python values; None for the outputs and for
    # runs, whose absence means one run.
    expected = dict(m1=1.0, theta1_start=-math.pi / 3, law="switching-curve", noise=False, seed=1, csv=None, plot=None)
    for name, default in expected.items():
        assert parameters[name].default == default, name
    assert "sample_period" in parameters and "runs" in parameters
    assert "json" not in parameters


def test_plot_with_runs_is_refused(tmp_path):
    with pytest.raises(mintime.InvalidArgument) as raised:
        mintime.reproduce(noise=True, runs=2, plot=str(tmp_path / "figures"))
    assert raised.value.parameter == "plot"
    assert not (tmp_path / "figures").exists()



def sign_at_sample(t, x):
    """v = −sgn(e + ė|ė|/2) at each sample: the built-in law "sign-at-sample" for |v| ≤ 1, in Python."""
    s = x[0] + 0.5 * x[1] * abs(x[1])
    return -1.0 if s > 0 else (1.0 if s < 0 else 0.0)


def test_a_python_law_on_the_full_arm_runs_as_the_same_built_in_law():
    # The same decisions at every sample through the same simulation: the same run, bit for bit.
    ours, built_in = mintime.reproduce(law=sign_at_sample), mintime.reproduce(law="sign-at-sample")
    assert ours.parameters["law"] == "python:sign_at_sample"
    for name in ("theta", "theta_dot", "v", "tau"):
        np.testing.assert_array_equal(getattr(ours, name), getattr(built_in, name), err_msg=name)
    assert [j["arrival_time"] for j in ours.joints] == [j["arrival_time"] for j in built_in.joints]


def test_a_python_law_class_gets_an_instance_per_joint():
    class Remembering:
        """The same law, recording the states its instance was given."""
        instances = []

        def __init__(self):
            self.seen = []
            Remembering.instances.append(self)

        def __call__(self, t, x):
            self.seen.append(float(x[0]))
            return sign_at_sample(t, x)

    run = mintime.reproduce(law=Remembering)
    joints = Remembering.instances[-2:]  # the two joints' (an earlier one checked that the law fits)
    # Each instance starts at its own joint's error: θ(0) − θd = −5π/6 and π.
    assert joints[0].seen[0] == pytest.approx(-5 * math.pi / 6) and joints[1].seen[0] == pytest.approx(math.pi)
    assert [j["arrival_time"] for j in run.joints] == [j["arrival_time"] for j in mintime.reproduce(
        law="sign-at-sample").joints]


def test_a_python_law_that_does_not_fit_or_a_study_is_refused_naming_law():
    for call in (lambda: mintime.reproduce(law=lambda t, x: 1 / 0),
                 lambda: mintime.reproduce(law=sign_at_sample, runs=3, noise=True)):
        with pytest.raises(mintime.InvalidArgument) as error:
            call()
        assert error.value.parameter == "law"
