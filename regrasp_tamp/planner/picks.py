"""The grasps the search picks and places objects with, and the operations they make at a node.

`GraspFrames`: each object's grasp candidates near its centre of mass (`GraspStream`, filtered on
its model), their gripper frames X_OG, and the cheap from-above test. `Picks`: per node, the
candidates whose screen passes where the object rests, their full grasping operations, and the
(pick, place) pairs that move an object to a placement. Caches are keyed by node id and by the
grasp's values (`grasp_key`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator

import numpy as np

from regrasp_tamp.gripper import X_OG_from_grasp, axis_distance, closes_on_each
from regrasp_tamp.manip.collision import CollisionWorld
from regrasp_tamp.manip.operations import GraspOperation, OperationChecker, PlaceOperation
from regrasp_tamp.plan import Node, Placement
from regrasp_tamp.planner.config import GraspConfig
from regrasp_tamp.planner.graph import hand
from regrasp_tamp.planner.models import ObjectModel
from regrasp_tamp.planner.streams import GraspStream, StageTimer
from regrasp_tamp.scene import Grasp

SCREEN_CHUNK = 8  # grasps screened together at a placement (`usable_picks`): most calls stop within a few


def grasp_key(grasp: Grasp) -> bytes:
    """A stable key of a grasp's values (p, q, d in O)."""
    return np.concatenate([grasp.p_Op, grasp.p_Oq, grasp.d_O]).astype(float).tobytes()


class GraspFrames:
    """Per object, its grasp candidates near the centre of mass of its model; X_OG of any grasp."""

    def __init__(self, config: GraspConfig, stream: GraspStream, models: dict[str, ObjectModel],
                 checker: OperationChecker):
        self.config, self.stream, self.models, self.checker = config, stream, models, checker
        self._X_OG: dict[bytes, np.ndarray] = {}
        self._near_com: dict[str, list[Grasp]] = {}

    def near_com(self, name: str) -> list[Grasp]:
        """`name`'s grasp candidates near its centre of mass, best first (farther out, gravity's lever
        arm turns the object in the fingers), whose fingers close on its model (`closes_on`)."""
        if name not in self._near_com:
            model = self.models[name]
            near = [c.grasp for c in self.stream.candidates(name)
                    if axis_distance(c.grasp, model.p_OScm) <= self.config.max_com_offset_m]
            self._near_com[name] = [g for g, ok in zip(near, closes_on_each(model.mesh, near)) if ok]
        return self._near_com[name]

    def X_OG(self, grasp: Grasp) -> np.ndarray:
        """X_OG of a grasp (cached by its values)."""
        key = grasp_key(grasp)
        if key not in self._X_OG:
            self._X_OG[key] = X_OG_from_grasp(grasp)
        return self._X_OG[key]

    def from_above(self, X_WO: np.ndarray, X_OGs: list[np.ndarray]) -> np.ndarray:
        """Per grasp X_OG, whether it can take the object at X_WO from above: its approach z_G has
        z_W below -`min_approach_down` and the open gripper is clear of the table (no IK)."""
        if not len(X_OGs):
            return np.zeros(0, bool)
        X_WGs = X_WO @ np.asarray(X_OGs)
        return (X_WGs[:, 2, 2] < -self.config.min_approach_down) & ~self.checker.grippers_in_table(X_WGs)


# (node, mover, X_WO of the mover, its near-centre-of-mass grasps, the indices already taken) -> more
# indices to screen: the target's grasps that turn it over or bridge it to a goal (`RegraspSearch`).
ExtraGrasps = Callable[[Node, str, np.ndarray, list[Grasp], list[int]], list[int]]


class Picks:
    """The picks and (pick, place) pairs of one search, per node."""

    def __init__(self, config: GraspConfig, frames: GraspFrames, world: CollisionWorld, checker: OperationChecker,
                 timer: StageTimer, deadline: float, extra_grasps: ExtraGrasps):
        self.config, self.frames, self.world, self.checker = config, frames, world, checker
        self.timer, self.deadline, self.extra_grasps = timer, deadline, extra_grasps
        self._pick_grasps: dict[tuple[int, str], list[Grasp]] = {}
        self._picks: dict[tuple[int, str, int], GraspOperation | None] = {}

    def pick_grasps(self, node: Node, mover: str) -> list[Grasp]:
        """The mover's grasp candidates near its centre of mass whose cheap screen passes where it
        rests at this node, the best `per_edge` and the `extra_grasps` (computed once per node; the
        full checks wait for `pick`)."""
        key = (node.id, mover)
        if key not in self._pick_grasps:
            with self.timer.time("edges"), self.world.at(node.poses, hand(node)):
                X_WO = node.poses[mover]
                grasps = self.frames.near_com(mover)
                order = list(range(min(len(grasps), self.config.per_edge)))
                order += self.extra_grasps(node, mover, X_WO, grasps, order)
                fails = self.checker.screen_grasps(mover, [grasps[k] for k in order], [X_WO] * len(order))
                self._pick_grasps[key] = [grasps[k] for k, fail in zip(order, fails) if fail is None]
        return self._pick_grasps[key]

    def pick(self, node: Node, mover: str, k: int) -> GraspOperation | None:
        """The full grasping operation of `pick_grasps(node, mover)[k]` if it is valid (cached)."""
        key = (node.id, mover, k)
        if key not in self._picks:
            with self.timer.time("edges"), self.world.at(node.poses, hand(node)):
                op = self.checker.check_grasp(mover, self.pick_grasps(node, mover)[k], X_WO=node.poses[mover])
            self._picks[key] = op if op.success else None
        return self._picks[key]

    def graspable_at(self, node: Node, mover: str, X_WO: np.ndarray) -> bool:
        """Necessary test for an edge to X_WO, before its physics check: the held grasp passes the
        cheap `screen_grasp` there, or one of the mover's `pick_grasps` does and is a valid `pick`."""
        if node.held == mover:
            with self.timer.time("edges"), self.world.at(node.poses, hand(node, empty=True)):
                return self.checker.screen_grasp(mover, node.held_grasp, X_WO) is None
        return any(True for _ in self.usable_picks(node, mover, X_WO))

    def usable_picks(self, node: Node, mover: str, X_WO: np.ndarray) -> Iterator[GraspOperation]:
        """The valid picks at this node whose grasp passes the placing screen at X_WO too, in order
        (the table test first, for all of them at once: it rejects most, at a fraction of the
        screen's cost; then the screens, `SCREEN_CHUNK` grasps per batch)."""
        grasps = self.pick_grasps(node, mover)
        if not grasps:
            return
        with self.timer.time("edges"):
            X_OGs = np.array([self.frames.X_OG(g) for g in grasps])
            clear = np.flatnonzero(~self.checker.grippers_in_table(X_WO @ X_OGs))
        for start in range(0, len(clear), SCREEN_CHUNK):
            if time.perf_counter() > self.deadline:
                return
            ks = clear[start:start + SCREEN_CHUNK]
            with self.timer.time("edges"), self.world.at(node.poses, hand(node)):
                fails = self.checker.screen_grasps(mover, [grasps[k] for k in ks], [X_WO] * len(ks), placing=True)
            for k, fail in zip(ks, fails):
                pick = self.pick(node, mover, int(k)) if fail is None else None
                if pick is not None:
                    yield pick

    def make_edge(self, node: Node, mover: str, placement: Placement
                  ) -> tuple[GraspOperation | None, PlaceOperation] | None:
        """A valid (pick, place) pair moving `mover` to `placement` (pick None: it is in the hand), or
        None. Picks are checked in full only for grasps whose screen passes at the placement too."""
        if node.held == mover:
            with self.timer.time("edges"), self.world.at(node.poses, hand(node)):
                place = self.checker.check_place(mover, node.held_grasp, placement.X_WO)
            return (None, place) if place.success else None
        for pick in self.usable_picks(node, mover, placement.X_WO):
            with self.timer.time("edges"), self.world.at(node.poses, hand(node)):
                place = self.checker.check_place(mover, pick.grasp, placement.X_WO, q_ref=pick.q_lift)
            if place.success:
                return pick, place
        return None


__all__ = ["ExtraGrasps", "GraspFrames", "Picks", "SCREEN_CHUNK", "grasp_key"]
