"""``massspring batch --cluster`` through a 2-worker LocalCluster (separate processes on this
machine): the same gradebook and outputs as local mode; resume and --only behave the same;
``massspring cluster-check`` passes against it and fails against nothing."""
import json
import re

import pytest

from tests.adversarial.build import add_corpus
from tests.grader.test_batch import read_book, run_batch, without_seconds

pytestmark = pytest.mark.slow  # a graded class: scheduled first (tests/conftest.py)

distributed = pytest.importorskip("distributed", reason="the cluster extra (dask, distributed) is not installed")

CLASS = ("correct", "spring_sign_flipped", "drag_sign_flipped", "syntax_error")


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None,
                                  worker_dashboard_address=None) as local:
        yield local


@pytest.fixture(scope="module")
def graded(tmp_path_factory, small_scenes, cluster):
    root = tmp_path_factory.mktemp("cluster")
    klass = root / "class"
    klass.mkdir()
    for name in CLASS:
        add_corpus(name, klass, zipped=name == "drag_sign_flipped")
    run_batch(klass, "-o", root / "local", "--scenes", small_scenes, "--jobs", "2")
    done = run_batch(klass, "-o", root / "cluster", "--scenes", small_scenes, "--cluster", cluster.scheduler_address)
    return {"class": klass, "root": root, "scenes": small_scenes, "address": cluster.scheduler_address,
            "stdout": done.stdout}


def test_the_cluster_gradebook_equals_the_local_one(graded):
    local, remote = read_book(graded["root"] / "local"), read_book(graded["root"] / "cluster")
    assert set(remote) == set(CLASS)
    assert without_seconds(remote) == without_seconds(local)
    assert remote["correct"]["total"] == "100.00" and remote["syntax_error"]["status"] == "graded"
    lines = (graded["root"] / "cluster" / "gradebook.csv").read_text().splitlines()
    assert lines[1:] == sorted(lines[1:])


def untimed(text: str) -> str:
    text = re.sub(r'"(execution_time|started|finished)": [0-9.e+-]+', "", text)  # when it ran, not what
    return re.sub(r"\(\d+(\.\d+)? s\)", "", text)


def test_the_outputs_are_written_here_as_in_local_mode(graded):
    for sid in CLASS:
        local, remote = graded["root"] / "local" / "students" / sid, graded["root"] / "cluster" / "students" / sid
        for name in ("feedback.md", "results.json"):
            assert untimed((remote / name).read_text()) == untimed((local / name).read_text()), (sid, name)
        assert json.loads((remote / "results.json").read_text())["extra_data"]["status"] == read_book(
            graded["root"] / "cluster")[sid]["status"]


def test_each_worker_grades_on_a_cpu_of_its_own(graded):
    """Two workers of one machine do not know each other; each leases its own CPU slot (a lock
    per CPU), where they once both pinned to slot 0 and took turns on one core."""
    import os

    from massspring.grader.sandbox import launch

    if len(os.sched_getaffinity(0)) < 2:
        pytest.skip("one CPU: nothing to share out")
    def leased():  # by the gradings this worker ran (the fixture's batch graded on both)
        return launch._held_cpu[0] if launch._held_cpu else None

    with distributed.Client(graded["address"]) as client:
        slots = client.run(leased)
    assert len(slots) == 2 and None not in slots.values() and len(set(slots.values())) == 2, slots


def test_resume_and_only_through_the_cluster(graded):
    out = graded["root"] / "cluster"
    before = (out / "gradebook.csv").read_text()
    done = run_batch(graded["class"], "-o", out, "--scenes", graded["scenes"], "--cluster", graded["address"])
    assert "already graded" in done.stderr and (out / "gradebook.csv").read_text() == before
    seconds = {sid: row["seconds"] for sid, row in read_book(out).items()}
    run_batch(graded["class"], "-o", out, "--scenes", graded["scenes"], "--cluster", graded["address"],
              "--only", "spring_sign_flipped")
    after = read_book(out)
    assert without_seconds(after) == without_seconds(read_book(graded["root"] / "local"))
    del seconds["spring_sign_flipped"]
    assert {sid: after[sid]["seconds"] for sid in seconds} == seconds  # the others were not regraded


def test_cluster_check_passes_against_it(graded):
    import subprocess
    import sys
    done = subprocess.run([sys.executable, "-m", "massspring.reference.cli", "cluster-check", graded["address"]],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.count("compatible") == 3 and "numpy" in done.stdout  # two workers, and the verdict


@pytest.fixture(scope="module", autouse=True)
def unreachable_check():
    """``cluster-check`` against nothing, started with the module: it waits out its 10 s connect
    time-out while the other tests grade, not on a core of its own."""
    import subprocess
    import sys
    process = subprocess.Popen([sys.executable, "-m", "massspring.reference.cli", "cluster-check", "tcp://127.0.0.1:9"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    yield process
    if process.poll() is None:
        process.kill()
    process.communicate()


def test_cluster_check_fails_when_unreachable(unreachable_check):
    _, stderr = unreachable_check.communicate(timeout=60)
    assert unreachable_check.returncode == 2 and "cannot reach" in stderr


def test_an_incompatible_worker_is_reported():
    from massspring.grader.instructor.cluster import _problems, versions
    here = versions()
    assert _problems(here, dict(here)) == []
    assert any("numpy" in p for p in _problems(here, {**here, "numpy": "1.0.0"}))
    assert any("massspring" in p for p in _problems(here, {**here, "code": "0" * 12}))


def batch_disturbed(graded, tmp_path, disturb, zipped=()):
    """Run a cluster batch of CLASS and call ``disturb(client, processing)`` (the scheduler's
    grading tasks per worker) until it does something; (what it did, the gradebook, the batch's
    exit status and stderr)."""
    import subprocess
    import sys
    import time
    from tests.grader.conftest import REPO

    klass = tmp_path / "class"
    klass.mkdir()
    for name in CLASS:
        add_corpus(name, klass, zipped=name in zipped)
    out = tmp_path / "out"
    with distributed.Client(graded["address"]) as client:
        client.wait_for_workers(2, timeout=120)  # a worker killed by an earlier test is back
    cmd = [sys.executable, "-m", "massspring.reference.cli", "batch", str(klass), "-o", str(out), "--scenes",
           str(graded["scenes"]), "--cluster", graded["address"], "--no-progress"]
    process = subprocess.Popen(cmd, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    done = None
    with distributed.Client(graded["address"]) as client:
        deadline = time.monotonic() + 60
        while done is None and time.monotonic() < deadline and process.poll() is None:
            grading = {w: [k for k in keys if str(k).startswith("grade-")] for w, keys in client.processing().items()}
            grading = {w: keys for w, keys in grading.items() if keys}
            if grading:
                done = disturb(client, grading)
            time.sleep(0.05)
    _, stderr = process.communicate(timeout=240)
    return done, (read_book(out) if process.returncode == 0 else None), process.returncode, stderr


def test_a_killed_worker_costs_only_a_retry(graded, tmp_path, cluster):
    """Kill one worker process while it grades: the batch still ends with the complete gradebook."""
    import os
    import signal
    import time

    def kill(client, grading):
        worker = next(iter(grading))
        pid = client.run(os.getpid, workers=[worker])[worker]
        time.sleep(0.5)  # into the submission, not its first line
        os.kill(pid, signal.SIGKILL)
        return pid

    killed, book, returncode, stderr = batch_disturbed(graded, tmp_path, kill, zipped=("drag_sign_flipped",))
    assert killed is not None, "no worker was busy grading"
    assert returncode == 0, stderr[-3000:]
    assert without_seconds(book) == without_seconds(read_book(graded["root"] / "local"))  # complete, and no crashed row


def test_a_task_the_scheduler_cancels_is_graded_again(graded, tmp_path, cluster):
    """Cancel a grading task on the scheduler (as when its shared data is lost): it is submitted again."""
    def cancel(client, grading):
        key = next(iter(grading.values()))[0]
        client.cancel([distributed.Future(key, client)], force=True)
        return key

    cancelled, book, returncode, stderr = batch_disturbed(graded, tmp_path, cancel)
    assert cancelled is not None, "no task was being graded"
    assert returncode == 0, stderr[-3000:]
    assert without_seconds(book) == without_seconds(read_book(graded["root"] / "local"))
