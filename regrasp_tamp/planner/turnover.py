"""Turning an object over on a flat support: which of its resting faces a pick-and-place links.

A top-down pick-and-place turns the object with the hand, so it changes the object's resting
face only between faces where one grasp approaches from above in both (the classic regrasp graph
of placements and grasps, Tournassoud, Lozano-Perez and Mazer 1987). The faces are those of the
object's model (the one the collision checker uses); the placements themselves come from the
sampler and the partial clouds, and, on a face one placement nearer the goal that the sampler
does not propose (a screwdriver standing on its end), from the face itself. The planner
(`TurnOverSteering`) uses this graph to choose the orientations it shows the placement sampler,
to rank placements and to estimate how many placements a node still needs; IK, collisions and
physics still decide every real edge. Also the two turns the planner shows the sampler: about the
vertical (`yaw_turns`) and to a grasp from above (`approach_down`).
"""

from __future__ import annotations

from collections import deque

import numpy as np
from scipy.spatial.transform import Rotation

from regrasp_tamp.manip.collision import CollisionWorld
from regrasp_tamp.manip.operations import OperationChecker
from regrasp_tamp.placement.geometry import yaw_matrix
from regrasp_tamp.plan import TABLE, Node, Placement, Support
from regrasp_tamp.planner.config import PlannerConfig
from regrasp_tamp.planner.graph import RegraspGraph, hand
from regrasp_tamp.planner.models import ObjectModel
from regrasp_tamp.planner.picks import GraspFrames, Picks, grasp_key
from regrasp_tamp.planner.streams import StageTimer, free_table_spots
from regrasp_tamp.scene import Grasp, Scene


def resting_faces(points_O: np.ndarray, max_faces: int = 8, min_probability: float = 0.01) -> list[np.ndarray]:
    """X_PO of the most probable resting poses of the hull of `points_O` on a plane P (z_P up;
    trimesh `compute_stable_poses`), most probable first."""
    import trimesh

    transforms, probabilities = trimesh.poses.compute_stable_poses(trimesh.convex.convex_hull(points_O))
    order = [k for k in np.argsort(-np.asarray(probabilities)) if probabilities[k] >= min_probability]
    return [np.asarray(transforms[k]) for k in order[:max_faces]]


class TurnGraph:
    """An object's resting faces linked by its grasps. `grasp_ok[f, g]`: grasp g can pick or
    place the object resting on face f (from above, the hand clear of the support);
    `goal_ok[f]`: the goal grasp can, on face f. Two faces are linked when one grasp can on both."""

    def __init__(self, grasp_ok: np.ndarray, goal_ok: np.ndarray):
        self.grasp_ok = np.asarray(grasp_ok, bool)
        self.goal_ok = np.asarray(goal_ok, bool)
        ok = self.grasp_ok.astype(int)
        self.linked = (ok @ ok.T) > 0
        self.to_goal = self._distances(list(np.flatnonzero(self.goal_ok)))
        # Per grasp: the fewest placements to a goal face from the faces it can put the object on.
        masked = np.where(self.grasp_ok, self.to_goal[:, None], np.inf)
        self.progress = masked.min(axis=0) if len(masked) else np.full(self.grasp_ok.shape[1], np.inf)

    def _distances(self, goals: list[int]) -> np.ndarray:
        """Placements from each face to a goal face (breadth-first over `linked`; inf: none)."""
        dist = np.full(len(self.goal_ok), np.inf)
        queue = deque(goals)
        dist[goals] = 0
        while queue:
            k = queue.popleft()
            for j in np.flatnonzero(self.linked[k]):
                if dist[j] == np.inf:
                    dist[j] = dist[k] + 1
                    queue.append(j)
        return dist

    def reachable(self, usable_now: np.ndarray) -> np.ndarray:
        """Faces one placement can bring the object to with one of the grasps usable now (bool per grasp)."""
        return self.grasp_ok[:, np.asarray(usable_now, bool)].any(axis=1)

    def placements_needed(self, goal_now: bool, reachable: np.ndarray) -> float:
        """0 if the goal grasp is usable now, else 1 + the fewest placements from a `reachable` face
        to a goal face (inf: no sequence of faces gets there)."""
        if goal_now:
            return 0.0
        return 1.0 + float(self.to_goal[np.asarray(reachable, bool)].min(initial=np.inf))

    def next_faces(self, reachable: np.ndarray, limit: int = 2) -> list[int]:
        """Up to `limit` of the `reachable` faces closest to a goal face, most probable first (none
        if no reachable face leads to a goal)."""
        faces = np.flatnonzero(np.asarray(reachable, bool) & np.isfinite(self.to_goal))
        if not len(faces):
            return []
        best = self.to_goal[faces].min()
        return [int(k) for k in faces if self.to_goal[k] == best][:limit]


class TurnOverSteering:
    """Steers the target over its resting faces on the table: each object's `TurnGraph` (faces of its
    model, grasps screened on them), the faces a node can reach, the placements it still needs (the
    best-first key) and the faces to show the sampler. `radius`: each object's footprint radius;
    `observed`: where each object was seen (X_WO)."""

    def __init__(self, scene: Scene, config: PlannerConfig, graph: RegraspGraph, models: dict[str, ObjectModel],
                 radius: dict[str, float], observed: dict[str, np.ndarray], frames: GraspFrames, picks: Picks,
                 world: CollisionWorld, checker: OperationChecker, timer: StageTimer):
        self.config, self.turn = config, config.turnover
        self.target, self.target_grasp, self.table_z = scene.target_object, scene.target_grasp, float(scene.X_WT[2, 3])
        self.table_spots_W = scene.table_spots_W(config.placements.table_spots_xy)  # follow X_WB, on the table
        self.graph, self.models, self.radius, self.observed = graph, models, radius, observed
        self.frames, self.picks, self.world, self.checker, self.timer = frames, picks, world, checker, timer
        self._turn_graphs: dict[str, TurnGraph] = {}
        self._faces: dict[str, list[np.ndarray]] = {}
        self._reachable: dict[tuple[int, str], np.ndarray] = {}
        self._needed: dict[int, float] = {}
        self._turning: bool | None = None

    @property
    def turning(self) -> bool:
        """Does the search steer the target over its resting faces (`TurnGraph`)? Only when a face
        where the target grasp passes its screen can be reached from another face: elsewhere (a
        goal only on a support, as in the teaser, or no face linked to a goal face) the faces say
        nothing about the way there, and the search ranks by steps alone."""
        if self._turning is None:
            to_goal = self.turn_graph(self.target).to_goal
            self._turning = bool(np.any(np.isfinite(to_goal) & (to_goal > 0)))
        return self._turning

    def turn_graph(self, name: str) -> TurnGraph:
        """`name`'s resting faces on the table (`resting_faces` of its model's hull, as X_WO at a free
        table spot, `faces`) linked by its grasps near the centre of mass: a grasp links the
        faces where it passes `screen_grasp` at one of `turn_yaws` turns about z_W, the other objects
        where they start; the target grasp is the target's goal."""
        if name not in self._turn_graphs:
            root = self.graph.root
            others = {n: X for n, X in root.poses.items() if n != name}
            spots = free_table_spots(others, self.radius, self.table_spots_W)
            xy = spots[0] if spots else self.observed[name][:2, 3]
            X_WP = np.eye(4)
            X_WP[:3, 3] = [xy[0], xy[1], self.table_z]
            points_O = np.asarray(self.models[name].mesh.vertices)
            X_POs = resting_faces(points_O, self.turn.faces, self.turn.face_probability)
            faces = [X_WP @ X_PO for X_PO in X_POs]
            grasps = self.frames.near_com(name)
            with self.timer.time("grasps"), self.world.at(root.poses, hand(root, empty=True)):
                grasp_ok = np.array([self.screens_on_face(name, X, grasps) for X in faces], bool)
                grasp_ok = grasp_ok.reshape(len(faces), len(grasps))
                goal_ok = np.array([name != self.target or self.screens_on_face(name, X, [self.target_grasp])[0]
                                    for X in faces], bool)
            self._faces[name] = faces
            self._turn_graphs[name] = TurnGraph(grasp_ok, goal_ok)
        return self._turn_graphs[name]

    def faces(self, name: str) -> list[np.ndarray]:
        """X_WO of `name` resting on each face of its `turn_graph`, at a free table spot."""
        self.turn_graph(name)
        return self._faces[name]

    def screens_on_face(self, name: str, X_WO: np.ndarray, grasps: list[Grasp]) -> np.ndarray:
        """Per grasp: does it pass `screen_grasp` with `name` at X_WO turned about z_W by one of
        `TurnOverConfig.yaws` angles? (the cheap `from_above` test first)."""
        turns = yaw_turns(X_WO, self.models[name].p_OScm, self.turn.yaws)
        out = np.zeros(len(grasps), bool)
        X_OGs = np.array([self.frames.X_OG(g) for g in grasps]).reshape(-1, 4, 4)
        for X in turns:
            todo = np.flatnonzero(~out)
            todo = todo[self.frames.from_above(X, X_OGs[todo])]
            fails = self.checker.screen_grasps(name, [grasps[k] for k in todo], [X] * len(todo))
            out[todo] = [fail is None for fail in fails]
        return out

    def reachable_faces(self, node: Node, mover: str) -> np.ndarray:
        """The mover's resting faces one placement may bring it to from this node (bool per face):
        with the held grasp if it is in the hand, else with a grasp that passes the screen where it is."""
        key = (node.id, mover)
        if key not in self._reachable:
            graph = self.turn_graph(mover)
            if node.held == mover:
                with self.timer.time("grasps"), self.world.at(node.poses, hand(node, empty=True)):
                    self._reachable[key] = np.array([self.screens_on_face(mover, X, [node.held_grasp])[0]
                                                     for X in self._faces[mover]], bool)
            else:
                usable = np.zeros(graph.grasp_ok.shape[1], bool)
                usable[[j for _, j in self._pick_columns(node, mover)]] = True
                self._reachable[key] = graph.reachable(usable)
        return self._reachable[key]

    def _pick_columns(self, node: Node, mover: str) -> list[tuple[int, int]]:
        """(k, j): the k-th of the node's `pick_grasps` of `mover` is column j of its `TurnGraph`."""
        columns = {grasp_key(g): j for j, g in enumerate(self.frames.near_com(mover))}
        return [(k, columns[grasp_key(g)]) for k, g in enumerate(self.picks.pick_grasps(node, mover))
                if grasp_key(g) in columns]

    def next_faces(self, node: Node, mover: str) -> list[int]:
        """Up to `TurnOverConfig.views` faces, the fewest placements from a goal face, that one placement can
        bring the mover to from this node: with the held grasp, or with a grasp that is a valid
        `pick` here (full checks only for the grasps that link the faces tried, nearest the goal
        first). Records the placements the node still needs for `placements_needed`."""
        graph = self.turn_graph(mover)
        reachable = self.reachable_faces(node, mover)
        if node.held != mover:
            columns = self._pick_columns(node, mover)
            for level in np.unique(graph.to_goal[reachable & np.isfinite(graph.to_goal)]):
                faces = [f for f in np.flatnonzero(reachable & (graph.to_goal == level))
                         if any(graph.grasp_ok[f, j] and self.picks.pick(node, mover, k) for k, j in columns)]
                if faces:
                    reachable = np.zeros_like(reachable)
                    reachable[faces] = True
                    break
            else:
                reachable = np.zeros_like(reachable)
        if mover == self.target:
            self._needed[node.id] = graph.placements_needed(False, reachable)
        return graph.next_faces(reachable, self.turn.views)

    def face_placements(self, node: Node, mover: str, support: Support, xy: np.ndarray,
                        sampled: list[Placement]) -> list[Placement]:
        """The mover resting on each of its `next_faces` at the table spot `xy` (its centre of mass
        above it), where none of the sampler's placements `sampled` rests on that face: samplers
        keep to the faces they learned (a screwdriver on its sides, never on its end), yet on the
        flat table the model's face is a resting pose (physics still certifies it). Score 0: not
        judged by the sampler. (The search asks only while `turning`, for a mover a grasp constrains.)"""
        proposed = {self.resting_face(mover, p.X_WO) for p in sampled}
        p_OScm = self.models[mover].p_OScm
        out = []
        for k in self.next_faces(node, mover):
            if k in proposed:
                continue
            X_WO = self._faces[mover][k].copy()
            X_WO[:2, 3] += np.asarray(xy) - (X_WO[:3, :3] @ p_OScm + X_WO[:3, 3])[:2]
            out.append(Placement(mover, support, X_WO, 0.0))
        return out

    def placements_needed(self, node: Node) -> float:
        """Estimated placements of the target still needed before the target grasp (`TurnGraph`),
        at most `max_depth`, for a node that failed the goal test (every node the search queues):
        from the faces the node's `next_faces` found, or (before) from those its screened grasps
        may reach; at least 1, even where the target grasp passes its cheap screen (in a box, on a
        support: the screen passed there and the full operation did not)."""
        needed = self._needed.get(node.id)
        if needed is None:
            needed = self.turn_graph(self.target).placements_needed(False, self.reachable_faces(node, self.target))
        return min(needed, float(self.config.search.max_depth))

    def resting_face(self, name: str, X_WO: np.ndarray, max_tilt_deg: float = 20.0) -> int | None:
        """The index of `name`'s face (in its `TurnGraph`) it rests on at X_WO: the face whose up
        direction is within `max_tilt_deg` of z_W seen in O; None if none is."""
        up_O = np.array([X[:3, :3].T @ [0.0, 0.0, 1.0] for X in self._faces[name]])
        cosines = up_O @ (X_WO[:3, :3].T @ [0.0, 0.0, 1.0])
        k = int(np.argmax(cosines))
        return k if cosines[k] > np.cos(np.radians(max_tilt_deg)) else None

    def faces_to_goal(self, node: Node, mover: str, placements: list[Placement]) -> list[float]:
        """Per placement of the target: how many placements its resting face still is from a goal
        face (`TurnGraph`); off the table's faces (on a support, tilted), as many as from where it is
        now (the most, where that is off them too).
        0 for the other objects, and when the search is not `turning`."""
        if mover != self.target or not self.turning:
            return [0.0] * len(placements)
        to_goal = self.turn_graph(mover).to_goal
        on_table = node.held != mover and node.supports.get(mover) == TABLE
        now = self.resting_face(mover, node.poses[mover]) if on_table else None
        now = float(to_goal.max(initial=0.0) if now is None else to_goal[now])
        faces = [self.resting_face(mover, p.X_WO) if p.support.is_table else None for p in placements]
        return [now if k is None else float(to_goal[k]) for k in faces]

    def on_non_goal_face(self, mover: str, placements: list[Placement]) -> list[bool]:
        """Per placement: is it the target, in a `turning` search, resting on one of its table faces
        where the face graph found the target grasp no use (`TurnGraph.goal_ok`)? The grasp's cheap
        screen may still pass there at some turn, but such a placement is no goal to rank first: on
        bench_06 the hammer's start face passed it at 40 placements per table spot, whose failed goal
        tests used up each spot's placements before those on the face one step from the goal."""
        if mover != self.target or not self.turning:
            return [False] * len(placements)
        goal_ok = self.turn_graph(mover).goal_ok
        faces = [self.resting_face(mover, p.X_WO) if p.support.is_table else None for p in placements]
        return [k is not None and not goal_ok[k] for k in faces]


def yaw_turns(X_WO: np.ndarray, p_OScm: np.ndarray, num: int) -> list[np.ndarray]:
    """X_WO and its turns by 2 pi k / num about the vertical line through the centre of mass p_OScm."""
    p_WScm = X_WO[:3, :3] @ p_OScm + X_WO[:3, 3]
    out = []
    for k in range(num):
        Y = yaw_matrix(2.0 * np.pi * k / num)
        Y[:3, 3] = p_WScm - Y[:3, :3] @ p_WScm
        out.append(Y @ X_WO)
    return out


def approach_down(X_WO: np.ndarray, X_OG: np.ndarray) -> np.ndarray:
    """X_WO turned about its origin by the smallest rotation that points G's approach axis z_G along -z_W."""
    a = X_WO[:3, :3] @ X_OG[:3, 2]
    down = np.array([0.0, 0.0, -1.0])
    axis = np.cross(a, down)
    s, c = np.linalg.norm(axis), float(np.dot(a, down))
    if s < 1e-9:
        R = np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    else:
        R = Rotation.from_rotvec(axis / s * np.arctan2(s, c)).as_matrix()
    out = X_WO.copy()
    out[:3, :3] = R @ X_WO[:3, :3]
    return out


__all__ = ["TurnGraph", "TurnOverSteering", "approach_down", "resting_faces", "yaw_turns"]
