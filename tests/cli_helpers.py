"""Helpers shared by the command-line tests.

``run`` executes a command in this process (``msds.cli.main`` with its stdout and stderr captured), which is
what ``python -m msds`` runs after its imports: the same exit status and the same text, without the half a second
of imports each subprocess costs (the command-line tests made about 120 of them, a minute of the suite).
``run_process`` starts the real ``python -m msds``; the tests that must see a whole process (its entry point,
warnings printed before ``main`` is reached, the exit status the shell sees) use it.
"""

import contextlib
import io
import subprocess
import sys


def run(*args):
    """``python -m msds ARGS`` in this process; returns a CompletedProcess (text mode) like :func:`run_process`."""
    from msds.cli import main

    argv = [str(a) for a in args]
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as exc:  # argparse's --help exits; the real process would exit with this status
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    return subprocess.CompletedProcess([sys.executable, "-m", "msds", *argv], code, out.getvalue(), err.getvalue())


def run_process(*args):
    """Run the real ``python -m msds ARGS`` in a subprocess; returns the CompletedProcess (text mode)."""
    return subprocess.run([sys.executable, "-m", "msds", *[str(a) for a in args]], capture_output=True, text=True)


def assert_usage_error(r, needle):
    """Bad input: exit status 2, exactly one line on stderr naming ``needle``, no traceback, nothing on stdout."""
    assert r.returncode == 2, (r.returncode, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0], r.stderr
    assert "Traceback" not in r.stderr
    assert r.stdout == ""
