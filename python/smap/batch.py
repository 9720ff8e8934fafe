"""Batch jobs over folders of meshes on Dask (distributed), with results in SQLite.

    python3 -m smap.batch transfer-all SOURCE.glb TARGET_DIR OUT_DIR [--local N | --scheduler ADDRESS]
                                       [--db FILE] [--retries N]

transfer-all gives every mesh of TARGET_DIR the texture of SOURCE (smap_map_create, then
smap_map_transfer_texture): OUT_DIR/<name>.glb and OUT_DIR/<name>.report.json per target. The
workers read the meshes from their paths and send the GLB and its report back as data; only the
client writes files and the database, so workers may be on other machines (they need the paths
and an importable smap). The table `tasks` of the SQLite database (default OUT_DIR/results.sqlite)
gets one row per target as its result arrives, each in its own transaction: a rerun skips the
targets done before, so an interrupted run loses no finished work. A target the library refuses
is a `failed` row with the library's message, and the others go on; the tasks of a worker that
dies are run again by Dask. Exit status: 0 when every task is done, 1 if any failed, 130 when
interrupted, 2 for usage errors.
"""
from __future__ import annotations

import argparse
import json
import os
import sqlite3
import statistics
import sys
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Optional, TextIO

MESH_EXTENSIONS = (".obj", ".off", ".ply", ".gltf", ".glb")

SCHEMA = """
CREATE TABLE IF NOT EXISTS tasks (
    input TEXT PRIMARY KEY,             -- the target mesh, as an absolute path
    status TEXT NOT NULL CHECK (status IN ('done', 'failed')),
    error TEXT,                         -- why it failed: the library's message, or Dask's
    seconds REAL,                       -- time the task took on its worker
    report TEXT,                        -- JSON: the map's report (construction, quality) and the output's size
    output TEXT,                        -- the GLB written, for done rows
    finished REAL NOT NULL              -- Unix time the client recorded the row
)
"""


def transfer_task(source_path: str, target_path: str) -> dict[str, Any]:
    """One target, run on a worker: the textured copy as GLB bytes and its report, or the error."""
    import smap  # on the worker

    start, cpu_start = time.perf_counter(), time.thread_time()
    try:
        with smap.Mesh.load(source_path) as source, smap.Mesh.load(target_path) as target, \
                smap.SurfaceMap.create(source, target) as surface_map, \
                surface_map.transfer_texture() as textured:
            glb = textured.to_bytes("glb")
            report = surface_map.report()
            report["output"] = {"vertices": textured.vertex_count, "triangles": textured.triangle_count,
                                "glb_bytes": len(glb)}
    except smap.Error as error:
        return {"status": "failed", "error": f"{type(error).__name__}: {error}",
                "seconds": time.perf_counter() - start, "cpu_seconds": time.thread_time() - cpu_start,
                "report": None, "glb": None}
    return {"status": "done", "error": None, "seconds": time.perf_counter() - start,
            "cpu_seconds": time.thread_time() - cpu_start, "report": report, "glb": glb}


class Results:
    """The client's SQLite database of finished tasks."""

    def __init__(self, path: Path):
        path.parent.mkdir(parents=True, exist_ok=True)
        self.connection = sqlite3.connect(str(path))
        # Write-ahead log, synced at checkpoints: a commit survives the client's crash or Ctrl-C
        # without an fsync per task (only a power loss could take the last few rows).
        self.connection.execute("PRAGMA journal_mode=WAL")
        self.connection.execute("PRAGMA synchronous=NORMAL")
        with self.connection:
            self.connection.execute(SCHEMA)

    def done(self) -> dict[str, Optional[str]]:
        rows = self.connection.execute("SELECT input, output FROM tasks WHERE status = 'done'")
        return dict(rows.fetchall())

    def record(self, input_path: str, status: str, error: Optional[str], seconds: Optional[float],
               report: Optional[dict], output: Optional[str]) -> None:
        with self.connection:  # one transaction per result: a crash keeps every row before it
            self.connection.execute(
                "INSERT OR REPLACE INTO tasks (input, status, error, seconds, report, output, finished) "
                "VALUES (?, ?, ?, ?, ?, ?, ?)",
                (input_path, status, error, seconds, json.dumps(report) if report is not None else None, output,
                 time.time()))

    def close(self) -> None:
        self.connection.close()


@dataclass
class Summary:
    total: int = 0
    done: int = 0
    failed: int = 0
    skipped: int = 0
    seconds: float = 0.0
    task_seconds: list[float] = field(default_factory=list)
    task_cpu_seconds: list[float] = field(default_factory=list)
    interrupted: bool = False

    def lines(self) -> list[str]:
        lines = [f"transfer-all: {self.total} targets: {self.done} done, {self.failed} failed, "
                 f"{self.skipped} skipped (done before), {self.seconds:.2f} s"
                 + (" (interrupted)" if self.interrupted else "")]
        if self.task_seconds:
            t = self.task_seconds
            lines.append(f"per task: mean {statistics.fmean(t):.3f} s, median {statistics.median(t):.3f} s, "
                         f"max {max(t):.3f} s, sum {sum(t):.2f} s over {self.seconds:.2f} s wall")
        return lines


class ProgressLine:
    """A bar redrawn in place on a terminal; elsewhere (logs, pipes) one line per finished task."""

    def __init__(self, total: int, stream: TextIO):
        self.total, self.stream, self.count, self.failed = total, stream, 0, 0
        self.start = time.perf_counter()
        self.tty = stream.isatty()

    def advance(self, name: str, status: str, seconds: Optional[float]) -> None:
        self.count += 1
        self.failed += status != "done"
        if self.tty:
            width = 30
            filled = width * self.count // max(self.total, 1)
            self.stream.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.count}/{self.total}"
                              f" ({self.failed} failed) {time.perf_counter() - self.start:.1f} s")
            if self.count == self.total:
                self.stream.write("\n")
        else:
            took = f" {seconds:.3f} s" if seconds is not None else ""
            self.stream.write(f"[{self.count}/{self.total}] {status} {name}{took}\n")
        self.stream.flush()


def mesh_files(folder: Path, exclude: Iterable[Path] = ()) -> list[Path]:
    excluded = {p.resolve() for p in exclude}
    return sorted(p.resolve() for p in folder.iterdir()
                  if p.is_file() and p.suffix.lower() in MESH_EXTENSIONS and p.resolve() not in excluded)


def output_name(target: Path) -> str:
    # The extension stays in the name so that a.obj and a.ply do not overwrite each other.
    return target.stem + ("" if target.suffix.lower() == ".glb" else "_" + target.suffix.lower()[1:])


def _write_atomically(path: Path, data: bytes) -> None:
    partial = path.with_name(path.name + ".partial")
    partial.write_bytes(data)
    os.replace(partial, path)


def transfer_all(client: Any, source: Path, target_dir: Path, out_dir: Path, db_path: Path,
                 retries: int = 2, stream: TextIO = sys.stderr) -> Summary:
    """Submits one task per target not done yet and records each result as it arrives."""
    from distributed import as_completed

    start = time.perf_counter()
    out_dir.mkdir(parents=True, exist_ok=True)
    targets = mesh_files(target_dir, exclude=[source])
    results = Results(db_path)
    summary = Summary(total=len(targets))
    try:
        done = results.done()
        pending = [t for t in targets if not (str(t) in done and done[str(t)] and os.path.exists(done[str(t)]))]
        summary.skipped = len(targets) - len(pending)
        # Keys of this run only: an interrupted run's cancelled tasks may still be winding down on
        # a shared cluster when the rerun submits the same targets.
        run = uuid.uuid4().hex[:8]
        futures = {client.submit(transfer_task, str(source), str(target), key=f"transfer-{target.name}-{run}-{i}",
                                 retries=retries, pure=False): target for i, target in enumerate(pending)}
        progress = ProgressLine(len(pending), stream)
        try:
            for future in as_completed(futures):
                target = futures[future]
                if future.status == "finished":
                    result = future.result()
                else:  # retries used up, or the worker died too often (KilledWorker)
                    exception = future.exception()
                    result = {"status": "failed", "error": f"{type(exception).__name__}: {exception}",
                              "seconds": None, "cpu_seconds": None, "report": None, "glb": None}
                output = None
                if result["status"] == "done":
                    glb_path = out_dir / f"{output_name(target)}.glb"
                    _write_atomically(glb_path, result["glb"])
                    _write_atomically(out_dir / f"{output_name(target)}.report.json",
                                      json.dumps(result["report"], indent=1).encode())
                    output = str(glb_path)
                    summary.done += 1
                else:
                    summary.failed += 1
                if result["seconds"] is not None:
                    summary.task_seconds.append(result["seconds"])
                    summary.task_cpu_seconds.append(result["cpu_seconds"])
                results.record(str(target), result["status"], result["error"], result["seconds"],
                               result["report"], output)
                progress.advance(target.name, result["status"], result["seconds"])
                del futures[future]
        except KeyboardInterrupt:
            summary.interrupted = True
            client.cancel(list(futures))
    finally:
        results.close()
        summary.seconds = time.perf_counter() - start
    return summary


def local_cluster(workers: int) -> Any:
    """A distributed.LocalCluster of worker processes, one thread each (the library's calls are the
    unit of parallelism), with glibc's own heap trimming."""
    import logging

    import dask
    from distributed import LocalCluster

    # distributed sets MALLOC_TRIM_THRESHOLD_=65536 in its workers against fragmentation; glibc then
    # returns memory to the system on almost every free, which doubled a transfer's CPU time here
    # (0.52 -> 1.08 s onto 27k vertices). The library's large allocations are short-lived.
    environ = {name: value for name, value in dask.config.get("distributed.nanny.pre-spawn-environ").items()
               if name != "MALLOC_TRIM_THRESHOLD_"}
    with dask.config.set({"distributed.nanny.pre-spawn-environ": environ}):
        return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                            silence_logs=logging.ERROR)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python3 -m smap.batch", description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    transfer = commands.add_parser("transfer-all", help="the texture of one source onto every mesh of a folder")
    transfer.add_argument("source", type=Path, help="textured source mesh (e.g. a .glb)")
    transfer.add_argument("target_dir", type=Path, help="folder of target meshes (.obj .off .ply .gltf .glb)")
    transfer.add_argument("out_dir", type=Path, help="folder for the GLBs, their reports and results.sqlite")
    where = transfer.add_mutually_exclusive_group()
    where.add_argument("--local", type=int, metavar="N", default=None,
                       help="a LocalCluster of N worker processes on this machine (default: one per core)")
    where.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler, e.g. tcp://host:8786")
    transfer.add_argument("--db", type=Path, help="SQLite database (default OUT_DIR/results.sqlite)")
    transfer.add_argument("--retries", type=int, default=2,
                          help="times Dask runs a task again after it raised (default 2)")
    return parser


def main(argv: Optional[list[str]] = None) -> int:
    args = _parser().parse_args(argv)
    if not args.source.is_file():
        print(f"transfer-all: {args.source}: no such file", file=sys.stderr)
        return 2
    if not args.target_dir.is_dir():
        print(f"transfer-all: {args.target_dir}: not a folder", file=sys.stderr)
        return 2
    from distributed import Client

    cluster = None
    try:
        if args.scheduler:
            client = Client(args.scheduler)
        else:
            cluster = local_cluster(args.local or os.cpu_count() or 1)
            client = Client(cluster)
    except KeyboardInterrupt:
        return 130
    except OSError as error:  # no scheduler at that address
        print(f"transfer-all: {error}", file=sys.stderr)
        return 2
    try:
        summary = transfer_all(client, args.source.resolve(), args.target_dir, args.out_dir,
                               args.db or args.out_dir / "results.sqlite", retries=args.retries)
    except KeyboardInterrupt:  # before any result: the database has what it had
        print("transfer-all: interrupted", file=sys.stderr)
        return 130
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    for line in summary.lines():
        print(line)
    if summary.interrupted:
        return 130
    return 1 if summary.failed else 0


if __name__ == "__main__":
    sys.exit(main())
