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
