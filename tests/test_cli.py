"""The `regrasp` command's conventions: `--json PATH|-`, `--version`, `-v` / `-q`, the exit codes,
progress on a terminal, and plan files that are executed only in the scene they were made for."""

from __future__ import annotations

import io
import json
import logging
import re
import sys

import numpy as np
import pytest

from regrasp_tamp.cli import app, main
from regrasp_tamp.paths import SCENES_DIR
from regrasp_tamp.plan import PLAN_SCHEMA_VERSION, Plan, PlanError, scene_hash
from regrasp_tamp.scene import Scene

TEASER = SCENES_DIR / "teaser.yaml"
# The target is already held in its target grasp: `solve` plans no step, `execute` checks the grasp.
HELD = """\
name: held
objects:
  - name: spoon
    asset: spoon_05
    grasp: {p: [0.060, -0.0049, 0.0204], q: [0.060, 0.0049, 0.0204], d: [0.0, 0.0, 1.0]}
  - name: mug
    asset: mug_08
    X_WO: {translation: [0.45, -0.20, 0.0], rpy_deg: [0, 0, 90]}
target:
  object: spoon
  grasp: {p: [0.060, -0.0049, 0.0204], q: [0.060, 0.0049, 0.0204], d: [0.0, 0.0, 1.0]}
"""


class Terminal(io.StringIO):
    """A standard error that says it is a terminal."""

    def isatty(self) -> bool:
        return True


def test_version_and_verbosity(monkeypatch, capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["--version"])
    assert exit_.value.code == 0 and re.fullmatch(r"regrasp \d+\.\d+\.\d+\S*\n", capsys.readouterr().out)
    # -v / -q before or after the subcommand set the library's log level for the command
    levels = []

    def record(args):
        levels.append(logging.getLogger("regrasp_tamp").getEffectiveLevel())
        logging.getLogger("regrasp_tamp.test").info("an info line")
        logging.getLogger("regrasp_tamp.test").warning("a warning line")
        return 0

    monkeypatch.setattr(app, "cmd_assets", record)
    for argv in (["assets"], ["-q", "assets"], ["assets", "-q"], ["assets", "-v"], ["-qq", "assets"]):
        assert main(argv) == 0
    assert levels == [logging.INFO, logging.WARNING, logging.WARNING, logging.DEBUG, logging.ERROR]
    err = capsys.readouterr().err.splitlines()
    assert err.count("an info line") == 2 and err.count("warning: a warning line") == 4  # no basicConfig copies


def test_json_is_a_path_or_dash_for_standard_output(tmp_path, capsys):
    assert main(["assets", "--kind", "support", "--json", "-"]) == 0
    out = capsys.readouterr().out
    rows = json.loads(out)  # standard output holds the JSON alone
    assert rows and {r["kind"] for r in rows} == {"support"}
    path = tmp_path / "sub" / "assets.json"
    assert main(["assets", "--kind", "support", "--json", str(path)]) == 0
    captured = capsys.readouterr()
    assert json.loads(path.read_text()) == rows and "bowl_00" in captured.out  # the listing too
    with pytest.raises(SystemExit) as exit_:
        main(["assets", "--json"])  # a path is required
    assert exit_.value.code == 2 and "--json: expected one argument" in capsys.readouterr().err
    for command in (["assets"], ["scene"], ["grasps", str(TEASER), "--object", "mug"], ["eval", "placement"],
                    ["place", "a.npy", "b.npy"], ["execute", "p.json", str(TEASER)]):
        assert main([*command, "--json", str(tmp_path)]) == 2, command  # a folder: refused before any work
        assert f"--json {tmp_path}: is a folder" in capsys.readouterr().err


def test_errors_of_the_input_are_one_line_and_bugs_are_bugs(monkeypatch, capsys):
    from regrasp_tamp.errors import InputError
    from regrasp_tamp.scene import SceneError

    def failing(error):
        def command(args):
            raise error
        return command

    for error in (SceneError("x.yaml: objects[0].asset: unknown"), InputError("--pose: expected 6 numbers"),
                  FileNotFoundError(2, "No such file or directory", "regrasp_tamp/placement/models/proposal.pt")):
        monkeypatch.setattr(app, "cmd_assets", failing(error))
        assert main(["assets"]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and err.startswith("regrasp assets: error: ") and "Traceback" not in err
    for bug in (ValueError("an internal check"), KeyError("x"), RuntimeError("drake"), ZeroDivisionError()):
        monkeypatch.setattr(app, "cmd_assets", failing(bug))
        assert main(["assets"]) == 70, bug
        err = capsys.readouterr().err
        assert "Traceback (most recent call last)" in err and type(bug).__name__ in err
        assert err.strip().splitlines()[-1].startswith("regrasp assets: internal error (a bug")
        assert "please report it" in err


def test_the_project_errors_share_one_base():
    from regrasp_tamp.assets.library import UnknownAssetError
    from regrasp_tamp.errors import CloudError, InputError, RegraspError
    from regrasp_tamp.placement.data import DatasetError
    from regrasp_tamp.planner.config import ConfigError
    from regrasp_tamp.scene import SceneError
    from regrasp_tamp.world.errors import PerceptionError

    for kind in (UnknownAssetError, CloudError, DatasetError, ConfigError, SceneError, PerceptionError, PlanError):
        assert issubclass(kind, InputError) and issubclass(kind, RegraspError) and issubclass(kind, ValueError)
    assert issubclass(UnknownAssetError, KeyError)


def test_the_scene_hash_follows_the_content_not_the_file(tmp_path):
    scene = Scene.from_yaml(TEASER)
    digest = scene_hash(scene)
    assert re.fullmatch(r"[0-9a-f]{64}", digest)
    reformatted = tmp_path / "same.yaml"  # other comments, key order and number formatting
    reformatted.write_text("# the teaser again\n" + TEASER.read_text().replace("0.45, -0.20", "4.5e-1, -0.2"))
    assert scene_hash(Scene.from_yaml(reformatted)) == digest
    assert scene_hash(Scene.from_dict(scene.to_dict())) == digest
    moved = tmp_path / "moved.yaml"  # the mug 1 mm further along x
    moved.write_text(TEASER.read_text().replace("0.45, -0.20", "0.451, -0.20"))
    assert scene_hash(Scene.from_yaml(moved)) != digest


@pytest.fixture(scope="module")
def held_plan(tmp_path_factory):
    """The held scene's YAML and its plan file, made by `regrasp solve --json` (no step to plan)."""
    folder = tmp_path_factory.mktemp("held")
    (folder / "held.yaml").write_text(HELD)
    assert main(["solve", str(folder / "held.yaml"), "--json", str(folder / "plan.json")]) == 0
    return folder / "held.yaml", folder / "plan.json"


def test_a_saved_plan_is_executed_in_its_scene_only(held_plan, tmp_path, capsys):
    scene_yaml, plan_json = held_plan
    data = json.loads(plan_json.read_text())
    assert data["schema_version"] == PLAN_SCHEMA_VERSION and data["scene"] == "held"
    assert data["scene_hash"] == scene_hash(Scene.from_yaml(scene_yaml))
    capsys.readouterr()
    assert main(["execute", str(plan_json), str(scene_yaml), "--json", "-"]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["success"] and record["scene"] == "held" and record["grasp_position_error_m"] < 0.005

    def refused(plan, scene, *expected):
        assert main(["execute", str(plan), str(scene)]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and all(e in err for e in expected), err

    refused(plan_json, TEASER, str(plan_json), "made for scene 'held', not for 'teaser'")
    moved = tmp_path / "moved.yaml"
    moved.write_text(HELD.replace("0.45, -0.20", "0.47, -0.20"))
    refused(plan_json, moved, str(plan_json), "another version of scene 'held'", str(moved))
    for version in (1, PLAN_SCHEMA_VERSION + 1):
        other = tmp_path / f"v{version}.json"
        other.write_text(json.dumps({**data, "schema_version": version}))
        refused(other, scene_yaml, str(other), f"plan schema version {version}")
    old = tmp_path / "old.json"  # written before plans had a version: version 1
    old.write_text(json.dumps({k: v for k, v in data.items() if k not in ("schema_version", "scene_hash")}))
    refused(old, scene_yaml, "plan schema version 1")
    truncated = tmp_path / "truncated.json"
    truncated.write_text(plan_json.read_text()[:50])
    refused(truncated, scene_yaml, str(truncated), "truncated or not JSON")
    refused(tmp_path / "missing.json", scene_yaml, "missing.json: plan file not found")
    failed = tmp_path / "failed.json"  # a plan that failed is not executed: exit 1
    failed.write_text(json.dumps({**data, "success": False, "reason": "no plan found within the time limit"}))
    assert main(["execute", str(failed), str(scene_yaml)]) == 1
    assert "holds no plan for 'held' (no plan found within the time limit)" in capsys.readouterr().out
    no_steps = tmp_path / "no_steps.json"
    no_steps.write_text(json.dumps({k: v for k, v in data.items() if k != "steps"}))
    refused(no_steps, scene_yaml, str(no_steps), "field 'steps' is missing")


def test_a_plan_round_trips_with_its_scene_hash():
    plan = Plan("teaser", False, reason="r", scene_hash="ab" * 32)
    again = Plan.from_dict(json.loads(plan.to_json()))
    assert again.scene_hash == plan.scene_hash and again.reason == "r" and not again.success
    with pytest.raises(PlanError, match="carries no scene hash"):
        Plan("teaser", False).check_made_for(Scene.from_yaml(TEASER))


def test_solve_shows_progress_on_a_terminal_and_nothing_but_json_with_json_dash(monkeypatch, tmp_path, capsys):
    # The true models: the search starts in a few seconds (no estimates to make), whatever the machine's load.
    args = ["solve", str(TEASER), "--sampler", "heuristic", "--knowledge", "models"]
    terminal = Terminal()
    monkeypatch.setattr(sys, "stderr", terminal)
    assert main([*args, "--time-limit", "20", "--json", str(tmp_path / "plan.json")]) in (0, 1)
    lines = [m.groups() for m in re.finditer(r"planning: (\d+) nodes, (\d+) edges, ([\d.]+) s", terminal.getvalue())]
    assert len(lines) >= 2, terminal.getvalue()  # redrawn while it plans
    assert int(lines[-1][0]) >= 1 and float(lines[-1][2]) > 1.0
    plan = json.loads((tmp_path / "plan.json").read_text())
    assert plan["graph"]["nodes"] >= int(lines[-1][0])

    assert "plan for 'teaser'" in capsys.readouterr().out  # the summary, on standard output

    terminal = Terminal()
    monkeypatch.setattr(sys, "stderr", terminal)
    assert main([*args, "--time-limit", "1", "--json", "-"]) in (0, 1)
    assert "planning:" not in terminal.getvalue()
    assert json.loads(capsys.readouterr().out)["scene"] == "teaser"  # standard output: the plan alone
    assert np.isfinite(plan["timings_s"]["total"])


def test_place_exits_1_when_no_placement_clears_the_threshold(tmp_path, capsys):
    rng = np.random.default_rng(0)
    np.save(tmp_path / "object.npy", np.c_[rng.uniform(-0.03, 0.03, (400, 2)), rng.uniform(0.0, 0.01, 400)])
    np.save(tmp_path / "support.npy", np.c_[rng.uniform(-0.15, 0.15, (800, 2)), np.zeros(800)])
    out = tmp_path / "place.json"
    assert main(["place", str(tmp_path / "object.npy"), str(tmp_path / "support.npy"), "--num", "16",
                 "--threshold", "1", "--json", str(out)]) == 1
    result = json.loads(out.read_text())
    assert result["kept"] == 0 and result["placements"] == [] and 0.0 <= result["best_score"] <= 1.0
    assert "0 of 16 placements scored above 1.0" in capsys.readouterr().out
