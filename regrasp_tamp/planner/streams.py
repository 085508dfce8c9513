"""Lazy streams the regrasp planner pulls from: placements (any sampler), grasps, and clouds.

Each stream computes on first request and caches, so a placement of an object on a support at
a given pose is sampled once however often the search comes back to it.
"""

from __future__ import annotations

import time
import zlib
from collections import defaultdict
from dataclasses import dataclass

import numpy as np
import trimesh

from regrasp_tamp.manip.grasp_synthesis import GraspCandidate, synthesize_grasps
from regrasp_tamp.plan import Placement, Support
from regrasp_tamp.planner.config import GRASP_SOURCES
from regrasp_tamp.planner.models import ObjectModel, Sampler

TABLE_PATCH_M = 0.4  # the ground patch the placement networks were trained with
TABLE_PATCH_POINTS = 1024


STAGES = ("perception", "placement_sampling", "placement_check", "grasps", "nodes", "edges", "search", "motion")


class StageTimer:
    """Wall time per planner stage, accumulated (every stage listed, 0 when unused)."""

    def __init__(self):
        self.seconds: dict[str, float] = defaultdict(float, dict.fromkeys(STAGES, 0.0))

    def time(self, stage: str):
        timer = self

        class _Scope:
            def __enter__(self):
                self.start = time.perf_counter()

            def __exit__(self, *exc):
                timer.seconds[stage] += time.perf_counter() - self.start

        return _Scope()


def table_patch(centre_xy: np.ndarray, z: float = 0.0, seed: int = 0) -> np.ndarray:
    """A table-top cloud: a square patch of points at height z around `centre_xy` (W)."""
    rng = np.random.default_rng([seed, 11])
    xy = rng.uniform(-TABLE_PATCH_M / 2, TABLE_PATCH_M / 2, (TABLE_PATCH_POINTS, 2)) + centre_xy
    return np.concatenate([xy, np.full((TABLE_PATCH_POINTS, 1), z)], axis=1)


def moved_cloud(points_W: np.ndarray, X_WO_from: np.ndarray, X_WO_to: np.ndarray) -> np.ndarray:
    """An object's cloud observed at X_WO_from, carried with the object to X_WO_to."""
    X = X_WO_to @ np.linalg.inv(X_WO_from)
    return points_W @ X[:3, :3].T + X[:3, 3]


@dataclass(frozen=True)
class PlacementKey:
    object_name: str
    support: Support
    support_pose_hash: int
    object_orientation_hash: int


class PlacementStream:
    """Stable placements of an object on a support (another object at its pose, or a table patch),
    proposed by `sampler` from the partial clouds, best score first. The sampler sees the clouds in
    the robot's base frame B (`X_WB`; W itself when the robot stands at the origin): the learned
    samplers are not equivariant to turns about z, and so a layout turned in W gets the same proposals."""

    def __init__(self, sampler: Sampler, clouds_W: dict[str, np.ndarray], observed_X_WO: dict[str, np.ndarray],
                 timer: StageTimer, num_samples: int = 32, threshold: float = 0.8, seed: int = 0,
                 X_WB: np.ndarray | None = None):
        self.sampler, self.clouds_W, self.observed = sampler, clouds_W, observed_X_WO
        identity = X_WB is None or np.array_equal(X_WB, np.eye(4))
        self.X_WB, self.X_BW = (None, None) if identity else (np.asarray(X_WB, float), np.linalg.inv(X_WB))
        self.timer, self.num_samples, self.threshold, self.seed = timer, num_samples, threshold, seed
        self._cache: dict[PlacementKey, list[Placement]] = {}
        self.calls = 0

    def cloud_at(self, name: str, X_WO: np.ndarray) -> np.ndarray:
        return moved_cloud(self.clouds_W[name], self.observed[name], X_WO)

    def placements(self, object_name: str, X_WO_now: np.ndarray, support: Support,
                   support_cloud_W: np.ndarray) -> list[Placement]:
        """Placements of `object_name` (now at X_WO_now) on `support` whose cloud is given (W)."""
        # The samplers centre both clouds, so placements depend on the object's orientation, not on
        # where it is: one query serves every position of the object in the same orientation.
        key = PlacementKey(object_name, support, zlib.crc32(np.round(support_cloud_W[:8], 4).tobytes()),
                           zlib.crc32(np.round(X_WO_now[:3, :3], 4).tobytes()))
        if key not in self._cache:
            with self.timer.time("placement_sampling"):
                object_cloud = self.cloud_at(object_name, X_WO_now)
                out = self.sampler.sample(self._in_B(object_cloud), self._in_B(support_cloud_W),
                                          num_samples=self.num_samples, threshold=self.threshold,
                                          seed=self.seed + self.calls)
            self.calls += 1
            self._cache[key] = [Placement(object_name, support, T @ X_WO_now, float(s))
                                for T, s in zip(self._to_W(out.poses), out.scores)]
        return self._cache[key]

    def refined(self, object_name: str, X_WO_now: np.ndarray, support: Support, support_cloud_W: np.ndarray,
                candidates_X_WO: list[np.ndarray]) -> list[Placement]:
        """Candidate poses of `object_name` (now at X_WO_now) on `support`, from elsewhere than the
        sampler's proposals, judged and refined by the sampler (`refine`), all of them best first (they
        are physically plausible by construction: the score ranks them, physics judges them; not cached)."""
        if not candidates_X_WO:
            return []
        with self.timer.time("placement_sampling"):
            X_now_inv = np.linalg.inv(X_WO_now)
            poses = np.array([X @ X_now_inv for X in candidates_X_WO])
            if self.X_WB is not None:
                poses = self.X_BW @ poses @ self.X_WB
            out = self.sampler.refine(self._in_B(self.cloud_at(object_name, X_WO_now)), self._in_B(support_cloud_W),
                                      poses, threshold=-np.inf, seed=self.seed + self.calls)
        self.calls += 1
        return [Placement(object_name, support, T @ X_WO_now, float(s))
                for T, s in zip(self._to_W(out.poses), out.scores)]

    def scores(self, object_name: str, X_WO_now: np.ndarray, support_cloud_W: np.ndarray,
               candidates_X_WO: list[np.ndarray]) -> np.ndarray:
        """The sampler's score of `object_name` (now at X_WO_now) at each of `candidates_X_WO` on the
        support whose cloud is given (W), as they are (`Sampler.score`)."""
        if not candidates_X_WO:
            return np.zeros(0)
        with self.timer.time("placement_check"):
            X_now_inv = np.linalg.inv(X_WO_now)
            poses = np.array([X @ X_now_inv for X in candidates_X_WO])
            if self.X_WB is not None:
                poses = self.X_BW @ poses @ self.X_WB
            return self.sampler.score(self._in_B(self.cloud_at(object_name, X_WO_now)), self._in_B(support_cloud_W),
                                      poses, seed=self.seed)

    def _in_B(self, points_W: np.ndarray) -> np.ndarray:
        return points_W if self.X_WB is None else points_W @ self.X_BW[:3, :3].T + self.X_BW[:3, 3]

    def _to_W(self, poses_B: np.ndarray) -> np.ndarray:
        """Transforms of the object as observed, from B to W (T_W = X_WB T_B X_BW)."""
        return poses_B if self.X_WB is None else self.X_WB @ np.asarray(poses_B) @ self.X_BW


class GraspStream:
    """Ranked grasp candidates of each object (object frame), synthesised once: from its observed
    cloud (`source` "cloud"), from a cloud sampled on its model's whole surface with the model's
    normals ("model": sides the cameras did not see get grasps too; `models`: the object models by
    name), or the cloud's followed by the model's ("cloud+model")."""

    SOURCES = GRASP_SOURCES
    MODEL_POINTS = 2048

    def __init__(self, clouds_W: dict[str, np.ndarray], observed_X_WO: dict[str, np.ndarray], timer: StageTimer,
                 models: dict[str, ObjectModel] | None = None, source: str = "cloud"):
        if source not in self.SOURCES or (source != "cloud" and models is None):
            raise ValueError(f"grasp source '{source}': choose from {self.SOURCES} (the model ones need `models`)")
        self.clouds_W, self.observed, self.timer = clouds_W, observed_X_WO, timer
        self.models, self.source = models, source
        self._cache: dict[str, tuple[GraspCandidate, ...]] = {}

    def candidates(self, name: str) -> tuple[GraspCandidate, ...]:
        if name not in self._cache:
            with self.timer.time("grasps"):
                out: tuple[GraspCandidate, ...] = ()
                if self.source != "model":
                    out += synthesize_grasps(self.clouds_W[name], self.observed[name]).candidates
                if self.source != "cloud":
                    mesh = self.models[name].mesh
                    points_O, faces = trimesh.sample.sample_surface(mesh, self.MODEL_POINTS,
                                                                    seed=zlib.crc32(name.encode()))
                    out += synthesize_grasps(points_O, self.observed[name], points_in_world=False,
                                             normals_O=mesh.face_normals[faces]).candidates
                self._cache[name] = out
        return self._cache[name]


def free_table_spots(poses: dict[str, np.ndarray], extents: dict[str, float], candidates_xy: np.ndarray,
                     clearance_m: float = 0.06) -> list[np.ndarray]:
    """Candidate table spots (xy) farther than their clearance from every resting object."""
    free = []
    for xy in candidates_xy:
        if all(np.linalg.norm(X[:2, 3] - xy) > extents[name] + clearance_m for name, X in poses.items()):
            free.append(np.asarray(xy, float))
    return free


def distinct_placements(placements: list[Placement], limit: int, min_shift_m: float = 0.01,
                        min_turn_rad: float = 0.2) -> list[Placement]:
    """Up to `limit` placements, best first, each farther than the thresholds from those kept."""
    kept: list[Placement] = []
    for p in placements:
        if len(kept) >= limit:
            break
        if all(np.linalg.norm(p.X_WO[:3, 3] - k.X_WO[:3, 3]) > min_shift_m
               or _angle_between(p.X_WO[:3, :3], k.X_WO[:3, :3]) > min_turn_rad for k in kept):
            kept.append(p)
    return kept


def _angle_between(R_a: np.ndarray, R_b: np.ndarray) -> float:
    return float(np.arccos(np.clip((np.trace(R_a.T @ R_b) - 1.0) / 2.0, -1.0, 1.0)))


__all__ = ["GraspStream", "PlacementStream", "StageTimer", "distinct_placements", "free_table_spots",
           "moved_cloud", "table_patch"]
