"""Baseline placement samplers of the paper's Table 1, with the learned sampler's interface.

They have no classifier: every pose they propose (or are given to `refine`) gets score 1 and is kept.
"""

from __future__ import annotations

import time

import numpy as np
from scipy.spatial.transform import Rotation

from regrasp_tamp.placement.geometry import cloud_centre, translation
from regrasp_tamp.placement.sampler import PlacementSamples, check_clouds, check_poses, keep


class _Unjudged:
    """`refine` and `score` for a sampler without a classifier."""

    def score(self, object_points, support_points, poses, seed: int = 0) -> np.ndarray:
        """Score 1 for every given pose (a baseline has no judge)."""
        check_clouds(object_points, support_points)
        return np.ones(len(check_poses(poses)))

    def refine(self, object_points, support_points, poses, threshold: float = 0.8,
               seed: int = 0) -> PlacementSamples:
        """The given candidate placements as they are, each with score 1 (a baseline has no judge)."""
        check_clouds(object_points, support_points)
        poses = check_poses(poses)
        return keep(poses, np.ones(len(poses)), threshold, {})


class RandomSampler(_Unjudged):
    """Rotation uniform on SO(3); translation uniform in [+-0.05, +-0.05, z + 0.02] in the support's
    frame, z its top (the paper's Random baseline)."""

    def sample(self, object_points, support_points, num_samples: int = 128, threshold: float = 0.8,
               seed: int = 0) -> PlacementSamples:
        obj, sup = check_clouds(object_points, support_points)
        rng = np.random.default_rng(seed)
        start = time.perf_counter()
        c_o, c_s = obj.mean(axis=0), cloud_centre(sup)
        top = sup[:, 2].max() - c_s[2]
        T = np.repeat(np.eye(4)[None], num_samples, axis=0)
        T[:, :3, :3] = Rotation.random(num_samples, random_state=rng).as_matrix()
        T[:, :3, 3] = rng.uniform([-0.05, -0.05, top], [0.05, 0.05, top + 0.02], (num_samples, 3))
        all_T = translation(c_s)[None] @ T @ translation(-c_o)[None]
        return keep(all_T, np.ones(num_samples), threshold, {"proposal": time.perf_counter() - start})


class HeuristicSampler(_Unjudged):
    """xy within 0.9 of the support's radius, the object's lowest point 1 cm above the support's
    top, the object's longest axis (PCA of its cloud) horizontal, random yaw and roll about it."""

    def sample(self, object_points, support_points, num_samples: int = 128, threshold: float = 0.8,
               seed: int = 0) -> PlacementSamples:
        obj, sup = check_clouds(object_points, support_points)
        rng = np.random.default_rng(seed)
        start = time.perf_counter()
        c_o, c_s = obj.mean(axis=0), cloud_centre(sup)
        radius = np.linalg.norm(sup[:, :2] - c_s[:2], axis=1).max()
        top = sup[:, 2].max()
        axes = np.linalg.svd(obj - c_o, full_matrices=False)[2]  # rows: principal axes, longest first
        R_align = np.stack([axes[0], axes[1], np.cross(axes[0], axes[1])])  # longest axis -> x
        poses = []
        for _ in range(num_samples):
            R = Rotation.from_euler("zx", rng.uniform(0, 2 * np.pi, 2)).as_matrix() @ R_align
            moved = (obj - c_o) @ R.T
            r, phi = 0.9 * radius * np.sqrt(rng.uniform()), rng.uniform(0, 2 * np.pi)
            t = np.array([c_s[0] + r * np.cos(phi), c_s[1] + r * np.sin(phi), top + 0.01 - moved[:, 2].min()])
            T = np.eye(4)
            T[:3, :3], T[:3, 3] = R, t
            poses.append(T @ translation(-c_o))
        return keep(np.array(poses), np.ones(num_samples), threshold, {"proposal": time.perf_counter() - start})
