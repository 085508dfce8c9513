"""Whether a placement on estimated shapes stands on what the cameras saw: a stability judge.

An estimate's unseen parts are guesses: a bowl's or an open box's inside is partly filled by the
hulls of its clusters, so an object settled onto an estimate (`contact.settle`, which only lowers
it) may rest on a lid that does not exist, or on one corner, and fall once released.
`seen_contact_points` collects the contacts that evidence backs: points of the other objects' seen
clouds near the placed object's parts, each pushing along the normal of the part's face it lies
closest to, and the object's vertices near the table top (the table is known), pushing up.
`in_equilibrium` asks whether forces at those contacts, within Coulomb friction cones, can carry
the object's weight at its estimated centre of mass, also with that centre moved a few millimetres
(it is an estimate too): a small linear programme. `stands_on_seen` composes the two and widens
the margin with the centre of mass's height, as a tilt of a few degrees would move it.

The contact distances are generous (8 mm to clouds, 2 cm to the table) because an estimate settled
by lowering alone is often tilted by a degree or two: a 30 cm tool then touches the table at one
end and comes to rest flat when let go. The planner applies the check only with
`world.seen_support` (off: against the true objects it keeps standing placements 2-3 times as
often as falling ones, but on a fresh scene set its plans executed no more; docs/world_model.md).

Frames: W world (z up). The model's parts and centre of mass are in its frame O, posed by X_WO.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linprog

from regrasp_tamp.manip.contact import model_polytopes
from regrasp_tamp.object_model import ObjectModel


def seen_contact_points(model: ObjectModel, X_WO: np.ndarray, clouds_W: list[np.ndarray], table_z: float | None,
                        contact_m: float = 0.008, table_contact_m: float = 0.02,
                        voxel_m: float = 0.005) -> tuple[np.ndarray, np.ndarray]:
    """The seen contacts that can hold up `model` resting at X_WO (W), one a `voxel_m` cell: points
    p_WC (K, 3) and the unit normals n_W (K, 3) along which each pushes on the object. A point of
    `clouds_W` (each (N, 3) in W: the other objects' clouds where they are now) within `contact_m`
    of (or inside) one of the model's parts pushes against the part's face it lies closest outside
    of; a model vertex within `table_contact_m` of the table top at height `table_z` (None: no
    table) is pushed up."""
    X_WO = np.asarray(X_WO, float)
    R, p = X_WO[:3, :3], X_WO[:3, 3]
    polys = model_polytopes(model)
    points, normals = [], []
    if table_z is not None:
        vertices_W = np.concatenate([P.vertices for P in polys]) @ R.T + p
        on = vertices_W[vertices_W[:, 2] - table_z <= table_contact_m]
        points.append(on)
        normals.append(np.tile([0.0, 0.0, 1.0], (len(on), 1)))
    lo = np.min([P.vertices.min(axis=0) for P in polys], axis=0) - contact_m
    hi = np.max([P.vertices.max(axis=0) for P in polys], axis=0) + contact_m
    for cloud_W in clouds_W:
        points_O = (np.asarray(cloud_W, float) - p) @ R
        near = points_O[np.all((points_O >= lo) & (points_O <= hi), axis=1)]
        if not len(near):
            continue
        per_part = [near @ P.normals.T - P.offsets for P in polys]  # (N, F_k) face offsets
        outside = np.stack([d.max(axis=1) for d in per_part], axis=1)  # (N, parts)
        part = outside.argmin(axis=1)
        keep = outside[np.arange(len(near)), part] <= contact_m
        for k in np.unique(part[keep]):
            sel = keep & (part == k)
            face = per_part[k][sel].argmax(axis=1)
            points.append(near[sel] @ R.T + p)
            normals.append(-polys[k].normals[face] @ R.T)
    if not points:
        return np.zeros((0, 3)), np.zeros((0, 3))
    points_W, normals_W = np.concatenate(points), np.concatenate(normals)
    _, first = np.unique(np.floor(points_W / voxel_m).astype(np.int64), axis=0, return_index=True)
    return points_W[first], normals_W[first]


def in_equilibrium(p_WC: np.ndarray, n_W: np.ndarray, p_WScm: np.ndarray, friction: float = 0.5,
                   com_margin_m: float = 0.0, max_normal_force: float = 3.0, edges: int = 6) -> bool:
    """Whether contact forces at p_WC (K, 3), each in its friction cone (coefficient `friction`,
    `edges`-sided pyramid) about the unit normal n_W it pushes along, their normal components
    summing to at most `max_normal_force` times the weight, can carry the object's weight acting at
    p_WScm (W), and still do with the centre of mass moved `com_margin_m` along +-x_W and +-y_W (it
    is an estimate). A linear feasibility problem (scipy's HiGHS) per centre of mass. (Without the
    bound, contacts pressing on opposite sides a millimetre apart could make any torque by
    squeezing: an object let go of rests on its contacts, nothing squeezes it.)"""
    if len(p_WC) < 1:
        return False
    n = np.asarray(n_W, float)
    t1 = np.cross(n, [1.0, 0.0, 0.0])
    small = np.linalg.norm(t1, axis=1) < 1e-6
    t1[small] = np.cross(n[small], [0.0, 1.0, 0.0])
    t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
    t2 = np.cross(n, t1)
    angles = 2 * np.pi * np.arange(edges) / edges
    rays = (n[:, None] + friction * (np.cos(angles)[None, :, None] * t1[:, None] + np.sin(angles)[None, :, None]
                                     * t2[:, None])).reshape(-1, 3)  # (K * edges, 3)
    at = np.repeat(np.asarray(p_WC, float), edges, axis=0)
    shifts = [np.zeros(3)] + ([np.array(s) * com_margin_m for s in ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0))]
                              if com_margin_m > 0 else [])
    for shift in shifts:
        arm = at - (np.asarray(p_WScm, float) + shift)
        A = np.vstack([rays.T, np.cross(arm, rays).T])  # (6, K * edges)
        b = np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0])  # the weight (unit), no net torque about the CoM
        result = linprog(np.zeros(len(rays)), A_ub=np.ones((1, len(rays))), b_ub=[max_normal_force], A_eq=A, b_eq=b,
                         bounds=(0, None), method="highs")
        if result.status != 0:
            return False
    return True


def stands_on_seen(model: ObjectModel, X_WO: np.ndarray, clouds_W: list[np.ndarray], table_z: float | None, *,
                   contact_m: float = 0.008, table_contact_m: float = 0.02, friction: float = 0.5,
                   com_margin_m: float = 0.003, tilt_deg: float = 5.0) -> bool:
    """Whether `model` at X_WO (W) stands on its seen contacts (`seen_contact_points`): in equilibrium
    (`in_equilibrium`) with its estimated centre of mass moved `com_margin_m` plus its height h above
    the lowest contact times tan(`tilt_deg`) along x and y, which is where the centre of mass goes
    when the object leans `tilt_deg` further over (the estimate's orientation and settling are off
    by a few degrees; a tall placement needs a wider base than a flat one)."""
    X_WO = np.asarray(X_WO, float)
    p_WC, n_W = seen_contact_points(model, X_WO, clouds_W, table_z, contact_m, table_contact_m)
    if not len(p_WC):
        return False
    p_WScm = X_WO[:3, :3] @ np.asarray(model.p_OScm, float) + X_WO[:3, 3]
    height = max(float(p_WScm[2] - p_WC[:, 2].min()), 0.0)
    return in_equilibrium(p_WC, n_W, p_WScm, friction, com_margin_m + height * np.tan(np.radians(tilt_deg)))


__all__ = ["in_equilibrium", "seen_contact_points", "stands_on_seen"]
