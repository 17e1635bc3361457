"""``massspring grade --part``: one part only, by class or short name (reference/contract.py)."""
import re

import pytest

from massspring.grader.cli import parse_parts, part_name
from massspring.reference.cli import main
from tests.conftest import SUBMISSIONS


@pytest.mark.parametrize("name,component", [("SpringForce", "SpringForce"), ("spring", "SpringForce"),
                                            ("gravity", "GravitationalForce"), ("DRAG", "DragDampingForce"),
                                            ("integrator", "SymplecticEuler")])
def test_part_names(name, component):
    assert part_name(name) == component


def test_parts_keep_grading_order_and_default_to_all():
    assert parse_parts(["SymplecticEuler", "SpringForce"]) == ("SpringForce", "SymplecticEuler")
    assert parse_parts(None) == ("SpringForce", "GravitationalForce", "DragDampingForce", "SymplecticEuler")


def test_an_unknown_part_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as exit:
        main(["grade", str(SUBMISSIONS / "correct"), "--part", "springs"])
    assert exit.value.code == 2
    assert "no part named 'springs'" in capsys.readouterr().err


def test_one_part_is_graded_alone(small_scenes, capsys):
    assert main(["grade", str(SUBMISSIONS / "drag_sign_flipped"), "--scenes", str(small_scenes),
                 "--part", "drag", "--jobs", "2"]) == 0
    out = capsys.readouterr().out
    assert "DragDampingForce" in out and "SpringForce" not in out and "SymplecticEuler" not in out
    total = re.search(r"Total ([\d.]+) / (\d+)", out)
    assert total and total.group(2) == "10" and float(total.group(1)) < 10  # drag's 10 points, some lost
