"""The benchmark's scene generator (`bench.scene_gen`) against the committed scenes.

A scene is made in tries: each try's random draws and physics drops fix its layout (which assets,
where they rest, whether the target starts in the gripper) and the target's candidate grasps (a
`Draft`); then the grasp choice (`_choose_grasps`, most of the time: station builds, operation
checks, witness drops) accepts the try or not. `scene_drafts` replays the tries' draws without
the grasp choice, so the layouts can be checked in seconds instead of minutes.

What reproduces and what does not (measured when these tests were written):
- bench_23 regenerates to its committed YAML exactly (the table's `size_m` is now written too;
  it is the default, so the content is the same).
- bench_00's layout is the committed one: its 14th try places hammer_05, mug_09 and box_08 where
  the YAML has them (hammer and box to 1e-9 m; mug_09 rests 4.6e-5 m / 0.016 deg from the committed
  pose, as it does in every committed scene holding mug_09: its upright drop in PyBullet no longer
  lands exactly where it did). Its target grasp does not reproduce: the committed one is among
  the try's candidates, but the 27th with the centre of mass near the finger axis, and the
  generator now tries the first 24 (`SceneGenConfig.max_grasps_checked`) and accepts the 9th. The
  committed scenes were made by an earlier version of the grasp choice; they are kept (the
  benchmark's figures are on them), so full regeneration of bench_00 is an expected failure below.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from regrasp_tamp.bench import scene_gen
from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR, BENCH_SEED
from regrasp_tamp.errors import RegraspError
from regrasp_tamp.gripper import axis_distance, grasps_match
from regrasp_tamp.scene import Scene

CONFIG = scene_gen.SceneGenConfig()
# Poses the committed YAML has (9 decimals) against the replayed draws: 0.1 mm and 0.05 deg hold
# mug_09's changed drop (4.6e-5 m, 0.016 deg); a changed draw moves an object by centimetres.
POSE_TOL_M, POSE_TOL_DEG = 1e-4, 0.05


def committed(index: int) -> Scene:
    return Scene.from_yaml(BENCH_SCENES_DIR / f"bench_{index:02d}.yaml")


def same_grasp(a, b) -> bool:
    return grasps_match(a, b, position_tol_m=1e-6, angle_tol_deg=1e-4)


def pose_error(X_a: np.ndarray, X_b: np.ndarray) -> tuple[float, float]:
    turn = Rotation.from_matrix(X_a[:3, :3].T @ X_b[:3, :3]).magnitude()
    return float(np.linalg.norm(X_a[:3, 3] - X_b[:3, 3])), float(np.degrees(turn))


def resting(scene: Scene) -> list:
    return [o for o in scene.objects if o.X_WO is not None]


def layout_draft(index: int) -> tuple[Scene, scene_gen.Draft, int]:
    """The committed scene and the first replayed draft with its target, start and resting assets."""
    scene = committed(index)
    assets = [(o.name, o.asset) for o in resting(scene)]
    for k, draft in enumerate(scene_gen.scene_drafts(index, BENCH_SEED, CONFIG)):
        if (draft.target, draft.held, [(e.name, e.asset) for e in draft.entries]) == (
                scene.object("target").asset, scene.held_object is not None, assets):
            return scene, draft, k
    pytest.fail(f"no try of bench_{index:02d} places {assets} (held target: {scene.held_object is not None})")


@pytest.fixture(scope="module")
def bench_00():
    return layout_draft(0)


def assert_layout(scene: Scene, draft: scene_gen.Draft) -> None:
    for planned, entry in zip(resting(scene), draft.entries):
        d_m, d_deg = pose_error(planned.X_WO, entry.X_WO)
        assert d_m <= POSE_TOL_M and d_deg <= POSE_TOL_DEG, (planned.name, d_m, d_deg)
    assert set(draft.placed) == {o.name for o in resting(scene)}


def test_bench_00_layout_is_the_committed_one(bench_00):
    scene, draft, k = bench_00
    assert [o.asset for o in scene.objects] == ["hammer_05", "mug_09", "box_08"] and not draft.held
    assert_layout(scene, draft)
    # The replayed draws are the generator's: the hammer and the box to the YAML's 9 decimals.
    for name in ("target", "box_2"):
        assert pose_error(scene.object(name).X_WO, draft.placed[name][1])[0] < 1e-8, name
    assert k == 13  # the 14th try's, the one `generate_scene(0, BENCH_SEED)` accepts today too


def test_bench_01_layout_is_the_committed_one():
    scene, draft, _ = layout_draft(1)
    assert_layout(scene, draft)


def test_bench_00_committed_target_grasp_meets_the_generators_criteria(bench_00):
    """The committed target grasp is one of the try's candidates, holds the hammer near its centre
    of mass, is not achievable where the hammer lies (a regrasp is needed), and is a valid grasping
    operation at one of the resting poses the generator drops the hammer into for this try; and
    the hammer can be picked where it lies from what the cameras see."""
    from regrasp_tamp.manip.collision import CollisionWorld
    from regrasp_tamp.manip.operations import OperationChecker

    scene, draft, _ = bench_00
    grasp = scene.target_grasp
    assert any(same_grasp(g, grasp) for g in draft.candidates)
    assert axis_distance(grasp, scene_gen.get_asset(draft.target).p_OScm) <= CONFIG.max_com_offset_m
    checker = OperationChecker(CollisionWorld(scene))
    assert not checker.check_grasp("target", grasp).success
    witnesses = scene_gen._witness_poses(draft.target, draft.placed, draft.rng(), CONFIG.witness_drops)
    assert len(witnesses) >= CONFIG.witness_drops // 2
    assert any(scene_gen._valid_at(checker, grasp, X_WO) for _, X_WO in witnesses)
    assert scene_gen._pickable_as_perceived(scene, checker)


@pytest.mark.xfail(strict=True, reason="bench_00 was committed by an earlier grasp choice: its target grasp is the "
                   "27th candidate near the centre of mass, the generator tries the first 24 (and accepts the 9th), "
                   "so regenerating bench_00 gives another target grasp (its layout is reproduced, above)")
def test_bench_00_committed_target_grasp_is_among_those_the_generator_tries(bench_00):
    scene, draft, _ = bench_00
    tried = scene_gen._grasps_checked(draft.target, list(draft.candidates), CONFIG)
    assert any(same_grasp(g, scene.target_grasp) for g in tried)


def test_regenerating_bench_23_reproduces_the_committed_yaml(tmp_path):
    path = tmp_path / "bench_23.yaml"
    path.write_text(scene_gen.generate_scene(23, seed=BENCH_SEED).to_yaml())
    # Both read from YAML (9 decimals) and written by today's writer (which adds the table's size).
    assert Scene.from_yaml(path).to_yaml() == committed(23).to_yaml()


def test_the_same_index_and_seed_give_the_same_scene():
    """bench_20 (the target starts in the gripper): generated twice in one process (the physics
    world shared and its history different) the scenes are the same; the layout is the committed
    one (its held and target grasps are not: an earlier grasp choice made them, see above)."""
    first = scene_gen.generate_scene(20, seed=BENCH_SEED)
    second = scene_gen.generate_scene(20, seed=BENCH_SEED)
    assert first.to_yaml() == second.to_yaml()
    scene = committed(20)
    assert first.held_object is not None and first.held_object.asset == scene.held_object.asset
    assert [(o.name, o.asset) for o in first.objects] == [(o.name, o.asset) for o in scene.objects]
    for mine, theirs in zip(resting(first), resting(scene)):
        assert pose_error(mine.X_WO, theirs.X_WO)[0] < 1e-8, mine.name


def test_a_scene_that_cannot_be_generated_is_an_error_naming_it_and_the_seed():
    with pytest.raises(RegraspError, match=r"benchmark scene 7 with scene_gen seed 5: none of its 0 tries"):
        scene_gen.generate_scene(7, 5, scene_gen.SceneGenConfig(max_tries=0))
