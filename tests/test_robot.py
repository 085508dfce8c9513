"""The arm is a real UR5: forward kinematics against the published DH parameters, limits, gripper."""

import numpy as np
import pytest

from regrasp_tamp.scene import Scene
from regrasp_tamp.sim.robot import ARM_JOINTS, JOINT_VELOCITY_LIMIT_RAD_S, ur5_dh_forward_kinematics
from regrasp_tamp.sim.station import StationConfig, build_station


@pytest.fixture(scope="module")
def station(tabletop_path):
    return build_station(Scene.from_yaml(tabletop_path), StationConfig(cameras=False))


def test_forward_kinematics_matches_published_ur5_parameters(station):
    plant = station.plant
    context = plant.CreateDefaultContext()
    base, tool0 = plant.GetFrameByName("base", station.arm), plant.GetFrameByName("tool0", station.arm)
    rng = np.random.default_rng(0)
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, 6)
        plant.SetPositions(context, station.arm, q)
        X_drake = plant.CalcRelativeTransform(context, base, tool0).GetAsMatrix4()
        np.testing.assert_allclose(X_drake, ur5_dh_forward_kinematics(q), atol=1e-6)


def test_tool_position_at_zero_configuration(station):
    plant = station.plant
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, station.arm, np.zeros(6))
    p = plant.CalcRelativeTransform(context, plant.GetFrameByName("base_link", station.arm),
                                    plant.GetFrameByName("tool0", station.arm)).translation()
    # (-(a2 + a3), d4 + d6, d1 - d5) of the UR5 in the ROS base_link frame.
    np.testing.assert_allclose(p, [0.81725, 0.19145, 0.089159 - 0.09465], atol=1e-6)


def test_joint_names_and_manual_limits(station):
    plant = station.plant
    joints = [plant.GetJointByName(name, station.arm) for name in ARM_JOINTS]
    for joint in joints:
        np.testing.assert_allclose(joint.position_upper_limits(), [2 * np.pi])
        np.testing.assert_allclose(joint.position_lower_limits(), [-2 * np.pi])
        np.testing.assert_allclose(joint.velocity_upper_limits(), [JOINT_VELOCITY_LIMIT_RAD_S])
    assert plant.num_actuators(station.arm) == 6


def test_gripper_has_two_prismatic_fingers_with_85mm_stroke(station):
    plant = station.plant
    fingers = [plant.GetJointByName(n, station.gripper) for n in ("left_finger_joint", "right_finger_joint")]
    assert all(j.type_name() == "prismatic" for j in fingers)
    assert sum(j.position_upper_limits()[0] - j.position_lower_limits()[0] for j in fingers) == pytest.approx(0.085)
    context = plant.CreateDefaultContext()
    for opening in (0.0, 0.04, 0.085):
        for j in fingers:
            j.set_translation(context, opening / 2)
        p_left = plant.GetBodyByName("left_finger", station.gripper).EvalPoseInWorld(context).translation()
        p_right = plant.GetBodyByName("right_finger", station.gripper).EvalPoseInWorld(context).translation()
        assert np.linalg.norm(p_left - p_right) == pytest.approx(opening, abs=1e-9)
