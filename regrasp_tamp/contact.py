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


@functools.cache
def asset_polytopes(asset_name: str) -> tuple[Polytope, ...]:
    out = []
    for part in get_asset(asset_name).parts:
        mesh = part.mesh
        normals = np.asarray(mesh.face_normals, float)
        offsets = np.einsum("ij,ij->i", normals, mesh.vertices[mesh.faces[:, 0]])
        out.append(Polytope(normals, offsets, np.asarray(mesh.vertices, float)))
    return tuple(out)


@dataclass(frozen=True)
class PolytopeSet:
    """Convex parts as one array of faces and one of vertices, grouped by part: part k has the faces
    from `face_starts[k]` and the vertices from `vertex_starts[k]` up to the next part's."""

    normals: np.ndarray  # (T, 3), all parts' faces: n . x <= b inside
    offsets: np.ndarray  # (T,)
    face_starts: np.ndarray  # (P,)
    vertices: np.ndarray  # (V, 3)
    vertex_starts: np.ndarray  # (P,)

    @functools.cached_property
    def xy_min(self) -> np.ndarray:  # (P, 2)
        return np.minimum.reduceat(self.vertices[:, :2], self.vertex_starts, axis=0)

    @functools.cached_property
    def xy_max(self) -> np.ndarray:
        return np.maximum.reduceat(self.vertices[:, :2], self.vertex_starts, axis=0)


def _stacked(sets: list[PolytopeSet]) -> PolytopeSet:
    faces = np.cumsum([0] + [len(S.normals) for S in sets[:-1]])
    vertices = np.cumsum([0] + [len(S.vertices) for S in sets[:-1]])
    return PolytopeSet(np.concatenate([S.normals for S in sets]), np.concatenate([S.offsets for S in sets]),
                       np.concatenate([S.face_starts + k for S, k in zip(sets, faces)]),
                       np.concatenate([S.vertices for S in sets]),
                       np.concatenate([S.vertex_starts + k for S, k in zip(sets, vertices)]))


def _single(poly: Polytope) -> PolytopeSet:
    return PolytopeSet(poly.normals, poly.offsets, np.zeros(1, int), poly.vertices, np.zeros(1, int))


@functools.cache
def _asset_set(asset_name: str) -> PolytopeSet:
    return _stacked([_single(P) for P in asset_polytopes(asset_name)])


def _posed(assets_at: list[tuple[str, np.ndarray]]) -> PolytopeSet | None:
    """The convex parts of each asset at its pose X_WO, in W, as one set (None if there are none)."""
    sets = []
    for name, X_WO in assets_at:
        S, R, p = _asset_set(name), X_WO[:3, :3], X_WO[:3, 3]
        normals = S.normals @ R.T
        sets.append(PolytopeSet(normals, S.offsets + normals @ p, S.face_starts, S.vertices @ R.T + p,
                                S.vertex_starts))
    return _stacked(sets) if sets else None


def ray_hits(points: np.ndarray, u: np.ndarray, poly: Polytope) -> tuple[np.ndarray, np.ndarray]:
    """For rays p + t u (t >= 0 forward), the entry and exit parameters (t_in, t_out) through `poly`;
    t_in > t_out where the line misses it. A point inside has t_in < 0 < t_out."""
    n, F = len(points), len(poly.normals)
    return _pair_hits(np.repeat(points, F, axis=0), np.tile(poly.normals, (n, 1)), np.tile(poly.offsets, n), u,
                      np.arange(n) * F)


def _pair_hits(points: np.ndarray, normals: np.ndarray, offsets: np.ndarray, u: np.ndarray,
               pair_starts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """`ray_hits` for (point, polytope) pairs, one row per face of the pair's polytope (the point
    repeated), the pairs' rows contiguous from `pair_starts`: (t_in, t_out) per pair."""
    slack = offsets - np.einsum("ij,ij->i", points, normals)  # >= 0 on the inner side
    nu = normals @ u
    with np.errstate(divide="ignore", invalid="ignore"):
        t = slack / nu
    entering, leaving, parallel = nu < -1e-12, nu > 1e-12, np.abs(nu) <= 1e-12
    t_in = np.maximum.reduceat(np.where(entering, t, -np.inf), pair_starts)
    t_out = np.minimum.reduceat(np.where(leaving, t, np.inf), pair_starts)
    t_in[np.logical_or.reduceat(parallel & (slack < 0), pair_starts)] = np.inf
    return t_in, t_out


def _moves(points: np.ndarray, u: np.ndarray, polys: PolytopeSet | None) -> tuple[float, float]:
    """How far the points can move along the vertical u before entering a polytope (free), and how far
    they must move back along -u to leave every polytope they are inside (stuck); inf / 0 when none
    applies. A vertical line meets a polytope only within its xy bounds: only those (point, part)
    pairs are cast, all at once."""
    if polys is None:
        return np.inf, 0.0
    xy_min, xy_max, xy = polys.xy_min, polys.xy_max, points[:, :2]
    parts = np.flatnonzero(np.all((xy_max >= xy.min(axis=0)) & (xy_min <= xy.max(axis=0)), axis=1))
    if not len(parts):
        return np.inf, 0.0
    xy_min, xy_max = xy_min[parts], xy_max[parts]
    near = np.flatnonzero(np.all((xy >= xy_min.min(axis=0)) & (xy <= xy_max.max(axis=0)), axis=1))
    point, part = np.nonzero(np.all((xy[near, None] >= xy_min[None]) & (xy[near, None] <= xy_max[None]), axis=2))
    if not len(point):
        return np.inf, 0.0
    point, part = near[point], parts[part]
    face_ends = np.append(polys.face_starts[1:], len(polys.normals))
    counts = (face_ends - polys.face_starts)[part]
    pair_starts = np.cumsum(counts) - counts
    face = np.repeat(polys.face_starts[part] - pair_starts, counts) + np.arange(counts.sum())
    t_in, t_out = _pair_hits(points[np.repeat(point, counts)], polys.normals[face], polys.offsets[face], u,
                             pair_starts)
    hit = t_in <= t_out
    ahead = hit & (t_in >= 0)
    inside = hit & (t_in < 0) & (t_out > 0)
    free = float(t_in[ahead].min()) if ahead.any() else np.inf
    stuck = float((-t_in[inside]).max()) if inside.any() else 0.0
    return free, stuck


def vertical_clearance(object_asset: str, X_WO: np.ndarray, others: list[tuple[str, np.ndarray]],
                       table_z: float | None) -> tuple[float, float]:
    """(gap, depth) of the object at X_WO above everything else: `gap` how far it can drop along -z_W
    before touching (inf: nothing below), `depth` how far it must rise to clear what it is sunk into."""
    mine, theirs = _posed([(object_asset, X_WO)]), _posed(others)
    gap, depth = _moves(mine.vertices, DOWN, theirs)
    if theirs is not None:
        gap_up, depth_up = _moves(theirs.vertices, -DOWN, mine)
        gap, depth = min(gap, gap_up), max(depth, depth_up)
    if table_z is not None:
        above_table = float(mine.vertices[:, 2].min()) - table_z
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
