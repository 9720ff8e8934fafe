#!/usr/bin/env python3
"""transfer-all on Dask against a plain loop over the C ABI.

    SMAP_LIBRARY=build-release/libsmap.so PYTHONPATH=python python3 bench/bench_batch.py [--targets 40] [--vertices 20000]

The texture of data/checker_sphere.glb onto TARGETS generated ellipsoids of about VERTICES vertices
each: (1) a plain loop in this process doing each task's work (load, map, transfer, GLB, files)
through smap's ctypes package, (2) smap.batch.transfer_all on a LocalCluster of one worker process,
(3) the same on two. Prints the sizes, the times, the overhead per task of (2) against (1) in wall
and in the tasks' CPU time, Dask's own time per task, and the speed-up of (3) over (2). Cluster
start-up is timed apart: it is paid once per run, not per task. On a machine others use, the
rounds differ by their load (printed): the fastest round of each kind is compared.
"""
from __future__ import annotations

import argparse
import io
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))

import smap  # noqa: E402
from smap import batch  # noqa: E402


def ellipsoid_of(vertices: int, a: float, b: float, c: float) -> smap.Mesh:
    """The ellipsoid primitive at the resolution whose mesh has about that many vertices."""
    low, high = 8, 2048
    while high - low > 1:
        middle = (low + high) // 2
        with smap.Mesh.primitive(smap.Primitive.ELLIPSOID, middle, a, b, c) as m:
            low, high = (middle, high) if m.vertex_count < vertices else (low, middle)
    return smap.Mesh.primitive(smap.Primitive.ELLIPSOID, high, a, b, c)


def make_targets(folder: Path, count: int, vertices: int) -> list[int]:
    sizes = []
    for i in range(count):
        with ellipsoid_of(vertices, 1.0 + 0.02 * i, 0.8, 0.6 + 0.01 * i) as m:
            m.save(folder / f"target_{i:02d}.glb")
            sizes.append(m.vertex_count)
    return sizes


def plain_loop(source: Path, targets: list[Path], out_dir: Path) -> tuple[float, float]:
    """(wall seconds, CPU seconds of the tasks) of the same work without Dask."""
    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    cpu = 0.0
    for target in targets:
        result = batch.transfer_task(str(source), str(target))
        assert result["status"] == "done", result["error"]
        (out_dir / f"{target.stem}.glb").write_bytes(result["glb"])
        cpu += result["cpu_seconds"]
    return time.perf_counter() - start, cpu


def on_cluster(workers: int, source: Path, target_dir: Path, out_dir: Path) -> tuple[float, float, batch.Summary]:
    from distributed import Client

    start = time.perf_counter()
    with batch.local_cluster(workers) as cluster, Client(cluster) as client:
        client.wait_for_workers(workers)
        client.run(lambda: __import__("smap"))  # the library loaded on every worker: start-up, not task time
        startup = time.perf_counter() - start
        summary = batch.transfer_all(client, source, target_dir, out_dir, out_dir / "results.sqlite",
                                     stream=io.StringIO())
    assert summary.failed == 0 and summary.done == summary.total
    return startup, summary.seconds, summary


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--targets", type=int, default=40)
    parser.add_argument("--vertices", type=int, default=20000)
    parser.add_argument("--repeat", type=int, default=2,
                        help="rounds of the three runs, interleaved; the fastest of each is compared")
    args = parser.parse_args()
    source = ROOT / "data" / "checker_sphere.glb"
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch)
        target_dir = folder / "targets"
        target_dir.mkdir()
        sizes = make_targets(target_dir, args.targets, args.vertices)
        targets = batch.mesh_files(target_dir)
        n = len(targets)
        with smap.Mesh.load(source) as s:
            source_vertices = s.vertex_count
        print(f"source {source.name}: {source_vertices} vertices; {n} targets of "
              f"{min(sizes)}..{max(sizes)} vertices (mean {statistics.fmean(sizes):.0f}); "
              f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
        runs: dict[str, list[tuple[float, float]]] = {"plain": [], "one": [], "two": []}
        dispatch: list[float] = []  # 1 worker: the run's wall time outside the tasks
        for round_ in range(args.repeat):
            wall, cpu = plain_loop(source, targets, folder / f"plain{round_}")
            runs["plain"].append((wall, cpu))
            print(f"round {round_ + 1}: plain loop (C ABI through ctypes, one process) {wall:.2f} s, "
                  f"task CPU {cpu:.2f} s")
            for name, workers in (("one", 1), ("two", 2)):
                startup, wall, summary = on_cluster(workers, source, target_dir, folder / f"{name}{round_}")
                runs[name].append((wall, sum(summary.task_cpu_seconds)))
                if workers == 1:
                    dispatch.append(wall - sum(summary.task_seconds))
                print(f"round {round_ + 1}: Dask, {workers} worker{'s' * (workers > 1)}: {wall:.2f} s "
                      f"(start-up {startup:.2f} s apart), task time {sum(summary.task_seconds):.2f} s, "
                      f"task CPU {sum(summary.task_cpu_seconds):.2f} s; load average {os.getloadavg()[0]:.2f}")
        plain, plain_cpu = min(runs["plain"])
        one, one_cpu = min(runs["one"])
        two, _ = min(runs["two"])
        print(f"fastest of {args.repeat}: plain {plain:.2f} s ({plain / n * 1000:.0f} ms per task), "
              f"1 worker {one:.2f} s ({one / n * 1000:.0f} ms per task), 2 workers {two:.2f} s")
        print(f"overhead per task, 1 worker against the plain loop: {(one - plain) / n * 1000:+.1f} ms "
              f"({100 * (one - plain) / plain:+.1f}%); task CPU {100 * (one_cpu - plain_cpu) / plain_cpu:+.1f}%")
        print(f"Dask's own time per task (1 worker: the run's wall time less the tasks' own): "
              f"{min(dispatch) / n * 1000:.1f} ms ({100 * min(dispatch) / plain:.1f}% of the plain loop)")
        print(f"speed-up, 2 workers against 1: {one / two:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
