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

Z_W = np.array([0.0, 0.0, 1.0])


class TurnGraph:
    """An object's resting faces (R_WO of its hull's most probable resting poses on a plane,
    trimesh) linked by its grasps (approach axes z_G in O). A grasp "points down" in an
    orientation when its approach has z_W below -`min_down`."""

    def __init__(self, points_O: np.ndarray, approaches_O: np.ndarray, goal_approach_O: np.ndarray | None = None,
                 max_faces: int = 8, min_probability: float = 0.01, min_down: float = 0.3):
        import trimesh

        transforms, probabilities = trimesh.poses.compute_stable_poses(trimesh.convex.convex_hull(points_O))
        order = [k for k in np.argsort(-np.asarray(probabilities)) if probabilities[k] >= min_probability]
        self.faces_R_WO = [np.asarray(transforms[k])[:3, :3] for k in order[:max_faces]]
        self.approaches_O = np.asarray(approaches_O, float).reshape(-1, 3)
        self.goal_approach_O = None if goal_approach_O is None else np.asarray(goal_approach_O, float)
        self.min_down = min_down
        down = np.stack([self._down(R, self.approaches_O) for R in self.faces_R_WO]) if self.faces_R_WO else \
            np.zeros((0, len(self.approaches_O)), bool)
        self.linked = (down.astype(int) @ down.T.astype(int)) > 0  # faces x faces: one grasp points down in both
        self.to_goal = self._distances([k for k, R in enumerate(self.faces_R_WO) if self.at_goal(R)])

    def _down(self, R_WO: np.ndarray, approaches_O: np.ndarray) -> np.ndarray:
        return approaches_O @ (R_WO.T @ Z_W) < -self.min_down

    def _distances(self, goals: list[int]) -> np.ndarray:
        """Placements from each face to a goal face (breadth-first over `linked`; inf: none)."""
        dist = np.full(len(self.faces_R_WO), np.inf)
        queue = deque(goals)
        dist[goals] = 0
        while queue:
            k = queue.popleft()
            for j in np.flatnonzero(self.linked[k]):
                if dist[j] == np.inf:
                    dist[j] = dist[k] + 1
                    queue.append(j)
        return dist

    def at_goal(self, R_WO: np.ndarray) -> bool:
        """Whether the goal grasp points down with the object in orientation R_WO (no goal: always)."""
        return self.goal_approach_O is None or bool(self._down(R_WO, self.goal_approach_O[None])[0])

    def reachable(self, R_WO: np.ndarray, approaches_O: np.ndarray | None = None) -> list[int]:
        """Faces one placement can bring the object to from orientation R_WO, with one of
        `approaches_O` (default: all the graph's grasps) pointing down before and after."""
        approaches = self.approaches_O if approaches_O is None else np.asarray(approaches_O, float).reshape(-1, 3)
        usable = approaches[self._down(R_WO, approaches)]
        return [k for k, R in enumerate(self.faces_R_WO) if self._down(R, usable).any()]

    def placements_needed(self, R_WO: np.ndarray) -> float:
        """0 if the goal grasp points down at R_WO, else 1 + the fewest placements from a face
        reachable from there to a goal face (inf: no sequence of faces gets there)."""
        if self.at_goal(R_WO):
            return 0.0
        return 1.0 + min((float(self.to_goal[k]) for k in self.reachable(R_WO)), default=np.inf)

    def progress(self, approaches_O: np.ndarray) -> np.ndarray:
        """Per grasp, the fewest placements to a goal face from the faces where it points down (inf:
        none): a pick with a grasp of lower value can turn the object closer to the goal."""
        approaches = np.asarray(approaches_O, float).reshape(-1, 3)
        out = np.full(len(approaches), np.inf)
        for k, R in enumerate(self.faces_R_WO):
            down = self._down(R, approaches)
            out[down] = np.minimum(out[down], self.to_goal[k])
        return out

    def next_faces(self, R_WO: np.ndarray, approaches_O: np.ndarray | None = None, limit: int = 2) -> list[np.ndarray]:
        """R_WO of up to `limit` faces reachable from R_WO that are closest to a goal face, most
        probable first (faces with no way to a goal are left out)."""
        reachable = [k for k in self.reachable(R_WO, approaches_O) if np.isfinite(self.to_goal[k])]
        if not reachable:
            return []
        best = min(self.to_goal[k] for k in reachable)
        return [self.faces_R_WO[k] for k in reachable if self.to_goal[k] == best][:limit]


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


__all__ = ["TurnGraph", "approach_down", "yaw_turns"]
