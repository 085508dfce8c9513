"""The interfaces the planner is written against: a placement sampler (`Sampler`) and an object model.

Any object with these attributes will do: `regrasp_tamp.placement`'s samplers are `Sampler`s; the
asset library's `Asset`s (`knowledge="models"`) and the perceived world model's `EstimatedModel`s
(`knowledge="perceived"`) are `ObjectModel`s (`regrasp_tamp.object_model`).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from regrasp_tamp.object_model import ObjectModel


class Samples(Protocol):
    poses: np.ndarray  # (N, 4, 4) transforms applied to the object as observed, best first
    scores: np.ndarray  # (N,)


class Sampler(Protocol):
    """Stable placements of an object on a support from their partial clouds (W, z up)."""

    def sample(self, object_points: np.ndarray, support_points: np.ndarray, *, num_samples: int,
               threshold: float, seed: int) -> Samples: ...

    def refine(self, object_points: np.ndarray, support_points: np.ndarray, poses: np.ndarray, *,
               threshold: float, seed: int) -> Samples: ...

    def score(self, object_points: np.ndarray, support_points: np.ndarray, poses: np.ndarray, *,
              seed: int) -> np.ndarray: ...


__all__ = ["ObjectModel", "Sampler", "Samples"]
