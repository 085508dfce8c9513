"""MeshCat playback of a plan: the robot moving through every step, recorded as an animation.

Kinematic playback (no physics): arm and fingers follow each step's trajectory; a picked object
rides with the gripper from the moment the fingers close on it until they open again.
"""

from __future__ import annotations

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.math import RigidTransform

from regrasp_tamp.gripper import X_OG_from_grasp
from regrasp_tamp.paths import cache_dir
from regrasp_tamp.plan import Plan
from regrasp_tamp.scene import Scene
from regrasp_tamp.sim.robot import ARM_JOINTS
from regrasp_tamp.sim.station import GRIPPER_JOINTS, StationConfig, build_station
from regrasp_tamp.sim.visualization import frame_workspace, record_step_labels

FRAME_DT_S = 1.0 / 30.0


def record_plan(plan: Plan, scene: Scene, meshcat: Meshcat, speedup: float = 1.0) -> float:
    """Record the plan's motions into meshcat's animation, the camera framed on the workspace
    (`frame_workspace`); returns its duration in seconds."""
    frame_workspace(meshcat, scene)
    station = build_station(scene, StationConfig(time_step=0.0, cameras=False), meshcat=meshcat)
    plant, diagram = station.plant, station.diagram
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    arm = [plant.GetJointByName(j, station.arm) for j in ARM_JOINTS]
    fingers = [plant.GetJointByName(j, station.gripper) for j in GRIPPER_JOINTS]
    G = station.grasp_frame()
    held = scene.held_object
    holding = (held.name, held.grasp) if held is not None else None

    meshcat.StartRecording(frames_per_second=1.0 / FRAME_DT_S, set_visualizations_while_recording=False)
    t_global = 0.0
    starts = []
    diagram.ForcedPublish(context)
    for step in plan.steps:
        starts.append(t_global)
        trajectory = step.trajectory
        times = np.arange(0.0, trajectory.duration + 1e-9, FRAME_DT_S * speedup)
        for t in np.append(times, trajectory.duration):
            q = np.array([np.interp(t, trajectory.times, trajectory.q[:, j]) for j in range(6)])
            opening = float(np.interp(t, trajectory.times, trajectory.opening))
            for joint, value in zip(arm, q):
                joint.set_angle(plant_context, value)
            for joint in fingers:
                joint.set_translation(plant_context, opening / 2)
            closed = opening <= step.grasp.width + 1e-4
            if step.kind == "pick" and closed:
                holding = (step.object_name, step.grasp)
            if step.kind == "place" and not closed and holding is not None:
                plant.SetFreeBodyPose(plant_context, station.object_body(step.object_name), RigidTransform(step.X_WO))
                holding = None
            if holding is not None:
                X_WG = G.CalcPoseInWorld(plant_context).GetAsMatrix4()
                X_WO = X_WG @ np.linalg.inv(X_OG_from_grasp(holding[1]))
                plant.SetFreeBodyPose(plant_context, station.object_body(holding[0]), RigidTransform(X_WO))
            context.SetTime(t_global + t / speedup)
            diagram.ForcedPublish(context)
        t_global += trajectory.duration / speedup
    record_step_labels(meshcat, plan.step_labels(), starts, t_global, cache_dir() / "labels")
    meshcat.StopRecording()
    meshcat.PublishRecording()
    return t_global
