"""Whether a placement rests on surface the cameras saw: a check for placements on estimated shapes.

An estimate's unseen parts are guesses: a bowl's or an open box's inside is partly filled by the
hulls of its clusters, so an object settled onto an estimate (`contact.settle`) may rest on a lid
that does not exist and fall in once released. `seen_contacts` counts the contacts that evidence
backs: points of the other objects' seen clouds within `contact_m` of the placed object's parts and
below its centre of mass (they can hold it up), and the object's vertices within `contact_m` of the
table top (the table is known). A placement with none rests on guesses alone.

Where the object's centre of mass lies over those contacts is not asked: the parts' unseen
undersides and the centre of mass are estimates too, and an object that leans into a mug rests on
contacts beside it. The planner applies the check only with `world.seen_support` (off: on a fresh
scene set it told falling placements from standing ones no better than chance, docs/world_model.md).

Frames: W world (z up). The model's parts and centre of mass are in its frame O, posed by X_WO.
"""

from __future__ import annotations

import numpy as np

from regrasp_tamp.manip.contact import model_polytopes
from regrasp_tamp.object_model import ObjectModel


def seen_contacts(model: ObjectModel, X_WO: np.ndarray, clouds_W: list[np.ndarray], table_z: float | None,
                  contact_m: float = 0.004) -> int:
    """How many seen contacts hold up `model` resting at X_WO (W): points of `clouds_W` (each (N, 3)
    in W: the other objects' clouds where they are now) and the model's vertices on the table top at
    height `table_z` (None: no table under it)."""
    X_WO = np.asarray(X_WO, float)
    R, p = X_WO[:3, :3], X_WO[:3, 3]
    polys = model_polytopes(model)
    count = 0
    if table_z is not None:
        vertices_W = np.concatenate([P.vertices for P in polys]) @ R.T + p
        count += int(np.count_nonzero(vertices_W[:, 2] - table_z <= contact_m))
    lo = np.min([P.vertices.min(axis=0) for P in polys], axis=0) - contact_m
    hi = np.max([P.vertices.max(axis=0) for P in polys], axis=0) + contact_m
    z_Scm = float(R[2] @ np.asarray(model.p_OScm, float))  # the centre of mass's height above O's origin, along z_W
    for cloud_W in clouds_W:
        points_O = (np.asarray(cloud_W, float) - p) @ R
        near = points_O[np.all((points_O >= lo) & (points_O <= hi), axis=1)]
        near = near[near @ R[2] <= z_Scm]
        if len(near):
            # a point's distance outside a convex part is at least its largest face offset (equal by a face)
            outside = np.min([np.max(near @ P.normals.T - P.offsets, axis=1) for P in polys], axis=0)
            count += int(np.count_nonzero(outside <= contact_m))
    return count


__all__ = ["seen_contacts"]
