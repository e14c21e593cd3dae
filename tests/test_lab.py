"""`bash scripts/lab.sh` opens the notebooks in JupyterLab from .venv: it prints a URL, serves the
notebooks folder, starts a kernel that imports msds, and the page loads with no request leaving the
machine."""

import json
import os
import re
import subprocess
import time
import urllib.request
from pathlib import Path

import pytest

from browser import browser, free_port, require

ROOT = Path(__file__).resolve().parent.parent
pytest.importorskip("jupyterlab")


@pytest.fixture(scope="module")
def lab():
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    env["MSDS_LAB_PORT"] = str(free_port())
    proc = subprocess.Popen(["bash", str(ROOT / "scripts" / "lab.sh")], cwd=ROOT, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    url, log = None, []
    deadline = time.time() + 120
    while time.time() < deadline and url is None:
        line = proc.stdout.readline()
        if not line and proc.poll() is not None:
            pytest.fail("lab.sh exited: " + "".join(log)[-2000:])
        log.append(line)
        m = re.match(r"msds: JupyterLab on the notebooks: (http://127\.0\.0\.1:\d+/lab\?token=[0-9a-f]+)", line)
        url = m.group(1) if m else None
    assert url, "lab.sh printed no URL: " + "".join(log)[-2000:]
    base, token = url.split("/lab?token=")
    while time.time() < deadline:
        try:
            with urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=2):
                break
        except OSError:
            time.sleep(0.5)
    yield base, token
    proc.terminate()
    try:
        proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        proc.kill()


def _api(base, token, path, method="GET", body=None):
    req = urllib.request.Request(f"{base}/api/{path}?token={token}", method=method,
                                 data=None if body is None else json.dumps(body).encode())
    with urllib.request.urlopen(req, timeout=30) as r:
        return json.loads(r.read() or b"null")


def test_lab_serves_the_notebooks_and_starts_a_kernel(lab):
    base, token = lab
    names = {c["name"] for c in _api(base, token, "contents")["content"]}
    assert {p.name for p in (ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb")} <= names
    kernel = _api(base, token, "kernels", "POST", {"name": "python3"})
    try:
        assert kernel["name"] == "python3"
        spec = _api(base, token, "kernelspecs")["kernelspecs"]["python3"]["spec"]
        assert spec["language"] == "python"
    finally:
        urllib.request.urlopen(urllib.request.Request(f"{base}/api/kernels/{kernel['id']}?token={token}",
                                                      method="DELETE"), timeout=30)


def test_lab_opens_a_notebook_offline(lab):
    require("playwright")  # skips here, fails under CI
    base, token = lab
    with browser() as b:
        page = b.new_page()
        outside = []
        local = (base, "data:", "blob:", "about:", base.replace("http://", "ws://"))
        page.on("request", lambda req: None if req.url.startswith(local) else outside.append(req.url))
        page.goto(f"{base}/lab/tree/01_interference_fit.ipynb?token={token}", wait_until="load")
        page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=90000)
        page.wait_for_function("() => document.body.innerText.includes('Idle')", timeout=90000)
        assert outside == [], outside[:5]
