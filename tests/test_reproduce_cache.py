"""The shared reproduction's cache (msds.reproduce.compute with a cache folder): one computation per entry,
also when several processes ask at once (the book's pages run in parallel, scripts/execute_book.py)."""

import multiprocessing
import time

import pytest

import msds.reproduce as reproduce


def _slow_compute(log):
    def fake(quick, progress):
        with open(log, "a") as fh:
            fh.write("computed\n")
        time.sleep(1.0)  # long enough that the second process asks while the first computes
        return {"quick": bool(quick), "value": 42}

    return fake


def _ask(cache, log, out):
    reproduce._compute = _slow_compute(log)  # inherited by the forked child only
    out.put(reproduce.compute(cache=cache)["value"])


@pytest.mark.skipif("fork" not in multiprocessing.get_all_start_methods(), reason="needs fork")
def test_two_processes_compute_the_shared_reproduction_once(tmp_path):
    ctx = multiprocessing.get_context("fork")
    log, out = tmp_path / "log", ctx.Queue()
    procs = [ctx.Process(target=_ask, args=(str(tmp_path / "cache"), str(log), out)) for _ in range(2)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(60)
    assert [p.exitcode for p in procs] == [0, 0]
    assert sorted(out.get(timeout=5) for _ in procs) == [42, 42]
    assert log.read_text().count("computed") == 1
    assert len(list((tmp_path / "cache").glob("reproduce-*.pkl"))) == 1


def _fake_compute(quick, progress):
    return {"quick": bool(quick)}


def test_quick_and_full_results_have_their_own_entries(tmp_path, monkeypatch):
    monkeypatch.setattr(reproduce, "_compute", _fake_compute)
    assert reproduce._cache_key(True) != reproduce._cache_key(False)
    assert reproduce.compute(quick=True, cache=tmp_path)["quick"] is True
    assert reproduce.compute(quick=False, cache=tmp_path)["quick"] is False
    assert len(list(tmp_path.glob("reproduce-*.pkl"))) == 2


def test_a_failed_computation_leaves_no_entry(tmp_path, monkeypatch):
    """The entry is written only once the computation has finished: a run that raises leaves nothing a later run
    would read as its result."""
    def fail(quick, progress):
        raise RuntimeError("interrupted")

    monkeypatch.setattr(reproduce, "_compute", fail)
    with pytest.raises(RuntimeError, match="interrupted"):
        reproduce.compute(cache=tmp_path)
    assert list(tmp_path.glob("reproduce-*.pkl")) == []
    monkeypatch.setattr(reproduce, "_compute", _fake_compute)
    assert reproduce.compute(cache=tmp_path) == {"quick": False}


@pytest.mark.parametrize("changed", ["presets/paper.toml", "solvers/runup.py", "reproduce.py"])
def test_the_cache_key_covers_every_source_and_preset_file(tmp_path, monkeypatch, changed):
    """The key is a digest of the package's sources and presets: on a copy of the package, editing a preset, a module
    of a subpackage or the top-level module gives a new key (a changed model never reads a stale entry); a compiled
    file in __pycache__ does not change it."""
    import shutil
    from pathlib import Path

    pkg = tmp_path / "msds"
    shutil.copytree(Path(reproduce.__file__).resolve().parent, pkg, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(reproduce, "__file__", str(pkg / "reproduce.py"))
    key = reproduce._cache_key(False)
    (pkg / "__pycache__").mkdir()
    (pkg / "__pycache__" / "reproduce.cpython-312.pyc").write_bytes(b"\0compiled")
    assert reproduce._cache_key(False) == key
    with (pkg / changed).open("a") as fh:
        fh.write("\n# edited\n")
    assert reproduce._cache_key(False) != key
