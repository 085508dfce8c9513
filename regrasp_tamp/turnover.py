"""Turning an object over on a flat support: which of its resting faces a pick-and-place links.

A top-down pick-and-place turns the object with the hand, so it changes the object's resting
face only between faces where one grasp approaches from above in both (the classic regrasp graph
of placements and grasps, Tournassoud, Lozano-Perez and Mazer 1987). The planner uses this graph
to choose the orientations it shows the placement sampler and to estimate how many placements a
node still needs; IK, collisions and physics still decide every real edge. Also the two turns
the planner shows the sampler: about the vertical (`yaw_turns`) and to a grasp from above
(`approach_down`).
"""

from __future__ import annotations

from collections import deque

import numpy as np
from scipy.spatial.transform import Rotation

from regrasp_tamp.placement.geometry import yaw_matrix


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


__all__ = ["TurnGraph", "approach_down", "resting_faces", "yaw_turns"]
