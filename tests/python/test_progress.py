"""Progress and interrupts: long calls report progress to a callback, and Ctrl-C (SIGINT) stops any
call as KeyboardInterrupt, leaving no output. Each Ctrl-C case runs in a child interpreter that
says when the call has started; the child is sent SIGINT and must end with KeyboardInterrupt long
before the call would have finished (a liveness bound, not a timing: the latency is printed)."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import mintime


def test_a_solve_reports_its_iterations():
    seen = []
    result = mintime.solve("arm-torque", intervals=40, tf_guess=[1.0], progress=lambda done, total: seen.append((done,
                                                                                                           total)))
    iterations = [done for done, total in seen]
    assert seen and all(total == 0 for _, total in seen)  # a solve's total is unknown
    assert iterations == sorted(iterations) and iterations[-1] <= result.iterations


def test_a_verification_reports_its_coverage_states():
    seen = []
    mintime.verify("switching-curve", problem="double-integrator", coverage_samples=16, workers=1,
                   progress=lambda done, total: seen.append((done, total)))
    # The optimum's solves first (their iterations, total 0), then the coverage states: the latest
    # count, sampled as the call waits, so rising to the last state.
    states = [(done, total) for done, total in seen if total > 0]
    assert states[-1] == (16, 16) and all(total == 16 for _, total in states)
    assert [done for done, _ in states] == sorted(done for done, _ in states)


def test_a_monte_carlo_study_reports_its_runs():
    seen = []
    study = mintime.reproduce(runs=4, noise=True, threads=1, progress=lambda done, total: seen.append((done, total)))
    runs = 4 * len(study.json["laws"])  # each law (the paper's and PTOS) runs 4 times
    assert seen[-1] == (runs, runs) and [done for done, _ in seen] == sorted(done for done, _ in seen)


def test_a_progress_callback_that_raises_stops_the_call():
    def fail(done, total):
        raise RuntimeError("stop here")
    with pytest.raises(RuntimeError, match="stop here"):
        mintime.solve("arm-torque", intervals=400, tf_guess=[1.0], progress=fail)


def test_a_bad_progress_argument_is_refused_by_name():
    with pytest.raises(mintime.InvalidArgument) as error:
        mintime.solve(progress=3)
    assert error.value.parameter == "progress"


def interrupted(call, tmp_path):
    """Runs `call` (Python text using mintime and OUT, a folder) in a child interpreter, sends it
    SIGINT once the call has started, and returns (its stderr, seconds from SIGINT to its end)."""
    script = textwrap.dedent(f"""
        import sys, time, mintime, numpy as np
        OUT = {str(tmp_path / 'out')!r}
        print("started", flush=True)
        {call}
        print("finished", flush=True)
    """)
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env=os.environ.copy())
    assert child.stdout.readline().strip() == "started"
    time.sleep(1.0)  # inside the call's C++ work
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    try:
        _, stderr = child.communicate(timeout=60)  # liveness: each call below runs for minutes
    except subprocess.TimeoutExpired:
        child.kill()
        pytest.fail("the call did not stop within 60 s of SIGINT")
    latency = time.monotonic() - sent
    print(f"stopped {latency:.3f} s after SIGINT")
    assert child.returncode != 0 and "KeyboardInterrupt" in stderr, stderr
    return stderr, latency


@pytest.mark.parametrize("call", [
    # A solve of minutes: at N = 20000 each Ipopt iteration factorizes a KKT system of 10^5 rows.
    'mintime.solve("arm-torque", intervals=20000, csv=OUT + ".csv")',
    # A built-in law's sweep of 10^4 states, its CSV and heat maps into OUT.
    'mintime.verify("switching-curve", sweep=True, x1_points=100, x2_points=100, output=OUT)',
    # A Monte Carlo study of 2000 noisy runs.
    'mintime.reproduce(runs=2000, noise=True)',
    # A Python law's verification with the paper's defaults: 28 million calls into Python.
    'mintime.verify(lambda t, x: -np.sign(x[0] + 0.5 * x[1] * abs(x[1])))',
    # A problem written in Python, verified with 1000 coverage states in this process.
    'import mintime.examples; mintime.verify("switching-curve", problem=mintime.examples.oscillator(), '
    'coverage_samples=1000, workers=1, report=OUT + ".md")',
])
def test_ctrl_c_stops_the_call_and_writes_nothing(call, tmp_path):
    interrupted(call, tmp_path)
    assert not any(p.name.startswith("out") for p in tmp_path.iterdir()), list(tmp_path.iterdir())
