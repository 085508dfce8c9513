"""The asset library: procedurally generated objects and supports, their split and their SDF models.

Each asset has a stable name (`spoon_03`), a category, a kind (`object` or `support`) and a split by
instance (`train` or `test`). Asset frame O: centred on the xy bounding box of the asset in its
canonical resting pose, z = 0 at its lowest point, so `X_WO` with z = 0 stands it on the table.
"""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh

from regrasp_tamp.assets.shapes import OBJECT_SHAPES, SUPPORT_SHAPES, Part
from regrasp_tamp.errors import InputError
from regrasp_tamp.object_model import ObjectModel
from regrasp_tamp.paths import CACHE_PACKAGE, cache_dir

LIBRARY_SEED = 2021
LIBRARY_VERSION = "assets-v1"
OBJECTS_PER_CATEGORY = 7
SUPPORTS_PER_CATEGORY = 10
TEST_FRACTION = 0.25

_COLOURS = {
    "spoon": (0.75, 0.75, 0.78), "fork": (0.70, 0.72, 0.76), "knife": (0.66, 0.68, 0.70),
    "hammer": (0.55, 0.35, 0.20), "wrench": (0.45, 0.47, 0.52), "spatula": (0.85, 0.35, 0.20),
    "corkscrew": (0.50, 0.30, 0.15), "screwdriver": (0.90, 0.70, 0.10), "mug": (0.20, 0.45, 0.75),
    "bowl": (0.92, 0.90, 0.82), "box": (0.72, 0.58, 0.38),
}


class UnknownAssetError(InputError, KeyError):
    """An asset name that the library does not hold."""

    def __str__(self) -> str:
        return str(self.args[0])


@dataclass(frozen=True, eq=False)
class Asset:
    """One generated asset: convex parts in frame O and its rigid-body mass properties."""

    name: str
    category: str
    kind: str
    split: str
    parts: tuple[Part, ...] = field(repr=False)
    mass_kg: float
    p_OScm: np.ndarray = field(repr=False)  # centre of mass in O
    I_SScm_O: np.ndarray = field(repr=False)  # rotational inertia about the centre of mass, O axes
    extents_m: tuple[float, float, float]
    visual: trimesh.Trimesh | None = field(default=None, repr=False)  # a user object's own mesh, in O
    rgb: tuple[float, float, float] | None = None  # a user object's colour (the library's is by category)
    folder: str | None = None  # a user object's cache folder (see `cache_folder`)

    @functools.cached_property
    def mesh(self) -> trimesh.Trimesh:
        """The visual mesh in O: a user object's own mesh, or all parts concatenated (parts may overlap)."""
        if self.visual is not None:
            return self.visual
        return trimesh.util.concatenate([p.mesh for p in self.parts])

    @property
    def colour(self) -> tuple[float, float, float]:
        return self.rgb if self.rgb is not None else _COLOURS[self.category]

    @property
    def cache_folder(self) -> str:
        """Its folder in the disk cache (`paths.cache_dir()`): SDF model and derived shapes; unique to
        its shape (a user object's is keyed by the hash of its file and settings, `assets.user`)."""
        return self.folder if self.folder is not None else f"{LIBRARY_VERSION}/{self.name}"

    def summary(self) -> dict:
        return {
            "name": self.name,
            "category": self.category,
            "kind": self.kind,
            "split": self.split,
            "mass_kg": round(self.mass_kg, 5),
            "extents_m": [round(e, 5) for e in self.extents_m],
        }


def _mass_properties(parts: list[Part]) -> tuple[float, np.ndarray, np.ndarray]:
    masses, coms, inertias = [], [], []
    for part in parts:
        mesh = part.mesh.copy()
        mesh.density = part.density_kg_m3
        masses.append(mesh.mass)
        coms.append(mesh.center_mass)
        inertias.append(mesh.moment_inertia)
    m = float(np.sum(masses))
    com = np.sum([mi * ci for mi, ci in zip(masses, coms)], axis=0) / m
    inertia = np.zeros((3, 3))
    for mi, ci, Ii in zip(masses, coms, inertias):
        d = ci - com
        inertia += Ii + mi * (np.dot(d, d) * np.eye(3) - np.outer(d, d))
    return m, com, inertia


def make_asset(name: str, category: str, kind: str, split: str, parts: list[Part]) -> Asset:
    """Move the parts into frame O (see module doc) and compute mass properties."""
    lo, hi = trimesh.util.concatenate([p.mesh for p in parts]).bounds
    shift = -np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2]])
    moved = []
    for part in parts:
        mesh = part.mesh.copy()
        mesh.apply_translation(shift)
        moved.append(Part(mesh, part.density_kg_m3))
    mass, com, inertia = _mass_properties(moved)
    extents = tuple(float(e) for e in hi - lo)
    return Asset(name, category, kind, split, tuple(moved), mass, com, inertia, extents)


def _generate(category: str, kind: str, index: int, count: int) -> Asset:
    shapes = OBJECT_SHAPES if kind == "object" else SUPPORT_SHAPES
    cat_id = sorted(shapes).index(category) + (0 if kind == "object" else 100)
    rng = np.random.default_rng([LIBRARY_SEED, cat_id, index])
    parts = shapes[category](rng)
    n_test = max(1, round(TEST_FRACTION * count))
    split = "test" if index >= count - n_test else "train"
    return make_asset(f"{category}_{index:02d}", category, kind, split, parts)


@functools.cache
def _catalogue() -> dict[str, tuple[str, str, int, int]]:
    """Every asset's name -> (category, kind, index, instances of its category)."""
    out = {}
    for kind, shapes, count in (("object", OBJECT_SHAPES, OBJECTS_PER_CATEGORY),
                                ("support", SUPPORT_SHAPES, SUPPORTS_PER_CATEGORY)):
        for category in sorted(shapes):
            for index in range(count):
                out[f"{category}_{index:02d}"] = (category, kind, index, count)
    return out


@functools.cache
def _asset(name: str) -> Asset:
    return _generate(*_catalogue()[name])


def asset_library() -> dict[str, Asset]:
    """Every asset of the library, by name (deterministic from `LIBRARY_SEED`)."""
    return {name: _asset(name) for name in _catalogue()}


def get_asset(name: str) -> Asset:
    """One library asset by name, generated on first use (the whole library takes seconds). A user's own
    object is not in the library: `assets.user.scene_asset` makes its asset from the scene."""
    if name not in _catalogue():
        raise UnknownAssetError(f"unknown asset '{name}' (the library has e.g. {', '.join(list(_catalogue())[:3])}, "
                                "...; `regrasp assets` lists them all)")
    return _asset(name)


def _write_atomic(path: Path, text: str) -> None:
    tmp = path.with_suffix(f"{path.suffix}.{os.getpid()}.tmp")  # per process: caches fill concurrently
    tmp.write_text(text)
    tmp.replace(path)


def _collision_xml(i: int) -> str:
    return f"""
      <collision name="collision_{i:02d}">
        <geometry><mesh><uri>collision_{i:02d}.obj</uri><drake:declare_convex/></mesh></geometry>
        <drake:proximity_properties>
          <drake:compliant_hydroelastic/>
          <drake:hydroelastic_modulus>1e7</drake:hydroelastic_modulus>
          <drake:hunt_crossley_dissipation>5.0</drake:hunt_crossley_dissipation>
          <drake:mu_dynamic>0.5</drake:mu_dynamic>
          <drake:mu_static>0.5</drake:mu_static>
        </drake:proximity_properties>
      </collision>"""


def asset_sdf(asset: ObjectModel) -> Path:
    """Write (once) the model's OBJ meshes and SDFormat model into its cache folder; return the SDF path.

    `asset`: a library `Asset` or any other `ObjectModel` (an estimate). One body named after the
    model; the visual is the concatenated mesh, the collision geometry is one declared-convex mesh
    per part.
    """
    out = cache_dir() / asset.cache_folder
    sdf_path = out / "model.sdf"
    if sdf_path.exists():
        return sdf_path
    out.mkdir(parents=True, exist_ok=True)
    for i, part in enumerate(asset.parts):
        _write_atomic(out / f"collision_{i:02d}.obj", trimesh.exchange.obj.export_obj(part.mesh, include_normals=True))
    _write_atomic(out / "visual.obj", trimesh.exchange.obj.export_obj(asset.mesh, include_normals=True))
    I = asset.I_SScm_O
    r, g, b = asset.colour
    com = " ".join(f"{c:.6f}" for c in asset.p_OScm)
    sdf = f"""<?xml version="1.0"?>
<sdf version="1.9">
  <model name="{asset.name}">
    <link name="{asset.name}">
      <inertial>
        <pose>{com} 0 0 0</pose>
        <mass>{asset.mass_kg:.6f}</mass>
        <inertia><ixx>{I[0, 0]:.9g}</ixx><iyy>{I[1, 1]:.9g}</iyy><izz>{I[2, 2]:.9g}</izz>
          <ixy>{I[0, 1]:.9g}</ixy><ixz>{I[0, 2]:.9g}</ixz><iyz>{I[1, 2]:.9g}</iyz></inertia>
      </inertial>
      <visual name="visual">
        <geometry><mesh><uri>visual.obj</uri></mesh></geometry>
        <material><diffuse>{r} {g} {b} 1</diffuse></material>
      </visual>{"".join(_collision_xml(i) for i in range(len(asset.parts)))}
    </link>
  </model>
</sdf>
"""
    _write_atomic(sdf_path, sdf)
    return sdf_path


def asset_package_uri(asset: ObjectModel) -> str:
    """`package://` URI of the model's SDF (the cache is registered as a package by the station)."""
    asset_sdf(asset)
    return f"package://{CACHE_PACKAGE}/{asset.cache_folder}/model.sdf"
