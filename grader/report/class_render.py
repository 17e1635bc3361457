"""Rendering a class report (grader.instructor.class_report) as Markdown and as one HTML page.

The page is self-contained and offline: inline CSS, histograms as inline SVG bars drawn here
(no plotting library, no script, no URL), and every figure also in a text table, so it reads
the same with or without the plot extra, in a browser or as text.
"""
from __future__ import annotations

import html
import time

from massspring.grader.status import ERROR, MISSING, TIMEOUT

STATUS_LABELS = {ERROR: "error (the grader failed)", MISSING: "missing (on the roster, no submission)"}
IDS_SHOWN = 40  # students listed per line before "and N more"


def clock(t: float) -> str:
    return time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(t))


def ids(names, limit: int = IDS_SHOWN) -> str:
    names = list(names)
    more = f" and {len(names) - limit} more" if len(names) > limit else ""
    return ", ".join(names[:limit]) + more


def bin_label(d, i: int) -> str:
    width = d.out_of / len(d.bins) if d.bins else 0
    return f"{i * width:g}-{(i + 1) * width:g}"


def warnings(report) -> list[str]:
    found = []
    for c in report.clusters:
        found.append(f"{len(c.ids)} time-outs ran together between {clock(c.start)} and {clock(c.end)}, while "
                     f"{c.finished_meanwhile - len(c.ids)} other row(s) finished: a sign of machine load, not of the "
                     f"students' loops. Regrade them: massspring batch ... "
                     + " ".join(f"--only {i}" for i in c.ids))
    if report.untimed_timeouts:
        found.append(f"{len(report.untimed_timeouts)} time-out(s) have no finish time (graded before times were "
                     f"recorded, or stopped by the batch itself): {ids(report.untimed_timeouts)}")
    if report.not_on_roster:
        found.append(f"{len(report.not_on_roster)} submission(s) not on the roster: {ids(report.not_on_roster)}")
    return found + list(report.notes)


def group_label(signature) -> list[str]:
    return [f.label() for f in signature]


# -- Markdown ----------------------------------------------------------------------------
def markdown(report) -> str:
    n = len(report.students)
    lines = [f"# Class report: {report.outdir.name}", "",
             f"{n} students; {len(report.statuses.get('graded', []))} graded. Generated {clock(time.time())}.", ""]
    for w in warnings(report):
        lines += [f"> **Warning:** {w}", ""]
    lines += ["## Scores", "", "| part | out of | n | mean | median | full marks | zero |", "|---|---|---|---|---|---|---|"]
    for d in report.distributions:
        lines.append(f"| {d.name} | {d.out_of:g} | {len(d.values)} | {d.mean:.2f} | {d.median:.2f} | {d.full} | {d.zero} |")
    for d in report.distributions:
        lines += ["", f"{d.name} (out of {d.out_of:g}):", "", "```text"]
        top = max(d.bins) if d.bins else 0
        for i, count in enumerate(d.bins):
            bar = "#" * round(30 * count / top) if top else ""
            lines.append(f"{bin_label(d, i):>11} {count:4d} {bar}")
        lines.append("```")
    lines += ["", "## Status", "", "| status | count | students |", "|---|---|---|"]
    for status, names in report.statuses.items():
        lines.append(f"| {STATUS_LABELS.get(status, status)} | {len(names)} | {md_cell(ids(names))} |")
    lines += ["", "## Failing checks, most students first", ""]
    lines += ranked_markdown(report.checks) or ["No property check failed."]
    lines += ["", "## Failing scenes", ""]
    lines += ranked_markdown(report.scenes) or ["No scene failed."]
    lines += ["", "## Students with the same mistakes, largest group first", ""]
    for number, g in enumerate(report.groups, 1):
        lines.append(f"{number}. **{len(g.students)} student(s)**: {ids(g.students)}")
        lines += [f"    - {md_cell(label)}" for label in group_label(g.signature)]
    if not report.groups:
        lines.append("No student failed a check.")
    lines += ["", "## Slowest submissions", "", "| id | status | seconds |", "|---|---|---|"]
    lines += [f"| {md_cell(s.id)} | {s.status} | {s.seconds:.1f} |" for s in report.slowest]
    if report.roster_used:
        lines += ["", "## Roster", "", f"Missing (on the roster, no submission): {ids(report.statuses.get(MISSING, [])) or 'none'}",
                  "", f"Not on the roster: {ids(report.not_on_roster) or 'none'}"]
    return "\n".join(lines) + "\n"


def md_cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def ranked_markdown(ranked) -> list[str]:
    lines = []
    for number, c in enumerate(ranked, 1):
        lines.append(f"{number}. **{c.component}.{c.check}**: {len(c.students)} student(s)")
        for diagnosis, names, example in c.diagnoses:
            what = f"It looks like {diagnosis}" if diagnosis and not diagnosis.startswith(
                ("raised", "timed out", "not implemented")) else (diagnosis or ("fails" if c.kind == "scene"
                                                                                else "no known mistake matched"))
            lines.append(f"    - {md_cell(what)} ({len(names)}): {ids(names)}")
            lines.append(f"        - e.g. {md_cell(example[:300])}")
    return lines


# -- HTML --------------------------------------------------------------------------------
CSS = """
body { font: 15px/1.45 system-ui, sans-serif; margin: 1.5em auto; max-width: 70em; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; } h2 { margin-top: 1.8em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: .5em 0; } td, th { border: 1px solid #ccc; padding: .2em .5em; text-align: left;
vertical-align: top; } th { background: #f0f0f0; } td.n { text-align: right; }
.warn { background: #fff3cd; border-left: 5px solid #e0a800; padding: .5em .8em; margin: .5em 0; }
.hists { display: flex; flex-wrap: wrap; gap: 1.5em; } figure { margin: 0; } figcaption { font-weight: 600; }
.bar { fill: #2c7fb8; } .axis { stroke: #555; } svg text { font: 10px sans-serif; fill: #333; }
details { margin: .2em 0; } code, pre { font-size: .9em; } pre { white-space: pre-wrap; background: #f7f7f7; padding: .4em; }
"""


def esc(text) -> str:
    return html.escape(str(text), quote=True)


def svg_histogram(d, width: int = 300, height: int = 140) -> str:
    """Bars of ``d.bins`` with their counts on top and the bin edges below."""
    left, right, bottom, top_pad = 10, 14, 28, 14  # room for the axis labels at both ends
    plot_w, plot_h = width - left - right, height - bottom - top_pad
    top = max(d.bins) if d.bins and max(d.bins) else 1
    step = plot_w / len(d.bins)
    parts = [f'<svg width="{width}" height="{height}" role="img" '
             f'aria-label="histogram of {esc(d.name)}">']
    for i, count in enumerate(d.bins):
        h = plot_h * count / top
        x, y = left + i * step + 1, top_pad + plot_h - h
        parts.append(f'<rect class="bar" x="{x:.1f}" y="{y:.1f}" width="{step - 2:.1f}" height="{h:.1f}">'
                     f'<title>{esc(bin_label(d, i))}: {count}</title></rect>')
        if count:
            parts.append(f'<text x="{x + (step - 2) / 2:.1f}" y="{y - 3:.1f}" text-anchor="middle">{count}</text>')
    base = top_pad + plot_h
    parts.append(f'<line class="axis" x1="{left}" y1="{base}" x2="{width - right}" y2="{base}"/>')
    for i in range(0, len(d.bins) + 1, 2):
        x = left + i * step
        parts.append(f'<text x="{x:.1f}" y="{base + 14}" text-anchor="middle">{d.out_of * i / len(d.bins):g}</text>')
    parts.append("</svg>")
    return "".join(parts)


def table(header, rows, numeric=()) -> str:
    out = ["<table><tr>" + "".join(f"<th>{esc(h)}</th>" for h in header) + "</tr>"]
    for row in rows:
        out.append("<tr>" + "".join(f'<td class="n">{cell}</td>' if i in numeric else f"<td>{cell}</td>"
                                   for i, cell in enumerate(row)) + "</tr>")
    return "".join(out) + "</table>"


def ranked_html(ranked, empty: str) -> str:
    if not ranked:
        return f"<p>{esc(empty)}</p>"
    rows = []
    for number, c in enumerate(ranked, 1):
        diag = []
        for diagnosis, names, example in c.diagnoses:
            what = diagnosis or ("fails" if c.kind == "scene" else "no known mistake matched")
            diag.append(f"<details><summary><b>{esc(what)}</b> ({len(names)}): {esc(ids(names))}</summary>"
                        f"<pre>{esc(example)}</pre></details>")
        rows.append((number, f"<code>{esc(c.component)}.{esc(c.check)}</code>", len(c.students), "".join(diag)))
    return table(("#", "check", "students", "diagnosis, students, and one student's message"), rows, numeric=(0, 2))


def page(report) -> str:
    n = len(report.students)
    body = [f"<h1>Class report: {esc(report.outdir.name)}</h1>",
            f"<p>{n} students; {len(report.statuses.get('graded', []))} graded. Generated {esc(clock(time.time()))} "
            f"from <code>{esc(report.outdir)}</code>.</p>"]
    body += [f'<div class="warn"><b>Warning:</b> {esc(w)}</div>' for w in warnings(report)]
    body.append("<h2>Scores</h2>")
    body.append(table(("part", "out of", "n", "mean", "median", "full marks", "zero"),
                      [(esc(d.name), f"{d.out_of:g}", len(d.values), f"{d.mean:.2f}", f"{d.median:.2f}", d.full, d.zero)
                       for d in report.distributions], numeric=(1, 2, 3, 4, 5, 6)))
    body.append('<div class="hists">')
    for d in report.distributions:
        counts = table(("score", "students"), [(esc(bin_label(d, i)), c) for i, c in enumerate(d.bins)], numeric=(1,))
        body.append(f"<figure><figcaption>{esc(d.name)} (out of {d.out_of:g})</figcaption>{svg_histogram(d)}"
                    f"<details><summary>counts</summary>{counts}</details></figure>")
    body.append("</div>")
    body.append("<h2>Status</h2>")
    body.append(table(("status", "count", "students"),
                      [(esc(STATUS_LABELS.get(s, s)), len(names), esc(ids(names)))
                       for s, names in report.statuses.items()], numeric=(1,)))
    body.append("<h2>Failing checks, most students first</h2>")
    body.append(ranked_html(report.checks, "No property check failed."))
    body.append("<h2>Failing scenes</h2>")
    body.append(ranked_html(report.scenes, "No scene failed."))
    body.append("<h2>Students with the same mistakes, largest group first</h2>")
    if report.groups:
        body.append(table(("#", "students", "who", "failing checks (and diagnoses)"),
                          [(i, len(g.students), esc(ids(g.students)),
                            "<br>".join(esc(label) for label in group_label(g.signature)))
                           for i, g in enumerate(report.groups, 1)], numeric=(0, 1)))
    else:
        body.append("<p>No student failed a check.</p>")
    body.append("<h2>Slowest submissions</h2>")
    body.append(table(("id", "status", "seconds", "finished"),
                      [(esc(s.id), esc(s.status), f"{s.seconds:.1f}", esc(clock(s.finished)) if s.finished else "")
                       for s in report.slowest], numeric=(2,)))
    timeouts = [s for s in report.students.values() if s.status == TIMEOUT and s.finished is not None]
    if timeouts:
        body.append("<h3>Time-outs, by finish time</h3>")
        body.append(table(("id", "started", "finished", "seconds"),
                          [(esc(s.id), esc(clock(s.started)), esc(clock(s.finished)), f"{s.seconds:.1f}")
                           for s in sorted(timeouts, key=lambda s: s.finished)], numeric=(3,)))
    if report.roster_used:
        body.append("<h2>Roster</h2>")
        body.append(f"<p><b>Missing</b> (on the roster, no submission): "
                    f"{esc(ids(report.statuses.get(MISSING, []))) or 'none'}</p>")
        body.append(f"<p><b>Not on the roster</b>: {esc(ids(report.not_on_roster)) or 'none'}</p>")
    return ("<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>Class report: {esc(report.outdir.name)}</title><style>{CSS}</style></head><body>\n"
            + "\n".join(body) + "\n</body></html>\n")


__all__ = ["markdown", "page", "svg_histogram"]
