"""The regrasp-graph TAMP planner (paper, Section 4.1): `solve_regrasp(scene)`.

Nodes are arrangements (the stable pose of every object); an edge moves exactly one object by a
valid grasping operation followed by a valid placement operation. Placements come lazily from a
placement sampler applied with every other object, or a free patch of the table, as the support;
grasps from the grasp stream; IK and collision certify operations as edges are generated, and
arm motions are planned only for the edges of a candidate plan (an edge whose motion fails is
dropped, with its subtree, and the search goes on).

Search: `best_first` (default) pops nodes by the number of pick-and-place steps so far, the
target's moves first at each depth, so the first plan found has the fewest steps the streams
allow; where the target must be turned onto another resting face first, the key adds the
placements the faces of its model say are still needed (`turnover.TurnOverSteering`); where its
goals are on supports only, the placements still needed to reach one (`goal_steering.GoalSteering`).
`dfs` is the paper's depth-first search. The loop itself is `graph_search.best_first`.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from dataclasses import dataclass, replace

import numpy as np

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.certification import PhysicsCertification
from regrasp_tamp.collision import CollisionWorld, HeldObject
from regrasp_tamp.contact import settle_all
from regrasp_tamp.goal_steering import GoalSteering
from regrasp_tamp.graph_search import best_first
from regrasp_tamp.grasping import X_OG_from_grasp, axis_distance, closes_on_each, grasps_match
from regrasp_tamp.motion_steps import MotionSteps
from regrasp_tamp.operations import (
    GraspOperation,
    OperationChecker,
    OperationConfig,
    PlaceOperation,
    target_grasp_infeasibility,
)
from regrasp_tamp.perception import observe_scene
from regrasp_tamp.plan import TABLE, Node, Placement, Plan, Step
from regrasp_tamp.scene import Grasp, Scene
from regrasp_tamp.stability_worker import start_worker
from regrasp_tamp.streams import (
    GraspStream,
    PlacementStream,
    StageTimer,
    distinct_placements,
    free_table_spots,
    table_patch,
)
from regrasp_tamp.turnover import TurnOverSteering, approach_down, resting_faces, yaw_turns

SCREEN_CHUNK = 8  # grasps screened together at a placement (`usable_picks`): most calls stop within a few


@dataclass(frozen=True)
class PlannerConfig:
    search: str = "best_first"  # or "dfs"
    max_depth: int = 3  # pick-and-place edges before the final pick
    num_samples: int = 32  # placement proposals per (object, support) query
    threshold: float = 0.65  # the fine-tuned classifier scores the teaser's leaning spoon 0.65-0.8
    placements_per_support: int = 12
    grasps_per_edge: int = 48  # grasp candidates screened for one edge
    grasp_source: str = "cloud+model"  # the observed clouds' grasps, then the models' (`GraspStream`); "cloud", "model"
    max_com_offset_m: float = 0.03  # picks: the object's centre of mass this close to the finger axis
    fallback_com_offset_m: float | None = 0.05  # if the streams run dry, search again with picks this close
    # ... and before that, with the arm this close to the table at grasps and placements (else the
    # IK's 1 mm): a pinch of a thin object lying on the table reaches down to it (bench_19's spatula)
    fallback_table_clearance_m: float | None = 0.0001
    table_clearance_m: float | None = None  # the arm's clearance from the table there in this search
    table_spots_xy: tuple[tuple[float, float], ...] = ((0.45, 0.22), (0.45, -0.22), (0.32, 0.0), (0.58, 0.05))
    table_yaws: int = 8  # a placement on the table is tried at this many turns about z_W (all as stable)
    distinct_proposals: int = 12  # sampler placements kept per query before the yaw turns
    certify_placements: bool = True  # physics-check each placement before its edge is built (`certified`)
    max_settle_shift_m: float = 0.05  # a placement that settles farther than this in physics is dropped
    recovery_tilt_deg: float = 3.0  # a placement must come back from this tilt (`BulletOracle.recovers`); 0: off
    drake_check_plans: bool = False  # a candidate plan's placements must also hold in Drake's physics (slow)
    drake_agreement: tuple[float, float] = (0.005, 5.0)  # m, deg: Drake's rest pose this close to the planned one
    resting_views: int = 2  # resting orientations of the cloud's hull tried as sampler views (see `views`)
    turn_faces: int = 10  # resting faces of an object's hull in its `TurnGraph`, at least this probable:
    turn_face_probability: float = 0.001  # (a screwdriver lands on its end, the face linking its sides, in 1 of 120)
    turn_views: int = 2  # faces on the way to the goal shown to the sampler (see `views`)
    turn_grasps: int = 16  # the target's picks: beyond the best `grasps_per_edge`, this many that turn it
    turn_yaws: int = 4  # turns about z_W at which a grasp is screened on each resting face
    min_approach_down: float = 0.3  # a grasp "points down" when its approach has z_W below minus this
    sibling_penalty: float = 0.1  # best-first: added to a node's key per child it has already yielded
    support_goals: int = 4  # goals sought on each support where no face leads to a goal (`GoalSteering`); 0: off
    seed_grid: int = 3  # seeds for goals and the held target on supports: a grid x grid lattice (0: off)
    seed_yaws: int = 12  # ... each seed orientation turned about z_W this many times
    seed_proposals: int = 24  # the best-scored seeds kept per support
    motion_time_limit_s: float = 5.0


@dataclass(frozen=True, eq=False)
class Edge:
    parent: int
    child: int
    object_name: str
    placement: Placement
    pick: GraspOperation | None  # None: the object starts in the hand
    place: PlaceOperation


class _Search(PhysicsCertification, TurnOverSteering, GoalSteering):
    """One planning query's graph, streams and bookkeeping."""

    def __init__(self, scene: Scene, sampler, config: PlannerConfig, seed: int, deadline: float,
                 timer: StageTimer, clouds_W: dict, observed: dict):
        self.scene, self.config, self.deadline, self.timer = scene, config, deadline, timer
        self.world = CollisionWorld(scene)
        self.checker = OperationChecker(self.world,
                                        config=OperationConfig(table_clearance_at_object_m=config.table_clearance_m))
        self.motion = MotionSteps(self.world, self.checker, timer, config.motion_time_limit_s)
        self.placements = PlacementStream(sampler, clouds_W, observed, timer, config.num_samples,
                                          config.threshold, seed)
        self.grasps = GraspStream(clouds_W, observed, timer, {o.name: o.asset for o in scene.objects},
                                  config.grasp_source)
        self.nodes: dict[int, Node] = {}
        self.edges: dict[int, Edge] = {}  # child id -> the edge that made it
        self.dead: set[int] = set()
        self._pick_grasps: dict[tuple[int, str], list[Grasp]] = {}
        self._picks: dict[tuple[int, str, int], GraspOperation | None] = {}
        self._X_OG: dict[int, tuple[Grasp, np.ndarray]] = {}  # id(grasp) -> (grasp, X_OG); the grasp keeps its id
        self._resting: dict[str, list[np.ndarray]] = {}
        self._near_com: dict[str, list[Grasp]] = {}
        self.expanded = 0
        self.assets = {o.name: o.asset for o in scene.objects}
        self.radius = {o.name: 0.5 * float(np.linalg.norm(get_asset(o.asset).extents_m[:2])) for o in scene.objects}
        self.target = scene.target_object
        self.init_certification()
        self.init_turn_overs()
        self.init_goal_steering()

    # ---- nodes ------------------------------------------------------------------------------

    def add_node(self, poses, parent, depth, held=None, held_grasp=None, supports=None) -> Node:
        node = Node(len(self.nodes), dict(poses), parent, depth, held, held_grasp, dict(supports or {}))
        self.nodes[node.id] = node
        return node

    def set_world(self, node: Node, hand_empty: bool = False) -> None:
        """The collision world at `node`; `hand_empty` for grasp screens (they empty the hand, and
        attaching an object's shapes to the gripper rebuilds the checker)."""
        self.world.set_held(HeldObject(node.held, node.held_grasp) if node.held and not hand_empty else None)
        self.world.set_arrangement(node.poses)

    def is_alive(self, node: Node) -> bool:
        while node is not None:
            if node.id in self.dead:
                return False
            node = self.nodes.get(node.parent) if node.parent is not None else None
        return True

    def goal_operation(self, node: Node) -> GraspOperation | None:
        """The target grasp as a valid grasping operation at this node, if it is one."""
        if node.held is not None or self.target not in node.poses:
            return None
        with self.timer.time("edges"):
            self.set_world(node)
            X_WO = node.poses[self.target]
            if self.checker.screen_grasp(self.target, self.scene.target_grasp, X_WO) is not None:
                return None
            op = self.checker.check_grasp(self.target, self.scene.target_grasp, X_WO=X_WO)
        return op if op.success else None

    # ---- edges ------------------------------------------------------------------------------

    def supports_for(self, node: Node, mover: str) -> Iterator[tuple[str, np.ndarray]]:
        """(support name, its cloud in W) for placing `mover`, for the other resting objects; then
        ("table@k", the spot's xy) for the free table spots (see `sampled`)."""
        others = {n: X for n, X in node.poses.items() if n != mover}
        for name, X in sorted(others.items(), key=lambda item: item[0] == self.target):
            if node.supports.get(name) == mover:
                continue
            yield name, self.placements.cloud_at(name, X)
        spots = free_table_spots(others, self.radius, np.array(self.config.table_spots_xy))
        for k, xy in enumerate(spots):
            yield f"{TABLE}@{k}", xy

    def sampled(self, mover: str, X_view: np.ndarray, support: str, cloud_or_xy: np.ndarray) -> list[Placement]:
        """Distinct sampled placements of `mover` (shown at X_view) on `support`. The table is flat:
        a table spot's placements are those on one patch, shifted to the spot."""
        if not support.startswith(TABLE):
            return distinct_placements(self.placements.placements(mover, X_view, support, cloud_or_xy),
                                       self.config.distinct_proposals)
        centre = np.asarray(self.config.table_spots_xy[0], float)
        patch = table_patch(centre, float(self.scene.X_WT[2, 3]))
        out = []
        proposed = self.placements.placements(mover, X_view, TABLE, patch)
        for p in distinct_placements(proposed, self.config.distinct_proposals):
            X = p.X_WO.copy()
            X[:2, 3] += np.asarray(cloud_or_xy) - centre
            out.append(Placement(mover, support, X, p.score))
        return out

    def movers(self, node: Node, target_only: bool) -> list[str]:
        """Objects that may move next: the held one, else any object nothing rests on."""
        if node.held is not None:
            return [node.held] if (node.held == self.target) == target_only else []
        resting = [n for n in node.poses if n not in node.supports.values()]
        if target_only:
            return [self.target] if self.target in resting else []
        return sorted(n for n in resting if n != self.target)

    def children(self, node: Node, target_only: bool) -> Iterator[Node]:
        """The node's children, lazily: per mover, per support (the other objects, then the table
        spots), the best-ranked placements that a pick and physics allow. While the target is steered
        over its faces (`turning`), its supports take turns, one child each: the faces on the table
        lead to a goal, but a goal on a support (a corkscrew in a bowl) may be nearer."""
        if node.depth >= self.config.max_depth:
            return
        for mover in self.movers(node, target_only):
            views = {on_table: self.views(node, mover, on_table) for on_table in (True, False)}
            per_support = [self._children_on(node, mover, views[support.startswith(TABLE)], support, cloud_or_xy)
                           for support, cloud_or_xy in self.supports_for(node, mover)]
            if mover == self.target and self.turning:
                yield from _take_turns(per_support)
            else:
                for generator in per_support:
                    yield from generator

    def _children_on(self, node: Node, mover: str, views: list[np.ndarray], support: str,
                     cloud_or_xy: np.ndarray) -> Iterator[Node]:
        """Children moving `mover` onto `support`: up to `placements_per_support` certified placements."""
        if time.perf_counter() > self.deadline:
            return
        sampled = [p for X_view in views for p in self.sampled(mover, X_view, support, cloud_or_xy)]
        if support.startswith(TABLE):
            sampled += self.face_placements(node, mover, support, cloud_or_xy, sampled)
        if node.held == mover and not support.startswith(TABLE) and self.steers_to_supports():
            sampled += self.seeded(node, mover, node.held_grasp, [X[:3, :3] for X in views[1:]], support, cloud_or_xy,
                                   placing=True)
        taken = 0
        candidates = self.candidates(node, mover, sampled)
        if mover == self.target:
            candidates = self.goals_on(node, support) + candidates
        for ranked, ahead in zip(candidates, candidates[1:] + [None]):
            if taken >= self.config.placements_per_support or time.perf_counter() > self.deadline:
                return
            if not self.graspable_at(node, mover, ranked.X_WO):
                continue
            placement = self.certified(node, ranked, ahead=ahead) if self.config.certify_placements else ranked
            if placement is None:
                continue
            taken += 1
            edge = self.make_edge(node, mover, placement)
            if edge is None:
                continue
            poses = dict(node.poses)
            poses[mover] = placement.X_WO
            supports = dict(node.supports)
            supports[mover] = support.split("@")[0]
            with self.timer.time("nodes"):
                child = self.add_node(poses, node.id, node.depth + 1, supports=supports)
            self.edges[child.id] = Edge(node.id, child.id, mover, placement, edge[0], edge[1])
            if mover == self.target:
                self.record_bridge(child, ranked, placement)
            yield child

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
        X_now = self.world_pose(node, mover)
        grasps = self.constraining_grasps(node, mover)
        if grasps and self.turning and on_table:
            turned = [self._faces[mover][k][:3, :3] for k in self.next_faces(node, mover)]
            if turned:  # shown on the faces nearer the goal only (its own face gets it no nearer)
                return [_with_rotation(X_now, R_WO) for R_WO in turned]
        orientations = []
        for grasp in grasps:
            X_OG = self.X_OG(grasp)
            orientations.append(approach_down(X_now, X_OG)[:3, :3])
            if not (on_table and self.turning):
                orientations += [R for R in self.resting_orientations(mover)
                                 if (R @ X_OG[:3, 2])[2] < -self.config.min_approach_down]
        if grasps and self.turning:
            orientations += [self._faces[mover][k][:3, :3] for k in self.next_faces(node, mover)]
        if mover == self.target and on_table:
            orientations += self.bridge_orientations(node, X_now)
        return [X_now] + [_with_rotation(X_now, R_WO) for R_WO in orientations]

    def resting_orientations(self, name: str) -> list[np.ndarray]:
        """R_WO of the `resting_views` most probable resting orientations of the hull of `name`'s cloud."""
        if name not in self._resting:
            X_WO = self.placements.observed[name]
            points_O = (self.placements.clouds_W[name] - X_WO[:3, 3]) @ X_WO[:3, :3]
            self._resting[name] = [X[:3, :3] for X in resting_faces(points_O, self.config.resting_views)]
        return self._resting[name]

    def candidates(self, node: Node, mover: str, sampled: list[Placement]) -> list[Placement]:
        """The sampled placements settled into contact (`contact.settle`), each on the table turned
        about z_W as well, ranked by the `constraining_grasps` whose screen fails (the most binding
        first; the target grasp counts as failing on a table face the face graph rules out,
        `on_non_goal_face`), then (for the target, when no resting face leads to a goal) by whether a grasp that puts
        it down at a goal on a support can take it there (`GoalSteering`), then by how far the
        target's resting face is from a goal face, then by score."""
        with self.timer.time("nodes"):
            asset = self.assets[mover]
            r_mover = self.radius[mover]
            table_z = float(self.scene.X_WT[2, 3])
            out = []
            for placement in sampled:
                on_table = placement.support.startswith(TABLE)
                X0 = placement.X_WO
                others = [(self.assets[n], X) for n, X in node.poses.items() if n != mover
                          and np.linalg.norm(X[:2, 3] - X0[:2, 3]) < r_mover + self.radius[n]]
                turns = yaw_turns(X0, get_asset(asset).p_OScm, self.config.table_yaws if on_table else 1)
                out += [Placement(mover, placement.support, X, placement.score)
                        for X in settle_all(asset, turns, others, table_z) if X is not None]
        grasps = self.constraining_grasps(node, mover)
        if not grasps or not out:
            return out
        with self.timer.time("edges"):
            self.set_world(node, hand_empty=True)
            fails = [tuple(f is not None for f in self.checker.screen_grasps(mover, grasps, [p.X_WO] * len(grasps)))
                     for p in out]
        fails = [(*f[:-1], f[-1] or off) for f, off in zip(fails, self.on_non_goal_face(mover, out))]
        to_goal = self.faces_to_goal(node, mover, out)
        bridges = [False] * len(out)
        if mover == self.target and self.steers_to_supports():
            self.support_goals()
            bridges = self.bridges_to_goal(node, out)
        order = sorted(range(len(out)), key=lambda k: (*fails[k], not bridges[k], to_goal[k], -out[k].score))
        return [out[k] for k in order]

    def world_pose(self, node: Node, name: str) -> np.ndarray:
        """Where `name` is at this node (the held object: in the hand at the start configuration)."""
        return self.placements.observed[name] if node.held == name else node.poses[name]

    def pick_grasps(self, node: Node, mover: str) -> list[Grasp]:
        """The mover's grasp candidates near its centre of mass whose cheap screen passes where it
        rests at this node (computed once per node; the full checks wait for `pick`)."""
        key = (node.id, mover)
        if key not in self._pick_grasps:
            with self.timer.time("edges"):
                self.set_world(node)
                X_WO = node.poses[mover]
                grasps = self.near_com_grasps(mover)
                order = list(range(min(len(grasps), self.config.grasps_per_edge)))
                if mover == self.target and self.turning:  # and its grasps that turn it closest to a goal face
                    progress = self.turn_graph(mover).progress
                    usable = self.from_above(X_WO, [self.X_OG(g) for g in grasps])
                    turning = [k for k in np.flatnonzero(usable & np.isfinite(progress)) if k >= len(order)]
                    order += sorted(turning, key=lambda k: progress[k])[: self.config.turn_grasps]
                if mover == self.target and self._bridges:  # and those that can put it down at a goal
                    bridges, taken = {id(g) for g in self._bridges}, set(order)
                    order += [k for k in range(len(grasps)) if k not in taken and id(grasps[k]) in bridges]
                fails = self.checker.screen_grasps(mover, [grasps[k] for k in order], [X_WO] * len(order))
                self._pick_grasps[key] = [grasps[k] for k, fail in zip(order, fails) if fail is None]
        return self._pick_grasps[key]

    def near_com_grasps(self, name: str) -> list[Grasp]:
        """`name`'s grasp candidates near its centre of mass, best first (farther out, gravity's lever
        arm turns the object in the fingers), whose fingers close on its model (`closes_on`)."""
        if name not in self._near_com:
            asset = get_asset(self.assets[name])
            near = [c.grasp for c in self.grasps.candidates(name)
                    if axis_distance(c.grasp, asset.p_OScm) <= self.config.max_com_offset_m]
            self._near_com[name] = [g for g, ok in zip(near, closes_on_each(asset.mesh, near)) if ok]
        return self._near_com[name]

    def X_OG(self, grasp: Grasp) -> np.ndarray:
        """X_OG of a grasp (cached; the grasp keeps its id)."""
        if id(grasp) not in self._X_OG:
            self._X_OG[id(grasp)] = (grasp, X_OG_from_grasp(grasp))
        return self._X_OG[id(grasp)][1]

    def pick(self, node: Node, mover: str, k: int) -> GraspOperation | None:
        """The full grasping operation of `pick_grasps(node, mover)[k]` if it is valid (cached)."""
        key = (node.id, mover, k)
        if key not in self._picks:
            with self.timer.time("edges"):
                self.set_world(node)
                op = self.checker.check_grasp(mover, self.pick_grasps(node, mover)[k], X_WO=node.poses[mover])
            self._picks[key] = op if op.success else None
        return self._picks[key]

    def graspable_at(self, node: Node, mover: str, X_WO: np.ndarray) -> bool:
        """Necessary test for an edge to X_WO, before its physics check: the held grasp passes the
        cheap `screen_grasp` there, or one of the mover's `pick_grasps` does and is a valid `pick`."""
        if node.held == mover:
            with self.timer.time("edges"):
                self.set_world(node, hand_empty=True)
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
            X_OGs = np.array([self.X_OG(g) for g in grasps])
            clear = np.flatnonzero(~self.checker.grippers_in_table(X_WO @ X_OGs))
        for start in range(0, len(clear), SCREEN_CHUNK):
            if time.perf_counter() > self.deadline:
                return
            ks = clear[start:start + SCREEN_CHUNK]
            with self.timer.time("edges"):
                self.set_world(node)
                fails = self.checker.screen_grasps(mover, [grasps[k] for k in ks], [X_WO] * len(ks), placing=True)
            for k, fail in zip(ks, fails):
                pick = self.pick(node, mover, int(k)) if fail is None else None
                if pick is not None:
                    yield pick

    def make_edge(self, node: Node, mover: str, placement: Placement):
        """A valid (pick, place) pair moving `mover` to `placement`, or None. Picks are checked in
        full only for grasps whose screen passes at the placement too."""
        if node.held == mover:
            with self.timer.time("edges"):
                self.set_world(node)
                place = self.checker.check_place(mover, node.held_grasp, placement.X_WO)
            return (None, place) if place.success else None
        for pick in self.usable_picks(node, mover, placement.X_WO):
            with self.timer.time("edges"):
                self.set_world(node)
                place = self.checker.check_place(mover, pick.grasp, placement.X_WO, q_ref=pick.q_lift)
            if place.success:
                return pick, place
        return None

    # ---- plans ------------------------------------------------------------------------------

    def path_to(self, node: Node) -> list[Node]:
        path = [node]
        while path[-1].parent is not None:
            path.append(self.nodes[path[-1].parent])
        return path[::-1]

    def realise(self, goal: Node, goal_op: GraspOperation) -> list[Step] | None:
        """Plan the arm motions of the path to `goal`; None (and the failed edge dropped) if one fails.
        Its placements must first recover from every tilt (`recovers`) and, with `drake_check_plans`,
        hold in Drake."""
        path = self.path_to(goal)
        q = np.asarray(self.scene.q0, float)
        steps: list[Step] = []
        for child in path[1:]:
            edge = self.edges[child.id]
            parent = self.nodes[edge.parent]
            if not self.recovers(parent, edge.placement, all_tilts=True) or (
                    self.config.drake_check_plans and not self.holds_in_drake(parent, child.id, edge.placement)):
                self.dead.add(child.id)
                return None
        aims = self.aimed_picks(path)
        self.drake_rests_ahead(aims)
        for parent, child in zip(path[:-1], path[1:]):
            edge = self.edges[child.id]
            if edge.pick is not None:
                pick = self.pick_step(q, parent, edge.pick, aims)
                if pick is None:
                    self.dead.add(child.id)
                    return None
                steps.append(pick)
                q = pick.trajectory.q[-1]
            self.set_world(parent)
            grasp = edge.pick.grasp if edge.pick is not None else parent.held_grasp
            step = self.motion.place_step(q, edge.place, grasp, parent.poses, edge.placement.support.split("@")[0])
            if step is None:
                self.dead.add(child.id)
                return None
            steps.append(step)
            q = edge.place.q_retreat
        final = self.pick_step(q, goal, goal_op, aims)
        if final is None:
            self.dead.add(goal.id)
            return None
        steps.append(final)
        return steps

    def pick_step(self, q: np.ndarray, node: Node, op: GraspOperation, aims: dict[tuple[int, str], str]) -> Step | None:
        """The pick step of `op` at `node` from q, aimed (`aimed_pick`) where `aims` has it."""
        poses = node.poses
        if (node.id, op.object_name) in aims:
            poses, op = self.aimed_pick(poses, op, aims[(node.id, op.object_name)])
        self.set_world(node)
        return self.motion.pick_step(q, op, poses)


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


def solve_regrasp(scene: Scene, *, sampler=None, time_limit: float = 60.0, seed: int = 0,
                  config: PlannerConfig | None = None, clouds_W: dict[str, np.ndarray] | None = None) -> Plan:
    """Plan pick-and-place steps that end with the scene's target held in the target grasp.

    `sampler`: any placement sampler with `sample(object_points, support_points, ...)` (default:
    the learned one, `make_sampler("learned")`). `clouds_W`: the objects' observed partial clouds in
    W at their scene poses (default: rendered from the scene's cameras).
    Planning failures are returned as a `Plan` with `success=False` and a reason.
    """
    config = config or PlannerConfig()
    if config.search not in ("best_first", "dfs"):
        raise ValueError(f"unknown search '{config.search}' (best_first or dfs)")
    start = time.perf_counter()
    deadline = start + time_limit
    timer = StageTimer()
    sampler_name = type(sampler).__name__ if sampler is not None else "PlacementSampler"

    def result(success: bool, steps=(), reason: str = "", graph: dict | None = None) -> Plan:
        timer.seconds["total"] = time.perf_counter() - start
        return Plan(scene.name, success, tuple(steps), reason, dict(timer.seconds), graph or {}, config.search,
                    sampler_name)

    held = scene.held_object
    if held is not None and held.name == scene.target_object and grasps_match(held.grasp, scene.target_grasp):
        return result(True, reason="the target is already held in the target grasp")
    reason = target_grasp_infeasibility(scene)
    if reason:
        return result(False, reason=reason)
    if sampler is None:
        from regrasp_tamp.placement import make_sampler

        sampler = make_sampler("learned")
    if config.recovery_tilt_deg > 0.0:
        start_worker()  # the second physics process starts while the cameras render
    with timer.time("perception"):
        observed, clouds_W = observe_scene(scene, clouds_W)
    graphs, failures = [], 0
    for attempt in _attempts(config):
        search = _Search(scene, sampler, attempt, seed, deadline, timer, clouds_W, observed)
        steps, failed = best_first(search, held)
        graphs.append(_graph(search))
        failures += failed
        if steps is not None:
            return result(True, steps, graph=_sum_graphs(graphs))
        if time.perf_counter() >= deadline:
            break
    graph = _sum_graphs(graphs)
    if time.perf_counter() >= deadline:
        why = f"no plan found within the time limit of {time_limit:.0f} s"
    else:
        why = (f"the streams ran dry: no reachable sequence of up to {config.max_depth} placements "
               "reaches the target grasp")
    if failures:
        why += f" ({failures} candidate plans failed: a placement unstable in Drake, or no arm motion)"
    return result(False, reason=f"{why}; {graph['nodes']} nodes, {graph['edges']} edges", graph=graph)


def _attempts(config: PlannerConfig) -> list[PlannerConfig]:
    """The configurations searched in turn while the streams run dry: `config`, then with the arm
    as close to the table at grasps and placements as `fallback_table_clearance_m`, then also with
    picks as far as `fallback_com_offset_m` from the centre of mass."""
    out = [config]
    if config.fallback_table_clearance_m is not None and config.table_clearance_m is None:
        out.append(replace(out[-1], table_clearance_m=config.fallback_table_clearance_m))
    wider = config.fallback_com_offset_m
    if wider is not None and wider > config.max_com_offset_m:
        out.append(replace(out[-1], max_com_offset_m=wider))
    return out


def _graph(search: _Search) -> dict:
    return {"nodes": len(search.nodes), "edges": len(search.edges), "expanded": search.expanded,
            "placement_queries": search.placements.calls, "dropped_edges": len(search.dead)}


def _sum_graphs(graphs: list[dict]) -> dict:
    """The sizes of the graphs searched, added up, and how many were searched."""
    return {**{k: sum(g[k] for g in graphs) for k in graphs[0]}, "searches": len(graphs)}


__all__ = ["Edge", "PlannerConfig", "solve_regrasp"]
