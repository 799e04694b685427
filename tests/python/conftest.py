"""Shared by the Python tests: the command line to compare with, and JSON without timings."""

import json
import os
import subprocess

import pytest

CLI = os.environ.get("MINTIME_CLI", "mintime")


def without_timings(value):
    """The JSON with every field that measures time on the clock removed (they differ run to run),
    and reused_analyses, which counts hits of this thread's cache of KKT patterns and so depends
    on what the process solved before."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if "seconds" not in k and k != "reused_analyses"}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


@pytest.fixture
def cli():
    """cli("solve", "--intervals", "50") -> (exit status, the JSON it printed)."""

    def run(*arguments):
        done = subprocess.run([CLI, *arguments, "--json"], capture_output=True, text=True, check=False)
        return done.returncode, json.loads(done.stdout) if done.stdout.strip() else None

    return run
