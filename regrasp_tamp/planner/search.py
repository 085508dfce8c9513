"""One planning query's regrasp graph and the parts that grow it (paper, Section 4.1).

Nodes are arrangements (the stable pose of every object); an edge moves exactly one object by a
valid grasping operation followed by a valid placement operation. `RegraspSearch.children` makes a
node's children lazily: placements from the placement sampler with every other object, or a free
patch of the table, as the support (`PlacementStream`), settled into contact and ranked; grasps
from the grasp stream (`Picks`); IK and collision certify operations as edges are made, physics
certifies placements (`PhysicsCertification`). Where the target must be turned onto another
resting face, `TurnOverSteering` chooses what the sampler is shown and estimates the placements
still needed; where its goals are on supports only, `GoalSteering` does. Arm motions are planned
only for a candidate plan (`PlanRealiser`).

The search owns its parts and hands each what it uses; the collision world is set for each query
by `CollisionWorld.at`.
"""

from __future__ import annotations

import time
from collections.abc import Iterator

import numpy as np

from regrasp_tamp.manip.collision import CollisionWorld
from regrasp_tamp.manip.contact import settle_all
from regrasp_tamp.manip.operations import GraspOperation, OperationChecker, OperationConfig
from regrasp_tamp.manip.support import stands_on_seen
from regrasp_tamp.placement.sampler import MIN_OBJECT_POINTS, MIN_SUPPORT_POINTS
from regrasp_tamp.plan import TABLE, Node, Placement, Support
from regrasp_tamp.planner.certification import PhysicsCertification
from regrasp_tamp.planner.config import PlannerConfig
from regrasp_tamp.planner.goal_steering import GoalSteering
from regrasp_tamp.planner.graph import Edge, RegraspGraph, hand, world_pose
from regrasp_tamp.planner.models import ObjectModel, Sampler
from regrasp_tamp.planner.motion_steps import MotionSteps
from regrasp_tamp.planner.picks import GraspFrames, Picks, grasp_key
from regrasp_tamp.planner.realise import PlanRealiser
from regrasp_tamp.planner.streams import (
    GraspStream,
    PlacementStream,
    StageTimer,
    distinct_placements,
    free_table_spots,
    table_patch,
)
from regrasp_tamp.planner.turnover import TurnOverSteering, approach_down, resting_faces, yaw_turns
from regrasp_tamp.scene import Grasp, Scene


def unusable_objects(clouds_W: dict[str, np.ndarray]) -> dict[str, dict[str, str]]:
    """The objects whose partial clouds are too small for the placement sampler: as a support
    ("support": name -> why) and as the object placed ("moved"); the search leaves them out there."""
    out: dict[str, dict[str, str]] = {"support": {}, "moved": {}}
    for name, cloud in clouds_W.items():
        for role, least in (("support", MIN_SUPPORT_POINTS), ("moved", MIN_OBJECT_POINTS)):
            if len(cloud) < least:
                out[role][name] = (f"the cameras see {len(cloud)} points of it, the placement sampler needs "
                                   f"{least} (hidden behind another object, or out of view?)")
    return out


class RegraspSearch:
    """The regrasp graph of one planning query (`graph`, rooted at the observed scene) and the parts
    that grow it. `models`: the object models by scene name; `clouds_W` and `observed`: each
    object's partial cloud (W) and the pose X_WO it was observed at. `perceived`: the models are
    estimates from those clouds, whose surfaces lie outside the true ones: the robot may come
    `world.surface_tolerance_m` into them, the fingers `world.grip_tolerance_m` farther into the one
    they close on, and with `world.seen_support` a placement must stand on seen surface (`supported`)."""

    def __init__(self, scene: Scene, sampler: Sampler, models: dict[str, ObjectModel], config: PlannerConfig,
                 seed: int, deadline: float, timer: StageTimer, clouds_W: dict[str, np.ndarray],
                 observed: dict[str, np.ndarray], perceived: bool = False):
        self.scene, self.config, self.deadline, self.timer = scene, config, deadline, timer
        self.target, self.models = scene.target_object, models
        self.radius = {name: 0.5 * float(np.linalg.norm(m.extents_m[:2])) for name, m in models.items()}
        self.graph = RegraspGraph()
        held = scene.held_object
        poses = {name: X for name, X in observed.items() if held is None or name != held.name}
        self.graph.add_node(poses, None, 0, held.name if held else None, held.grasp if held else None,
                            {name: TABLE for name in poses})
        estimates = config.world
        self.world = world = CollisionWorld(
            scene, models, object_padding_m=-estimates.surface_tolerance_m if perceived else 0.0)
        self.checker = checker = OperationChecker(world, config=OperationConfig(
            table_clearance_at_object_m=config.grasps.table_clearance_m,
            grip_tolerance_m=estimates.grip_tolerance_m if perceived else 0.0))
        motion = MotionSteps(world, checker, timer, config.motion.time_limit_s)
        queries = config.placements
        self.placements = PlacementStream(sampler, clouds_W, observed, timer, queries.num_samples, queries.threshold,
                                          seed, scene.X_WB)
        grasps = GraspStream(clouds_W, observed, timer, models, config.grasps.source)
        self.frames = GraspFrames(config.grasps, grasps, models, checker)
        self.picks = Picks(config.grasps, self.frames, world, checker, timer, deadline, self._target_extra_grasps)
        table_z = float(scene.X_WT[2, 3])
        self.certification = PhysicsCertification(config.certification, models, table_z, world, checker, timer)
        self.turnover = TurnOverSteering(scene, config, self.graph, models, self.radius, observed, self.frames,
                                         self.picks, world, checker, timer)
        self.goals = GoalSteering(scene, config, self.graph, models, self.frames, self.placements, self.turnover,
                                  self.certification, self, world, checker, timer)
        self.realiser = PlanRealiser(scene, config.certification, self.graph, self.certification, motion, world)
        self.unusable = unusable_objects(clouds_W)
        self.estimates = estimates if perceived else None
        self._resting: dict[str, list[np.ndarray]] = {}

    @property
    def root(self) -> Node:
        return self.graph.root

    def goal_operation(self, node: Node) -> GraspOperation | None:
        """The target grasp as a valid grasping operation at this node, if it is one."""
        if node.held is not None or self.target not in node.poses:
            return None
        with self.timer.time("edges"), self.world.at(node.poses, hand(node)):
            X_WO = node.poses[self.target]
            if self.checker.screen_grasp(self.target, self.scene.target_grasp, X_WO) is not None:
                return None
            op = self.checker.check_grasp(self.target, self.scene.target_grasp, X_WO=X_WO)
        return op if op.success else None

    def priority(self, node: Node, target_only: bool, yielded: int) -> tuple[float, bool]:
        """The best-first key of a node's children (target moves or others'), and whether ties go to
        the newest node: steps so far (moving another object first counts half a step more); when
        `turning`, plus the placements still needed and `sibling_penalty` per child yielded; else,
        with goals on supports known, plus the target placements still needed."""
        base = node.depth + (0.0 if target_only else 0.5)
        if self.turnover.turning:
            return (base + self.turnover.placements_needed(node)
                    + self.config.search.sibling_penalty * yielded), True
        needed = self.goals.goal_placements_needed(node)
        return base + needed, bool(needed)

    # ---- children ---------------------------------------------------------------------------

    def supports_for(self, node: Node, mover: str) -> Iterator[tuple[Support, np.ndarray]]:
        """(support, its cloud in W) for placing `mover`, for the other resting objects; then
        (a table spot, the spot's xy) for the free table spots (see `sampled`)."""
        others = {n: X for n, X in node.poses.items() if n != mover}
        for name, X in sorted(others.items(), key=lambda item: item[0] == self.target):
            if node.supports.get(name) == mover or name in self.unusable["support"]:
                continue
            yield Support(name), self.placements.cloud_at(name, X)
        spots = free_table_spots(others, self.radius, self.scene.table_spots_W(self.config.placements.table_spots_xy))
        for k, xy in enumerate(spots):
            yield Support.table(k), xy

    def sampled(self, mover: str, X_view: np.ndarray, support: Support, cloud_or_xy: np.ndarray) -> list[Placement]:
        """Distinct sampled placements of `mover` (shown at X_view) on `support`. The table is flat:
        a table spot's placements are those on one patch, shifted to the spot."""
        queries = self.config.placements
        if not support.is_table:
            return distinct_placements(self.placements.placements(mover, X_view, support, cloud_or_xy),
                                       queries.distinct)
        centre = self.scene.table_spots_W(queries.table_spots_xy)[0]
        patch = table_patch(centre, float(self.scene.X_WT[2, 3]))
        out = []
        proposed = self.placements.placements(mover, X_view, Support.table(), patch)
        for p in distinct_placements(proposed, queries.distinct):
            X = p.X_WO.copy()
            X[:2, 3] += np.asarray(cloud_or_xy) - centre
            out.append(Placement(mover, support, X, p.score))
        return out

    def movers(self, node: Node, target_only: bool) -> list[str]:
        """Objects that may move next: the held one, else any object nothing rests on."""
        if node.held is not None:
            return [node.held] if (node.held == self.target) == target_only else []
        resting = [n for n in node.poses if n not in node.supports.values() and n not in self.unusable["moved"]]
        if target_only:
            return [self.target] if self.target in resting else []
        return sorted(n for n in resting if n != self.target)

    def children(self, node: Node, target_only: bool) -> Iterator[Node]:
        """The node's children, lazily: per mover, per support (the other objects, then the table
        spots), the best-ranked placements that a pick and physics allow. While the target is steered
        over its faces (`turning`), its supports take turns, one child each: the faces on the table
        lead to a goal, but a goal on a support (a corkscrew in a bowl) may be nearer."""
        if node.depth >= self.config.search.max_depth:
            return
        for mover in self.movers(node, target_only):
            views = {on_table: self.views(node, mover, on_table) for on_table in (True, False)}
            per_support = [self._children_on(node, mover, views[support.is_table], support, cloud_or_xy)
                           for support, cloud_or_xy in self.supports_for(node, mover)]
            if mover == self.target and self.turnover.turning:
                yield from _take_turns(per_support)
            else:
                for generator in per_support:
                    yield from generator

    def _children_on(self, node: Node, mover: str, views: list[np.ndarray], support: Support,
                     cloud_or_xy: np.ndarray) -> Iterator[Node]:
        """Children moving `mover` onto `support`: up to `per_support` certified placements."""
        if time.perf_counter() > self.deadline:
            return
        sampled = [p for X_view in views for p in self.sampled(mover, X_view, support, cloud_or_xy)]
        if support.is_table and self.turnover.turning and self.constraining_grasps(node, mover):
            sampled += self.turnover.face_placements(node, mover, support, cloud_or_xy, sampled)
        if node.held == mover and not support.is_table and self.goals.steers_to_supports():
            sampled += self.goals.seeded(node, mover, world_pose(node, mover, self.placements.observed),
                                         node.held_grasp, [X[:3, :3] for X in views[1:]], support, cloud_or_xy,
                                         placing=True)
        taken = 0
        candidates = self.candidates(node, mover, sampled, support, cloud_or_xy)
        if mover == self.target:
            candidates = self.goals.goals_on(node, support) + candidates
        for ranked, ahead in zip(candidates, candidates[1:] + [None]):
            if taken >= self.config.placements.per_support or time.perf_counter() > self.deadline:
                return
            if not self.picks.graspable_at(node, mover, ranked.X_WO):
                continue
            placement = self.certification.certified(node, ranked, ahead=ahead)
            if placement is None or not self.supported(node, placement):
                continue
            taken += 1
            edge = self.picks.make_edge(node, mover, placement)
            if edge is None:
                continue
            poses = dict(node.poses)
            poses[mover] = placement.X_WO
            supports = dict(node.supports)
            supports[mover] = support.name
            with self.timer.time("nodes"):
                child = self.graph.add_node(poses, node.id, node.depth + 1, supports=supports)
            self.graph.add_edge(Edge(node.id, child.id, mover, placement, edge[0], edge[1]))
            if mover == self.target:
                self.goals.record_bridge(child, ranked, placement)
            yield child

    def supported(self, node: Node, placement: Placement) -> bool:
        """Planning from estimates, whether `placement` rests as the evidence allows: on the table,
        with `world.observed_face_only`, only on the face the object was seen resting on (z of its
        estimated frame, vertical when it was seen, within `world.observed_face_deg` of up; its
        other faces are the completion's walls and the cloud's hull, guesses); with
        `world.seen_support`, standing on seen surface (`manip.support.stands_on_seen`: forces at its
        contacts with the other objects' clouds where they are at `node`, and with the table, carry
        its weight at the estimated centre of mass). Always with the true models."""
        c = self.estimates
        if c is None:
            return True
        X_WO = placement.X_WO
        if c.observed_face_only and placement.support.is_table \
                and X_WO[2, 2] < np.cos(np.radians(c.observed_face_deg)):
            return False
        if not c.seen_support:
            return True
        with self.timer.time("nodes"):
            clouds = [self.placements.cloud_at(name, X) for name, X in node.poses.items()
                      if name != placement.object_name]
            return stands_on_seen(self.models[placement.object_name], X_WO, clouds,
                                  float(self.scene.X_WT[2, 3]), contact_m=c.seen_contact_m,
                                  table_contact_m=c.seen_table_contact_m, friction=c.seen_friction,
                                  com_margin_m=c.seen_com_margin_m, tilt_deg=c.seen_tilt_deg)

    def constraining_grasps(self, node: Node, mover: str) -> list[Grasp]:
        """The grasps a placement of `mover` should suit, most binding first: the held grasp for the
        object in the hand (it leaves the hand only in a placement that suits it), the target grasp
        for the target (a goal needs one), none for the others (any of their grasps will do)."""
        grasps = [node.held_grasp] if node.held == mover else []
        return grasps + ([self.scene.target_grasp] if mover == self.target else [])

    def views(self, node: Node, mover: str, on_table: bool) -> list[np.ndarray]:
        """Poses X_WO in which the mover's cloud is shown to the placement sampler (samplers mostly
        keep the orientation they are shown). Where it is; for each grasp constraining its
        placement, turned so that it approaches straight down and, for a support other than the
        table, turned into each resting orientation of the cloud's hull in which it approaches
        from above (trimesh; a tilted pose on a support, like the teaser's spoon on the mug, comes
        from these; on the table the object's faces below stand for them); and turned onto the
        resting faces of the object one placement reaches that are closest to a goal face
        (`TurnGraph.next_faces`; a turn-over may take more than one placement)."""
        X_now = world_pose(node, mover, self.placements.observed)
        grasps = self.constraining_grasps(node, mover)
        turning = self.turnover.turning
        if grasps and turning and on_table:
            turned = [self.turnover.faces(mover)[k][:3, :3] for k in self.turnover.next_faces(node, mover)]
            if turned:  # shown on the faces nearer the goal only (its own face gets it no nearer)
                return [_with_rotation(X_now, R_WO) for R_WO in turned]
        orientations = []
        for grasp in grasps:
            X_OG = self.frames.X_OG(grasp)
            orientations.append(approach_down(X_now, X_OG)[:3, :3])
            if not (on_table and turning):
                orientations += [R for R in self.resting_orientations(mover)
                                 if (R @ X_OG[:3, 2])[2] < -self.config.grasps.min_approach_down]
        if grasps and turning:
            orientations += [self.turnover.faces(mover)[k][:3, :3] for k in self.turnover.next_faces(node, mover)]
        if mover == self.target and on_table and self.goals.steers_to_supports():
            self.goals.support_goals()
            if self.goals.bridges:
                here = [node.held_grasp] if node.held == self.target else self.picks.pick_grasps(node, self.target)
                orientations += self.goals.bridge_orientations(node, X_now, here)
        return [X_now] + [_with_rotation(X_now, R_WO) for R_WO in orientations]

    def resting_orientations(self, name: str) -> list[np.ndarray]:
        """R_WO of the `resting_views` most probable resting orientations of the hull of `name`'s cloud."""
        if name not in self._resting:
            X_WO = self.placements.observed[name]
            points_O = (self.placements.clouds_W[name] - X_WO[:3, 3]) @ X_WO[:3, :3]
            self._resting[name] = [X[:3, :3] for X in resting_faces(points_O, self.config.placements.resting_views)]
        return self._resting[name]

    def candidates(self, node: Node, mover: str, sampled: list[Placement], support: Support,
                   cloud_or_xy: np.ndarray) -> list[Placement]:
        """The sampled placements settled into contact (`contact.settle`), each on the table turned
        about z_W as well; with `placements.judge_final` and no physics in the planner, only those the
        sampler scores at least its threshold there (`judged`); ranked by the `constraining_grasps`
        whose screen fails (the most binding first; the target grasp counts as failing on a table
        face the face graph rules out, `on_non_goal_face`), then (for the target, when no resting face
        leads to a goal) by whether a grasp that puts it down at a goal on a support can take it there
        (`GoalSteering`), then by how far the target's resting face is from a goal face, then by score."""
        with self.timer.time("nodes"):
            model, r_mover = self.models[mover], self.radius[mover]
            table_z = float(self.scene.X_WT[2, 3])
            out = []
            for placement in sampled:
                X0 = placement.X_WO
                others = [(self.models[n], X) for n, X in node.poses.items() if n != mover
                          and np.linalg.norm(X[:2, 3] - X0[:2, 3]) < r_mover + self.radius[n]]
                turns = yaw_turns(X0, model.p_OScm, self.config.placements.table_yaws if placement.support.is_table
                                  else 1)
                out += [Placement(mover, placement.support, X, placement.score)
                        for X in settle_all(model, turns, others, table_z) if X is not None]
        out = self.judged(node, mover, out, support, cloud_or_xy)
        grasps = self.constraining_grasps(node, mover)
        if not grasps or not out:
            return out
        with self.timer.time("edges"), self.world.at(node.poses, hand(node, empty=True)):
            fails = [tuple(f is not None for f in self.checker.screen_grasps(mover, grasps, [p.X_WO] * len(grasps)))
                     for p in out]
        fails = [(*f[:-1], f[-1] or off) for f, off in zip(fails, self.turnover.on_non_goal_face(mover, out))]
        to_goal = self.turnover.faces_to_goal(node, mover, out)
        bridges = [False] * len(out)
        if mover == self.target and self.goals.steers_to_supports():
            self.goals.support_goals()
            bridges = self.goals.bridges_to_goal(node, out)
        order = sorted(range(len(out)), key=lambda k: (*fails[k], not bridges[k], to_goal[k], -out[k].score))
        return [out[k] for k in order]

    def judged(self, node: Node, mover: str, placements: list[Placement], support: Support,
               cloud_or_xy: np.ndarray) -> list[Placement]:
        """With no physics in the planner (`certification.enabled` false) and `placements.judge_final`:
        `placements` rescored by the sampler where they are (its classifier is then the only stability
        judge, and settling or turning a proposal moves it from where it was scored), those under the
        threshold dropped. Otherwise `placements` as they are."""
        queries = self.config.placements
        if self.config.certification.enabled or not queries.judge_final or not placements:
            return placements
        cloud_W = table_patch(np.asarray(cloud_or_xy), float(self.scene.X_WT[2, 3])) if support.is_table \
            else cloud_or_xy
        X_now = world_pose(node, mover, self.placements.observed)
        scores = self.placements.scores(mover, X_now, cloud_W, [p.X_WO for p in placements])
        return [Placement(p.object_name, p.support, p.X_WO, float(s)) for p, s in zip(placements, scores)
                if s >= queries.threshold]

    def _target_extra_grasps(self, node: Node, mover: str, X_WO: np.ndarray, grasps: list[Grasp],
                             taken: list[int]) -> list[int]:
        """`Picks.extra_grasps`: for the target, beyond the best ones (`taken`), its grasps that turn it
        closest to a goal face (`TurnOverConfig.grasps` of them) and those that can put it down at a
        goal on a support (`GoalSteering.bridges`)."""
        if mover != self.target:
            return []
        extra: list[int] = []
        if self.turnover.turning:
            progress = self.turnover.turn_graph(mover).progress
            usable = self.frames.from_above(X_WO, [self.frames.X_OG(g) for g in grasps])
            turning = [k for k in np.flatnonzero(usable & np.isfinite(progress)) if k >= len(taken)]
            extra += sorted(turning, key=lambda k: progress[k])[: self.config.turnover.grasps]
        if self.goals.bridges:
            bridges, seen = {grasp_key(g) for g in self.goals.bridges}, set(taken + extra)
            extra += [k for k in range(len(grasps)) if k not in seen and grasp_key(grasps[k]) in bridges]
        return extra


def _take_turns(generators: list[Iterator[Node]]) -> Iterator[Node]:
    """One item from each generator in turn, until all run dry."""
    active = list(generators)
    while active:
        for generator in list(active):
            item = next(generator, None)
            if item is None:
                active.remove(generator)
            else:
                yield item


def _with_rotation(X: np.ndarray, R: np.ndarray) -> np.ndarray:
    out = X.copy()
    out[:3, :3] = R
    return out


__all__ = ["RegraspSearch"]
