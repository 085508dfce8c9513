"""Dense collision checks of joint-space paths: how far a joint step can move any robot point
(`compute_sweep_radii`), and the first colliding configuration of a densely sampled path with few
queries (`first_collision_certified`)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from pydrake.planning import RobotClearance, SceneGraphCollisionChecker

from regrasp_tamp.gripper import GRIPPER_MAX_OPENING_M
from regrasp_tamp.manip.held_shapes import shape_points
from regrasp_tamp.sim.robot import ARM_JOINTS


def compute_sweep_radii(checker: SceneGraphCollisionChecker, arm, gripper, gripper_base,
                        held_vertices_B: np.ndarray | None) -> np.ndarray:
    """`CollisionWorld.sweep_radii` (see there) from the checker's collision geometry: the `arm` and
    `gripper` model instances, and the held object's vertices in the frame of the `gripper_base` body
    (None: the hand is empty)."""
    plant = checker.plant()
    inspector = checker.model().scene_graph().model_inspector()
    joints = [plant.GetJointByName(j, arm) for j in ARM_JOINTS]
    chain = [j.child_body() for j in joints]
    context = plant.CreateDefaultContext()
    robot_bodies = [plant.get_body(b) for m in (arm, gripper) for b in plant.GetBodyIndices(m)]
    static = {int(b.index()) for b in plant.GetBodiesWeldedTo(joints[0].parent_body())}
    distal = [b for b in robot_bodies if b not in chain and int(b.index()) not in static]
    rho, link = np.zeros(6), np.zeros(6)
    for i, joint in enumerate(joints):
        origin_B = joint.frame_on_child().GetFixedPoseInBodyFrame().translation()
        bodies = [chain[i]] + (distal if i == 5 else [])
        points = []
        for opening in (0.0, GRIPPER_MAX_OPENING_M):
            plant.SetPositions(context, gripper, np.full(2, opening / 2))
            for body in bodies:
                X_CB = plant.CalcRelativeTransform(context, chain[i].body_frame(), body.body_frame()).GetAsMatrix4()
                for g in plant.GetCollisionGeometriesForBody(body):
                    X_BGeo = inspector.GetPoseInFrame(g).GetAsMatrix4()
                    pts = shape_points(inspector.GetShape(g))
                    points.append(pts @ (X_CB @ X_BGeo)[:3, :3].T + (X_CB @ X_BGeo)[:3, 3])
            if i == 5 and held_vertices_B is not None:
                X_CB = plant.CalcRelativeTransform(context, chain[i].body_frame(), gripper_base.body_frame())
                X_CB = X_CB.GetAsMatrix4()
                points.append(held_vertices_B @ X_CB[:3, :3].T + X_CB[:3, 3])
        rho[i] = np.max(np.linalg.norm(np.concatenate(points) - origin_B, axis=1))
        if i < 5:
            next_B = joints[i + 1].frame_on_parent().GetFixedPoseInBodyFrame().translation()
            link[i] = np.linalg.norm(next_B - origin_B)
    radii = np.zeros(6)
    radii[5] = rho[5]
    for i in range(4, -1, -1):
        radii[i] = max(rho[i], link[i] + radii[i + 1])
    return radii


def first_collision_certified(qs: np.ndarray, is_free: Callable[[np.ndarray], bool],
                              clearance: Callable[[np.ndarray, float], RobotClearance], sweep_radii: np.ndarray,
                              chain_depths: np.ndarray, influence_m: float = 0.05) -> int | None:
    """The index of the first row of qs (arm configurations) that `is_free` says collides, or None,
    with fewer queries than one per row (conservative advancement).

    At a checked row k, `clearance(q, influence_m)` gives the distance d of every robot body pair
    (robot-environment and robot-robot) within `influence_m`; `chain_depths[body]`: how many arm
    joints lie between the body and the world. A later row j is certified free without a query
    while, for every such pair, the joints between its two bodies move its points by less than d
    (bound: sum over those joints of r_i |q_j,i - q_k,i|, r = `sweep_radii`) and all joints
    together by less than `influence_m`; rows that are not certified are queried.
    """
    qs = np.asarray(qs, float)
    n = len(qs)
    if n == 0:
        return None
    travel = np.vstack([np.zeros(6), np.cumsum(np.abs(np.diff(qs, axis=0)), axis=0)]) * sweep_radii
    # cumulative[lo][hi]: how far points move through joints lo+1..hi (1-based), row by row
    cumulative = {(lo, hi): travel[:, lo:hi].sum(axis=1) for lo in range(7) for hi in range(lo + 1, 7)}
    k = 0
    while k < n:
        if not is_free(qs[k]):
            return k
        near = clearance(qs[k], influence_m)
        whole = cumulative[0, 6]
        reach = int(np.searchsorted(whole, whole[k] + influence_m, side="left"))
        depth = chain_depths
        for a, b, d in zip(near.robot_indices(), near.other_indices(), near.distances()):
            lo, hi = sorted((depth[int(a)], depth[int(b)]))
            if lo < hi:  # bodies with no joint between them never move relative to each other
                pair = cumulative[lo, hi]
                reach = min(reach, int(np.searchsorted(pair, pair[k] + d, side="left")))
        k = max(reach, k + 1)
    return None


__all__ = ["compute_sweep_radii", "first_collision_certified"]
