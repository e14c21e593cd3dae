"""CI cannot pass without the browser tests: scripts/browser.sh fails, and the tests fail rather than skip."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

import browser

ROOT = Path(__file__).resolve().parent.parent


def _outcome(*modules):
    """What browser.require decides, caught here (a skip raised inside a test would skip this test)."""
    try:
        browser.require(*modules)
    except pytest.fail.Exception as exc:
        return "fail", str(exc)
    except pytest.skip.Exception as exc:
        return "skip", str(exc)
    return "run", ""


def test_missing_chromium_skips_locally_and_fails_under_ci(monkeypatch):
    monkeypatch.setattr(browser, "CHROMIUM", None)
    monkeypatch.delenv("CI", raising=False)
    kind, msg = _outcome("pytest")
    assert kind == "skip" and "Debian's chromium is not installed" in msg
    monkeypatch.setenv("CI", "true")
    kind, msg = _outcome("pytest")
    assert kind == "fail" and "CI is set and Debian's chromium is not installed" in msg
    monkeypatch.setattr(browser, "CHROMIUM", "/usr/bin/chromium")
    kind, msg = _outcome("no_such_package")
    assert kind == "fail" and "the Python package 'no_such_package' is not installed" in msg
    assert _outcome("pytest") == ("run", "")


@pytest.mark.parametrize("ci,status", [("true", 1), (None, 0)])
def test_chromium_setup_script_without_chromium_or_apt(ci, status):
    """With neither chromium nor apt-get on PATH the script cannot install: it says why, and fails under CI."""
    env = {"PATH": "/nonexistent", "HOME": os.environ.get("HOME", "/")}
    if ci:
        env["CI"] = ci
    r = subprocess.run([shutil.which("bash"), str(ROOT / "scripts" / "browser.sh")], env=env, capture_output=True,
                       text=True)
    assert r.returncode == status, r.stderr
    assert "chromium not found and cannot be installed here" in r.stderr
    assert ("CI needs the browser tests" in r.stderr) == bool(ci)
