"""``massspring batch --cluster ADDRESS`` and ``massspring cluster-check ADDRESS``: grading on dask.distributed.

The submitting process does what it does in local mode (finds the submissions, decides what
to grade, computes or loads the reference runs, writes every output and the gradebook); only
the grading of one submission moves. The reference runs are scattered to every worker once;
each submission is shipped as its bytes (a zip as it is, a folder as its regular files), and
the worker recreates it in its private work folder and runs ``one_submission.grade_entry_data``, the
function the local pool runs: the submission in its own sandboxed, resource-limited process,
the comparing and scoring in the task's (trusted) process. The task returns plain data (the
row, results.json's data, the feedback files' texts), which the submitting process writes exactly
as in local mode, so resume and ``--only`` behave the same.

A task that raises is retried RETRIES times (dask ``retries=``); a task whose worker dies is
rescheduled by the scheduler until its ``distributed.scheduler.allowed-failures`` (default 3)
is used up; a task the scheduler cancels (its shared reference data lost with a killed worker)
is submitted again, RESUBMITS times, with the data shared again if it is gone. A task that
still fails becomes a "crashed" row with an "internal grader error" reason, which the next run
grades again; the batch goes on.

Needs the optional extra ``cluster`` (``pip install ".[cluster]"``) here and on every worker.
"""
from __future__ import annotations

import atexit
import hashlib
import itertools
import os
import sys
import tempfile
import threading
import uuid
from concurrent.futures import CancelledError  # distributed's FutureCancelledError is one
from pathlib import Path


from massspring.grader.instructor import archive
from massspring.grader.instructor import one_submission
from massspring.grader.instructor import gradebook
from massspring.grader.sandbox.launch import lease_cpu_slot, remove_tree
from massspring.grader.status import ERROR, internal_reason
from massspring.reference import package

RETRIES = 2
RESUBMITS = 2  # a task the scheduler cancelled (its shared data lost with a killed worker) is submitted again
CONNECT_TIMEOUT = "10s"
INSTALL_HINT = "--cluster needs dask and distributed: pip install \"massspring[cluster]\" (here and on every worker)"


def _client(address: str):
    try:
        from distributed import Client
    except ImportError:
        raise ValueError(INSTALL_HINT) from None
    try:
        return Client(address, timeout=CONNECT_TIMEOUT)
    except (OSError, TimeoutError) as exc:
        raise ValueError(f"cannot reach the dask scheduler at {address}: {exc}") from None


# -- on a worker -------------------------------------------------------------------------
_state: dict = {}
_lock = threading.Lock()
_grading = threading.Lock()  # one submission at a time per worker process (start workers with --nthreads 1)


def _worker_root():
    """This worker process's private work folder and sandbox framework, made once."""
    with _lock:
        if "root" not in _state:
            root, framework = one_submission.make_work_root()
            _state.update(root=root, framework=framework)
            atexit.register(_cleanup)
        return _state["root"], _state["framework"]


def _cleanup() -> None:
    with _lock:
        root = _state.pop("root", None)
        _state.pop("framework", None)
    if root is not None:
        remove_tree(str(root))


def _unpack(payload: dict, folder: Path) -> archive.Entry:
    """The submission of ``payload`` recreated under ``folder`` (the grader's own files, not yet staged)."""
    path = folder / payload["name"]
    if payload["kind"] == "zip":
        path.write_bytes(payload["zip"])
    else:
        path.mkdir()
        for rel, data in payload["files"].items():
            target = path / rel
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)
    return archive.Entry(payload["id"], path, payload["kind"])


def grade_task(payload: dict, runs: list, options, grading: str) -> dict:
    """The dask task: grade one shipped submission like the local pool does; plain data back."""
    with _grading:  # captured output and resource limits are per process, not per thread
        return _grade(payload, runs, options, grading)


def _grade(payload: dict, runs: list, options, grading: str) -> dict:
    root, framework = _worker_root()
    ctx = one_submission.Context(runs, framework, options, one_submission.private_roots(options, root), root, os.getpid(), grading)
    unpacked = Path(tempfile.mkdtemp(prefix="unpack-", dir=root / "stage"))
    try:
        entry = _unpack(payload, unpacked)
        stage = None
        if "error" in payload:  # the submitting side found it not gradable (a folder too large to ship)
            def stage(entry, dest, reason=payload["error"]):
                raise archive.NotGradable(reason)
        # workers share a machine without knowing each other: each leases a CPU of its own
        row, data, feedback = one_submission.grade_entry_data(entry, 0, ctx, lease_cpu_slot(),
                                                              digest=payload["digest"], stage=stage)
    finally:
        remove_tree(str(unpacked))
    return {"row": row, "results": data, "feedback": feedback}


# -- on the submitting side --------------------------------------------------------------
def _pack(entry: archive.Entry) -> dict:
    payload = {"id": entry.id, "name": entry.path.name, "kind": entry.kind, "digest": archive.content_digest(entry)}
    if entry.kind == "zip":
        payload["zip"] = entry.path.read_bytes()
        return payload
    files = {}
    try:
        for rel, name, source in archive.folder_files(entry.path):
            files[str(rel / name)] = source.read_bytes()
    except archive.NotGradable as exc:
        files, payload["error"] = {}, str(exc)
    payload["files"] = files
    return payload


def schedule(todo: list, runs: list, options, grading: str):
    """Grade ``todo`` on the cluster at ``options.cluster``; write each one's outputs; yield its row."""
    client = _client(options.cluster)
    try:
        problems = incompatible(client)
        if problems:
            raise ValueError("the cluster cannot grade this batch: " + "; ".join(problems)
                             + " (massspring cluster-check " + options.cluster + ")")
        from distributed import as_completed

        def share():  # once per worker, not per submission
            [future] = client.scatter([runs], broadcast=True, hash=False)
            return future

        shared = share()
        window = 2 * max(1, sum(client.nthreads().values()))  # submissions in flight (their bytes are in memory)
        tag = uuid.uuid4().hex[:8]
        entries, resubmitted, pending = {}, {}, iter(todo)

        def submit(entry):
            attempt = resubmitted.get(entry.id, 0)
            future = client.submit(grade_task, _pack(entry), shared, options, grading, pure=False, retries=RETRIES,
                                   key=f"grade-{tag}-{entry.id}" + (f"-again{attempt}" if attempt else ""))
            entries[future.key] = entry
            return future

        running = as_completed([submit(e) for e in itertools.islice(pending, window)])
        for future in running:
            entry = entries.pop(future.key)
            try:
                result = future.result()
            except Exception as exc:  # retries used up, its workers kept dying, or the scheduler dropped it
                if isinstance(exc, CancelledError) and resubmitted.get(entry.id, 0) < RESUBMITS:
                    # e.g. with the shared reference data of a killed worker: share it again if
                    # it is gone and grade the submission again, a few times
                    future.release()
                    resubmitted[entry.id] = resubmitted.get(entry.id, 0) + 1
                    if shared.status != "finished":
                        shared = share()
                    running.add(submit(entry))
                    continue
                row = gradebook.make_row(entry.id, {}, ERROR, internal_reason(exc), 0.0)
            else:
                one_submission.write_outputs(options.outdir, entry.id, result["results"], result["feedback"])
                row = result["row"]
            future.release()
            following = next(pending, None)
            if following is not None:
                running.add(submit(following))
            yield row
    finally:
        client.close()


# -- cluster-check -----------------------------------------------------------------------
def versions() -> dict:
    """What a grading process must agree on (run on each worker by cluster-check)."""
    from importlib import metadata

    import numpy
    h = hashlib.sha256()
    root = package.root()
    for part in ("grader", "reference"):
        for path in sorted((root / part).rglob("*")):
            if path.suffix in (".py", ".json") and "__pycache__" not in path.parts:
                h.update(str(path.relative_to(root)).encode() + b"\0" + path.read_bytes())
    try:
        massspring = metadata.version("massspring")
    except metadata.PackageNotFoundError:
        massspring = "not installed"
    return {"massspring": massspring, "code": h.hexdigest()[:12], "numpy": numpy.__version__,
            "python": ".".join(map(str, sys.version_info[:2]))}


def _problems(here: dict, there: dict) -> list[str]:
    found = []
    if there["massspring"] != here["massspring"] or there["code"] != here["code"]:
        found.append(f"massspring {there['massspring']} (code {there['code']}), not {here['massspring']} "
                     f"(code {here['code']})")
    if there["numpy"].split(".")[:2] != here["numpy"].split(".")[:2]:
        found.append(f"numpy {there['numpy']}, not {here['numpy']}")
    if there["python"] != here["python"]:
        found.append(f"Python {there['python']}, not {here['python']}")
    return found


def incompatible(client, report=None) -> list[str]:
    """What keeps the cluster from grading like this machine ([]: nothing)."""
    here = versions()
    if report:
        report(f"here: massspring {here['massspring']} (code {here['code']}), numpy {here['numpy']}, "
               f"Python {here['python']}")
    workers = client.run(versions)
    if not workers:
        return ["the cluster has no workers"]
    problems = []
    for address, there in sorted(workers.items()):
        found = _problems(here, there)
        if report:
            report(f"{address}: massspring {there['massspring']} (code {there['code']}), numpy {there['numpy']}, "
                   f"Python {there['python']}: " + ("; ".join(found) if found else "compatible"))
        problems += [f"{address}: {p}" for p in found]
    return problems


def cluster_check(address: str) -> int:
    """Print each worker's versions; 0 if all are compatible with this machine, 2 if not or unreachable."""
    try:
        client = _client(address)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    try:
        problems = incompatible(client, report=print)
    finally:
        client.close()
    if problems:
        print(f"incompatible: {len(problems)} problem(s); install the same massspring and numpy on every worker "
              "(pip install \".[cluster]\" from the same checkout)", file=sys.stderr)
        return 2
    print("compatible")
    return 0
