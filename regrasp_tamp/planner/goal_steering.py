"""Steering the target towards goals on supports.

Where the target grasp works only with the target on a support (a spatula in a bowl, a knife
across a mug), the goal placement is rarely one placement away: the grasp that puts the target
there must also pick it where it lies. The search finds such goals once, at the start's
arrangement (the sampler's placements on each support, certified, where the target grasp is a
valid operation), collects the *bridge grasps* that can put the target down at one of them, and
then ranks the target's placements elsewhere by whether a bridge grasp can take it there, and
offers the goals themselves first whenever the target may be placed on their support.

The sampler's proposals seldom hold a goal: its generator puts an object in the few resting modes
it learned (a knife on a box's floor), rarely in the one orientation the target grasp needs
(grasped from above). So the goals are also sought among *seeds* (`seed_poses`): the target in the
orientations the target grasp approaches from above in, turned about the vertical and dropped onto
the support at a lattice of spots, judged and refined by the sampler (`refine`: the learned
sampler's classifier and CEM), then certified like any proposal.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Protocol

import numpy as np

from regrasp_tamp.manip.collision import CollisionWorld
from regrasp_tamp.manip.contact import settle_all
from regrasp_tamp.manip.operations import GraspOperation, OperationChecker
from regrasp_tamp.plan import Node, Placement, Support
from regrasp_tamp.planner.certification import PhysicsCertification
from regrasp_tamp.planner.config import PlannerConfig
from regrasp_tamp.planner.graph import RegraspGraph, hand, world_pose
from regrasp_tamp.planner.models import ObjectModel
from regrasp_tamp.planner.picks import GraspFrames
from regrasp_tamp.planner.streams import PlacementStream, StageTimer
from regrasp_tamp.planner.turnover import TurnOverSteering, approach_down, yaw_turns
from regrasp_tamp.scene import Grasp, Scene


def seed_poses(model: ObjectModel, orientations_W: list[np.ndarray], support_cloud_W: np.ndarray,
               others: list[tuple[str, np.ndarray]], table_z: float, yaws: int, grid: int) -> list[np.ndarray]:
    """X_WO of the object (its model) in each of `orientations_W` (R_WO), turned about z_W by `yaws`
    angles, its centre of mass over a `grid` x `grid` lattice on the support cloud's xy extent,
    dropped from 5 cm above the support's top until it touches (`contact.settle` against `others`
    and the table; `others`: (model, X_WO) pairs); only those that come to rest above the table (on the
    support). Collisions with anything else are left to the checks every placement gets."""
    vertices_O = np.asarray(model.mesh.vertices)
    lo, hi = support_cloud_W[:, :2].min(axis=0), support_cloud_W[:, :2].max(axis=0)
    top = float(support_cloud_W[:, 2].max())
    spots = (np.arange(grid) + 0.5) / grid
    drops = []
    for R_WO in orientations_W:
        X_R = np.eye(4)
        X_R[:3, :3] = R_WO
        for X_turned in yaw_turns(X_R, model.p_OScm, yaws):
            R = X_turned[:3, :3]
            p_cm = R @ model.p_OScm
            drop_z = top + 0.05 - float((vertices_O @ R.T)[:, 2].min())
            for fx in spots:
                for fy in spots:
                    X = X_turned.copy()
                    X[:2, 3] = lo + (hi - lo) * [fx, fy] - p_cm[:2]
                    X[2, 3] = drop_z
                    drops.append(X)
    settled = settle_all(model, drops, others, table_z, max_shift_m=top + 0.06 - table_z)
    return [X for X in settled
            if X is not None and (vertices_O @ X[:3, :3].T + X[:3, 3])[:, 2].min() > table_z + 0.005]


class Proposals(Protocol):
    """The search's placement machinery, as goal steering uses it at the root (`RegraspSearch`)."""

    def views(self, node: Node, mover: str, on_table: bool) -> list[np.ndarray]: ...

    def supports_for(self, node: Node, mover: str) -> Iterator[tuple[Support, np.ndarray]]: ...

    def sampled(self, mover: str, X_view: np.ndarray, support: Support, cloud_or_xy: np.ndarray
                ) -> list[Placement]: ...

    def candidates(self, node: Node, mover: str, sampled: list[Placement], support: Support,
                   cloud_or_xy: np.ndarray) -> list[Placement]: ...

    def goal_operation(self, node: Node) -> GraspOperation | None: ...


class GoalSteering:
    """The target's goals on supports, the bridge grasps that put it down at one, and what they say
    about a node (the best-first key, the views, the ranking). `proposals` finds the goals (once, at
    the root); `certification` judges them."""

    def __init__(self, scene: Scene, config: PlannerConfig, graph: RegraspGraph, models: dict[str, ObjectModel],
                 frames: GraspFrames, placements: PlacementStream, turnover: TurnOverSteering,
                 certification: PhysicsCertification, proposals: Proposals, world: CollisionWorld,
                 checker: OperationChecker, timer: StageTimer):
        self.config, self.goal_config = config, config.goals
        self.target, self.target_grasp, self.table_z = scene.target_object, scene.target_grasp, float(scene.X_WT[2, 3])
        self.graph, self.models, self.frames, self.placements = graph, models, frames, placements
        self.turnover, self.certification, self.proposals = turnover, certification, proposals
        self.world, self.checker, self.timer = world, checker, timer
        self._goals: list[Placement] | None = None
        self.bridges: list[Grasp] = []  # grasps that can put the target down at a goal
        self._bridge_ok: dict[tuple[int, bytes], bool] = {}  # (node id, X_WO): a bridge grasp passes its screen
        self._bridged: set[int] = set()  # nodes whose target a bridge grasp can take to a goal

    def steers_to_supports(self) -> bool:
        """Only where no resting face on the table leads to a goal (`turning` is False)."""
        return self.goal_config.per_support > 0 and not self.turnover.turning

    def support_goals(self) -> list[Placement]:
        """Certified placements of the target on the other objects where they start, from which the
        target grasp is a valid grasping operation there (computed once, at the start's arrangement)."""
        if self._goals is not None:
            return self._goals
        self._goals = []
        root, proposals = self.graph.root, self.proposals
        target, limit = self.target, self.goal_config.per_support
        views = proposals.views(root, target, on_table=False)
        for support, cloud in proposals.supports_for(root, target):
            if support.is_table:
                continue
            sampled = [p for X_view in views for p in proposals.sampled(target, X_view, support, cloud)]
            found = self._goals_among(root, sampled, limit, support, cloud)
            if not found:  # seeds only where the sampler's proposals hold no goal
                orientations = [X[:3, :3] for X in views[1:]]
                X_now = world_pose(root, target, self.placements.observed)
                seeds = self.seeded(root, target, X_now, self.target_grasp, orientations, support, cloud)
                found = self._goals_among(root, seeds, limit, support, cloud)
            self._goals += found
        self.bridges = self._bridge_grasps(root, self._goals)
        return self._goals

    def _goals_among(self, root: Node, sampled: list[Placement], limit: int, support: Support,
                     cloud: np.ndarray) -> list[Placement]:
        """Up to `limit` goals among the `sampled` placements of the target (certified; at most 3 x
        `limit` certified), the candidates whose target-grasp screen passes first. Only those that
        are goals are asked whether they `recovers` from every tilt (most certified ones are not; the
        goals steer the search, so a goal that a later tilt topples must not take a place among them)."""
        found, certified = [], 0
        candidates = self.proposals.candidates(root, self.target, sampled, support, cloud)
        screened = self._screened(root, self.target, self.target_grasp, candidates)
        for placement, ahead in zip(screened, screened[1:] + [None]):
            if len(found) >= limit or certified >= 3 * limit:
                break
            placement = self.certification.certified(root, placement, recovery=False, ahead=ahead)
            if placement is None:
                continue
            certified += 1
            at_goal = self.with_target_at(root, placement)
            if self.proposals.goal_operation(at_goal) is not None and \
                    self.certification.recovers(root, placement, all_tilts=True):
                found.append(placement)
        return found

    def seeded(self, node: Node, mover: str, X_now: np.ndarray, grasp: Grasp, orientations_W: list[np.ndarray],
               support: Support, cloud: np.ndarray, placing: bool = False) -> list[Placement]:
        """`mover`'s `seed_poses` on `support` (in `orientations_W`) where `grasp` passes its screen
        (picking it there, or with `placing` putting it there), judged by the sampler with the mover
        shown at X_now: the `seed_proposals` best."""
        goal_config = self.goal_config
        if goal_config.seed_grid <= 0 or not orientations_W:
            return []
        with self.timer.time("nodes"):
            seeds = seed_poses(self.models[mover], orientations_W, cloud,
                               [(self.models[support.name], node.poses[support.name])],
                               self.table_z, goal_config.seed_yaws, goal_config.seed_grid)
        seeds = self._screened(node, mover, grasp, [Placement(mover, support, X, 1.0) for X in seeds], placing)
        judged = self.placements.refined(mover, X_now, support, cloud, [p.X_WO for p in seeds])
        return judged[: goal_config.seed_proposals]

    def _screened(self, node: Node, mover: str, grasp: Grasp, placements: list[Placement],
                  placing: bool = False) -> list[Placement]:
        """The placements of `mover` where `grasp` passes its screen (the hand empty), or with
        `placing` the placing screen (the hand closed on it clear of the rest, too)."""
        with self.timer.time("edges"), self.world.at(node.poses, hand(node, empty=True)):
            fails = self.checker.screen_grasps(mover, [grasp] * len(placements), [p.X_WO for p in placements], placing)
            return [p for p, fail in zip(placements, fails) if fail is None]

    def with_target_at(self, node: Node, placement: Placement) -> Node:
        """A node (not in the graph) like `node` with the hand empty and the target at `placement`."""
        poses = dict(node.poses)
        poses[self.target] = placement.X_WO
        return Node(-1, poses, node.id, node.depth + 1, supports={**node.supports, self.target: placement.support.name})

    def _bridge_grasps(self, root: Node, goals: list[Placement]) -> list[Grasp]:
        """The best `turn_grasps` of the target's near-centre-of-mass grasps that pass the cheap
        placing screen at one of `goals` (they must put it down there)."""
        grasps, wanted = self.frames.near_com(self.target), self.config.turnover.grasps
        usable = np.zeros(len(grasps), bool)
        chunk = 2 * wanted  # in rank order, until `wanted` are usable: the later ones cannot be among the best
        with self.timer.time("grasps"):
            for start in range(0, len(grasps), chunk):
                for goal in goals:
                    with self.world.at(self.with_target_at(root, goal).poses):
                        todo = start + np.flatnonzero(~usable[start:start + chunk])
                        fails = self.checker.screen_grasps(self.target, [grasps[k] for k in todo],
                                                           [goal.X_WO] * len(todo), placing=True)
                        usable[todo] = [fail is None for fail in fails]
                if usable.sum() >= wanted:
                    break
        return [g for g, ok in zip(grasps, usable) if ok][:wanted]

    def bridges_to_goal(self, node: Node, placements: list[Placement]) -> list[bool]:
        """Per placement of the target: can a bridge grasp take it there (its screen passes)? All
        False until `support_goals` has found some (it runs once the search steers to supports)."""
        if not self.bridges:
            return [False] * len(placements)
        X_OGs = [self.frames.X_OG(g) for g in self.bridges]
        out = []
        with self.timer.time("edges"), self.world.at(node.poses, hand(node, empty=True)):
            for p in placements:
                above = [self.bridges[k] for k in np.flatnonzero(self.frames.from_above(p.X_WO, X_OGs))]
                fails = self.checker.screen_grasps(self.target, above, [p.X_WO] * len(above), until_pass=True)
                out.append(any(f is None for f in fails))
                self._bridge_ok[(node.id, p.X_WO.tobytes())] = out[-1]
        return out

    def record_bridge(self, child: Node, ranked: Placement, placement: Placement) -> None:
        """Note whether a bridge grasp can take the target from `child`, made by `placement` (where
        physics put `ranked`, ranked as one by `bridges_to_goal`)."""
        if self._bridge_ok.get((child.parent, ranked.X_WO.tobytes())) and self.bridges_to_goal(child, [placement])[0]:
            self._bridged.add(child.id)

    def goal_placements_needed(self, node: Node) -> float:
        """Placements of the target still needed before the target grasp, as the best-first key
        counts them once goals on supports are known: 1 from a node whose target a bridge grasp can
        take to one, else 2; 0 (no estimate) while none is known."""
        if not self.bridges:
            return 0.0
        return 1.0 if node.id in self._bridged else 2.0

    def bridge_orientations(self, node: Node, X_now: np.ndarray, here: list[Grasp], limit: int = 2
                            ) -> list[np.ndarray]:
        """R_WO to show the target in on the table, for a placement from which a bridge grasp can take
        it to a goal: for the `limit` pairs of a grasp that can put it down from here (`here`: the
        held grasp, or the screened picks) and a bridge grasp with the closest approach axes (within 60
        deg), the target turned so that their mean axis points down (looks for the goals first)."""
        if not self.steers_to_supports():
            return []
        self.support_goals()
        if not self.bridges:
            return []
        a_here = np.array([self.frames.X_OG(g)[:3, 2] for g in here]).reshape(-1, 3)
        a_bridge = np.array([self.frames.X_OG(g)[:3, 2] for g in self.bridges])
        cosines = a_here @ a_bridge.T
        out = []
        for flat in np.argsort(-cosines, axis=None)[:limit]:
            i, j = np.unravel_index(flat, cosines.shape)
            if cosines[i, j] < 0.5:
                break
            X_OA = np.eye(4)
            X_OA[:3, 2] = (a_here[i] + a_bridge[j]) / np.linalg.norm(a_here[i] + a_bridge[j])
            out.append(approach_down(X_now, X_OA)[:3, :3])
        return out

    def goals_on(self, node: Node, support: Support) -> list[Placement]:
        """The `support_goals` on `support`, where it still stands as it did at the start."""
        if self._goals is None or support.is_table:
            return []
        X_now, X_start = node.poses.get(support.name), self.graph.root.poses.get(support.name)
        if X_now is None or X_start is None or not np.allclose(X_now, X_start, atol=1e-6):
            return []
        return [g for g in self._goals if g.support == support]


__all__ = ["GoalSteering", "Proposals", "seed_poses"]
