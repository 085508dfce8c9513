"""The interfaces the planner is written against: a placement sampler (`Sampler`) and an object model.

Any object with these attributes will do: `regrasp_tamp.placement`'s samplers are
`Sampler`s, the asset library's `Asset`s are `ObjectModel`s.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
import trimesh

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.scene import Scene


class Samples(Protocol):
    poses: np.ndarray  # (N, 4, 4) transforms applied to the object as observed, best first
    scores: np.ndarray  # (N,)


class Sampler(Protocol):
    """Stable placements of an object on a support from their partial clouds (W, z up)."""

    def sample(self, object_points: np.ndarray, support_points: np.ndarray, *, num_samples: int,
               threshold: float, seed: int) -> Samples: ...

    def refine(self, object_points: np.ndarray, support_points: np.ndarray, poses: np.ndarray, *,
               threshold: float, seed: int) -> Samples: ...


class ObjectModel(Protocol):
    """An object's shape in its frame O, as the planner uses it."""

    name: str
    mesh: trimesh.Trimesh  # in O
    p_OScm: np.ndarray  # centre of mass in O
    extents_m: np.ndarray  # the mesh's axis-aligned extents in O


def library_models(scene: Scene) -> dict[str, ObjectModel]:
    """The scene's objects' models from the asset library, by object name."""
    return {o.name: get_asset(o.asset) for o in scene.objects}


__all__ = ["ObjectModel", "Sampler", "Samples", "library_models"]
