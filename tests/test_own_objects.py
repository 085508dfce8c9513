"""A user's own object (issue #38): a mesh / SDF / URDF file made into an asset (coacd parts, trimesh
inertia, a disk cache by content hash), its bad input in one line, and a scene with a mesh that is not
in the library planned and executed."""

import logging
import types
from pathlib import Path

import numpy as np
import pytest
import trimesh
import yaml

from regrasp_tamp.assets import library, user
from regrasp_tamp.assets.user import scene_asset
from regrasp_tamp.paths import REPO_ROOT
from regrasp_tamp.scene import Scene, SceneError

MALLET = REPO_ROOT / "examples" / "mallet.stl"
MALLET_SCENE = REPO_ROOT / "examples" / "mallet.yaml"


@pytest.fixture
def fresh_cache(tmp_path, monkeypatch):
    """An empty disk cache and no user assets made in this process (both restored afterwards)."""
    monkeypatch.setenv("REGRASP_TAMP_CACHE", str(tmp_path / "cache"))
    saved = dict(user._MADE)
    user._MADE.clear()
    yield tmp_path / "cache"
    user._MADE.clear()
    user._MADE.update(saved)


def _scene_with(tmp_path: Path, entry: dict, name: str = "own.yaml") -> Scene:
    """A one-object scene (the object resting on the table) written beside the test's files."""
    data = {"name": "own", "objects": [{"name": "thing", "X_WO": {"translation": [0.45, 0.0, 0.0]}, **entry}],
            "target": {"object": "thing", "grasp": {"p": [0.0, -0.011, 0.011], "q": [0.0, 0.011, 0.011],
                                                    "d": [0.0, 0.0, -1.0]}}}
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return Scene.from_yaml(path)


def _mallet_copy(tmp_path: Path, suffix: str = ".stl", scale: float = 1.0) -> Path:
    mesh = trimesh.load(MALLET, force="mesh")
    mesh.apply_scale(scale)
    path = tmp_path / f"mallet{suffix}"
    mesh.export(path)
    return path


def test_a_mesh_becomes_an_asset_with_its_mass_inertia_and_convex_parts(fresh_cache):
    scene = Scene.from_yaml(MALLET_SCENE)
    asset = scene_asset(scene.object("mallet"))
    mesh = trimesh.load(MALLET, force="mesh")
    assert mesh.is_watertight and asset.name == scene.object("mallet").asset
    assert asset.mass_kg == pytest.approx(0.25)
    # the file is already centred in x, y with its base at z = 0, so frame O is the file's frame
    solid = mesh.copy()
    solid.density = 0.25 / mesh.volume
    np.testing.assert_allclose(asset.p_OScm, solid.center_mass, atol=1e-6)
    np.testing.assert_allclose(asset.I_SScm_O, solid.moment_inertia, rtol=1e-5, atol=1e-12)
    # concave (a head on a handle): more than one convex part, each convex, together covering the mesh
    assert len(asset.parts) >= 2 and all(p.mesh.is_convex for p in asset.parts)
    union_volume = trimesh.boolean.union([p.mesh for p in asset.parts]).volume
    assert union_volume == pytest.approx(mesh.volume, rel=0.05)
    # the SDF that Drake and PyBullet load carries that mass and those parts
    sdf = library.asset_sdf(asset)
    assert sdf.is_relative_to(fresh_cache) and f"<mass>{asset.mass_kg:.6f}</mass>" in sdf.read_text()
    assert len(list(sdf.parent.glob("collision_*.obj"))) == len(asset.parts)


def test_a_second_load_reads_the_cache_and_the_physics_worker_gets_the_asset_whole(fresh_cache, monkeypatch):
    import coacd

    calls = []
    run = coacd.run_coacd
    monkeypatch.setattr(coacd, "run_coacd", lambda *a, **k: calls.append(1) or run(*a, **k))
    scene = Scene.from_yaml(MALLET_SCENE)
    first = scene_asset(scene.object("mallet"))
    assert calls == [1]
    user._MADE.clear()  # as in a new process
    again = scene_asset(Scene.from_yaml(MALLET_SCENE).object("mallet"))
    assert calls == [1], "the second load decomposed the mesh again"
    np.testing.assert_array_equal(again.p_OScm, first.p_OScm)
    # The physics worker has only the library: a user object's asset goes to it whole, then by name.
    from regrasp_tamp.physics.worker import _received, _Worker

    sender = types.SimpleNamespace(models_sent=set())
    assert _Worker.carried(sender, first) == ("model", first) and _received(("model", first)) is first
    assert _Worker.carried(sender, first) == ("known", first.name) and _received(("known", first.name)) is first
    assert _Worker.carried(sender, library.get_asset("mug_08")) == ("asset", "mug_08")


def test_a_changed_setting_is_a_new_model(fresh_cache, tmp_path):
    path = _mallet_copy(tmp_path)
    light = _scene_with(tmp_path, {"mesh": path.name, "mass_kg": 0.2}).object("thing")
    heavy = _scene_with(tmp_path, {"mesh": path.name, "mass_kg": 0.4}).object("thing")
    assert light.asset != heavy.asset
    assert scene_asset(heavy).mass_kg == pytest.approx(2 * scene_asset(light).mass_kg)
    assert scene_asset(heavy).cache_folder != scene_asset(light).cache_folder


def test_com_override_moves_the_centre_of_mass_and_the_inertia_about_it(fresh_cache, tmp_path):
    path = _mallet_copy(tmp_path)
    plain = scene_asset(_scene_with(tmp_path, {"mesh": path.name, "mass_kg": 0.25}).object("thing"))
    com = [0.05, 0.0, 0.02]
    moved = scene_asset(_scene_with(tmp_path, {"mesh": path.name, "mass_kg": 0.25, "com_m": com}).object("thing"))
    np.testing.assert_allclose(moved.p_OScm, com, atol=1e-9)
    d = np.asarray(com) - plain.p_OScm
    np.testing.assert_allclose(moved.I_SScm_O, plain.I_SScm_O + 0.25 * (d @ d * np.eye(3) - np.outer(d, d)),
                               atol=1e-12)


@pytest.mark.parametrize("suffix", [".obj", ".ply", ".glb"])
def test_obj_ply_and_glb_give_the_same_model(fresh_cache, tmp_path, suffix):
    reference = scene_asset(Scene.from_yaml(MALLET_SCENE).object("mallet"))
    path = _mallet_copy(tmp_path, suffix)
    asset = scene_asset(_scene_with(tmp_path, {"mesh": path.name, "mass_kg": 0.25}).object("thing"))
    np.testing.assert_allclose(asset.extents_m, reference.extents_m, atol=1e-6)
    np.testing.assert_allclose(asset.p_OScm, reference.p_OScm, atol=1e-6)


def test_single_link_sdf_and_urdf_models_give_their_geometry_and_inertia(fresh_cache, tmp_path):
    _mallet_copy(tmp_path, ".obj")
    (tmp_path / "mallet.sdf").write_text("""<?xml version="1.0"?>
<sdf version="1.9"><model name="mallet"><link name="body">
  <inertial><mass>0.3</mass><pose>0.01 0 0.02 0 0 0</pose>
    <inertia><ixx>1e-4</ixx><iyy>4e-4</iyy><izz>4e-4</izz><ixy>0</ixy><ixz>0</ixz><iyz>0</iyz></inertia></inertial>
  <collision name="c"><geometry><mesh><uri>mallet.obj</uri></mesh></geometry></collision>
  <visual name="v"><geometry><mesh><uri>mallet.obj</uri></mesh></geometry></visual>
</link></model></sdf>""")
    sdf_asset = scene_asset(_scene_with(tmp_path, {"sdf": "mallet.sdf"}).object("thing"))
    assert sdf_asset.mass_kg == pytest.approx(0.3)
    np.testing.assert_allclose(sdf_asset.p_OScm, [0.01, 0.0, 0.02], atol=1e-9)  # the file is centred already
    np.testing.assert_allclose(np.diag(sdf_asset.I_SScm_O), [1e-4, 4e-4, 4e-4])
    (tmp_path / "block.urdf").write_text("""<?xml version="1.0"?>
<robot name="block"><link name="block">
  <inertial><mass value="0.2"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
  <collision><origin xyz="0 0 0.02"/><geometry><box size="0.04 0.06 0.04"/></geometry></collision>
</link></robot>""")
    block = scene_asset(_scene_with(tmp_path, {"urdf": "block.urdf", "mass_kg": 0.5}).object("thing"))
    assert block.mass_kg == pytest.approx(0.5) and len(block.parts) == 1  # a box is its own part
    np.testing.assert_allclose(block.extents_m, [0.04, 0.06, 0.04], atol=1e-9)
    np.testing.assert_allclose(block.I_SScm_O[0, 0], 0.5 / 12 * (0.06 ** 2 + 0.04 ** 2), rtol=1e-6)


@pytest.mark.parametrize("entry, field, words", [
    ({"mesh": "missing.stl", "mass_kg": 0.2}, "objects[0].mesh", "cannot read 'missing.stl'"),
    ({"mesh": "garbage.stl", "mass_kg": 0.2}, "objects[0].mesh", "cannot read 'garbage.stl' as a mesh"),
    ({"mesh": "mallet.stl", "mass_kg": 0.2, "scale": 1000}, "objects[0].mesh", "give scale: 0.001"),
    ({"mesh": "mallet.stl", "mass_kg": 0.0}, "objects[0].mass_kg", "expected a mass > 0 kg"),
    ({"mesh": "mallet.stl", "mass_kg": -1}, "objects[0].mass_kg", "expected a mass > 0 kg"),
    ({"mesh": "mallet.stl"}, "objects[0].mass_kg", "needs its mass"),
    ({"mesh": "mallet.dae", "mass_kg": 0.2}, "objects[0].mesh", "expected a .obj / .stl / .ply / .glb file"),
    ({"mesh": "mallet.stl", "mass_kg": 0.2, "com_m": [1, 0, 0]}, "objects[0].com_m", "outside the object's"),
    ({"urdf": "two.urdf"}, "objects[0].urdf", "only single-link models"),
    ({"asset": "mug_08", "mass_kg": 0.2}, "objects[0]", "not to a library asset"),
])
def test_bad_own_objects_are_named_in_one_line(fresh_cache, tmp_path, entry, field, words):
    _mallet_copy(tmp_path)
    (tmp_path / "mallet.dae").write_text("<COLLADA/>")
    (tmp_path / "garbage.stl").write_bytes(b"solid nothing\nthis is not an stl\n")
    (tmp_path / "two.urdf").write_text('<robot name="r"><link name="a"/><link name="b"/></robot>')
    with pytest.raises(SceneError) as err:
        scene_asset(_scene_with(tmp_path, entry).object("thing"))
    message = str(err.value)
    assert "\n" not in message and f"own.yaml: {field}" in message and words in message, message


def test_a_mesh_that_is_not_watertight_says_what_was_assumed(fresh_cache, tmp_path, caplog):
    mesh = trimesh.load(MALLET, force="mesh")
    open_mesh = trimesh.Trimesh(mesh.vertices, mesh.faces[:-2])  # two triangles short: a hole
    open_mesh.export(tmp_path / "open.stl")
    with caplog.at_level(logging.WARNING, logger="regrasp_tamp.assets.user"):
        asset = scene_asset(_scene_with(tmp_path, {"mesh": "open.stl", "mass_kg": 0.25}).object("thing"))
    [record] = [r for r in caplog.records if "watertight" in r.getMessage()]
    assert "own.yaml: objects[0].mesh" in record.getMessage() and "convex hull" in record.getMessage()
    hull = mesh.convex_hull
    np.testing.assert_allclose(asset.p_OScm, hull.center_mass, atol=1e-6)  # what it said it assumed


def test_a_scene_with_a_mesh_not_in_the_library_plans_and_executes():
    """examples/mallet.yaml: the mallet, held across its head, must end held across its handle."""
    from regrasp_tamp.execution import execute
    from regrasp_tamp.gripper import grasps_match
    from regrasp_tamp.planner import solve_regrasp

    scene = Scene.from_yaml(MALLET_SCENE)
    assert scene.object("mallet").source is not None and scene.object("mallet").asset not in library.asset_library()
    plan = solve_regrasp(scene, time_limit=60.0, seed=0)
    assert plan.success, plan.reason
    assert [s.kind for s in plan.steps][-1] == "pick" and plan.steps[-1].object_name == "mallet"
    run = execute(plan, scene)
    assert run.success, run.reason
    assert grasps_match(run.achieved_grasp, scene.target_grasp)
