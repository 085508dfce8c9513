"""Cross-entropy-method refinement of placement poses against the stability classifier's score."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import torch

from regrasp_tamp.placement.geometry import axis_angle_to_matrix


@dataclass(frozen=True)
class CEMConfig:
    """CEM settings (docs/placement.md); the paper's released code uses population 4, 2 elites,
    1 iteration, std 0.01 on every proposal (barely a refinement)."""

    population: int = 8
    elites: int = 2
    iterations: int = 2
    std_translation_m: float = 0.01
    std_rotation_rad: float = 0.08
    refine_top_k: int | None = 32  # refine the K best-scored proposals (None: all of them)


def perturb(T: torch.Tensor, delta: torch.Tensor, centre: torch.Tensor) -> torch.Tensor:
    """Apply 6-D deltas (..., 6) [translation, axis-angle about `centre` (..., 3)] to poses (..., 4, 4)."""
    R = axis_angle_to_matrix(delta[..., 3:])
    D = torch.zeros_like(T)
    D[..., :3, :3] = R
    D[..., :3, 3] = centre - (R @ centre.unsqueeze(-1)).squeeze(-1) + delta[..., :3]
    D[..., 3, 3] = 1.0
    return D @ T


@torch.no_grad()
def cem_refine(score: Callable[[torch.Tensor], torch.Tensor], T: torch.Tensor, scores: torch.Tensor,
               centres: torch.Tensor, config: CEMConfig,
               generator: torch.Generator) -> tuple[torch.Tensor, torch.Tensor]:
    """Refine poses T (K, 4, 4) with initial `scores` (K,); `centres` (K, 3) are the rotation
    centres (the placed object's centroid). Returns the best pose seen per proposal and its
    score, so no score ever goes down."""
    order = torch.argsort(scores, descending=True)
    chosen = order[: config.refine_top_k] if config.refine_top_k is not None else order
    best_T, best_s = T.clone(), scores.clone()
    if config.iterations <= 0 or len(chosen) == 0:
        return best_T, best_s
    T0, c0 = T[chosen], centres[chosen]
    n = len(chosen)
    mean = torch.zeros(n, 6)
    std = torch.tensor([config.std_translation_m] * 3 + [config.std_rotation_rad] * 3).expand(n, 6).clone()
    for _ in range(config.iterations):
        delta = mean.unsqueeze(1) + std.unsqueeze(1) * torch.randn(n, config.population, 6, generator=generator)
        candidates = perturb(T0.unsqueeze(1).expand(-1, config.population, -1, -1), delta,
                             c0.unsqueeze(1).expand(-1, config.population, -1))
        s = score(candidates.reshape(-1, 4, 4)).reshape(n, config.population)
        top = s.topk(config.elites, dim=1)
        elite = torch.gather(delta, 1, top.indices.unsqueeze(-1).expand(-1, -1, 6))
        mean, std = elite.mean(dim=1), elite.std(dim=1).clamp_min(1e-4)
        improved = top.values[:, 0] > best_s[chosen]
        idx = chosen[improved]
        best_s[idx] = top.values[improved, 0]
        best_T[idx] = candidates[improved, top.indices[improved, 0]]
    return best_T, best_s
