"""Tests of the sdafarm Python package (apps/python): real scenes, real MuJoCo simulations,
the same validation as the command line."""

import os
from pathlib import Path

import pytest

import sdafarm

ROOT = Path(os.environ["SDA_SOURCE_DIR"])
THREE = str(ROOT / "scenes/examples/three_cartons.yaml")


def test_a_scene_is_checked_and_summarised():
    assert "middle" in sdafarm.check_scene(THREE)


def test_a_bad_scene_raises_scene_error_naming_file_line_and_key():
    with pytest.raises(sdafarm.SceneError) as caught:
        sdafarm.check_scene(str(ROOT / "tests/data/bad_scene.yaml"))
    problems = caught.value.problems
    assert len(problems) == 3
    file, line, key, message = next(p for p in problems if p[2] == "objects[1].mas")
    assert file.endswith("bad_scene.yaml") and line == 7 and "unknown key" in message
    assert "objects[1].mas" in str(caught.value)


def test_plan_gives_the_order_and_the_report():
    # Three cartons stacked: taking the top one first disturbs nothing, and so on down.
    plan = sdafarm.plan(THREE, engine="mujoco")
    assert plan.status == "optimal" and plan.exit_code == 0
    best = plan.ranked[0]
    assert best.order == ["top", "middle", "bottom"]
    assert plan.next_removal == "top"
    assert best.cost == pytest.approx(sum(s.cost for s in best.steps if s.cost is not None))
    assert plan.report["report"] == {"format": "sdafarm-plan-report", "version": 1}
    assert plan.report["settings"]["engine"] == "mujoco"


def test_a_baseline_policy_plans_its_own_order():
    plan = sdafarm.plan(THREE, policy="greedy", engine="mujoco", workers=1)
    assert plan.report["settings"]["policy"] == "greedy"
    assert plan.ranked[0].order == ["top", "middle", "bottom"]


def test_options_are_the_command_lines_and_validated_alike():
    with pytest.raises(ValueError, match=r"--gap must be in \[0, 1\)"):
        sdafarm.plan(THREE, engine="mujoco", gap=2)
    with pytest.raises(ValueError, match="wheels"):
        sdafarm.plan(THREE, wheels=4)
    with pytest.raises(ValueError, match="--policy must be sda"):
        sdafarm.plan(THREE, policy="psychic")


def test_predict_judges_one_removal():
    # The top carton rests on the others alone: lifting it away leaves them where they are, and
    # the weighted swept volume of an object that does not move is its own volume, a ratio of 1.
    p = sdafarm.predict(THREE, "top", engine="mujoco")
    assert p.status == "ok" and p.accepted
    assert 1.0 <= p.cost < 1.05
    with pytest.raises(ValueError, match="no object 'lid'"):
        sdafarm.predict(THREE, "lid", engine="mujoco")


def test_predict_with_samples_removes_it_from_noisy_copies_too():
    # The three cartons on a floor rest whatever 2 mm and 1° do to them, and the top one lifts off
    # the others in every copy as it does in the scene: no event, a ratio of 1 within 5 %.
    p = sdafarm.predict(THREE, "top", engine="mujoco", samples=4, pose_noise=(0.002, 1.0), seed=3)
    assert p.events == 0
    assert len(p.samples) + len(p.document["left_out"]) == 3
    assert p.samples, "some copy rests"
    for copy in p.samples:
        assert copy["status"] == "ok" and copy["events"] == 0
        assert 1.0 <= copy["value"] < 1.05
    with pytest.raises(ValueError, match="needs a --pose-noise above 0,0"):
        sdafarm.predict(THREE, "top", engine="mujoco", samples=3)


def test_generate_writes_a_scene_that_loads(tmp_path):
    out = tmp_path / "pile.yaml"
    name = sdafarm.generate(str(out), kind="container", objects=3, seed=4)
    assert out.exists() and name
    assert "carton" in sdafarm.check_scene(str(out))
    with pytest.raises(ValueError, match="kind must be container or shelf"):
        sdafarm.generate(str(tmp_path / "x.yaml"), kind="pallet")
