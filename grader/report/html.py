"""A GradeReport as one self-contained HTML page: ``massspring grade --html`` and batch's feedback.html.

The score per part, every failing check's message and, for each failing scene, plots drawn
from its StepTrace (grader.oracle.step_trace): the residual per step on a log scale against
the 1e-10 tolerance and, for a public scene, the wrong particle's reference path around the
first wrong step with the student's steps from it, and its state at that step. A hidden scene
shows residuals only. Plots are PNGs embedded as base64, styles are inline: the page fetches
nothing and reads the same offline. Without matplotlib (the plot extra) the page is text only
and says so.
"""
from __future__ import annotations

import base64
import html
import io
from collections import defaultdict

import numpy as np

from massspring.reference.atomic import atomic_write
from massspring.reference.contract import COMPONENT_NAMES

from massspring.grader.report.results import GradeReport
from massspring.grader.status import NOT_IMPLEMENTED

PLOTTED_SCENES = 8  # failing scenes drawn (about 0.2 s each on an idle core); the rest are listed with their messages
RESIDUAL_FLOOR = 1e-18  # a residual of exactly 0 is drawn here (a log scale has no 0)

STYLE = """
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 60em; color: #222; padding: 0 1em; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 1.6em; } h3 { font-size: 1em; }
table { border-collapse: collapse; margin: 0.6em 0; }
td, th { border: 1px solid #bbb; padding: 0.25em 0.7em; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { color: #176a2a; font-weight: bold; } .fail { color: #a3161b; font-weight: bold; }
.todo { color: #8a5a00; font-weight: bold; }
pre { background: #f5f5f5; padding: 0.6em; white-space: pre-wrap; border-left: 3px solid #ccc; }
.scene { border-top: 1px solid #ddd; padding-top: 0.4em; }
.notice { background: #fff6d6; padding: 0.5em 0.8em; border: 1px solid #e6cf7a; }
img { max-width: 100%; height: auto; }
"""


def plotting_available() -> bool:
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def prepare_plotting() -> None:
    """Load matplotlib and its fonts once by drawing a small figure: processes forked after
    this (batch's grading processes) inherit them instead of each loading them again."""
    if plotting_available():
        _png(scene_figure({"res_x": np.ones(1), "res_v": np.ones(1), "tolerance": 1e-10, "first_wrong": 1,
                           "hidden": True}))


def _e(text) -> str:
    return html.escape(str(text), quote=True)


def _vec(a) -> str:
    return f"({a[0]:.12g}, {a[1]:.12g})"


def _png(fig) -> str:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    buffer = io.BytesIO()
    FigureCanvasAgg(fig).print_png(buffer)
    return base64.b64encode(buffer.getvalue()).decode("ascii")


def draw_residuals(ax, trace: dict) -> None:
    """Largest position and velocity residual per step, log scale, with the tolerance."""
    steps = np.arange(1, len(trace["res_x"]) + 1)
    for values, label, style in ((trace["res_x"], "position", "o-"), (trace["res_v"], "velocity", "s--")):
        shown = np.where(np.isfinite(values), np.maximum(values, RESIDUAL_FLOOR), np.nan)
        ax.semilogy(steps, shown, style, markersize=3, linewidth=1, label=f"{label} residual")
    ax.axhline(trace["tolerance"], color="#a3161b", linewidth=1, label=f"tolerance {trace['tolerance']:g}")
    if trace["first_wrong"]:
        ax.axvline(trace["first_wrong"], color="#888", linestyle=":", linewidth=1,
                   label=f"first wrong step {trace['first_wrong']}")
    ax.set_xlim(0.5, max(len(steps), 2) + 0.5)
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel("step (grading stops at the first wrong one)")
    ax.set_ylabel("largest residual (any particle)")
    ax.set_ylim(RESIDUAL_FLOOR / 10, 1e3)
    decades = [10.0 ** e for e in range(-18, 3, 4)]
    ax.set_yticks(decades, [f"{d:.0e}".replace("e+0", "e").replace("e-0", "e-") for d in decades])  # plain text: mathtext is slow
    ax.minorticks_off()
    ax.legend(fontsize=7, loc="center right")  # right steps sit low, wrong ones high: the middle is free


def draw_trajectory(ax, trace: dict) -> None:
    """The wrong particle's reference path around the first wrong step, and the student's
    steps, each taken from the reference's frame before it (as the oracle grades)."""
    path = trace["reference_path"]
    ax.plot(path[:, 0], path[:, 1], "o-", color="#1f5fa8", markersize=3, linewidth=1, label="reference")
    first = trace["first_wrong"]
    frames = trace["frames"]
    for n, (step, got) in enumerate(trace["candidate_steps"]):
        before = path[frames.index(step - 1)]
        wrong = step == first
        ax.plot([before[0], got[0]], [before[1], got[1]], "-", color="#d9822b", linewidth=0.8,
                label="your steps, each from the reference's frame" if n == 0 else None)
        ax.plot(got[0], got[1], "x", color="#a3161b" if wrong else "#d9822b", markersize=9 if wrong else 5,
                label=f"your step {step} (first wrong)" if wrong else None)
    ax.plot(*trace["state"]["expected_x"], "o", markerfacecolor="none", markeredgecolor="#1f5fa8", markersize=10,
            label=f"reference after step {first}")
    ax.set_title(f"particle {trace['particle']}, steps {frames[0] + 1} to {frames[-1]}", fontsize=9)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.ticklabel_format(useOffset=False)
    ax.legend(fontsize=7, loc="best")


def scene_figure(trace: dict):
    """One figure per scene (one image to render): the residuals, and for a public scene with a
    wrong step the trajectory beside them. A bare Figure: no pyplot state, no window."""
    from matplotlib.figure import Figure

    both = not trace["hidden"] and "state" in trace
    fig = Figure(figsize=(11.0 if both else 5.6, 3.6), dpi=72)
    axes = fig.subplots(1, 2 if both else 1, squeeze=False)[0]
    fig.subplots_adjust(left=0.09 if both else 0.16, right=0.98, bottom=0.15, top=0.92, wspace=0.28)
    draw_residuals(axes[0], trace)
    if both:
        draw_trajectory(axes[1], trace)
    return fig


def _state_table(trace: dict) -> str:
    s = trace["state"]
    k = trace["first_wrong"]
    rows = [("position", s["start_x"], s["expected_x"], s["got_x"], s["residual_x"]),
            ("velocity", s["start_v"], s["expected_v"], s["got_v"], s["residual_v"])]
    body = "".join(f"<tr><td>{name}</td><td>{_vec(a)}</td><td>{_vec(b)}</td><td>{_vec(c)}</td>"
                   f"<td class='num'>{r:.3g}</td></tr>" for name, a, b, c, r in rows)
    return (f"<p>State of particle {trace['particle']} at step {k} ({trace['wrong_particles']} particle(s) wrong "
            f"at this step):</p><table><tr><th></th><th>before the step (frame {k - 1})</th>"
            f"<th>expected after it</th><th>yours</th><th>residual</th></tr>{body}</table>")


def _scene_section(r, plots: bool) -> str:
    trace = r.info.get("trace")
    parts = [f"<div class='scene'><h3>{_e(r.name.removeprefix('scene '))} "
             f"<span class='fail'>[{_e(r.outcome.status)}]</span></h3>", f"<pre>{_e(r.outcome.message)}</pre>"]
    if trace is None:
        return "".join(parts) + "</div>"
    if trace["hidden"]:
        parts.append("<p>This scene is hidden: only its residuals are shown, never its states.</p>")
    if plots and len(trace["res_x"]):
        both = not trace["hidden"] and "state" in trace
        alt = "residual per step" + (", and the trajectory around the first wrong step" if both else "")
        parts.append(f"<img alt='{alt}' src='data:image/png;base64,{_png(scene_figure(trace))}'>")
    if not trace["hidden"] and "state" in trace:
        parts.append(_state_table(trace))
    return "".join(parts) + "</div>"


def html_page(report: GradeReport, plots: bool | None = None) -> str:
    """The whole page. ``plots`` None: draw them when matplotlib is installed."""
    if plots is None:
        plots = plotting_available()
    if plots:
        import matplotlib
        matplotlib.use("Agg", force=True)  # no display needed, nothing opened
    by_component = defaultdict(list)
    for r in report.results:
        by_component[r.component].append(r)
    out = ["<!doctype html><html lang='en'><head><meta charset='utf-8'>",
           f"<title>massspring grade: {_e(report.submission)}</title><style>{STYLE}</style></head><body>",
           f"<h1>massspring grade: {_e(report.submission)}</h1>",
           f"<p><b>Total {report.score:.2f} / {report.max_score:g}</b></p>"]
    if not plots:
        out.append("<p class='notice'>Text only: the plots need matplotlib (pip install 'massspring[plot]').</p>")
    out.append("<table><tr><th>part</th><th>score</th><th>checks passing</th><th></th></tr>")
    for component in COMPONENT_NAMES:
        results = by_component.get(component, [])
        got, out_of = report.component_score(component)
        failed = [r for r in results if not r.outcome.passed]
        mark = ("not graded" if not results else "<span class='pass'>PASS</span>" if not failed else "<span class='todo'>TODO</span>"
                if all(r.outcome.status == NOT_IMPLEMENTED for r in failed) else "<span class='fail'>FAIL</span>")
        out.append(f"<tr><td>{component}</td><td class='num'>{got:.2f} / {out_of:g}</td>"
                   f"<td class='num'>{len(results) - len(failed)} of {len(results)}</td><td>{mark}</td></tr>")
    out.append("</table>")
    plotted = 0
    for component in COMPONENT_NAMES:
        failed = [r for r in by_component.get(component, []) if not r.outcome.passed]
        if not failed:
            continue
        out.append(f"<h2>{component}</h2>")
        if all(r.outcome.status == NOT_IMPLEMENTED for r in failed):
            out.append(f"<p>{_e(failed[0].outcome.message)}</p>")
            continue
        for r in failed:
            if r.kind == "scene":
                draw = plots and plotted < PLOTTED_SCENES and "trace" in r.info
                plotted += draw
                out.append(_scene_section(r, draw))
            else:
                out.append(f"<h3>{_e(r.name)} <span class='fail'>[{_e(r.outcome.status)}]</span></h3>"
                           f"<pre>{_e(r.outcome.message)}</pre>")
            if r.outcome.output:
                out.append(f"<p>Your code printed:</p><pre>{_e(r.outcome.output[:2000])}</pre>")
    if plots and plotted == PLOTTED_SCENES:
        out.append(f"<p>Plots are drawn for the first {PLOTTED_SCENES} failing scenes.</p>")
    if report.notes:
        out.append("<h2>Notes (not scored)</h2><ul>" + "".join(f"<li>{_e(n)}</li>" for n in report.notes) + "</ul>")
    out.append("</body></html>\n")
    return "\n".join(out)


def write_html(report: GradeReport, path, plots: bool | None = None) -> None:
    """Write the page atomically (a crash never leaves half a file)."""
    with atomic_write(path, encoding="utf-8") as f:
        f.write(html_page(report, plots))


def not_gradable_html(sid: str, reason: str) -> str:
    """feedback.html for a submission that could not be graded (the words of feedback.md)."""
    return (f"<!doctype html><html lang='en'><head><meta charset='utf-8'><title>Feedback: {_e(sid)}</title>"
            f"<style>{STYLE}</style></head><body><h1>Feedback: {_e(sid)}</h1>"
            f"<p><b>Total 0 / 100</b> (status: not-gradable)</p><p>The submission could not be graded: {_e(reason)}.</p>"
            "<p>Submit a folder or a .zip holding spring_force.py, gravitational_force.py, drag_damping_force.py "
            "and symplectic_euler.py (at the top, or in one folder).</p></body></html>\n")
