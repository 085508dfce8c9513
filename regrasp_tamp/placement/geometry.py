"""Pose and point-cloud helpers shared by the placement networks (torch and numpy)."""

from __future__ import annotations

import numpy as np
import torch


def axis_angle_to_matrix(v: torch.Tensor) -> torch.Tensor:
    """Rotation matrices (..., 3, 3) from axis-angle vectors (..., 3) (Rodrigues' formula)."""
    angle = v.norm(dim=-1, keepdim=True).clamp_min(1e-8)
    k = v / angle
    kx, ky, kz = k.unbind(-1)
    zero = torch.zeros_like(kx)
    K = torch.stack([zero, -kz, ky, kz, zero, -kx, -ky, kx, zero], dim=-1).reshape(*v.shape[:-1], 3, 3)
    s, c = torch.sin(angle).unsqueeze(-1), torch.cos(angle).unsqueeze(-1)
    eye = torch.eye(3, dtype=v.dtype, device=v.device).expand(K.shape)
    return eye + s * K + (1 - c) * (K @ K)


def matrix_to_axis_angle(R: np.ndarray) -> np.ndarray:
    """Axis-angle vectors (..., 3) of rotation matrices (..., 3, 3) (numpy; via scipy)."""
    from scipy.spatial.transform import Rotation

    return Rotation.from_matrix(R.reshape(-1, 3, 3)).as_rotvec().reshape(*R.shape[:-2], 3)


def pose_6d_to_matrix(x: torch.Tensor) -> torch.Tensor:
    """(..., 6) [translation, axis-angle] -> (..., 4, 4) rigid transforms."""
    T = torch.zeros(*x.shape[:-1], 4, 4, dtype=x.dtype, device=x.device)
    T[..., :3, :3] = axis_angle_to_matrix(x[..., 3:])
    T[..., :3, 3] = x[..., :3]
    T[..., 3, 3] = 1.0
    return T


def transform_points(T: torch.Tensor, p: torch.Tensor) -> torch.Tensor:
    """Apply transforms T (..., 4, 4) to points p (..., N, 3)."""
    return p @ T[..., :3, :3].transpose(-1, -2) + T[..., None, :3, 3]


def cloud_centre(points: np.ndarray) -> np.ndarray:
    """The paper's normalisation centre of a cloud: (x mean, y mean, z min)."""
    return np.array([points[:, 0].mean(), points[:, 1].mean(), points[:, 2].min()])


def translation(p: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = p
    return T


def resample(points: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    """Exactly n points: a random subset, or all of them plus random repeats."""
    if len(points) >= n:
        return points[rng.choice(len(points), n, replace=False)]
    return np.concatenate([points, points[rng.choice(len(points), n - len(points), replace=True)]])


def yaw_matrix(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    T = np.eye(4)
    T[:2, :2] = [[c, -s], [s, c]]
    return T
