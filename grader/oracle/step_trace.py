"""What a report shows of a failed scene check: residuals per step and the states around the first wrong one.

A StepTrace watches compare_steps (its ``observe`` hook) and keeps the largest position and
velocity residual of every compared step, and the candidate's last two chunks of states;
``summary()`` turns that into plain data for grader.report.html. A hidden scene's trace keeps
residuals only: never a state, the reference's or the candidate's (which is the reference's
within 1e-10 on every right step).
"""
from __future__ import annotations

import numpy as np

from massspring.reference.simulation import settings_for

from massspring.grader.oracle.scene_checks import MAX_RESIDUAL, ReferenceRun

WINDOW = 12  # steps shown on either side of the first wrong one


class StepTrace:
    def __init__(self, run: ReferenceRun, hidden: bool):
        self.run, self.hidden = run, hidden
        self.res_x: list[np.ndarray] = []
        self.res_v: list[np.ndarray] = []
        self.chunks: list[tuple[int, np.ndarray, np.ndarray]] = []  # (k0, x1, v1), the last two

    def observe(self, k0: int, x1, v1, mx, mv) -> None:
        self.res_x.append(np.array(mx, dtype=float))
        self.res_v.append(np.array(mv, dtype=float))
        if not self.hidden:
            self.chunks = (self.chunks + [(k0, x1, v1)])[-2:]

    def _candidate(self, k: int):
        """The candidate's state after stepping from reference frame k, if it is still kept."""
        for k0, x1, v1 in self.chunks:
            if k0 <= k < k0 + len(x1):
                return x1[k - k0], v1[k - k0]
        return None

    def summary(self) -> dict:
        """Plain data: residuals per step (step s goes from frame s - 1 to frame s), the first
        wrong step, and for a public scene the wrong particle's states around it."""
        res_x = np.concatenate(self.res_x) if self.res_x else np.zeros(0)
        res_v = np.concatenate(self.res_v) if self.res_v else np.zeros(0)
        right = (res_x < MAX_RESIDUAL) & (res_v < MAX_RESIDUAL)  # NaN is wrong
        wrong = np.flatnonzero(~right)
        out = {"res_x": res_x, "res_v": res_v, "tolerance": MAX_RESIDUAL, "hidden": self.hidden,
               "steps": self.run.graded_steps, "dt": settings_for(self.run.spec).dt,
               "first_wrong": int(wrong[0]) + 1 if len(wrong) else None}
        if self.hidden or not len(wrong):
            return out
        k = int(wrong[0])  # the step from frame k to frame k + 1
        x1, v1 = self._candidate(k)
        rx = np.hypot(*(x1 - self.run.x[k + 1]).reshape(-1, 2).T)
        rv = np.hypot(*(v1 - self.run.v[k + 1]).reshape(-1, 2).T)
        bad = ~((rx < MAX_RESIDUAL) & (rv < MAX_RESIDUAL))
        p = int(np.flatnonzero(bad)[0])
        frames = range(max(k - WINDOW, 0), min(k + WINDOW + 1, self.run.graded_steps) + 1)
        stepped = [(j, self._candidate(j)) for j in range(frames.start, frames.stop - 1)]
        out.update({
            "particle": p, "wrong_particles": int(bad.sum()),
            "frames": list(frames), "reference_path": self.run.x[list(frames)][:, 2 * p:2 * p + 2].copy(),
            "candidate_steps": [(j + 1, got[0][2 * p:2 * p + 2].copy()) for j, got in stepped if got is not None],
            "state": {"start_x": self.run.x[k, 2 * p:2 * p + 2].copy(), "start_v": self.run.v[k, 2 * p:2 * p + 2].copy(),
                      "expected_x": self.run.x[k + 1, 2 * p:2 * p + 2].copy(),
                      "expected_v": self.run.v[k + 1, 2 * p:2 * p + 2].copy(),
                      "got_x": x1[2 * p:2 * p + 2].copy(), "got_v": v1[2 * p:2 * p + 2].copy(),
                      "residual_x": float(rx[p]), "residual_v": float(rv[p])},
        })
        return out
