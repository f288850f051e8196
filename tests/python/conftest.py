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


# A skipped test checks nothing, and pytest's skip does not fail the suite: every skip fails
# it unless its reason is listed here with why it may be skipped. (None are: each test's
# inputs are made by the suite itself.)
ALLOWED_SKIPS: dict[str, str] = {}


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if report.skipped and not hasattr(report, "wasxfail"):
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        if not any(allowed in reason for allowed in ALLOWED_SKIPS):
            report.outcome = "failed"
            report.longrepr = ("skipped without a listed reason (tests/python/conftest.py "
                               f"ALLOWED_SKIPS): {reason}")
