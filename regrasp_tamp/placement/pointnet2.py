"""PointNet++ in plain PyTorch (Qi et al. 2017): farthest point sampling, ball query, grouping,
set abstraction (single- and multi-scale) and feature propagation. Batched; points are (B, N, 3)
and features (B, N, C), all float32 (distances in bf16 lose neighbours)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch
from torch import nn


def farthest_point_sample(xyz: torch.Tensor, num_samples: int) -> torch.Tensor:
    """Indices (B, S) of S points chosen by iterative farthest point sampling (first point: index 0)."""
    if xyz.requires_grad or xyz.device.type != "cpu" or xyz.dtype != torch.float32:
        return _farthest_point_sample(xyz, num_samples)
    # The loop is S tiny steps: numpy's per-call cost on a CPU is a fraction of torch's, and the
    # float32 arithmetic (and the first index among equal maxima) is the same.
    planes = xyz.detach().permute(2, 0, 1).contiguous().numpy()
    return torch.from_numpy(_farthest_point_sample_numpy(planes, num_samples))


def _farthest_point_sample(xyz: torch.Tensor, num_samples: int) -> torch.Tensor:
    B, N, _ = xyz.shape
    indices = torch.zeros(B, num_samples, dtype=torch.long, device=xyz.device)
    distance = torch.full((B, N), float("inf"), device=xyz.device)
    farthest = torch.zeros(B, dtype=torch.long, device=xyz.device)
    batch = torch.arange(B, device=xyz.device)
    # Contiguous coordinate planes: a sum over a length-3 last axis is ~3x slower on a CPU.
    x, y, z = (c.contiguous() for c in xyz.unbind(-1))
    for i in range(num_samples):
        indices[:, i] = farthest
        c = xyz[batch, farthest]
        d2 = (x - c[:, 0:1]) ** 2 + (y - c[:, 1:2]) ** 2 + (z - c[:, 2:3]) ** 2
        distance = torch.minimum(distance, d2)
        farthest = distance.argmax(-1)
    return indices


def _farthest_point_sample_numpy(planes: np.ndarray, num_samples: int) -> np.ndarray:
    """`farthest_point_sample` on coordinate planes (3, B, N)."""
    x, y, z = planes
    B, N = x.shape
    indices = np.zeros((B, num_samples), np.int64)
    distance = np.full((B, N), np.inf, np.float32)
    farthest = np.zeros(B, np.int64)
    batch = np.arange(B)
    d2 = np.empty((B, N), np.float32)
    t = np.empty((B, N), np.float32)
    for i in range(num_samples):
        indices[:, i] = farthest
        np.subtract(x, x[batch, farthest][:, None], out=d2)
        np.multiply(d2, d2, out=d2)
        np.subtract(y, y[batch, farthest][:, None], out=t)
        np.multiply(t, t, out=t)
        np.add(d2, t, out=d2)
        np.subtract(z, z[batch, farthest][:, None], out=t)
        np.multiply(t, t, out=t)
        np.add(d2, t, out=d2)
        np.minimum(distance, d2, out=distance)
        farthest = distance.argmax(-1)
    return indices


def gather(points: torch.Tensor, indices: torch.Tensor) -> torch.Tensor:
    """points (B, N, C), indices (B, ...) -> (B, ..., C)."""
    B = points.shape[0]
    flat = indices.reshape(B, -1)
    out = torch.gather(points, 1, flat.unsqueeze(-1).expand(-1, -1, points.shape[-1]))
    return out.reshape(*indices.shape, points.shape[-1])


def ball_query(xyz: torch.Tensor, centres: torch.Tensor, radius: float, k: int) -> torch.Tensor:
    """Indices (B, S, k) of up to k points within `radius` of each centre; short neighbourhoods
    repeat their nearest point (every centre is itself a point, so none is empty)."""
    d2 = torch.cdist(centres, xyz) ** 2  # (B, S, N)
    k = min(k, xyz.shape[1])
    nearest_d2, nearest = d2.topk(k, dim=-1, largest=False)
    outside = nearest_d2 > radius * radius
    return torch.where(outside, nearest[..., :1].expand_as(nearest), nearest)


class SharedMLP(nn.Sequential):
    """Pointwise MLP over the last dimension with batch norm and ReLU."""

    def __init__(self, channels: Sequence[int]):
        layers: list[nn.Module] = []
        for c_in, c_out in zip(channels[:-1], channels[1:]):
            layers += [nn.Linear(c_in, c_out, bias=False), _PointBatchNorm(c_out), nn.ReLU(inplace=True)]
        super().__init__(*layers)


class _PointBatchNorm(nn.BatchNorm1d):
    """BatchNorm over the channel (last) dimension of any (..., C) tensor."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        shape = x.shape
        return super().forward(x.reshape(-1, shape[-1])).reshape(shape)


@torch.no_grad()
def fold_batch_norms(module: nn.Module) -> nn.Module:
    """Fold every batch norm that follows a linear layer in a `nn.Sequential` into that layer, for
    inference (the same function of the input in eval mode, one pass fewer over the features);
    in place, returns `module` in eval mode."""
    module.eval()
    for seq in [m for m in module.modules() if isinstance(m, nn.Sequential)]:
        for i in range(len(seq) - 1):
            linear, norm = seq[i], seq[i + 1]
            if not (isinstance(linear, nn.Linear) and isinstance(norm, nn.BatchNorm1d)):
                continue
            scale = norm.weight / torch.sqrt(norm.running_var + norm.eps)
            bias = linear.bias if linear.bias is not None else torch.zeros_like(norm.running_mean)
            fused = nn.Linear(linear.in_features, linear.out_features)
            fused.weight.copy_(linear.weight * scale.unsqueeze(1))
            fused.bias.copy_((bias - norm.running_mean) * scale + norm.bias)
            seq[i], seq[i + 1] = fused, nn.Identity()
    return module


class SetAbstraction(nn.Module):
    """Sample centroids, group neighbours at one or more radii, apply a PointNet per group, max-pool.

    `num_centroids=None` groups all points around the origin (the global feature)."""

    def __init__(self, num_centroids: int | None, radii: Sequence[float], neighbours: Sequence[int],
                 in_channels: int, mlps: Sequence[Sequence[int]]):
        super().__init__()
        self.num_centroids, self.radii, self.neighbours = num_centroids, list(radii), list(neighbours)
        self.mlps = nn.ModuleList(SharedMLP([in_channels + 3, *mlp]) for mlp in mlps)
        self.out_channels = sum(mlp[-1] for mlp in mlps)

    def forward(self, xyz: torch.Tensor, features: torch.Tensor | None) -> tuple[torch.Tensor, torch.Tensor]:
        if self.num_centroids is None:
            grouped = xyz.unsqueeze(1)
            if features is not None:
                grouped = torch.cat([grouped, features.unsqueeze(1)], dim=-1)
            return xyz.new_zeros(xyz.shape[0], 1, 3), self.mlps[0](grouped).amax(dim=2)
        centres = gather(xyz, farthest_point_sample(xyz, self.num_centroids))
        outputs = []
        for radius, k, mlp in zip(self.radii, self.neighbours, self.mlps):
            idx = ball_query(xyz, centres, radius, k)
            grouped = gather(xyz, idx) - centres.unsqueeze(2)
            if features is not None:
                grouped = torch.cat([grouped, gather(features, idx)], dim=-1)
            outputs.append(mlp(grouped).amax(dim=2))
        return centres, torch.cat(outputs, dim=-1)


class FeaturePropagation(nn.Module):
    """Interpolate coarse features back to finer points (inverse-distance over 3 neighbours)."""

    def __init__(self, in_channels: int, mlp: Sequence[int]):
        super().__init__()
        self.mlp = SharedMLP([in_channels, *mlp])

    def forward(self, xyz_fine: torch.Tensor, xyz_coarse: torch.Tensor, features_fine: torch.Tensor | None,
                features_coarse: torch.Tensor) -> torch.Tensor:
        if xyz_coarse.shape[1] == 1:
            interpolated = features_coarse.expand(-1, xyz_fine.shape[1], -1)
        else:
            d2 = torch.cdist(xyz_fine, xyz_coarse) ** 2
            d2, idx = d2.topk(3, dim=-1, largest=False)
            weights = 1.0 / (d2 + 1e-8)
            weights = weights / weights.sum(-1, keepdim=True)
            interpolated = (gather(features_coarse, idx) * weights.unsqueeze(-1)).sum(2)
        if features_fine is not None:
            interpolated = torch.cat([interpolated, features_fine], dim=-1)
        return self.mlp(interpolated)


class PointNet2Encoder(nn.Module):
    """Set-abstraction levels ending in a global feature (B, out_channels)."""

    def __init__(self, levels: Sequence[dict], in_channels: int = 0, out_channels: int = 128):
        super().__init__()
        self.levels = nn.ModuleList()
        channels = in_channels
        for level in levels:
            sa = SetAbstraction(level.get("centroids"), level.get("radii", [0.0]), level.get("neighbours", [0]),
                                channels, level["mlps"])
            self.levels.append(sa)
            channels = sa.out_channels
        self.head = nn.Sequential(nn.Linear(channels, 2 * out_channels), nn.BatchNorm1d(2 * out_channels),
                                  nn.ReLU(inplace=True), nn.Linear(2 * out_channels, out_channels),
                                  nn.BatchNorm1d(out_channels), nn.ReLU(inplace=True))
        self.out_channels = out_channels

    def forward(self, xyz: torch.Tensor, features: torch.Tensor | None = None) -> torch.Tensor:
        for level in self.levels:
            xyz, features = level(xyz, features)
        return self.head(features.squeeze(1))
