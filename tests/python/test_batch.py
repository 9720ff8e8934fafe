"""python3 -m smap.batch transfer-all on Dask clusters of two worker processes: results and their
rows, a broken target, a worker killed mid-run, and an interrupted client's rerun."""
import json
import os
import signal
import sqlite3
import subprocess
import sys
import time

import pytest

import smap
from helpers import ROOT

distributed = pytest.importorskip("distributed")

SOURCE = os.path.join(ROOT, "data", "checker_sphere.glb")
GOOD_TARGETS = 12


def batch_environment():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.dirname(os.path.dirname(smap.__file__)) + os.pathsep + env.get("PYTHONPATH", "")
    env["SMAP_LIBRARY"] = smap.library_path()
    return env


def batch_command(target_dir, out_dir, *options):
    return [sys.executable, "-m", "smap.batch", "transfer-all", SOURCE, str(target_dir), str(out_dir), *options]


def rows(out_dir):
    with sqlite3.connect(str(out_dir / "results.sqlite")) as db:
        db.row_factory = sqlite3.Row
        return {r["input"]: dict(r) for r in db.execute("SELECT * FROM tasks")}


def row_count(out_dir):
    path = out_dir / "results.sqlite"
    if not path.exists():
        return 0
    try:
        with sqlite3.connect(str(path)) as db:
            return db.execute("SELECT COUNT(*) FROM tasks").fetchone()[0]
    except sqlite3.OperationalError:  # the client has not made the table yet
        return 0


def wait_for_rows(out_dir, count, process, timeout=60):
    deadline = time.monotonic() + timeout
    while row_count(out_dir) < count:
        assert process.poll() is None, "the batch ended before it had the rows the test waits for"
        assert time.monotonic() < deadline, "no rows in time"
        time.sleep(0.01)


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if "seconds" not in k}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def comparable(out_dir):
    """What must not depend on how the run went: per input its status, error, report and GLB."""
    result = {}
    for name, row in rows(out_dir).items():
        glb = open(row["output"], "rb").read() if row["output"] else None
        report = without_timings(json.loads(row["report"])) if row["report"] else None
        result[name] = (row["status"], row["error"], report, glb)
    return result


@pytest.fixture(scope="module")
def targets(tmp_path_factory):
    folder = tmp_path_factory.mktemp("targets")
    for i in range(GOOD_TARGETS):  # about 0.3 s of work each
        mesh = smap.Mesh.primitive(smap.Primitive.ELLIPSOID, 40, 1.0 + 0.05 * i, 0.8, 0.6 + 0.03 * i)
        mesh.save(folder / f"ellipsoid_{i:02d}.{('obj', 'ply', 'glb')[i % 3]}")
    (folder / "broken.obj").write_text("v 0 0 0\nv 1 0 0\nf 1 2 3\n")  # a face past the last vertex
    (folder / "notes.txt").write_text("not a mesh: not a task")
    return folder


@pytest.fixture(scope="module")
def reference(targets, tmp_path_factory):
    """One uninterrupted run on its own LocalCluster of two workers."""
    out_dir = tmp_path_factory.mktemp("reference")
    run = subprocess.run(batch_command(targets, out_dir, "--local", "2"), env=batch_environment(),
                         capture_output=True, text=True, timeout=300)
    return out_dir, run


@pytest.fixture(scope="module")
def cluster():
    """A cluster of two worker processes the tests can reach into (to kill a worker)."""
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=50) as local, distributed.Client(local) as client:
        yield local, client


def test_every_good_target_gets_a_valid_glb_and_a_row_and_the_broken_one_an_error(reference, targets):
    out_dir, run = reference
    assert run.returncode == 1, run.stderr  # one task failed
    assert f"{GOOD_TARGETS + 1} targets: {GOOD_TARGETS} done, 1 failed, 0 skipped" in run.stdout
    table = rows(out_dir)
    assert len(table) == GOOD_TARGETS + 1
    broken = table.pop(str(targets / "broken.obj"))
    assert broken["status"] == "failed" and broken["output"] is None
    assert broken["error"] == "IndexOutOfRange: OBJ line 3: vertex index 3 but the file defines 2 vertices"
    source = smap.Mesh.load(SOURCE)
    glbs = []
    for name, row in table.items():
        assert row["status"] == "done" and row["error"] is None and row["seconds"] > 0
        report = json.loads(row["report"])
        assert report["construction"] == "sphere" and report["quality"]["bijective"] is True
        target = smap.Mesh.load(name)
        with smap.Mesh.load(row["output"]) as result:
            # The target's shape with the source's texture: its first vertices are the target's.
            assert result.texture == source.texture and result.uvs is not None
            assert result.vertex_count == report["output"]["vertices"] >= target.vertex_count
            assert abs(result.vertices[: target.vertex_count] - target.vertices).max() < 1e-6
        assert os.path.exists(row["output"].replace(".glb", ".report.json"))
        glbs.append(row["output"])
    validator = subprocess.run(["node", os.path.join(ROOT, "tests", "gltf_validate.mjs"), *glbs], cwd=ROOT,
                               capture_output=True, text=True, timeout=120)
    assert validator.returncode == 0, validator.stdout + validator.stderr
    assert f"{GOOD_TARGETS} passed, 0 failed" in validator.stdout


def test_a_rerun_after_a_complete_run_recomputes_nothing_but_the_failure(reference, targets, cluster):
    out_dir, _ = reference
    before = rows(out_dir)
    run = subprocess.run(batch_command(targets, out_dir, "--scheduler", cluster[0].scheduler_address),
                         env=batch_environment(), capture_output=True, text=True, timeout=300)
    assert run.returncode == 1
    assert f"0 done, 1 failed, {GOOD_TARGETS} skipped" in run.stdout
    after = rows(out_dir)
    changed = [name for name in after if after[name]["finished"] != before[name]["finished"]]
    assert changed == [str(targets / "broken.obj")]


def test_a_worker_killed_mid_run_loses_no_task(targets, cluster, tmp_path, reference):
    local, client = cluster
    process = subprocess.Popen(batch_command(targets, tmp_path, "--scheduler", local.scheduler_address),
                               env=batch_environment(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for_rows(tmp_path, 2, process)
    worker_pids = client.run(os.getpid)
    os.kill(next(iter(worker_pids.values())), signal.SIGKILL)
    rows_at_kill = row_count(tmp_path)
    stdout, stderr = process.communicate(timeout=300)
    assert rows_at_kill < GOOD_TARGETS, "the run ended before the kill: nothing was tested"
    assert process.returncode == 1, stderr
    table = rows(tmp_path)
    assert len(table) == GOOD_TARGETS + 1  # input is the key: once each
    assert sorted(r["status"] for r in table.values()).count("done") == GOOD_TARGETS
    assert comparable(tmp_path) == comparable(reference[0])
    client.wait_for_workers(2, timeout=60)  # the nanny started a new one


def test_an_interrupted_run_resumes_without_recomputing_and_ends_as_an_uninterrupted_one(
        targets, cluster, tmp_path, reference):
    local, _ = cluster
    command = batch_command(targets, tmp_path, "--scheduler", local.scheduler_address)
    # Ctrl-C reaches a foreground job with SIGINT at its default; under a shell's `&` (a CI script
    # started in the background) it is inherited ignored, and Python then never raises
    # KeyboardInterrupt. The child gets the foreground's disposition.
    process = subprocess.Popen(command, env=batch_environment(), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    wait_for_rows(tmp_path, GOOD_TARGETS // 3, process)
    process.send_signal(signal.SIGINT)  # Ctrl-C
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == 130, stdout + stderr
    assert "(interrupted)" in stdout
    first = rows(tmp_path)
    finished_first = {name: row["finished"] for name, row in first.items() if row["status"] == "done"}
    assert 0 < len(first) < GOOD_TARGETS + 1, "the run was not stopped half-way"
    rerun_start = time.time()
    run = subprocess.run(command, env=batch_environment(), capture_output=True, text=True, timeout=300)
    assert run.returncode == 1, run.stderr
    skipped = len(finished_first)
    assert f"{GOOD_TARGETS - skipped} done, 1 failed, {skipped} skipped" in run.stdout
    second = rows(tmp_path)
    assert len(second) == GOOD_TARGETS + 1
    for name, finished in finished_first.items():
        assert second[name]["finished"] == finished  # not recomputed
    recomputed = [name for name, row in second.items() if row["finished"] >= rerun_start]
    assert len(recomputed) == GOOD_TARGETS + 1 - skipped
    assert comparable(tmp_path) == comparable(reference[0])


def test_usage_errors_exit_with_status_2(tmp_path):
    missing = subprocess.run(batch_command(tmp_path / "nothing", tmp_path / "out"), env=batch_environment(),
                             capture_output=True, text=True, timeout=60)
    assert missing.returncode == 2 and "not a folder" in missing.stderr
    compare = subprocess.run([sys.executable, "-m", "smap.batch", "compare-all", str(tmp_path)],
                             env=batch_environment(), capture_output=True, text=True, timeout=60)
    assert compare.returncode == 2  # not in the library yet (README: limits)
