"""Settling a proposed placement into contact: a vertical shift until the object just touches.

A sampler's pose is good to a centimetre or so: it may float above its support or sink into it.
`settle` translates the object along z_W (orientation kept) until its lowest contact with the
support, the table or any other resting object is `gap_m` away, so that the release drops it by
no more than that and the descent check sees the object's true clearance. Geometry is the assets'
convex parts (the same shapes the collision checker and the physics use): exact ray casts of
vertices against convex polytopes, both ways (object vertices down onto the others' parts, their
vertices up into the object's parts), so vertex-face contacts are found in either direction.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from regrasp_tamp.assets.library import get_asset

DOWN = np.array([0.0, 0.0, -1.0])


@dataclass(frozen=True)
class Polytope:
    """A convex part as halfspaces n_i . x <= b_i (frame of its asset) and its vertices."""

    normals: np.ndarray  # (F, 3)
    offsets: np.ndarray  # (F,)
    vertices: np.ndarray  # (V, 3)

    @property
    def xy_min(self) -> np.ndarray:
        return self.vertices[:, :2].min(axis=0)

    @property
    def xy_max(self) -> np.ndarray:
        return self.vertices[:, :2].max(axis=0)


@functools.cache
def asset_polytopes(asset_name: str) -> tuple[Polytope, ...]:
    out = []
    for part in get_asset(asset_name).parts:
        mesh = part.mesh
        normals = np.asarray(mesh.face_normals, float)
        offsets = np.einsum("ij,ij->i", normals, mesh.vertices[mesh.faces[:, 0]])
        out.append(Polytope(normals, offsets, np.asarray(mesh.vertices, float)))
    return tuple(out)


def _posed(asset_name: str, X_WO: np.ndarray) -> list[Polytope]:
    R, p = X_WO[:3, :3], X_WO[:3, 3]
    return [Polytope(P.normals @ R.T, P.offsets + P.normals @ R.T @ p, P.vertices @ R.T + p)
            for P in asset_polytopes(asset_name)]


def ray_hits(points: np.ndarray, u: np.ndarray, poly: Polytope) -> tuple[np.ndarray, np.ndarray]:
    """For rays p + t u (t >= 0 forward), the entry and exit parameters (t_in, t_out) through `poly`;
    t_in > t_out where the line misses it. A point inside has t_in < 0 < t_out."""
    nu = poly.normals @ u  # (F,)
    slack = poly.offsets[None, :] - points @ poly.normals.T  # (N, F): >= 0 on the inner side
    with np.errstate(divide="ignore", invalid="ignore"):
        t = slack / nu[None, :]
    entering, leaving, parallel = nu < -1e-12, nu > 1e-12, np.abs(nu) <= 1e-12
    t_in = np.max(np.where(entering[None, :], t, -np.inf), axis=1)
    t_out = np.min(np.where(leaving[None, :], t, np.inf), axis=1)
    outside_parallel = np.any(parallel[None, :] & (slack < 0), axis=1)
    t_in[outside_parallel] = np.inf
    return t_in, t_out


def _moves(points: np.ndarray, u: np.ndarray, polys: list[Polytope]) -> tuple[float, float]:
    """How far the points can move along the vertical u before entering a polytope (free), and how far
    they must move back along -u to leave every polytope they are inside (stuck); inf / 0 when none
    applies. (A vertical line meets a polytope only within its xy bounds: only those points are cast.)"""
    free, stuck = np.inf, 0.0
    xy = points[:, :2]
    for poly in polys:
        near = np.all((xy >= poly.xy_min) & (xy <= poly.xy_max), axis=1)
        if not near.any():
            continue
        t_in, t_out = ray_hits(points[near], u, poly)
        hit = t_in <= t_out
        ahead = hit & (t_in >= 0)
        if ahead.any():
            free = min(free, float(t_in[ahead].min()))
        inside = hit & (t_in < 0) & (t_out > 0)
        if inside.any():
            stuck = max(stuck, float((-t_in[inside]).max()))
    return free, stuck


def vertical_clearance(object_asset: str, X_WO: np.ndarray, others: list[tuple[str, np.ndarray]],
                       table_z: float | None) -> tuple[float, float]:
    """(gap, depth) of the object at X_WO above everything else: `gap` how far it can drop along -z_W
    before touching (inf: nothing below), `depth` how far it must rise to clear what it is sunk into."""
    mine = _posed(object_asset, X_WO)
    mine_vertices = np.concatenate([P.vertices for P in mine])
    theirs = [P for name, X in others for P in _posed(name, X)]
    gap, depth = _moves(mine_vertices, DOWN, theirs)
    if theirs:
        their_vertices = np.concatenate([P.vertices for P in theirs])
        gap_up, depth_up = _moves(their_vertices, -DOWN, mine)
        gap, depth = min(gap, gap_up), max(depth, depth_up)
    if table_z is not None:
        above_table = float(mine_vertices[:, 2].min()) - table_z
        if above_table >= 0.0:
            gap = min(gap, above_table)
        else:
            depth = max(depth, -above_table)
    return gap, depth


def settle(object_asset: str, X_WO: np.ndarray, others: list[tuple[str, np.ndarray]], table_z: float | None,
           *, gap_m: float = 0.002, max_shift_m: float = 0.03, iterations: int = 6) -> np.ndarray | None:
    """X_WO shifted along z_W so the object rests `gap_m` above its first contact below, or None when
    that takes more than `max_shift_m` (the proposal was not near a resting pose there)."""
    X = np.array(X_WO, float)
    shift = 0.0
    for _ in range(iterations):
        gap, depth = vertical_clearance(object_asset, X, others, table_z)
        if depth > 0.0:  # sunk in: rise out, then look again (rising may meet an overhang)
            step = depth + gap_m
        elif np.isfinite(gap):
            step = -(gap - gap_m)
        else:
            return None  # nothing below it
        X[2, 3] += step
        shift += step
        if abs(shift) > max_shift_m:
            return None
        if depth == 0.0:
            return X
    return None


__all__ = ["Polytope", "asset_polytopes", "ray_hits", "settle", "vertical_clearance"]
