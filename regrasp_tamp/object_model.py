"""`ObjectModel`: what the planner, the collision checker, contact settling and the physics checks know
of an object. Both a library `Asset` (`knowledge="models"`) and a `world.EstimatedModel` estimated
from the cameras' clouds (`knowledge="perceived"`) are `ObjectModel`s.

Frame O is the model's own: parts, mesh, centre of mass and inertia are all expressed in it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

import numpy as np

if TYPE_CHECKING:
    import trimesh

# Where the planner's models come from (`solve_regrasp(knowledge=...)`): estimated from the cameras'
# clouds alone, or the library's true models
KNOWLEDGE = ("perceived", "models")


class ObjectModel(Protocol):
    """An object's shape and mass properties in its frame O."""

    name: str  # the model's body name in a station; unique to its shape (a library asset's name, or an
    # estimate's object name and content hash)
    parts: tuple  # `assets.shapes.Part`s (a convex mesh in O and its density): collision, settling, physics
    mass_kg: float
    p_OScm: np.ndarray  # centre of mass in O
    I_SScm_O: np.ndarray  # rotational inertia about the centre of mass, O axes
    extents_m: tuple[float, float, float] | np.ndarray  # the parts' axis-aligned extents in O

    @property
    def mesh(self) -> trimesh.Trimesh: ...  # the parts concatenated, in O

    @property
    def colour(self) -> tuple[float, float, float]: ...  # for illustration

    @property
    def cache_folder(self) -> str: ...  # the folder of the disk cache (under `paths.cache_dir()`) holding its
    # SDF model and derived shapes: unique to its shape


__all__ = ["KNOWLEDGE", "ObjectModel"]
