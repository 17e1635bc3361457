"""reference.bench.accuracy: the work-precision report on the scenes with closed forms."""
from __future__ import annotations

import builtins
import functools
import shutil

import numpy as np
import pytest

from massspring.reference.bench import accuracy
from massspring.reference.bench.accuracy import (ASYMPTOTIC_ERROR, ASYMPTOTIC_H_OMEGA, analytic_scenes, format_report, measure,
                                      observed_order, plot, run_case, time_steps, write_csv)
from massspring.reference.bench.analytic import INTEGRATORS, solution_for
from massspring.reference.cli import main
from massspring.reference.scene_file import load_scene

from ._helpers import ASSETS

ANALYTIC = ASSETS / "Analytic"
SCENES = [p.stem for p in analytic_scenes()]
# the asymptotic part of each sweep (h omega <= 0.1), enough for the order and cheap to run untimed
ASYMPTOTIC_SWEEP = {"kepler_ellipse": (1024, 4)}  # n = 1024 ... 8192 steps per orbit
DEFAULT_SWEEP = (64, 5)  # n = 64 ... 1024 over one period: h omega from 0.098 to 0.006


@functools.lru_cache(maxsize=None)
def asymptotic_report(name):
    first, points = ASYMPTOTIC_SWEEP.get(name, DEFAULT_SWEEP)
    return run_case(ANALYTIC / f"{name}.xml", points=points, repeats=0, first=first)


def test_the_analytic_scenes_are_found():
    assert SCENES == ["damped_critical", "damped_overdamped", "damped_underdamped", "harmonic_oscillator",
                      "kepler_ellipse", "projectile_drag"]


@pytest.mark.parametrize("name", SCENES)
def test_observed_orders_are_one_within_a_tenth(name):
    report = asymptotic_report(name)
    for order in report.orders:
        assert order.points >= 3, order
        assert order.order == pytest.approx(1.0, abs=0.1), order


@pytest.mark.parametrize("name", SCENES)
def test_errors_shrink_as_dt_shrinks(name):
    report = asymptotic_report(name)
    for integrator in INTEGRATORS:
        errors = [p.l2 for p in report.points if p.integrator == integrator]
        assert all(p.status == "ok" for p in report.points)
        assert all(b < a for a, b in zip(errors, errors[1:])), (integrator, errors)
        assert errors[-1] < 0.05


def test_points_past_the_limit_are_marked_not_dropped():
    report = run_case(ANALYTIC / "harmonic_oscillator.xml", integrators=["symplectic-euler", "implicit-euler"],
                      points=3, repeats=1)
    status = {(p.integrator, p.steps): p.status for p in report.points}
    assert len(report.points) == 6
    assert status[("symplectic-euler", 2)] == "UNSTABLE"  # h omega = pi > 2: the energy ran away
    assert status[("symplectic-euler", 4)] == "ok" and status[("implicit-euler", 2)] == "ok"
    projectile = run_case(ANALYTIC / "projectile_drag.xml", integrators=["explicit-euler"], points=2, repeats=1)
    # h gamma = pi > 2 over two steps: the velocity factor 1 - h gamma = -2.14 has not run away yet
    assert [p.status for p in projectile.points] == ["past limit", "ok"]


def test_newton_failure_is_marked():
    spec = load_scene(ANALYTIC / "kepler_ellipse.xml")
    point = measure(spec, solution_for(spec), "implicit-euler", 8, 1.0, repeats=1)
    assert point.status == "NEWTON@1" and point.wall is None and np.isnan(point.l2)


def test_wall_time_is_the_minimum_of_the_runs(monkeypatch):
    ticks = iter([0.0, 5.0, 10.0, 12.0, 20.0, 27.0])  # runs of 5, 2 and 7 seconds
    monkeypatch.setattr(accuracy.time, "perf_counter", lambda: next(ticks))
    spec = load_scene(ANALYTIC / "projectile_drag.xml")
    assert time_steps(spec, "explicit-euler", 0.1, 3, repeats=3) == 2.0


def test_the_order_uses_only_asymptotic_ok_points():
    report = run_case(ANALYTIC / "projectile_drag.xml", integrators=["implicit-euler"], points=11, repeats=0)
    used = [p for p in report.points if p.status == "ok" and p.l2 <= ASYMPTOTIC_ERROR and p.h_omega <= ASYMPTOTIC_H_OMEGA]
    assert observed_order(report.points).points == len(used) == 6
    # every point of the sweep is accurate to 0.1, but at h omega ~ 1 not yet first order: with them
    # the slope would be 0.9
    every = np.polyfit(np.log([p.h for p in report.points]), np.log([p.l2 for p in report.points]), 1)[0]
    assert every < 0.92 and observed_order(report.points).order == pytest.approx(1.0, abs=0.02)


def test_kepler_conserves_momentum_and_symplectic_euler_angular_momentum():
    report = asymptotic_report("kepler_ellipse")
    for p in report.points:
        assert p.momentum < 1e-13  # pair forces: every integrator conserves momentum to rounding
        if p.integrator == "symplectic-euler":
            assert p.angular < 1e-13  # x' x v' = x x v' = x x v + h x x a(x) = x x v: exact
        else:
            assert p.angular > 1e-4


def test_each_integrator_matches_its_exact_discrete_solution():
    for name in SCENES:
        for check in asymptotic_report(name).discrete:
            if name == "kepler_ellipse":
                assert check.deviation is None
            else:
                assert check.exact and check.deviation < 1e-12 < check.error, (name, check)


def test_the_report_the_csv_and_the_plot(tmp_path):
    reports = [asymptotic_report("harmonic_oscillator"), asymptotic_report("kepler_ellipse")]
    text = format_report(reports)
    for words in ("harmonic_oscillator: undamped spring: k = 100, m = 1, l0 = 1, omega_0 = 10 rad/s",
                  "errors relative to L = 0.5 (amplitude)", "L2 err", "final err", "max err", "energy err",
                  "momentum", "ang. mom.", "Observed order of convergence", "Exact discrete solutions",
                  "exact to rounding: the error is discretisation", "no discrete closed form (nonlinear force)"):
        assert words in text, words
    write_csv(reports, tmp_path / "a.csv")
    lines = (tmp_path / "a.csv").read_text().splitlines()
    assert lines[0].startswith("scene,integrator,steps,h,h_omega,status,wall_s,l2_error") and len(lines) == 1 + 4 * 5 + 4 * 4
    pytest.importorskip("matplotlib")
    assert plot(reports, tmp_path / "a.png")
    assert (tmp_path / "a.png").read_bytes()[:4] == b"\x89PNG"


def test_without_matplotlib_the_table_is_printed_and_the_plot_explained(tmp_path, capsys, monkeypatch):
    real_import = builtins.__import__

    def no_matplotlib(name, *args, **kwargs):
        if name == "matplotlib" or name.startswith("matplotlib."):
            raise ImportError("No module named 'matplotlib'")
        return real_import(name, *args, **kwargs)

    scenes = tmp_path / "scenes"
    scenes.mkdir()
    shutil.copy(ANALYTIC / "projectile_drag.xml", scenes)
    monkeypatch.setattr(builtins, "__import__", no_matplotlib)
    status = main(["bench", "accuracy", "--quick", "--repeats", "1", "--scenes", str(scenes),
                   "--output-dir", str(tmp_path / "out")])
    out = capsys.readouterr().out
    assert status == 0 and "projectile_drag: projectile" in out and 'pip install ".[plot]"' in out
    assert (tmp_path / "out" / "accuracy.csv").exists() and not (tmp_path / "out" / "accuracy.png").exists()


def test_bench_accuracy_quick_writes_the_png(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    shutil.copy(ANALYTIC / "damped_critical.xml", scenes)
    assert main(["bench", "accuracy", "--quick", "--repeats", "1", "--scenes", str(scenes),
                 "--output-dir", str(tmp_path / "out")]) == 0
    out = capsys.readouterr().out
    assert out.count("\n  explicit ") == 8  # the quick sweep: 8 time steps
    assert (tmp_path / "out" / "accuracy.png").read_bytes()[:4] == b"\x89PNG"


def test_a_folder_without_scenes_is_a_clear_error(tmp_path, capsys):
    assert main(["bench", "accuracy", "--scenes", str(tmp_path)]) == 2
    assert "no scenes with closed forms" in capsys.readouterr().err
