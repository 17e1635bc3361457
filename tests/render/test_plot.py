"""reference.render.plot: the energy chart and the orbit panels (needs matplotlib)."""
from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from massspring.reference.render.history import History, run_history  # noqa: E402
from massspring.reference.render.plot import _runaway, energy_figure, is_two_body_gravitation, save_figure  # noqa: E402
from massspring.reference.scene_file import load_scene  # noqa: E402
from massspring.reference.simulation import settings_for  # noqa: E402

from ._helpers import FOUNTAIN, SUN_EARTH  # noqa: E402

PNG = b"\x89PNG\r\n\x1a\n"


def short_runs(spec, names, keep_positions=False):
    return {name: run_history(spec, settings_for(spec, name, duration=0.5), keep_positions=keep_positions,
                              max_points=200) for name in names}


def test_energy_and_orbits_figure_is_written_as_png(tmp_path):
    spec = load_scene(SUN_EARTH)
    runs = short_runs(spec, ["explicit-euler", "symplectic-euler"], keep_positions=True)
    fig = energy_figure(spec, runs, runs)
    assert len(fig.axes) == 3  # the energy chart and two orbit panels
    titles = [ax.get_title() for ax in fig.axes[1:]]
    assert titles[0].startswith("explicit Euler") and titles[1].startswith("symplectic Euler")
    labels = [line.get_label() for line in fig.axes[0].get_lines()]
    assert "explicit Euler: total" in labels and "symplectic Euler: kinetic" in labels
    path = tmp_path / "energy.png"
    save_figure(fig, str(path))
    assert path.read_bytes()[:8] == PNG and path.stat().st_size > 10_000


def test_energy_only_figure_has_one_chart(tmp_path):
    spec = load_scene(FOUNTAIN)
    fig = energy_figure(spec, short_runs(spec, ["symplectic-euler"]))
    assert len(fig.axes) == 1 and len(fig.axes[0].get_lines()) == 3  # total, kinetic, potential


def test_two_body_gravitation_scenes_get_orbits_by_themselves():
    assert is_two_body_gravitation(load_scene(SUN_EARTH))
    assert not is_two_body_gravitation(load_scene(FOUNTAIN))


def history(name, total):
    total = np.asarray(total, dtype=float)
    return History(name, np.arange(len(total), dtype=float), total / 2, total / 2, total, None)


def test_a_runaway_run_is_kept_off_the_chart_scale():
    runs = {"explicit-euler": history("explicit-euler", [1.0, 10.0, 1e6, 1e12]),
            "symplectic-euler": history("symplectic-euler", [1.0, 1.1, 0.9, 1.0])}
    assert _runaway(runs) == {"explicit-euler"}
    fig = energy_figure(load_scene(SUN_EARTH), runs)
    low, high = fig.axes[0].get_ylim()
    assert high < 10 and low > -10
    assert any("leaves the chart" in text.get_text() for text in fig.axes[0].texts)
