"""reference.bench.stability: bisection for the largest stable time step, against the linear theory."""
from __future__ import annotations

import math
import shutil

import pytest

from massspring.reference.bench import stability
from massspring.reference.bench.stability import largest_stable, run_case, stable, theory_for
from massspring.reference.cli import main
from massspring.reference.scene_file import load_scene

from ._helpers import ASSETS

HARD = ASSETS / "HardCases"
QUICK = dict(steps=2000, tolerance=1e-2)


def measured(name, integrator, **kwargs):
    case = run_case(HARD / f"{name}.xml", integrators=[integrator], **{**QUICK, **kwargs})
    return case.results[0]


# --- the bisection itself ---------------------------------------------------------------------------

def test_bisection_brackets_a_threshold():
    calls = []

    def below(h):
        calls.append(h)
        return h < 0.3

    h, relation, trials = largest_stable(below, 1.0, tolerance=1e-3)
    assert relation == "=" and 0.3 / 1.001 <= h < 0.3 and trials == len(calls)


def test_bisection_reports_no_limit_and_no_stable_step():
    assert largest_stable(lambda h: True, 2.0) == (20.0, ">=", 1)
    assert largest_stable(lambda h: False, 2.0)[:2] == (2e-4, "<")


def test_the_scan_finds_the_first_failure_from_below_when_stability_is_not_monotone():
    # stable below 0.1, unstable in [0.1, 0.5), stable again above: the answer is 0.1, not 10
    h, relation, _ = largest_stable(lambda h: h < 0.1 or h >= 0.5, 1.0, tolerance=1e-3, low=1e-2, high=10, scan=16)
    assert relation == "=" and 0.1 / 1.001 <= h < 0.1


def test_a_stable_run_is_finite_with_bounded_energy():
    spec = load_scene(HARD / "stiff_spring.xml")  # omega = 1000
    assert stable(spec, "symplectic-euler", 0.0019, steps=500)
    assert not stable(spec, "symplectic-euler", 0.0021, steps=500)
    assert not stable(spec, "explicit-euler", 0.001, steps=500)  # energy x 2 per step
    assert stable(spec, "implicit-euler", 1.0, steps=50)


# --- measured against theory ----------------------------------------------------------------------

def test_symplectic_limit_on_the_stiff_spring_is_two_over_omega():
    # just below 2 / omega the bounded oscillation peaks at E0 / (1 - h omega / 2), over the bound of
    # E0 + 100 S from h omega = 200 / 101: so the bisection lands within 1.5% below the theory
    r = measured("stiff_spring", "symplectic-euler")
    assert r.theory == pytest.approx(0.002) and 0.985 < r.value / r.theory < 1.0
    assert r.estimate == pytest.approx(r.theory)  # what the blow-up message would say


@pytest.mark.parametrize("name, integrator, limit", [
    ("stiff_damped_spring", "explicit-euler", 200 / 1000 ** 2),
    ("stiff_damped_spring", "symplectic-euler", 4 / (200 + math.sqrt(200 ** 2 + 4 * 1000 ** 2))),
    ("stiff_overdamped_spring", "explicit-euler", 4 / (3000 + math.sqrt(3000 ** 2 - 4 * 1000 ** 2))),
    ("stiff_overdamped_spring", "symplectic-euler", 4 / (3000 + math.sqrt(3000 ** 2 + 4 * 1000 ** 2))),
], ids=["under-explicit", "under-symplectic", "over-explicit", "over-symplectic"])
def test_damped_limits_match_the_formulas(name, integrator, limit):
    r = measured(name, integrator)
    assert r.theory == pytest.approx(limit, rel=1e-12)
    # a slowly growing instability needs time to show: the measured limit may sit a few % above
    assert 0.99 < r.value / limit < 1.06


def test_overdamped_symplectic_euler_is_less_stable_than_explicit():
    assert measured("stiff_overdamped_spring", "symplectic-euler").value < \
        measured("stiff_overdamped_spring", "explicit-euler").value


@pytest.mark.parametrize("name, omega", [("mass_ratio", math.sqrt(100 * (1e6 + 1) / 1e6)),
                                         ("fifty_springs", 50.0), ("zero_rest_length", 2.0)])
def test_symplectic_limit_uses_the_right_omega(name, omega):
    # the reduced mass; the 50 springs together (2 / 50, not one spring's 2 / 10); l0 = 0
    r = measured(name, "symplectic-euler")
    assert r.theory == pytest.approx(2 / omega, rel=1e-3)
    assert 0.98 < r.value / r.theory < 1.0


@pytest.mark.parametrize("integrator", ["linearized-implicit-euler", "implicit-euler"])
def test_the_implicit_integrators_have_no_limit_on_a_stiff_spring(integrator):
    r = measured("stiff_spring", integrator)
    assert r.relation == ">=" and r.value == pytest.approx(0.02) and r.theory == math.inf


def test_explicit_euler_undamped_is_unstable_for_every_h_and_the_value_says_where_growth_shows():
    r = measured("stiff_spring", "explicit-euler", steps=2000)
    assert r.theory == 0.0
    # (1 + (h omega)^2)^2000 ~ 101 at the measured h
    assert (1 + (r.value * 1000) ** 2) ** 2000 == pytest.approx(101, rel=0.1)


def test_near_collision_symplectic_needs_steps_of_a_few_pericentre_time_scales():
    spec = load_scene(HARD / "near_collision.xml")
    tau = theory_for(spec).encounter["tau"]
    r = measured("near_collision", "symplectic-euler")
    assert 5 * tau < r.value < 50 * tau < spec.dt  # the scene's dt is far above it


def test_cases_without_a_step_to_bisect_say_why():
    case = run_case(HARD / "coincident_particles.xml")
    assert case.theory is None and "undefined" in case.note


# --- the command --------------------------------------------------------------------------------------

def test_bench_stability_prints_the_table_and_writes_the_csv(tmp_path, capsys, monkeypatch):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    for name in ("stiff_spring", "coincident_particles"):
        shutil.copy(HARD / f"{name}.xml", scenes)
    monkeypatch.setattr(stability, "QUICK_STEPS", 300)
    status = main(["bench", "stability", "--quick", "--scenes", str(scenes), "--output-dir", str(tmp_path / "out")])
    out = capsys.readouterr().out
    assert status == 0
    assert "Largest stable time step by bisection" in out and "stiff_spring" in out and "symplectic" in out
    assert "coincident_particles: no stable dt" in out and "none (stable for every h)" in out
    rows = (tmp_path / "out" / "stability.csv").read_text().splitlines()
    assert rows[0].startswith("case,integrator,relation,largest_stable_dt") and len(rows) == 1 + 4 + 1


def test_bench_without_a_name_prints_help(capsys):
    assert main(["bench"]) == 2
    out = capsys.readouterr().out
    assert "accuracy" in out and "stability" in out
