"""Independent dense collision re-check of a whole plan, as stored (the sampled trajectories).

The plan is replayed in a fresh `CollisionWorld`: the hand is empty or holds the object the steps
say, objects rest where the steps put them (or where a pick finds them), the fingers follow the
opening channel. Consecutive samples are joined by straight joint segments sampled so that no
robot point moves more than `step_m`, and every sample must be collision-free. Exempt, as in the
operation checks: the fingers while they close or open on the object, and the held object within
`contact_tolerance_m` (height of the gripper) of where it rests on its support, since it is in
contact there.
"""

from __future__ import annotations

import numpy as np

from regrasp_tamp.manip.collision import CollisionWorld, HeldObject
from regrasp_tamp.manip.operations import OperationConfig
from regrasp_tamp.plan import Plan
from regrasp_tamp.scene import Scene

STEP_M = 0.001


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[start, end) index ranges where mask holds."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(int), [0]])))
    return list(zip(edges[::2], edges[1::2]))


def recheck_plan(plan: Plan, scene: Scene, step_m: float = STEP_M) -> list[str]:
    """Problems found (empty when every trajectory of the plan is collision-free)."""
    world = CollisionWorld(scene)
    tolerance = OperationConfig().contact_tolerance_m
    poses = {o.name: o.X_WO for o in scene.objects if o.X_WO is not None}
    problems = []
    for index, step in enumerate(plan.steps, start=1):
        if step.kind == "pick" and step.object_name in poses:
            poses[step.object_name] = step.X_WO  # where the pick finds it (`PhysicsCertification.aimed_pick`)
        q, opening = step.trajectory.q, step.trajectory.opening
        closed = opening <= step.grasp.width + 1e-4
        fingers_still = np.concatenate([[True], np.abs(np.diff(opening)) <= 1e-9])
        height = np.array([world.X_WG(qi)[2, 3] for qi in q])
        clear_of_support = np.ones(len(q), dtype=bool)
        if closed.any():  # the object touches its support at the first (pick) or last (place) closed sample
            contact = np.flatnonzero(closed)[0 if step.kind == "pick" else -1]
            direction = 1 if step.kind == "pick" else -1
            i = contact
            while 0 <= i < len(q) and closed[i] and height[i] <= height[contact] + tolerance:
                clear_of_support[i] = False  # only the samples next to the contact, not any low sample
                i += direction
        held = HeldObject(step.object_name, step.grasp)
        for mask, in_hand in ((~closed & fingers_still, None), (closed & clear_of_support, held)):
            for start, end in _runs(mask):
                with world.scoped():
                    world.set_held(in_hand)
                    resting = {n: X for n, X in poses.items() if in_hand is None or n != in_hand.name}
                    if in_hand is None and step.kind == "place" and start > np.flatnonzero(closed).max(initial=-1):
                        resting[step.object_name] = step.X_WO  # released
                    world.set_arrangement(resting)
                    if in_hand is None:
                        world.set_gripper_opening(float(opening[start]))
                    samples = world.path_samples(q[start:end], step_m)
                    bad = world.first_collision(samples)
                    if bad is not None:
                        problems.append(f"step {index} ({step.describe()}): collision at sample {bad} of "
                                        f"{len(samples)}: {world.describe_collision(samples[bad])}")
        if step.kind == "pick":
            poses.pop(step.object_name, None)
        else:
            poses[step.object_name] = step.X_WO
    return problems
