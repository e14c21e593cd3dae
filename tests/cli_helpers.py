"""Helpers shared by the command-line tests."""

import subprocess
import sys


def run(*args):
    """Run ``python -m msds ARGS``; returns the CompletedProcess (text mode)."""
    return subprocess.run([sys.executable, "-m", "msds", *args], capture_output=True, text=True)


def assert_usage_error(r, needle):
    """Bad input: exit status 2, exactly one line on stderr naming ``needle``, no traceback, nothing on stdout."""
    assert r.returncode == 2, (r.returncode, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0], r.stderr
    assert "Traceback" not in r.stderr
    assert r.stdout == ""
