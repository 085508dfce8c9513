"""Objects that start at rest: a scene object floating above, sunk into or tipping off what is under it.

`check_resting(station)` (run by `build_station` on a scene's true models) refuses, in one line naming
the object, a resting object (X_WO given, not held) that
- floats: farther than `FLOAT_TOL_M` from the table and every other object (Drake's signed distances
  between its convex parts and theirs, in W), saying how far, where its lowest point is and where
  the table top is;
- tips over: it touches the table alone, its centre of mass lies more than `TIP_MARGIN_M` outside
  the convex hull (xy) of its vertices within `CONTACT_TOL_M` of the table top (it stands on an
  edge or a corner), and released there in PyBullet it moves more than `TIP_SHIFT_M` or turns more
  than `TIP_TURN_DEG` (an object that only rocks a few degrees onto its resting face, like a spoon
  whose handle end is a millimetre up, is accepted). Objects leaning on others are not judged so.
Sinking in is the station's interpenetration check (more than 2 mm deep). The distance query costs
about a millisecond per object; the drop, only for an object off its footprint, a few more.

`settle: true` on an object asks for a drop instead: `settled_scene(scene)` releases each such object
from X_WO in PyBullet (`physics.bullet.BulletOracle.drop`: onto the table, or onto the object under
it, at that object's pose in the scene) and logs where it came to rest; the planner and the
execution start from there. The drop is deterministic, so every call gives the same scene.
"""

from __future__ import annotations

import dataclasses
import logging

import numpy as np
import trimesh
from scipy.spatial import ConvexHull, QhullError
from scipy.spatial.transform import Rotation

from regrasp_tamp.scene import Scene, SceneError

FLOAT_TOL_M = 0.003  # farther than this from everything: floating
CONTACT_TOL_M = 0.003  # vertices this close to the table top are its footprint
TIP_MARGIN_M = 0.002  # the centre of mass this far outside the footprint: it tips ...
TIP_SHIFT_M, TIP_TURN_DEG = 0.02, 15.0  # ... and falls over if a drop moves or turns it more than this

_log = logging.getLogger(__name__)
_SETTLED: dict[str, Scene] = {}


def _where(scene: Scene, name: str) -> str:
    index = next(i for i, o in enumerate(scene.objects) if o.name == name)
    return f"{scene.source}: objects[{index}] '{name}'"


def check_resting(station, table) -> None:
    """Raise a `SceneError` for the first resting object of `station.scene` that floats or tips (module
    doc); `table`: the table's model instance in the station's plant."""
    scene, plant = station.scene, station.plant
    resting = [o for o in scene.objects if o.X_WO is not None]
    if not resting:
        return
    context = station.diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    query = plant.get_geometry_query_input_port().Eval(plant_context)
    owner = {}  # collision geometry id -> scene object name, or "the table"
    for label, model in [("the table", table),
                         *((o.name, station.objects[o.name]) for o in resting)]:
        for body_index in plant.GetBodyIndices(model):
            for geometry in plant.GetCollisionGeometriesForBody(plant.get_body(body_index)):
                owner[geometry] = label
    near: dict[str, dict[str, float]] = {o.name: {} for o in resting}  # object -> {other: distance}
    for pair in query.ComputeSignedDistancePairwiseClosestPoints(max_distance=1.0):
        a, b = owner.get(pair.id_A), owner.get(pair.id_B)
        if a is None or b is None or a == b:
            continue
        for me, other in ((a, b), (b, a)):
            if me in near:
                near[me][other] = min(near[me].get(other, np.inf), float(pair.distance))
    table_z = float(scene.X_WT[2, 3])
    for obj in resting:
        model = station_model(station, obj.name)
        vertices_W = _vertices_W(model, obj.X_WO)
        other, distance = min(near[obj.name].items(), key=lambda item: item[1], default=("", np.inf))
        if distance > FLOAT_TOL_M:
            lowest = float(vertices_W[:, 2].min())
            what = (f"the table top (its lowest point at z = {lowest:.4f} m, the table top at z = {table_z:.4f} m)"
                    if other == "the table" else f"'{other}', the nearest thing to it" if other
                    else "anything (nothing within 1 m)")
            raise SceneError(f"{_where(scene, obj.name)}: floats {distance * 1000:.1f} mm above {what}: "
                             "lower its X_WO.translation, or give `settle: true` to drop it in physics")
        touching = {o for o, d in near[obj.name].items() if d <= FLOAT_TOL_M}
        if touching == {"the table"}:
            outside = _outside_footprint(model, obj.X_WO, vertices_W, table_z)
            if outside is not None and outside > TIP_MARGIN_M:
                _check_does_not_tip(scene, obj, model, outside)


def _check_does_not_tip(scene: Scene, obj, model, outside_m: float) -> None:
    """Its centre of mass is outside its footprint: released in PyBullet, does it only rock onto another
    face (a spoon onto its handle's end), or fall over (farther than `TIP_SHIFT_M` / `TIP_TURN_DEG`)?"""
    from regrasp_tamp.physics.bullet import bullet_oracle
    from regrasp_tamp.physics.protocol import pose_change

    X_TO = np.linalg.inv(scene.X_WT) @ obj.X_WO
    shift_m, turn_deg = pose_change(X_TO, bullet_oracle().drop(model, None, X_TO))
    if shift_m > TIP_SHIFT_M or turn_deg > TIP_TURN_DEG:
        raise SceneError(f"{_where(scene, obj.name)}: tilted off its support: it stands on an edge or corner, its "
                         f"centre of mass {outside_m * 1000:.1f} mm outside what it stands on, and falls over when "
                         f"released (in PyBullet it turns {turn_deg:.0f} deg and moves {shift_m * 1000:.0f} mm): "
                         "correct X_WO.rpy_deg, or give `settle: true` to plan from where it comes to rest")
    _log.info("%s: rocks %.1f deg / %.1f mm onto its resting pose when released (accepted)", _where(scene, obj.name),
              turn_deg, shift_m * 1000)


def station_model(station, name: str):
    """The model (an `Asset`) of the station's scene object `name`."""
    from regrasp_tamp.assets.user import scene_asset

    return scene_asset(station.scene.object(name))


def _vertices_W(model, X_WO: np.ndarray) -> np.ndarray:
    vertices_O = np.concatenate([np.asarray(p.mesh.vertices) for p in model.parts])
    return vertices_O @ X_WO[:3, :3].T + X_WO[:3, 3]


def _outside_footprint(model, X_WO: np.ndarray, vertices_W: np.ndarray, table_z: float) -> float | None:
    """How far (m) the centre of mass's xy lies outside the hull of the vertices on the table (0 inside)."""
    p_WScm = X_WO[:3, :3] @ model.p_OScm + X_WO[:3, 3]
    feet = vertices_W[vertices_W[:, 2] <= table_z + CONTACT_TOL_M, :2]
    if len(feet) == 0:
        return None
    try:
        hull = ConvexHull(feet)
    except QhullError:  # on a line or a point
        segment = feet - feet.mean(axis=0)
        axis = np.linalg.svd(segment, full_matrices=False)[2][0]
        t = np.clip((p_WScm[:2] - feet.mean(axis=0)) @ axis, (segment @ axis).min(), (segment @ axis).max())
        return float(np.linalg.norm(p_WScm[:2] - (feet.mean(axis=0) + t * axis)))
    signed = hull.equations[:, :2] @ p_WScm[:2] + hull.equations[:, 2]  # <= 0 inside every edge
    if np.all(signed <= 0):
        return 0.0
    polygon = feet[hull.vertices]
    edges = np.roll(polygon, -1, axis=0) - polygon
    t = np.clip(np.einsum("ij,ij->i", p_WScm[:2] - polygon, edges) / np.einsum("ij,ij->i", edges, edges), 0, 1)
    return float(np.min(np.linalg.norm(polygon + t[:, None] * edges - p_WScm[:2], axis=1)))


# ---------------------------------------------------------------------------------------------
# settle: true


def settled_scene(scene: Scene) -> Scene:
    """`scene` with each object marked `settle: true` moved to where it comes to rest when released
    from its X_WO (PyBullet), its flag cleared; the scene itself when none is marked."""
    if not any(o.settle for o in scene.objects):
        return scene
    key = scene.to_yaml()
    if key not in _SETTLED:
        from regrasp_tamp.assets.user import scene_asset
        from regrasp_tamp.physics.bullet import bullet_oracle

        objects = list(scene.objects)
        for i, obj in enumerate(objects):
            if not obj.settle:
                continue
            model = scene_asset(obj)
            support = _support_under(scene, obj, model)
            X_WS = scene.X_WT if support is None else support.X_WO
            X_SO = bullet_oracle().drop(model, None if support is None else scene_asset(support),
                                        np.linalg.inv(X_WS) @ obj.X_WO)
            X_WO = X_WS @ X_SO
            moved = float(np.linalg.norm(X_WO[:3, 3] - obj.X_WO[:3, 3]))
            turned = float(np.degrees(Rotation.from_matrix(X_WO[:3, :3] @ obj.X_WO[:3, :3].T).magnitude()))
            rpy = Rotation.from_matrix(X_WO[:3, :3]).as_euler("xyz", degrees=True)
            on = "the table" if support is None else f"'{support.name}'"
            _log.warning("%s: settled on %s: at rest at (%.4f, %.4f, %.4f) m, rpy (%.1f, %.1f, %.1f) deg, %.1f mm "
                         "and %.1f deg from its X_WO", _where(scene, obj.name), on, *X_WO[:3, 3], *rpy,
                         moved * 1000, turned)
            objects[i] = dataclasses.replace(obj, X_WO=X_WO, settle=False)
        _SETTLED[key] = dataclasses.replace(scene, objects=tuple(objects))
    return _SETTLED[key]


def _support_under(scene: Scene, obj, model):
    """The resting object right under `obj` (its top below obj's centre of mass, its footprint under it),
    the highest such; None for the table."""
    from regrasp_tamp.assets.user import scene_asset

    p_WScm = obj.X_WO[:3, :3] @ model.p_OScm + obj.X_WO[:3, 3]
    best, best_top = None, -np.inf
    for other in scene.objects:
        if other is obj or other.X_WO is None or other.settle:
            continue
        hull = trimesh.convex.convex_hull(_vertices_W(scene_asset(other), other.X_WO))
        lo, hi = hull.bounds
        if np.all(p_WScm[:2] >= lo[:2]) and np.all(p_WScm[:2] <= hi[:2]) and lo[2] < p_WScm[2] and hi[2] > best_top:
            best, best_top = other, hi[2]
    return best


__all__ = ["CONTACT_TOL_M", "FLOAT_TOL_M", "TIP_MARGIN_M", "check_resting", "settled_scene"]
