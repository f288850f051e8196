"""Shared by the Python tests: every child process gets a deadline. subprocess.run without a
timeout gets DEADLINE seconds; past it the child is killed and the test fails with what the
child printed, instead of hanging the suite."""

import subprocess

import pytest

DEADLINE = 900

_run = subprocess.run


def _run_with_deadline(*args, **kwargs):
    kwargs.setdefault("timeout", DEADLINE)
    try:
        return _run(*args, **kwargs)
    except subprocess.TimeoutExpired as e:
        pytest.fail(f"{e.cmd} did not end within {e.timeout} s and was killed\n"
                    f"stdout: {e.stdout!r}\nstderr: {e.stderr!r}")


@pytest.fixture(autouse=True)
def child_processes_have_a_deadline(monkeypatch):
    monkeypatch.setattr(subprocess, "run", _run_with_deadline)
