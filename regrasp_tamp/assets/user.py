"""A user's own objects: a mesh file or a single-link SDFormat / URDF model made into an `Asset`.

`scene_asset(obj)` is the one resolver from a scene object to its model: the library asset it
names, or, for an object given as `mesh:` / `sdf:` / `urdf:` (`scene.ObjectSource`), its user asset:
- geometry: the file's mesh (or the link's geometries, posed in the link frame), times `scale`;
- frame O: the file's axes, moved like the library's (`library.make_asset`): the origin at the centre
  of the xy bounding box, z = 0 at the lowest point, so X_WO with z = 0 stands it on the table;
- convex parts: `coacd` on each mesh (a convex mesh, box, cylinder or sphere is its own part), with
  `COACD` (about 2 s for a mug-sized mesh of 400 faces on this 2-core machine; docs/own_objects.md);
- mass properties: `mass_kg` spread uniformly over the mesh's volume (trimesh); a mesh that is not
  watertight gets its convex hull's volume, with a warning saying so; `com_m` overrides the
  centroid (the inertia is then taken about it). A model's own `<inertial>` is used as given when
  the scene sets neither `mass_kg` nor `com_m` (without an inertia tensor: its mass and centre of
  mass, the inertia from the geometry); `mass_kg` makes it all come from the geometry.
The result is cached on disk by a hash of the files' bytes, the scale, mass, centre of mass and the
coacd settings (`cache_dir()/user-v1/<name>-<hash>`): the model SDF that Drake and PyBullet load (via
`library.asset_sdf`), the parts and `asset.json`. A second load reads the cache (milliseconds).
The physics worker, which has only the library, receives a user asset whole (`physics.worker`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

from regrasp_tamp.assets.library import Asset, _write_atomic, asset_sdf, get_asset
from regrasp_tamp.assets.model_files import Geometry, load_mesh, read_link_model
from regrasp_tamp.assets.shapes import Part
from regrasp_tamp.paths import cache_dir
from regrasp_tamp.scene import ObjectSource, SceneError, SceneObject

USER_VERSION = "user-v1"
USER_CATEGORY = "user"
USER_COLOUR = (0.32, 0.62, 0.38)
MAX_EXTENT_M = 1.0  # a tabletop object wider than this is taken to be in the wrong units
COM_OUTSIDE_TOL_M = 0.001

_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class CoacdSettings:
    """`coacd.run_coacd` arguments. Chosen for seconds per object (coacd's defaults take about twice as
    long and give 1.5-2.5x the parts on the same meshes: docs/own_objects.md has the measurements)."""

    threshold: float = 0.08  # concavity tolerance (coacd's default 0.05)
    max_convex_hull: int = 16  # at most this many parts per mesh (default: no limit)
    preprocess_mode: str = "off"  # "auto" remeshes a mesh that is not a manifold first: 20x slower, worse parts
    preprocess_resolution: int = 30  # default 50
    resolution: int = 1000  # surface samples for the concavity (default 2000)
    mcts_nodes: int = 20
    mcts_iterations: int = 60  # default 150
    mcts_max_depth: int = 2  # default 3
    seed: int = 0


COACD = CoacdSettings()


_MADE: dict[str, Asset] = {}  # user objects' assets made in this process, by name (it hashes file and settings)


def scene_asset(obj: SceneObject) -> Asset:
    """The model of a scene object: the library asset `obj.asset`, or its user asset (`obj.source`)."""
    if obj.source is None:
        return get_asset(obj.asset)
    if obj.asset not in _MADE:
        _MADE[obj.asset] = user_asset(obj.source, obj.asset)
    return _MADE[obj.asset]


def true_models(scene) -> dict[str, Asset]:
    """The scene's objects' true models, by object name (`knowledge="models"`): `scene_asset` of each."""
    return {o.name: scene_asset(o) for o in scene.objects}


def _field(source: ObjectSource, field: str) -> str:
    return f"{source.context or source.path}.{field}"


@dataclass(frozen=True)
class _Shape:
    """What the file gives, in the file's frame F after `scale`."""

    meshes: tuple[trimesh.Trimesh, ...]
    primitive: tuple[bool, ...]
    files: tuple[Path, ...]
    mass_kg: float | None = None  # a model's <inertial>
    p_FScm: np.ndarray | None = None
    I_SScm_F: np.ndarray | None = None


def _read(source: ObjectSource) -> _Shape:
    S = np.diag([*source.scale, 1.0])
    where = _field(source, source.kind)
    if source.kind == "mesh":
        mesh = load_mesh(source.path, where)
        mesh.apply_transform(S)
        return _Shape((mesh,), (False,), (source.path,))
    link = read_link_model(source.path, source.kind, where)
    meshes = []
    for geometry in link.geometries:
        mesh = geometry.mesh.copy()
        mesh.apply_transform(S)
        meshes.append(mesh)
    files = (source.path, *sorted({g.file for g in link.geometries if isinstance(g, Geometry) and g.file}))
    inertia = None  # at the same mass, a uniform scale s multiplies the inertia by s^2 (else: from the mesh)
    if link.I_SScm_L is not None and len(set(source.scale)) == 1:
        inertia = link.I_SScm_L * source.scale[0] ** 2
    p = None if link.p_LScm is None else link.p_LScm * np.asarray(source.scale)
    return _Shape(tuple(meshes), tuple(g.primitive for g in link.geometries), files, link.mass_kg, p, inertia)


def cache_key(source: ObjectSource, files: tuple[Path, ...], settings: CoacdSettings = COACD) -> str:
    """Hash of everything the asset depends on: the files' bytes, scale, mass, com and coacd settings."""
    h = hashlib.sha256(USER_VERSION.encode())
    for path in files:
        h.update(path.read_bytes())
    h.update(repr((source.kind, source.scale, source.mass_kg, source.com_m, dataclasses.astuple(settings))).encode())
    return h.hexdigest()[:20]


def user_asset(source: ObjectSource, name: str, settings: CoacdSettings = COACD) -> Asset:
    """The `Asset` of a user's object named `name` (from the disk cache when it holds it)."""
    shape = _read(source)
    folder = f"{USER_VERSION}/{name}-{cache_key(source, shape.files, settings)[:12]}"
    cached = _load(folder, name)
    if cached is not None:
        _log.debug("%s: %s read from the cache (%s)", source.context, name, folder)
        return cached
    start = time.perf_counter()
    asset = _build(source, shape, name, folder, settings)
    asset_sdf(asset)  # collision_XX.obj, visual.obj and model.sdf
    meta = {"name": name, "file": str(source.path), "mass_kg": asset.mass_kg, "p_OScm": asset.p_OScm.tolist(),
            "I_SScm_O": asset.I_SScm_O.tolist(), "extents_m": list(asset.extents_m), "parts": len(asset.parts),
            "coacd": dataclasses.asdict(settings), "seconds": round(time.perf_counter() - start, 3)}
    _write_atomic(cache_dir() / folder / "asset.json", json.dumps(meta, indent=1))
    _log.info("%s: %s decomposed into %d convex parts in %.1f s (cached in %s)", source.context, name,
              len(asset.parts), meta["seconds"], folder)
    return _load(folder, name)  # as read back, so every process works with the same numbers


def _build(source: ObjectSource, shape: _Shape, name: str, folder: str, settings: CoacdSettings) -> Asset:
    whole = trimesh.util.concatenate(list(shape.meshes))
    extents = whole.extents
    if float(np.max(extents)) > MAX_EXTENT_M:
        hint = " (a file in millimetres? give scale: 0.001)" if float(np.max(extents)) > 10.0 else " (give scale)"
        raise SceneError(f"{_field(source, source.kind)}: '{source.path.name}' is {np.max(extents):.3g} m across "
                         f"({' x '.join(f'{e:.3g}' for e in extents)} m), more than a tabletop object's "
                         f"{MAX_EXTENT_M:.0f} m{hint}")
    lo, hi = whole.bounds
    shift = -np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2]])  # frame F -> O, as the library's
    mass, p_FScm, I = _mass_properties(source, shape, whole)
    parts = []
    for mesh, primitive in zip(shape.meshes, shape.primitive):
        parts.extend(_convex_parts(mesh, primitive, source, settings))
    volume = sum(p.volume for p in parts)
    moved = []
    for part in parts:
        part.apply_translation(shift)
        moved.append(Part(part, mass / volume))
    visual = whole.copy()
    visual.apply_translation(shift)
    if np.linalg.norm(shift) > 1e-6:
        _log.info("%s: frame O of %s is the file's frame moved by (%.4f, %.4f, %.4f) m (xy centred, base at z = 0)",
                  source.context, name, *shift)
    return Asset(name, USER_CATEGORY, "object", "user", tuple(moved), mass, p_FScm + shift, I,
                 tuple(float(e) for e in hi - lo), visual=visual, rgb=USER_COLOUR, folder=folder)


def _mass_properties(source: ObjectSource, shape: _Shape, whole: trimesh.Trimesh) -> tuple[float, np.ndarray,
                                                                                           np.ndarray]:
    """(mass, centre of mass in F, inertia about it in F's axes)."""
    if source.mass_kg is None and source.com_m is None and shape.mass_kg is not None:
        if shape.mass_kg <= 0:
            raise SceneError(f"{_field(source, source.kind)}: '{source.path.name}' gives a mass of {shape.mass_kg} kg "
                             "(give mass_kg > 0)")
        if shape.I_SScm_F is not None:
            return shape.mass_kg, np.asarray(shape.p_FScm, float), np.asarray(shape.I_SScm_F, float)
    mass = source.mass_kg if source.mass_kg is not None else shape.mass_kg
    if mass is None:
        raise SceneError(f"{_field(source, 'mass_kg')}: '{source.path.name}' gives no <inertial> mass; give mass_kg")
    solid = whole if len(shape.meshes) == 1 else _union(shape.meshes)
    if not (solid.is_watertight and solid.is_volume and solid.volume > 0):
        hull = whole.convex_hull
        _log.warning("%s: '%s' is not watertight, so it has no volume: its mass properties assume its convex "
                     "hull (%.1f cm^3) filled uniformly", _field(source, source.kind), source.path.name,
                     hull.volume * 1e6)
        solid = hull
    solid = solid.copy()
    solid.density = mass / solid.volume
    p_cm, I = np.asarray(solid.center_mass, float), np.asarray(solid.moment_inertia, float)
    given = source.com_m if source.com_m is not None else shape.p_FScm if source.mass_kg is None else None
    if given is not None:
        com = np.asarray(given, float)
        lo, hi = whole.bounds
        if np.any(com < lo - COM_OUTSIDE_TOL_M) or np.any(com > hi + COM_OUTSIDE_TOL_M):
            raise SceneError(f"{_field(source, 'com_m')}: {com.tolist()} lies outside the object's bounding box "
                             f"{np.round(lo, 4).tolist()} .. {np.round(hi, 4).tolist()} (m, in the file's frame)")
        d = com - p_cm  # parallel axis: the inertia about the given centre of mass
        I = I + mass * (np.dot(d, d) * np.eye(3) - np.outer(d, d))
        p_cm = com
    return float(mass), p_cm, I


def _union(meshes) -> trimesh.Trimesh:
    try:
        return trimesh.boolean.union(list(meshes))
    except Exception:  # no boolean engine, or a mesh it refuses: the plain concatenation
        return trimesh.util.concatenate(list(meshes))


def _convex_parts(mesh: trimesh.Trimesh, primitive: bool, source: ObjectSource,
                  settings: CoacdSettings) -> list[trimesh.Trimesh]:
    if primitive or mesh.is_convex:
        return [mesh.convex_hull]
    import coacd

    coacd.set_log_level("error")
    kwargs = dataclasses.asdict(settings)
    try:
        pieces = coacd.run_coacd(coacd.Mesh(np.asarray(mesh.vertices), np.asarray(mesh.faces)), **kwargs)
    except Exception as err:  # coacd gives up on some broken meshes: the hull, said so
        _log.warning("%s: coacd failed on '%s' (%s): its convex hull is used", _field(source, source.kind),
                     source.path.name, err)
        return [mesh.convex_hull]
    parts = [trimesh.convex.convex_hull(np.asarray(v)) for v, _ in pieces if len(v) >= 4]
    return [p for p in parts if p.volume > 1e-12] or [mesh.convex_hull]


# ---------------------------------------------------------------------------------------------
# The disk cache: `user-v1/<name>-<hash>/` holds the parts, the visual mesh, model.sdf and asset.json.


def _load(folder: str, name: str) -> Asset | None:
    root = cache_dir() / folder
    try:
        meta = json.loads((root / "asset.json").read_text())
        parts = [trimesh.load(root / f"collision_{i:02d}.obj", force="mesh", process=False)
                 for i in range(meta["parts"])]
        visual = trimesh.load(root / "visual.obj", force="mesh", process=False)
    except (OSError, ValueError, KeyError):
        return None
    density = meta["mass_kg"] / sum(p.volume for p in parts)
    return Asset(name, USER_CATEGORY, "object", "user", tuple(Part(p, density) for p in parts), meta["mass_kg"],
                 np.array(meta["p_OScm"]), np.array(meta["I_SScm_O"]), tuple(meta["extents_m"]), visual=visual,
                 rgb=USER_COLOUR, folder=folder)


__all__ = ["COACD", "CoacdSettings", "cache_key", "true_models", "scene_asset", "user_asset"]
