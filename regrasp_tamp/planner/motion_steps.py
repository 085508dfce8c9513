"""Turn certified grasping and placement operations into time-parameterised pick and place steps.

A pick: transit (empty hand, open) to the pre-grasp, straight approach, close, straight lift.
A place: transfer (object in hand) to the pre-place, straight descent, open, straight retreat.
With the object in the hand (lift, transfer, descent) the arm keeps to `MotionConfig.carrying()`,
and the transfer keeps the palm and the object `carry_clearance_m` from everything else where it
can (the object may sit a few degrees off its planned grasp: a long tool's tip then hangs lower).
The straight segments were checked densely when the operations were certified; transit and
transfer come from the motion planner, which re-checks every trajectory densely before use.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from regrasp_tamp.manip.collision import CollisionWorld, HeldObject
from regrasp_tamp.manip.motion import MotionConfig, plan_motion, time_parameterize
from regrasp_tamp.manip.operations import GraspOperation, OperationChecker, PlaceOperation
from regrasp_tamp.plan import Step, Trajectory
from regrasp_tamp.scene import Grasp

FINGER_TIME_S = 0.6
PADDED_TRANSFER_TIME_S = 1.0  # RRT-Connect's budget for a transfer with the clearance margin, before one without


def _hold(q: np.ndarray, opening_from: float, opening_to: float) -> Trajectory:
    """The arm still at q while the fingers move from one opening to another."""
    return Trajectory(np.array([0.0, FINGER_TIME_S]), np.stack([q, q]), np.array([opening_from, opening_to]))


class MotionSteps:
    def __init__(self, world: CollisionWorld, checker: OperationChecker, timer, time_limit_s: float):
        self.world, self.checker, self.timer = world, checker, timer
        self.config = MotionConfig(planning_time_s=time_limit_s)
        self.failures: list[str] = []

    def _free(self, q_a: np.ndarray, q_b: np.ndarray, opening: float, config: MotionConfig) -> Trajectory | None:
        """A planned, densely re-checked motion in the world's current state."""
        with self.timer.time("motion"):
            result = plan_motion(self.world, q_a, q_b, config)
        if not result.success:
            self.failures.append(result.message)
            return None
        return self._sampled(result.trajectory, opening)

    def _line(self, qs: list[np.ndarray], opening: float, config: MotionConfig) -> Trajectory:
        """Timing of a straight joint segment that the operation checks already certified."""
        with self.timer.time("motion"):
            trajectory = time_parameterize(np.array(qs), config, smooth=False)
        if trajectory is None:  # Toppra failed on a plain segment: fall back to a slow constant speed
            qs = np.array(qs)
            duration = max(0.5, float(np.abs(qs[-1] - qs[0]).max()) / (0.25 * config.velocity_limit_rad_s))
            return Trajectory(np.array([0.0, duration]), qs[[0, -1]], np.full(2, opening))
        return self._sampled(trajectory, opening)

    @staticmethod
    def _sampled(trajectory, opening: float, dt: float = 0.05) -> Trajectory:
        """Sample a Drake trajectory of arm positions at `dt` (and its end)."""
        t0, t1 = trajectory.start_time(), trajectory.end_time()
        times = np.unique(np.append(np.arange(t0, t1, dt), t1))
        q = np.array([trajectory.value(t).ravel() for t in times])
        return Trajectory(times - t0, q, np.full(len(times), opening))

    def pick_step(self, q_from: np.ndarray, op: GraspOperation, poses: dict[str, np.ndarray],
                  q_rejoin: np.ndarray | None = None) -> Step | None:
        """With `q_rejoin`, the lift goes on, object in hand, to that configuration (where a plan's
        later steps start: see `closed_loop.reaimed`)."""
        world = self.world
        with world.scoped():
            world.set_held(None)
            world.set_arrangement(poses)
            world.set_gripper_opening(op.approach_opening_m)
            transit = self._free(q_from, op.q_pregrasp, op.approach_opening_m, self.config)
            if transit is None:
                return None
            approach = self._line([op.q_pregrasp, op.q_grasp], op.approach_opening_m, self.config)
        close = _hold(op.q_grasp, op.approach_opening_m, op.grasp.width)
        parts = [transit, approach, close, self._line([op.q_grasp, op.q_lift], op.grasp.width, self.config.carrying())]
        if q_rejoin is not None:
            with world.scoped():
                world.set_arrangement({n: X for n, X in poses.items() if n != op.object_name})
                world.set_held(HeldObject(op.object_name, op.grasp))
                rejoin = self._free(op.q_lift, q_rejoin, op.grasp.width, self.config.carrying())
            if rejoin is None:
                return None
            parts.append(rejoin)
        return Step("pick", op.object_name, op.grasp, op.X_WO, Trajectory.concatenate(parts))

    def place_step(self, q_from: np.ndarray, op: PlaceOperation, grasp: Grasp, poses: dict[str, np.ndarray],
                   support: str) -> Step | None:
        """`poses`: the resting objects' (any pose of the held object among them is ignored)."""
        world = self.world
        with world.scoped():
            world.set_arrangement({n: X for n, X in poses.items() if n != op.object_name})
            world.set_held(HeldObject(op.object_name, grasp))
            padded_try = replace(self.config.carrying(),
                                 planning_time_s=min(self.config.planning_time_s, PADDED_TRANSFER_TIME_S))
            with world.padded(self.config.carry_clearance_m):
                transfer = self._free(q_from, op.q_preplace, grasp.width, padded_try)
            if transfer is None:  # e.g. the lift ends closer than that to a support: without the margin
                transfer = self._free(q_from, op.q_preplace, grasp.width, self.config.carrying())
            if transfer is None:
                return None
        descent = self._line([op.q_preplace, op.q_place], grasp.width, self.config.carrying())
        release = _hold(op.q_place, grasp.width, op.release_opening_m)
        retreat = self._line([op.q_place, op.q_retreat], op.release_opening_m, self.config)
        return Step("place", op.object_name, grasp, op.X_WO,
                    Trajectory.concatenate([transfer, descent, release, retreat]), support)
