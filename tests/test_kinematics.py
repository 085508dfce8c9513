"""UR5 IK (closed form + Drake InverseKinematics/SNOPT), typed failures, and the collision world."""

import json

import numpy as np
import pytest

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.gripper import GRIPPER_MAX_OPENING_M
from regrasp_tamp.manip.collision import CollisionWorld, HeldObject
from regrasp_tamp.manip.held_shapes import held_object_hulls
from regrasp_tamp.manip.kinematics import (
    PLANNING_Q_LOWER,
    PLANNING_Q_UPPER,
    ArmIK,
    IkFailure,
    pose_error,
    ur5_analytic_ik,
    ur5_analytic_ik_batch,
    wrap_into_box,
)
from regrasp_tamp.scene import Scene
from regrasp_tamp.sim.robot import HOME_Q, ur5_dh_forward_kinematics


@pytest.fixture(scope="module")
def world(tabletop_path):
    return CollisionWorld(Scene.from_yaml(tabletop_path))


@pytest.fixture(scope="module")
def ik(world):
    return ArmIK(world)


def drake_X_WG(world, q):
    plant = world.plant
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, world.full_q(q))
    return plant.CalcRelativeTransform(context, plant.world_frame(),
                                       plant.GetFrameByName("grasp_frame", world.gripper)).GetAsMatrix4()


def test_closed_form_ik_inverts_the_dh_model():
    rng = np.random.default_rng(0)
    for _ in range(200):
        q = rng.uniform(-np.pi, np.pi, 6)
        X = ur5_dh_forward_kinematics(q)
        solutions = ur5_analytic_ik(X)
        assert 1 <= len(solutions) <= 8
        for s in solutions:
            np.testing.assert_allclose(ur5_dh_forward_kinematics(s), X, atol=1e-9)
        wrapped = (solutions - q + np.pi) % (2 * np.pi) - np.pi
        assert np.abs(wrapped).max(axis=1).min() < 1e-7  # q itself is one of them
    far = np.eye(4)
    far[:3, 3] = [2.0, 0.0, 0.0]
    assert len(ur5_analytic_ik(far)) == 0


def test_closed_form_ik_of_many_poses_at_once_gives_each_poses_solutions():
    """`ur5_analytic_ik_batch` keeps each pose's branches apart: per pose, the valid rows are that
    pose's solutions in the same order, unreachable poses have none."""
    rng = np.random.default_rng(1)
    X = ur5_dh_forward_kinematics(rng.uniform(-np.pi, np.pi, (40, 6)))
    X[::7, :3, 3] = [2.0, 0.0, 0.0]  # out of reach
    q, valid = ur5_analytic_ik_batch(X)
    assert q.shape == (40, 8, 6) and valid.shape == (40, 8)
    assert not valid[::7].any() and valid[1:7].any(axis=1).all()
    for X_k, q_k, valid_k in zip(X, q, valid):
        np.testing.assert_allclose(q_k[valid_k], ur5_analytic_ik(X_k), atol=1e-12)
        np.testing.assert_allclose(ur5_dh_forward_kinematics(q_k[valid_k]), np.broadcast_to(X_k, (valid_k.sum(), 4, 4)),
                                   atol=1e-9)


def test_analytic_solutions_of_many_poses_match_one_at_a_time(world, ik):
    rng = np.random.default_rng(2)
    X_WGs = np.array([world.X_WG(q) for q in rng.uniform(PLANNING_Q_LOWER, PLANNING_Q_UPPER, (12, 6))])
    batch = ik.analytic_solutions_batch(X_WGs, HOME_Q)
    assert sum(len(b) for b in batch) > 12
    for X_WG, solutions in zip(X_WGs, batch):
        single = ik.analytic_solutions(X_WG, HOME_Q)
        np.testing.assert_allclose(solutions, single, atol=1e-12)
        for q in solutions:
            assert pose_error(world.X_WG(q), X_WG)[0] < 1e-6


def random_free_configurations(world, n, seed=0):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        q = rng.uniform(PLANNING_Q_LOWER, PLANNING_Q_UPPER)
        if world.X_WG(q)[2, 3] > 0.03 and world.clearance_m(q) > 0.01:
            out.append(q)
    return np.array(out)


def test_ik_of_fk_recovers_the_pose_within_1mm(world, ik):
    for q in random_free_configurations(world, 20):
        X_WG = drake_X_WG(world, q)
        np.testing.assert_allclose(world.X_WG(q), X_WG, atol=1e-9)  # DH model == Drake plant
        result = ik.solve(X_WG, q_ref=np.asarray(HOME_Q))
        assert result.success, result.message
        position, angle = pose_error(drake_X_WG(world, result.q), X_WG)  # checked on the Drake plant
        assert position < 1e-3 and angle < 1e-2
        assert np.all(result.q >= PLANNING_Q_LOWER) and np.all(result.q <= PLANNING_Q_UPPER)
        assert world.is_collision_free(result.q) and result.clearance_m >= ik.config.min_distance_m - 1e-6


def test_ik_without_closed_form_seeds_still_uses_snopt(world):
    """The optimizer alone (random seeds) solves easy targets; the closed form is only a seed."""
    class NoSeeds(ArmIK):
        def analytic_solutions(self, X_WG, q_ref=None):
            return np.zeros((0, 6))

    ik = NoSeeds(world)
    solved = 0
    for q in random_free_configurations(world, 5, seed=3):
        result = ik.solve(world.X_WG(q), seeds=q[None, :] + 0.05)
        solved += result.success
        if result.success:
            assert pose_error(world.X_WG(result.q), world.X_WG(q))[0] < 1e-3
    assert solved == 5


def test_typed_ik_failures(world, ik):
    far = np.eye(4)
    far[:3, 3] = [1.5, 0.0, 0.3]
    result = ik.solve(far)
    assert result.failure is IkFailure.UNREACHABLE and result.q is None and not result.success
    inside_table = np.diag([1.0, -1.0, -1.0, 1.0])  # pointing down, G 3 cm below the table top
    inside_table[:3, 3] = [0.45, 0.0, -0.03]
    result = ik.solve(inside_table)
    assert result.failure is IkFailure.IN_COLLISION and "table_top" in result.message
    assert ik.solve(inside_table, check_collision=False).success  # reachable, only in collision


def test_held_object_moves_with_the_gripper(world):
    """A held spoon collides with another object where the empty gripper does not."""
    grasp = Scene.from_yaml(world.scene.source.replace("tabletop", "teaser")).object("spoon").grasp
    X_WB = world.object_pose("bowl")
    found = None
    with world.scoped():
        for dx in np.linspace(-0.25, -0.05, 21):
            X_WG = np.diag([1.0, -1.0, -1.0, 1.0])
            X_WG[:3, 3] = X_WB[:3, 3] + [dx, 0.0, 0.05]
            for q in ArmIK(world).analytic_solutions(X_WG):
                world.set_held(None)
                world.set_gripper_opening(grasp.width)
                free_alone = world.is_collision_free(q)
                world.set_held(HeldObject("spoon", grasp))
                if free_alone and not world.is_collision_free(q):
                    found = q
                    break
            if found is not None:
                break
        assert found is not None
        assert world.gripper_opening_m == pytest.approx(grasp.width)
        contacts = world.contacts(found)
        assert contacts and contacts[0].robot_body == "gripper_base/held spoon"
        assert contacts[0].other_body in ("bowl", "box")
        # the held object's own body is out of the scene, and the hulls cover its pieces
        assert world.object_pose("spoon")[2, 3] < -5.0
        assert len(held_object_hulls(get_asset("spoon_05"))) <= 4
    assert world.held is None and world.gripper_opening_m == pytest.approx(GRIPPER_MAX_OPENING_M)
    assert world.object_pose("spoon")[2, 3] == pytest.approx(0.0)


def test_wrapping_into_the_joint_box_keeps_each_configuration_nearest_the_reference():
    rng = np.random.default_rng(5)
    q = rng.uniform(-4 * np.pi, 4 * np.pi, (200, 6))
    q_ref = rng.uniform(PLANNING_Q_LOWER, PLANNING_Q_UPPER)
    wrapped = wrap_into_box(q, q_ref)
    turns = (wrapped[:, None, :] - q[None, :, :]) / (2 * np.pi)  # whole turns from the row it came from
    source = np.flatnonzero(np.all(np.abs(turns - np.round(turns)) < 1e-9, axis=2).any(axis=0))
    assert len(wrapped) == len(source) > 0
    assert np.all((wrapped >= PLANNING_Q_LOWER) & (wrapped <= PLANNING_Q_UPPER))
    for row in wrapped:  # no other 2-pi equivalent inside the box is nearer q_ref
        for turn in (-1.0, 1.0):
            other = row + 2 * np.pi * turn
            inside = (other >= PLANNING_Q_LOWER) & (other <= PLANNING_Q_UPPER)
            assert np.all(~inside | (np.abs(other - q_ref) >= np.abs(row - q_ref)))
    # joint 2 at pi/2 has no 2-pi equivalent in its range [-pi, 0]: the configuration is dropped
    assert len(wrap_into_box(np.array([[0.0, 0.5 * np.pi, 0, 0, 0, 0]]), np.zeros(6))) == 0


def test_the_held_hulls_cuts_are_kept_on_disk_and_cover_every_part_once(tmp_path, monkeypatch):
    """`_hull_cuts` chooses contiguous groups of the ordered parts once, writes them next to the
    asset's model and reads them back after; the groups cover every part exactly once."""
    from regrasp_tamp.manip import held_shapes

    monkeypatch.setattr(held_shapes, "cache_dir", lambda: tmp_path)
    asset = next(get_asset(name) for name in ("corkscrew_00", "spoon_05") if len(get_asset(name).parts) > 4)
    cuts = held_shapes._hull_cuts(asset, 4)
    [cached] = list(tmp_path.rglob("held_hulls_*.json"))
    assert cached.parent == tmp_path / asset.cache_folder
    assert len(cuts) == 4 and cuts[0][0] == 0 and cuts[-1][1] == len(asset.parts)
    assert all(a[1] == b[0] and a[0] < a[1] for a, b in zip(cuts, cuts[1:]))
    other = [(0, 1), (1, 2), (2, 3), (3, len(asset.parts))]
    cached.write_text(json.dumps(other))
    assert held_shapes._hull_cuts(asset, 4) == other  # read back, not chosen again
