"""Transit and transfer motions: collision-free at 1 mm, within limits, and typed failures."""

import numpy as np
import pytest

from regrasp_tamp.gripper import GRIPPER_MAX_OPENING_M
from regrasp_tamp.manip.collision import CollisionWorld, HeldObject
from regrasp_tamp.manip.kinematics import PLANNING_Q_UPPER, ArmIK
from regrasp_tamp.manip.motion import (
    MotionConfig,
    MotionFailure,
    plan_to_pose,
    plan_transfer,
    plan_transit,
    recheck_trajectory,
    time_parameterize,
)
from regrasp_tamp.scene import Scene
from regrasp_tamp.sim.robot import JOINT_VELOCITY_LIMIT_RAD_S


def down(x, y, z):
    """G pointing straight down (approach -z_W) at (x, y, z)."""
    X = np.diag([1.0, -1.0, -1.0, 1.0])
    X[:3, 3] = [x, y, z]
    return X


@pytest.fixture(scope="module")
def setup(teaser_path):
    scene = Scene.from_yaml(teaser_path)  # the spoon starts in the hand, the mug on the table
    world = CollisionWorld(scene)
    held = HeldObject("spoon", scene.object("spoon").grasp)
    world.set_held(None)
    world.set_gripper_opening(GRIPPER_MAX_OPENING_M)  # the state plan_transit plans in
    ik = ArmIK(world)
    p = world.object_pose("mug")[:3, 3]
    sides = [ik.solve(down(p[0], p[1] + dy, 0.06)).q for dy in (-0.15, 0.15)]  # low, on either side of the mug
    return world, ik, held, sides


def samples_1mm(world, trajectory):
    """Configurations along q(t), refined until no robot point moves more than 1 mm between two."""
    times = np.linspace(trajectory.start_time(), trajectory.end_time(), 200)
    for _ in range(6):
        qs = trajectory.vector_values(times).T
        steps = np.abs(np.diff(qs, axis=0)) @ world.sweep_radii()
        if steps.max() <= 1e-3:
            return times, qs
        pieces = np.ceil(steps / 1e-3).astype(int) + 1
        times = np.concatenate([np.linspace(t0, t1, n, endpoint=False) for t0, t1, n in
                                zip(times[:-1], times[1:], pieces)] + [times[-1:]])
    raise AssertionError("could not sample at 1 mm")


def test_transit_around_the_mug_never_collides(setup):
    world, _, _, (a, b) = setup
    straight = world.segment_samples(a, b)
    assert world.first_collision(straight) is not None  # the direct move goes through the mug
    plan = plan_transit(world, a, b)
    assert plan.success, plan.message
    times, qs = samples_1mm(world, plan.trajectory)
    assert world.are_collision_free(qs).all()  # every configuration, one check each
    np.testing.assert_allclose(qs[0], a, atol=1e-9)
    np.testing.assert_allclose(qs[-1], b, atol=1e-9)
    velocity = plan.trajectory.MakeDerivative(1).vector_values(times)
    assert np.abs(velocity).max() <= JOINT_VELOCITY_LIMIT_RAD_S * (1 + 1e-6)
    assert np.abs(velocity[:, [0, -1]]).max() < 1e-6  # starts and ends at rest
    assert plan.recheck.ok and plan.recheck.max_step_m <= 1e-3 and plan.duration_s > 0


def test_transfer_carries_the_spoon_around_the_mug(setup):
    world, ik, held, _ = setup
    p = world.object_pose("mug")[:3, 3]
    with world.scoped():
        world.set_held(held)
        a, b = (ik.solve(down(p[0] - 0.02, p[1] + dy, 0.12)).q for dy in (-0.17, 0.17))
        plan = plan_transfer(world, a, b, held)
        assert plan.success, plan.message
        assert world.first_collision(samples_1mm(world, plan.trajectory)[1]) is None  # with the spoon attached
    assert world.held is None  # plan_transfer leaves the world as it found it


def test_re_attaching_the_held_grasp_keeps_the_object_on_the_gripper(setup):
    """Setting the same held grasp again leaves its shapes on the gripper (no rebuild of the checker);
    a block that empties the hand, as a grasp screen does, puts them back when it ends."""
    world, ik, held, _ = setup
    p = world.object_pose("mug")[:3, 3]

    def gripper_contacts():
        return sorted(round(c.distance_m, 6) for c in world.contacts(q, 0.1) if c.robot_body.startswith("gripper_base"))

    with world.scoped():
        world.set_held(held)
        q = ik.solve(down(p[0], p[1] + 0.2, 0.09)).q
        attached = gripper_contacts()
        world.set_held(HeldObject(held.name, held.grasp))
        assert gripper_contacts() == attached
        with world.scoped():
            world.set_held(None)
            assert gripper_contacts() != attached
        assert gripper_contacts() == attached


def test_padding_keeps_the_palm_and_a_held_object_off_the_environment(setup):
    world, ik, held, _ = setup
    p = world.object_pose("mug")[:3, 3]
    with world.scoped():
        world.set_held(held)
        q = ik.solve(down(p[0], p[1] + 0.2, 0.09)).q
        gaps = [c.distance_m for c in world.contacts(q, 0.1)
                if c.robot_body.startswith("gripper_base") and c.other_body in ("table_top", "mug")]
        gap = min(gaps)
        assert 0.015 < gap < 0.08 and world.is_collision_free(q)
        with world.padded(gap - 0.01):
            assert world.is_collision_free(q)
        with world.padded(gap + 0.01):
            assert not world.is_collision_free(q)
        assert world.is_collision_free(q)  # the padding is gone after the block


def test_recheck_catches_a_trajectory_through_the_mug(setup):
    world, _, _, (a, b) = setup
    through = time_parameterize(np.array([a, b]), MotionConfig(), smooth=False)
    check = recheck_trajectory(world, through)
    assert not check.ok and check.first_collision_time_s is not None and "mug" in check.message


def test_typed_failures(setup):
    world, ik, _, (a, b) = setup
    in_table = ik.solve(down(0.45, 0.1, -0.02), check_collision=False).q
    assert plan_transit(world, in_table, b).failure is MotionFailure.START_IN_COLLISION
    assert plan_transit(world, a, in_table).failure is MotionFailure.GOAL_IN_COLLISION
    outside = np.array(b)
    outside[1] = PLANNING_Q_UPPER[1] + 0.3  # shoulder lift below the horizontal
    assert plan_transit(world, a, outside).failure is MotionFailure.UNREACHABLE
    assert plan_to_pose(world, ik, a, down(1.6, 0.0, 0.2)).failure is MotionFailure.UNREACHABLE
    rushed = plan_transit(world, a, b, config=MotionConfig(planning_time_s=1e-6))
    assert rushed.failure is MotionFailure.TIMED_OUT and rushed.trajectory is None
