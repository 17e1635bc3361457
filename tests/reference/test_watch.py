"""reference.watch in a run: a finite trajectory is never changed, a growing energy is said once,
only a non-finite state (or --stop-on-blowup) stops; impossible step counts are clear errors."""
from __future__ import annotations

import numpy as np
import pytest

from massspring.reference.cli import main
from massspring.reference.components import build_scene
from massspring.reference.scene_file import SceneError, parse_scene
from massspring.reference.simulation import SimulationBlowUp, make_integrator, run, settings_for

from ._helpers import ASSETS, particle, spec_of

# explicit Euler at h omega = 0.1 on a spring anchored at a fixed particle: the energy grows by exactly
# 1 + (h omega)^2 = 1.01 per step, so 1.01^1000 = 2.1e4 times by the end, long before any overflow
GROWING = (particle(fixed=1), particle(px=1.1), '<edge i="0" j="1"/>', '<springforce edge="0" k="100" l0="1"/>')


def growing_spec(duration=10.0):
    return spec_of('<integrator type="explicit-euler" dt="0.01"/>', f'<duration time="{duration}"/>', *GROWING,
                   path="grow.xml")


def plain_loop(spec):
    """The same steps with no watch at all: what the trajectory must be."""
    scene, integrator = build_scene(spec), make_integrator(spec.integrator)
    with np.errstate(all="ignore"):
        for n in range(1, spec.steps + 1):
            integrator.step(scene, spec.dt)
    return scene


def test_a_growing_but_finite_run_goes_to_the_end_unchanged_with_one_warning(capsys):
    spec = growing_spec()
    scene = build_scene(spec)
    result = run(scene, make_integrator(spec.integrator), settings_for(spec))
    assert result.steps == 1000
    expected = plain_loop(spec)
    np.testing.assert_array_equal(scene.x, expected.x)  # bit for bit: the watch changes nothing
    np.testing.assert_array_equal(scene.v, expected.v)
    err = capsys.readouterr().err
    assert err.count("warning: ") == 1 and len(result.warnings) == 1
    # E(256) / E0 = 1.01^256 = 12.77: 11.77 times the scale E0 = 0.5 at the first check
    assert "grow.xml: the energy grew from 0.5 to " in err and "by step 256, 11.77 times its initial scale 0.5" in err
    assert "it goes on" in err and "1 + (dt omega)^2 = 1.01;" in err


def test_a_growth_of_0_2_percent_per_step_is_not_shown_as_1():
    # dt omega = 0.045: 1 + (dt omega)^2 = 1.002025, which three digits would print as "1"
    spec = spec_of('<integrator type="explicit-euler" dt="0.0045"/>', '<duration time="30"/>', *GROWING, path="slow.xml")
    result = run(build_scene(spec), make_integrator(spec.integrator), settings_for(spec), warn=None)
    assert result.steps == spec.steps and len(result.warnings) == 1
    assert "1 + (dt omega)^2 = 1.00202;" in result.warnings[0]


def test_stop_on_blowup_keeps_the_early_stop():
    spec = growing_spec()
    with pytest.raises(SimulationBlowUp, match="by step 256, .*stopped while the state is still finite"):
        run(build_scene(spec), make_integrator(spec.integrator), settings_for(spec), stop_on_blowup=True)


def test_the_same_run_gives_the_same_words_every_time():
    spec = growing_spec()
    messages = {run(build_scene(spec), make_integrator(spec.integrator), settings_for(spec), warn=None).warnings[0]
                for _ in range(3)}
    assert len(messages) == 1


def test_spring_test02explicit_runs_all_3000_steps(capsys):
    # the instability scene of SpringTests at the official length: 3000 steps of dt = 0.005
    path = ASSETS / "SpringTests" / "test02explicit.xml"
    assert main(["simulate", str(path), "--duration", "15", "--no-progress"]) == 0
    out, err = capsys.readouterr()
    assert "3000 steps" in out and err.count("warning: ") == 1
    assert main(["simulate", str(path), "--duration", "15", "--no-progress", "--stop-on-blowup"]) == 3
    assert "stopped while the state is still finite" in capsys.readouterr().err


def scene_file(tmp_path, dt, duration=3, name="scene.xml"):
    path = tmp_path / name
    path.write_text(f'<scene><integrator type="explicit-euler" dt="{dt}"/><duration time="{duration}"/>'
                    f'{particle()}</scene>')
    return path


@pytest.mark.parametrize("dt, words", [("5e-324", "would take inf steps"), ("1e-300", "would take 3e+300 steps"),
                                       ("1e-9", "3000000000 steps, more than the cap of 100000000")])
def test_an_impossible_step_count_is_a_clear_error_with_exit_2(tmp_path, capsys, dt, words):
    assert main(["simulate", str(scene_file(tmp_path, dt)), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and words in err and "Traceback" not in err


def test_max_steps_moves_the_cap(tmp_path, capsys):
    path = scene_file(tmp_path, "0.01")  # 300 steps
    assert main(["simulate", str(path), "--no-progress", "--max-steps", "299"]) == 2
    assert "300 steps, more than the cap of 299" in capsys.readouterr().err
    assert main(["simulate", str(path), "--no-progress", "--max-steps", "300"]) == 0


def test_internal_entities_are_expanded_and_external_ones_refused():
    doc = (b'<?xml version="1.0"?>\n<!DOCTYPE scene [<!ENTITY dt "0.01"> <!ENTITY mass "2">]>\n'
           b'<scene><integrator type="explicit-euler" dt="&dt;"/>'
           b'<particle m="&mass;" px="0" py="0" vx="0" vy="0" fixed="0"/></scene>')
    spec = parse_scene(doc, "ent.xml")
    assert spec.dt == 0.01 and spec.mass.tolist() == [2.0]
    external = (b'<?xml version="1.0"?>\n<!DOCTYPE scene [<!ENTITY secret SYSTEM "file:///etc/hostname">]>\n'
                b'<scene><description text="&secret;"/></scene>')
    with pytest.raises(SceneError, match="ext.xml:3: the file is not well-formed XML"):
        parse_scene(external, "ext.xml")
