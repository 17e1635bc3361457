"""launch.lease_cpu_slot: processes that do not know each other (a machine's dask workers) each
get a CPU slot no other live one holds, and a process that ends gives its slot back."""
import os
import subprocess
import sys

import pytest

LEASE = ("from massspring.grader.sandbox.launch import lease_cpu_slot as lease\n"
         "print(lease(), lease(), flush=True)\n"  # asked twice: the same slot, not a second one
         "input()\n")  # holds it until told to end


def holder(tmp_path):
    """A process holding its slot until its stdin closes; (process, the slot it printed twice)."""
    env = dict(os.environ, TMPDIR=str(tmp_path))  # locks of its own, apart from any other test's
    process = subprocess.Popen([sys.executable, "-c", LEASE], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               text=True, env=env)
    first, again = process.stdout.readline().split()
    assert first == again
    return process, first


def end(process):
    process.stdin.close()
    process.wait(timeout=30)


def test_live_processes_hold_different_slots_and_an_ended_one_gives_its_slot_back(tmp_path):
    cpus = len(os.sched_getaffinity(0))
    if cpus < 2:
        pytest.skip("one CPU")
    held = [holder(tmp_path) for _ in range(cpus)]
    try:
        assert sorted(slot for _, slot in held) == [str(i) for i in range(cpus)]
        extra, slot = holder(tmp_path)
        end(extra)
        assert slot == "None"  # every CPU is taken: it pins to the one it runs on
        end(held[0][0])
        newcomer, slot = holder(tmp_path)
        end(newcomer)
        assert slot == held[0][1]
    finally:
        for process, _ in held:
            if process.poll() is None:
                end(process)
