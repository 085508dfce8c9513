"""Settling a proposed placement into contact: a vertical shift until the object just touches.

A sampler's pose is good to a centimetre or so: it may float above its support or sink into it.
`settle` translates the object along z_W (orientation kept) until its lowest contact with the
support, the table or any other resting object is `gap_m` away, so that the release drops it by
no more than that and the descent check sees the object's true clearance. Geometry is the object
models' convex parts (`parts`: the same shapes the collision checker and the physics use; a library
asset's or an estimate's, whichever the planner was given): exact ray casts of
vertices against convex polytopes, both ways (object vertices down onto the others' parts, their
vertices up into the object's parts), so vertex-face contacts are found in either direction.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from regrasp_tamp.object_model import ObjectModel

DOWN = np.array([0.0, 0.0, -1.0])


@dataclass(frozen=True)
class Polytope:
    """A convex part as halfspaces n_i . x <= b_i (frame O of its model) and its vertices."""

    normals: np.ndarray  # (F, 3)
    offsets: np.ndarray  # (F,)
    vertices: np.ndarray  # (V, 3)


_POLYTOPES: dict[str, tuple[Polytope, ...]] = {}  # by the model's `cache_folder` (unique to its shape)


def model_polytopes(model: ObjectModel) -> tuple[Polytope, ...]:
    """The model's convex parts (`model.parts`, in O) as polytopes; `model` is an `ObjectModel`."""
    if model.cache_folder in _POLYTOPES:
        return _POLYTOPES[model.cache_folder]
    out = []
    for part in model.parts:
        mesh = part.mesh
        normals = np.asarray(mesh.face_normals, float)
        offsets = np.einsum("ij,ij->i", normals, mesh.vertices[mesh.faces[:, 0]])
        out.append(Polytope(normals, offsets, np.asarray(mesh.vertices, float)))
    _POLYTOPES[model.cache_folder] = tuple(out)
    return _POLYTOPES[model.cache_folder]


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


_SETS: dict[str, PolytopeSet] = {}


def _model_set(model: ObjectModel) -> PolytopeSet:
    if model.cache_folder not in _SETS:
        _SETS[model.cache_folder] = _stacked([_single(P) for P in model_polytopes(model)])
    return _SETS[model.cache_folder]


def _posed(models_at: list[tuple[ObjectModel, np.ndarray]]) -> PolytopeSet | None:
    """The convex parts of each model at its pose X_WO, in W, as one set (None if there are none)."""
    sets = []
    for model, X_WO in models_at:
        S, R, p = _model_set(model), X_WO[:3, :3], X_WO[:3, 3]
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


def _within_xy_bounds(xy: np.ndarray, xy_min: np.ndarray, xy_max: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Every (point, part) pair with the point inside the part's xy bounds (inclusive): the points
    sorted by x, each part's x range found by bisection, then its y range tested."""
    order = np.argsort(xy[:, 0], kind="stable")
    xs = xy[order, 0]
    lo, hi = np.searchsorted(xs, xy_min[:, 0], "left"), np.searchsorted(xs, xy_max[:, 0], "right")
    counts = np.maximum(hi - lo, 0)
    part = np.repeat(np.arange(len(xy_min)), counts)
    point = order[np.repeat(lo - (np.cumsum(counts) - counts), counts) + np.arange(counts.sum())]
    y = xy[point, 1]
    inside = (y >= xy_min[part, 1]) & (y <= xy_max[part, 1])
    return point[inside], part[inside]


def _moves(points: np.ndarray, u: np.ndarray, polys: PolytopeSet | None, groups: int,
           point_group: np.ndarray | None = None, part_group: np.ndarray | None = None
           ) -> tuple[np.ndarray, np.ndarray]:
    """Per group (of the points, `point_group`, or else of the parts, `part_group`): how far the
    points can move along the vertical u before entering a polytope (free), and how far they must
    move back along -u to leave every polytope they are inside (stuck); inf / 0 where none applies.
    A vertical line meets a polytope only within its xy bounds: only those (point, part) pairs are
    cast, all at once."""
    free, stuck = np.full(groups, np.inf), np.zeros(groups)
    if polys is None:
        return free, stuck
    point, part = _within_xy_bounds(points[:, :2], polys.xy_min, polys.xy_max)
    if not len(point):
        return free, stuck
    face_ends = np.append(polys.face_starts[1:], len(polys.normals))
    counts = (face_ends - polys.face_starts)[part]
    pair_starts = np.cumsum(counts) - counts
    face = np.repeat(polys.face_starts[part] - pair_starts, counts) + np.arange(counts.sum())
    t_in, t_out = _pair_hits(points[np.repeat(point, counts)], polys.normals[face], polys.offsets[face], u,
                             pair_starts)
    group = point_group[point] if point_group is not None else part_group[part]
    hit = t_in <= t_out
    ahead = hit & (t_in >= 0)
    inside = hit & (t_in < 0) & (t_out > 0)
    np.minimum.at(free, group[ahead], t_in[ahead])
    np.maximum.at(stuck, group[inside], -t_in[inside])
    return free, stuck


def _clearances(model: ObjectModel, X_WOs: np.ndarray, theirs: PolytopeSet | None,
                table_z: float | None) -> tuple[np.ndarray, np.ndarray]:
    """`vertical_clearance` of the object at each of the poses X_WOs (K, 4, 4) above `theirs`, in one pass."""
    mine = _posed([(model, X) for X in X_WOs])
    S, K = _model_set(model), len(X_WOs)
    gap, depth = _moves(mine.vertices, DOWN, theirs, K, point_group=np.repeat(np.arange(K), len(S.vertices)))
    if theirs is not None:
        gap_up, depth_up = _moves(theirs.vertices, -DOWN, mine, K,
                                  part_group=np.repeat(np.arange(K), len(S.face_starts)))
        gap, depth = np.minimum(gap, gap_up), np.maximum(depth, depth_up)
    if table_z is not None:
        above_table = np.min(mine.vertices[:, 2].reshape(K, -1), axis=1) - table_z
        gap = np.where(above_table >= 0.0, np.minimum(gap, above_table), gap)
        depth = np.where(above_table >= 0.0, depth, np.maximum(depth, -above_table))
    return gap, depth


def vertical_clearance(model: ObjectModel, X_WO: np.ndarray, others: list[tuple[ObjectModel, np.ndarray]],
                       table_z: float | None) -> tuple[float, float]:
    """(gap, depth) of the object at X_WO above everything else: `gap` how far it can drop along -z_W
    before touching (inf: nothing below), `depth` how far it must rise to clear what it is sunk into."""
    gap, depth = _clearances(model, np.asarray(X_WO, float)[None], _posed(others), table_z)
    return float(gap[0]), float(depth[0])


def settle_all(model: ObjectModel, X_WOs: list[np.ndarray], others: list[tuple[ObjectModel, np.ndarray]],
               table_z: float | None, *, gap_m: float = 0.002, max_shift_m: float = 0.03, iterations: int = 6,
               max_points: int = 20_000) -> list[np.ndarray | None]:
    """`settle` of each pose in `X_WOs` against the same `others` ((model, X_WO) pairs), cast together
    (`max_points` object vertices at a time)."""
    X = np.array(X_WOs, float).reshape(-1, 4, 4)
    theirs = _posed(others)
    chunk = max(1, max_points // len(_model_set(model).vertices))
    shift = np.zeros(len(X))
    out: list[np.ndarray | None] = [None] * len(X)
    active = np.arange(len(X))
    for _ in range(iterations):
        if not len(active):
            break
        gap, depth = (np.concatenate(c) for c in zip(*(
            _clearances(model, X[active[k:k + chunk]], theirs, table_z)
            for k in range(0, len(active), chunk))))
        sunk = depth > 0.0  # sunk in: rise out, then look again (rising may meet an overhang)
        moving = sunk | np.isfinite(gap)  # else nothing below it
        step = np.where(sunk, depth + gap_m, -(gap - gap_m))
        active, step, sunk = active[moving], step[moving], sunk[moving]
        X[active, 2, 3] += step
        shift[active] += step
        near = np.abs(shift[active]) <= max_shift_m
        for k in active[near & ~sunk]:
            out[k] = X[k].copy()
        active = active[near & sunk]
    return out


def settle(model: ObjectModel, X_WO: np.ndarray, others: list[tuple[ObjectModel, np.ndarray]], table_z: float | None,
           *, gap_m: float = 0.002, max_shift_m: float = 0.03, iterations: int = 6) -> np.ndarray | None:
    """X_WO shifted along z_W so the object rests `gap_m` above its first contact below, or None when
    that takes more than `max_shift_m` (the proposal was not near a resting pose there)."""
    return settle_all(model, [X_WO], others, table_z, gap_m=gap_m, max_shift_m=max_shift_m,
                      iterations=iterations)[0]


__all__ = ["Polytope", "model_polytopes", "ray_hits", "settle", "settle_all", "vertical_clearance"]
