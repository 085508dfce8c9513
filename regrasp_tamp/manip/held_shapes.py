"""The held object's collision shapes: a few convex hulls covering its convex parts.

Each shape added to a `SceneGraphCollisionChecker` costs ~4 ms, so a 31-piece spoon would cost
0.1 s per grasp: the parts, ordered along the asset's longest extent, are cut into at most
`HELD_MAX_HULLS` contiguous groups whose hulls have the least total volume (`_hull_cuts`, cached on
disk in the model's cache folder). The hulls contain the exact parts, so the held object is checked
conservatively.
"""

from __future__ import annotations

import functools
import json
import os

import numpy as np
import trimesh
from pydrake.common import MemoryFile
from pydrake.geometry import Box, Convex, InMemoryMesh, Mesh
from scipy.spatial import ConvexHull

from regrasp_tamp.object_model import ObjectModel
from regrasp_tamp.paths import cache_dir

HELD_MAX_HULLS = 4
HULL_CUTS_VERSION = 1  # of `_hull_cuts`' cached answers: raise it when the cuts are chosen differently


def shape_points(shape) -> np.ndarray:
    """Vertices (N, 3) of a shape's bounding polytope in its own frame."""
    if isinstance(shape, Box):
        half = 0.5 * np.asarray(shape.size())
        return np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
    if isinstance(shape, (Mesh, Convex)):
        hull = shape.GetConvexHull()
        return np.array([hull.vertex(i) for i in range(hull.num_vertices())])
    raise TypeError(f"no bounding points for shape {type(shape).__name__}")


@functools.cache  # by the model's identity: library assets and estimates are made once
def held_object_hulls(model: ObjectModel, max_hulls: int = HELD_MAX_HULLS) -> tuple[trimesh.Trimesh, ...]:
    """At most `max_hulls` convex hulls (in O) covering the model's convex parts.

    The parts are ordered along the model's longest extent and cut into contiguous groups; the cuts
    minimise the total hull volume (`_hull_cuts`, cached on disk in the model's cache folder).
    """
    parts = [p.mesh for p in model.parts]
    if len(parts) <= max_hulls:
        return tuple(trimesh.convex.convex_hull(p.vertices) for p in parts)
    order = _along_longest_extent(parts)
    return tuple(trimesh.convex.convex_hull(np.concatenate([parts[k].vertices for k in order[i:j]]))
                 for i, j in _hull_cuts(model, max_hulls))


def _along_longest_extent(parts: list[trimesh.Trimesh]) -> np.ndarray:
    vertices = np.concatenate([p.vertices for p in parts])
    axis = int(np.argmax(vertices.max(0) - vertices.min(0)))
    return np.argsort([p.vertices[:, axis].mean() for p in parts])


def _hull_cuts(model: ObjectModel, max_hulls: int) -> list[tuple[int, int]]:
    """The groups (i, j) of the ordered parts order[i:j] whose hulls have the least total volume
    (dynamic programming over every contiguous group's hull; 0.1-0.6 s, so kept in the cache)."""
    path = cache_dir() / model.cache_folder / f"held_hulls_v{HULL_CUTS_VERSION}_{max_hulls}.json"
    if path.exists():
        return [tuple(group) for group in json.loads(path.read_text())]
    parts = [p.mesh for p in model.parts]
    order = _along_longest_extent(parts)
    n = len(parts)
    points = [np.concatenate([parts[k].vertices for k in order[i:]]) for i in range(n)]
    sizes = np.cumsum([0] + [len(parts[k].vertices) for k in order])
    volume = {(i, j): ConvexHull(points[i][:sizes[j] - sizes[i]]).volume for i in range(n) for j in range(i + 1, n + 1)}
    cost = np.full((max_hulls + 1, n + 1), np.inf)
    cut = np.zeros((max_hulls + 1, n + 1), dtype=int)
    cost[0, 0] = 0.0
    for k in range(1, max_hulls + 1):
        for j in range(1, n + 1):
            for i in range(k - 1, j):
                c = cost[k - 1, i] + volume[i, j]
                if c < cost[k, j]:
                    cost[k, j], cut[k, j] = c, i
    groups, j = [], n
    for k in range(max_hulls, 0, -1):
        groups.append((int(cut[k, j]), j))
        j = int(cut[k, j])
    groups.reverse()
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(f".tmp{os.getpid()}")
    tmp.write_text(json.dumps(groups))
    tmp.replace(path)
    return groups


def convex_shape(mesh: trimesh.Trimesh, label: str) -> Convex:
    text = trimesh.exchange.obj.export_obj(mesh, include_normals=False, include_texture=False)
    return Convex(InMemoryMesh(mesh_file=MemoryFile(text, ".obj", label)))


__all__ = ["HELD_MAX_HULLS", "convex_shape", "held_object_hulls", "shape_points"]
