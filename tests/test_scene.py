"""Scene YAML: round trip, the built plant, and one clear error per kind of bad input."""

import json

import numpy as np
import pytest
import yaml

from regrasp_tamp.cli import main
from regrasp_tamp.scene import Scene, SceneError
from regrasp_tamp.sim.station import StationConfig, build_station


def test_yaml_round_trip(teaser_path, tmp_path):
    scene = Scene.from_yaml(teaser_path)
    path = tmp_path / "again.yaml"
    path.write_text(scene.to_yaml())
    again = Scene.from_yaml(path)
    assert again.to_dict() == scene.to_dict()
    assert [o.name for o in again.objects] == ["spoon", "mug"]
    np.testing.assert_allclose(again.object("mug").X_WO, scene.object("mug").X_WO, atol=1e-8)
    np.testing.assert_allclose(again.target_grasp.d_O, [0, 0, 1])


def _write(tmp_path, data) -> str:
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path)


def _base(teaser_path):
    return yaml.safe_load(teaser_path.read_text())


@pytest.mark.parametrize(
    "mutate, field",
    [
        (lambda d: d["objects"][1].update(X_WO={"translation": [0.4, 0.1]}), "objects[1].X_WO.translation"),
        (lambda d: d["objects"][1].update(X_WO={"translation": "here"}), "objects[1].X_WO.translation"),
        (lambda d: d["target"]["grasp"].update(d=[0, 0, 2.0]), "target.grasp.d"),
        (lambda d: d["target"].update(object="fork"), "target.object"),
        (lambda d: d.pop("target"), "missing field(s) ['target']"),
        (lambda d: d["objects"][0].update(X_WO={"translation": [0.4, 0, 0]}), "objects[0]"),
        (lambda d: d["objects"][1].update(colour="red"), "objects[1]"),
    ],
)
def test_malformed_scene_names_file_and_field(teaser_path, tmp_path, mutate, field):
    data = _base(teaser_path)
    mutate(data)
    path = _write(tmp_path, data)
    with pytest.raises(SceneError) as err:
        Scene.from_yaml(path)
    message = str(err.value)
    assert path in message and field in message and "\n" not in message


def test_missing_file(tmp_path):
    with pytest.raises(SceneError, match="scene file not found"):
        Scene.from_yaml(tmp_path / "nope.yaml")


def test_a_key_given_twice_is_refused_with_its_lines(teaser_path, tmp_path):
    """YAML keeps the last of two equal keys; a scene (or planner config) that repeats one is refused."""
    from regrasp_tamp.planner import PlannerConfig

    text = teaser_path.read_text()
    path = tmp_path / "twice.yaml"
    path.write_text(text + "\nname: another\n")
    with pytest.raises(SceneError, match=r"twice\.yaml: not valid YAML \(key 'name' appears twice \(lines 3 and \d+\)"):
        Scene.from_yaml(path)
    config = tmp_path / "planner.yaml"
    config.write_text("search: {max_depth: 2}\nturnover: {faces: 4}\nsearch: {max_depth: 1}\n")
    with pytest.raises(ValueError, match=r"planner\.yaml: .*key 'search' appears twice \(lines 1 and 3\)"):
        PlannerConfig.from_yaml(config)


def test_a_start_configuration_outside_the_joint_limits_is_refused(teaser_path, tmp_path):
    data = yaml.safe_load(teaser_path.read_text())
    data.setdefault("robot", {})["q0"] = [0.0, -1.9, 7.0, -1.571, -1.571, 0.0]
    path = tmp_path / "q0.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(SceneError, match=r"q0\.yaml: robot\.q0: elbow_joint at 7\.000 rad is outside the UR5's joint"):
        build_station(Scene.from_yaml(path), StationConfig(cameras=False))


def test_a_target_grasp_wider_than_the_gripper_closes_on_is_refused_at_load(teaser_path, tmp_path):
    """The same limit as the planner's (`gripper.MAX_GRASP_WIDTH_M`), checked when the station is built."""
    from regrasp_tamp.gripper import MAX_GRASP_WIDTH_M

    data = yaml.safe_load(teaser_path.read_text())
    half = 0.5 * (MAX_GRASP_WIDTH_M + 0.001)  # 1 mm too wide
    data["target"]["grasp"] = {"p": [0.0, -half, 0.01], "q": [0.0, half, 0.01], "d": [0.0, 0.0, 1.0]}
    path = tmp_path / "wide.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(SceneError, match=r"wide\.yaml: target\.grasp: contact points 82\.0 mm apart, the gripper "
                                         r"closes on at most 81 mm"):
        build_station(Scene.from_yaml(path), StationConfig(cameras=False))


def test_unknown_asset_is_named(teaser_path, tmp_path):
    data = _base(teaser_path)
    data["objects"][1]["asset"] = "teapot_99"
    path = _write(tmp_path, data)
    with pytest.raises(SceneError, match=r"objects\[1\].asset: unknown asset 'teapot_99'"):
        build_station(Scene.from_yaml(path), StationConfig(cameras=False))


def test_interpenetrating_objects_are_refused(tabletop_path, tmp_path):
    data = yaml.safe_load(tabletop_path.read_text())
    data["objects"][1]["X_WO"]["translation"] = [0.40, 0.15, 0.0]  # the bowl on top of the spoon
    path = _write(tmp_path, data)
    with pytest.raises(SceneError, match="'spoon' and 'bowl' interpenetrate|'bowl' and 'spoon' interpenetrate"):
        build_station(Scene.from_yaml(path), StationConfig(cameras=False))
    # a simulator's state (a closed loop's stop) is what it is: built for the cameras, not judged
    station = build_station(Scene.from_yaml(path), StationConfig(cameras=False, check_scene=False))
    assert set(station.objects) == {"spoon", "bowl", "box"}


def test_held_object_sits_between_the_fingers(teaser_path):
    station = build_station(Scene.from_yaml(teaser_path), StationConfig(cameras=False))
    plant = station.plant
    context = plant.CreateDefaultContext()
    X_WO = plant.EvalBodyPoseInWorld(context, station.object_body("spoon")).GetAsMatrix4()
    grasp = station.scene.object("spoon").grasp
    p_W = X_WO[:3, :3] @ grasp.p_Op + X_WO[:3, 3]
    q_W = X_WO[:3, :3] @ grasp.p_Oq + X_WO[:3, 3]
    fingers = [plant.GetBodyByName(n, station.gripper).EvalPoseInWorld(context).translation()
               for n in ("left_finger", "right_finger")]
    # each contact point lies on the inner face plane of a finger
    X_WG = station.grasp_frame().CalcPoseInWorld(context)
    x_G = X_WG.rotation().matrix()[:, 0]
    assert {round(float(np.dot(c - X_WG.translation(), x_G)), 5) for c in (p_W, q_W)} == \
        {round(float(np.dot(f - X_WG.translation(), x_G)), 5) for f in fingers}


def test_scene_cli_json_and_html(teaser_path, tmp_path, capsys):
    html = tmp_path / "scene.html"
    assert main(["scene", str(teaser_path), "--json", "-", "--html", str(html)]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["robot_joints"] == ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                       "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
    assert summary["gripper_joints"] == ["left_finger_joint", "right_finger_joint"]
    assert set(summary["objects"]) == {"spoon", "mug"}
    assert summary["objects"]["mug"]["translation"] == pytest.approx([0.45, -0.2, 0.0])
    text = html.read_text()
    assert "<html" in text.lower() and "three" in text.lower() and len(text) > 100_000


def test_scene_cli_error_is_one_line(tmp_path, capsys):
    assert main(["scene", str(tmp_path / "missing.yaml")]) == 2
    err = capsys.readouterr().err.strip()
    assert "scene file not found" in err and "\n" not in err


# ---- own objects, the table's size, layouts that move, objects that are not at rest (#38, #41) ----


def test_an_own_object_the_table_size_and_settle_round_trip(tmp_path):
    from regrasp_tamp.paths import REPO_ROOT

    data = {"name": "own", "table": {"size_m": [1.8, 0.9]},
            "objects": [{"name": "mallet", "mesh": str(REPO_ROOT / "examples" / "mallet.stl"), "scale": 1.0,
                         "mass_kg": 0.3, "com_m": [0.01, 0.0, 0.02], "settle": True,
                         "X_WO": {"translation": [0.45, 0.0, 0.01]}}],
            "target": {"object": "mallet", "grasp": {"p": [0, -0.01, 0.01], "q": [0, 0.01, 0.01], "d": [0, 0, -1]}}}
    path = _write(tmp_path, data)
    scene = Scene.from_yaml(path)
    mallet = scene.object("mallet")
    assert scene.table_size_m == (1.8, 0.9) and mallet.settle and mallet.source.mass_kg == 0.3
    assert mallet.source.com_m == (0.01, 0.0, 0.02) and mallet.asset.startswith("mallet_")
    again_path = tmp_path / "sub" / "again.yaml"  # elsewhere: the mesh's path still resolves
    again_path.parent.mkdir()
    again_path.write_text(scene.to_yaml())
    again = Scene.from_yaml(again_path)
    assert again.to_dict() == scene.to_dict() and again.object("mallet").asset == mallet.asset


def test_the_table_has_the_scenes_size(teaser_path, tmp_path):
    data = _base(teaser_path)
    data["table"] = {"size_m": [2.0, 1.2]}
    station = build_station(Scene.from_yaml(_write(tmp_path, data)), StationConfig(cameras=False))
    plant, inspector = station.plant, station.scene_graph.model_inspector()
    table = plant.GetBodyByName("table_top")
    [geometry] = plant.GetCollisionGeometriesForBody(table)
    box = inspector.GetShape(geometry)
    assert (box.width(), box.depth()) == pytest.approx((2.0, 1.2))
    data["table"] = {"size_m": [2.0, 0.0]}
    with pytest.raises(SceneError, match=r"bad\.yaml: table\.size_m: expected two lengths"):
        Scene.from_yaml(_write(tmp_path, data))


@pytest.mark.parametrize("pose, words", [
    ({"translation": [0.45, -0.20, 0.02], "rpy_deg": [0, 0, 90]},
     r"objects\[1\] 'mug': floats 20\.0 mm above the table top \(its lowest point at z = 0\.0200 m"),
    ({"translation": [0.45, -0.20, 0.0248], "rpy_deg": [40, 0, 90]},
     r"objects\[1\] 'mug': tilted off its support: .* falls over when released"),
    ({"translation": [0.45, -0.20, -0.01], "rpy_deg": [0, 0, 90]}, r"'(table|mug)' and '(table|mug)' interpenetrate "
                                                                  r"by 10\.0 mm"),
])
def test_an_object_not_at_rest_is_refused_naming_it_and_how_far_off(teaser_path, tmp_path, pose, words):
    data = _base(teaser_path)
    data["objects"][1]["X_WO"] = pose
    path = _write(tmp_path, data)
    with pytest.raises(SceneError, match=words) as err:
        build_station(Scene.from_yaml(path), StationConfig(cameras=False))
    assert "\n" not in str(err.value) and path in str(err.value)


def test_settle_drops_the_object_and_says_where_it_came_to_rest(teaser_path, tmp_path, caplog):
    import logging

    from regrasp_tamp.sim.resting import settled_scene

    data = _base(teaser_path)
    data["objects"][1].update(X_WO={"translation": [0.45, -0.20, 0.0248], "rpy_deg": [40, 0, 90]}, settle=True)
    scene = Scene.from_yaml(_write(tmp_path, data))
    with caplog.at_level(logging.WARNING, logger="regrasp_tamp.sim.resting"):
        settled = settled_scene(scene)
    [line] = [r.getMessage() for r in caplog.records if "settled on the table" in r.getMessage()]
    assert "objects[1] 'mug'" in line and "at rest at" in line
    X_WO = settled.object("mug").X_WO
    assert not settled.object("mug").settle and abs(X_WO[2, 3]) < 0.003  # upright on the table again
    assert np.degrees(np.arccos(np.clip(X_WO[2, 2], -1, 1))) < 2.0
    station = build_station(scene, StationConfig(cameras=False))  # the station settles it the same way
    np.testing.assert_allclose(station.scene.object("mug").X_WO, X_WO)


def _moved(scene: Scene, X: np.ndarray) -> Scene:
    import dataclasses

    return dataclasses.replace(scene, X_WB=X @ scene.X_WB, X_WT=X @ scene.X_WT, objects=tuple(
        dataclasses.replace(o, X_WO=None if o.X_WO is None else X @ o.X_WO) for o in scene.objects))


_YAW = np.radians(30.0)
MOVE = np.array([[np.cos(_YAW), -np.sin(_YAW), 0, 0.3], [np.sin(_YAW), np.cos(_YAW), 0, -0.5], [0, 0, 1, 0.1],
                 [0, 0, 0, 1.0]])  # 30 deg about z_W, then (0.3, -0.5, 0.1) m


def test_the_default_cameras_and_table_spots_follow_the_robot_and_the_table(teaser_path):
    from regrasp_tamp.planner import PlannerConfig

    scene = Scene.from_yaml(teaser_path)
    moved = _moved(scene, MOVE)
    for camera, camera_moved in zip(scene.camera_specs(), moved.camera_specs(), strict=True):
        np.testing.assert_allclose(camera_moved.X_WC, MOVE @ camera.X_WC, atol=1e-9)
    spots_B = PlannerConfig().placements.table_spots_xy
    spots = scene.table_spots_W(spots_B)
    np.testing.assert_allclose(spots, spots_B)  # robot at the origin: B is W
    np.testing.assert_allclose(moved.table_spots_W(spots_B), spots @ MOVE[:2, :2].T + MOVE[:2, 3], atol=1e-9)
    small = __import__("dataclasses").replace(scene, table_size_m=(0.5, 0.5))  # x_T in [0.1, 0.6], y_T within 0.25
    np.testing.assert_allclose(small.table_spots_W(spots_B), [(0.45, 0.22), (0.45, -0.22), (0.32, 0.0),
                                                              (0.58, 0.05)][2:3])


def test_the_teaser_still_plans_with_the_table_and_the_robot_moved(teaser_path):
    from regrasp_tamp.planner import solve_regrasp

    scene = _moved(Scene.from_yaml(teaser_path), MOVE)
    plan = solve_regrasp(scene, time_limit=60.0, seed=0, knowledge="models")
    assert plan.success, plan.reason
    assert plan.steps[-1].kind == "pick" and plan.steps[-1].object_name == "spoon"
    for step in plan.steps:  # the placements are on the moved table or the moved mug
        if step.kind == "place":
            X_TO = np.linalg.inv(scene.X_WT) @ step.X_WO
            assert np.all(np.abs(X_TO[:2, 3]) < np.asarray(scene.table_size_m) / 2) and X_TO[2, 3] > -0.003


def test_resting_check_of_an_object_standing_on_a_line():
    """The tipping test's footprint may be a line (a cylinder on its side): the centre of mass's
    distance from that segment, not a crash."""
    from regrasp_tamp.sim.resting import _outside_footprint

    class Model:
        p_OScm = np.array([0.0, 0.03, 0.05])

    feet = np.array([[x, 0.0, 0.0] for x in np.linspace(-0.05, 0.05, 5)])
    assert _outside_footprint(Model, np.eye(4), feet, 0.0) == pytest.approx(0.03)
    Model.p_OScm = np.array([0.08, 0.0, 0.05])  # beyond the segment's end
    assert _outside_footprint(Model, np.eye(4), feet, 0.0) == pytest.approx(0.03)
