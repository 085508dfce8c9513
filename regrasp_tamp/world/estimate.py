"""An object's model estimated from its fused partial cloud alone: shape, centre of mass, a prior mass.

Frames: W world (z up, z = 0 on the table top). O is the estimated object frame and follows the asset
library's convention at observation time: axes parallel to W, origin at the centre of the cloud's xy
bounding box and at the height `support_z` of the surface the object rests on (the table top, or the
top of what it rests on), so the estimated shape's lowest point is z = 0 in O. A held object (no
support) gets z = 0 at its lowest seen point and no completion.

The cameras look down, so an object's underside is never seen. Completing the cloud with each point's
projection onto the support adds the footprint it must stand on; two shapes are built from that:

- `"hull"`: the convex hull of the completed cloud (one part). It contains the seen surface and fills
  every cavity (a bowl's or a mug's inside).
- `"clusters"`: k-means clusters of the cloud, each closed down to the support only where no other
  cluster is seen below it, grown by their neighbours' nearest points so that their hulls overlap, and
  each cluster's hull one part: a few convex parts that keep cavities partly open. With
  `split_rise_m`, a part whose top rises that far above the highest point seen under it (its hull
  bridges a cavity the cameras saw into: across a bowl from rim to rim) is split in two, again
  until none does (or `max_split_parts`): the cavity opens where it was seen.

Mass: nothing in a cloud says what an object is made of, and a default density times the hull volume
is meaningless for thin-walled objects (the hulls are 2-11 times the material, a bowl's 9-11 times). The estimate
therefore takes a stated category-free prior, `EstimateConfig.prior_mass_kg` (0.1 kg: the asset
library's objects weigh 0.04-0.76 kg, median 0.07 kg), spread uniformly over the estimated shape. Only
steps that simulate dynamics or check a grip against gravity need it; the centre of mass, the inertia's
shape and every geometric step (collision, settling, placement, grasps) do not depend on it.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field

import numpy as np
import trimesh
from scipy.cluster.vq import kmeans2
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from regrasp_tamp.assets.shapes import Part
from regrasp_tamp.world.errors import PerceptionError

SHAPES = ("hull", "clusters")
PERCEIVED_COLOUR = (0.45, 0.75, 0.45)  # estimated shapes are drawn in one colour


@dataclass(frozen=True)
class EstimateConfig:
    """Options of `estimate_model`; lengths in metres."""

    min_points: int = 64  # fewer seen points than this: hidden or out of view, no estimate
    max_extent_m: float = 1.0  # a cloud wider than this is no tabletop object (or not in metres)
    # Outliers (flying pixels, stray mask pixels): a point whose `outlier_neighbours`-th nearest neighbour is
    # farther than the larger of `outlier_distance_m` and `outlier_spacing_factor` times that distance's
    # median over the cloud (a fixed number of points spreads thin over a large box).
    outlier_neighbours: int = 4
    outlier_distance_m: float = 0.01
    outlier_spacing_factor: float = 3.0
    max_gap_m: float = 0.05  # pieces of the cloud (joined at that outlier distance) farther than this from the
    # largest are dropped: stray pixels of a grown mask seen far behind the object, not a part hidden by another
    below_support_tolerance_m: float = 0.01  # many seen points (`max_below_fraction`) this far below the
    max_below_fraction: float = 0.05  # support: the support height is wrong
    # Points less than this above the support are dropped: they cannot be told from the support itself (a
    # grown mask takes in table pixels, some far behind the object; the rendered table top lies at z = 1-2 mm),
    # and the completion restores the footprint they would give. Objects thinner than this are not seen at all.
    support_band_m: float = 0.003
    min_thickness_m: float = 0.001  # a completed cloud thinner than this along some axis has no volume
    shape: str = "hull"  # "hull" or "clusters" (see the module doc)
    max_parts: int = 6  # clusters: at most this many convex parts
    min_points_per_part: int = 48  # clusters: fewer parts when the cloud is sparse
    shadow_radius_m: float = 0.004  # clusters: a point is not projected down if another cluster lies
    shadow_gap_m: float = 0.01  # within this xy radius and at least this much lower
    overlap_spacing_factor: float = 1.5  # clusters: each part also takes its neighbours' points this many
    # point spacings away, so that adjacent hulls overlap instead of leaving slits between them
    # clusters: a part whose top rises more than `split_rise_m` above the highest point seen in some xy cell
    # of `split_cell_m` under it spans a cavity seen into (a bowl's or a mug's inside, the gap between a
    # handle and a blade): it is split in two, until no part does or there are `max_split_parts` parts.
    split_rise_m: float | None = None
    split_cell_m: float = 0.006
    max_split_parts: int = 16
    prior_mass_kg: float = 0.1  # the stated mass prior (module doc), spread uniformly over the shape
    seed: int = 0  # k-means initialisation

    def __post_init__(self):
        if self.shape not in SHAPES:
            raise ValueError(f"EstimateConfig.shape: '{self.shape}' is not one of {', '.join(SHAPES)}")
        if self.min_points < 4 or self.max_parts < 1 or self.prior_mass_kg <= 0 or self.max_extent_m <= 0:
            raise ValueError("EstimateConfig: min_points >= 4, max_parts >= 1, prior_mass_kg > 0 and max_extent_m > 0")
        if self.max_split_parts < self.max_parts or self.split_cell_m <= 0:
            raise ValueError("EstimateConfig: max_split_parts >= max_parts and split_cell_m > 0")


@dataclass(frozen=True, eq=False)
class EstimatedModel:
    """An object's model from its cloud: an `ObjectModel`, as the planner and physics read it.

    Everything is in O (module doc) except `X_WO`, the pose of O in W when the cloud was taken. The mass
    properties are those of the union of the parts at uniform density (overlaps counted once);
    each part carries that density. `name` is the model's (its body's in a station, and its cache
    folder's): the object's name and a hash of the cloud and the shape method, so that estimates of
    the same object from different views never share a cache entry.
    """

    object_name: str  # the scene object it was estimated for
    name: str
    parts: tuple[Part, ...] = field(repr=False)
    mesh: trimesh.Trimesh = field(repr=False)  # all parts concatenated (parts may overlap)
    mass_kg: float
    p_OScm: np.ndarray = field(repr=False)  # centroid of the estimated shape
    I_SScm_O: np.ndarray = field(repr=False)  # about the centre of mass, O axes, at `mass_kg`
    extents_m: tuple[float, float, float]
    X_WO: np.ndarray = field(repr=False)
    points_O: np.ndarray = field(repr=False)  # the cleaned cloud the estimate was made from
    support_z: float | None  # height in W of the surface it rests on; None when held
    volume_m3: float
    method: str  # the `EstimateConfig.shape` that built it

    @property
    def colour(self) -> tuple[float, float, float]:
        return PERCEIVED_COLOUR

    @property
    def cache_folder(self) -> str:
        return f"perceived/{self.name}"


def _fail(name: str, cause: str) -> PerceptionError:
    return PerceptionError(f"object '{name}': {cause}")


def _extent_text(span: np.ndarray) -> str:
    return " x ".join(f"{s:.2f}" for s in span) + " m"


def _main_piece(points: np.ndarray, join_m: float, max_gap_m: float) -> np.ndarray:
    """The points of the cloud's largest piece (points joined when closer than `join_m`) and of every other
    piece that comes within `max_gap_m` of it."""
    if len(points) < 2:
        return points
    pairs = cKDTree(points).query_pairs(join_m, output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(points),) * 2)
    count, labels = connected_components(graph, directed=False)
    if count == 1:
        return points
    main = labels == np.argmax(np.bincount(labels))
    gap, _ = cKDTree(points[main]).query(points, distance_upper_bound=max_gap_m)
    near = np.unique(labels[np.isfinite(gap)])
    return points[np.isin(labels, near)]


def clean_cloud(name: str, points_W: np.ndarray, support_z: float | None, config: EstimateConfig) -> np.ndarray:
    """The cloud (N, 3) in W without non-finite points, points on or below the support, outliers and stray
    pieces far from its main piece, checked to be an estimable object. Raises `PerceptionError`.
    """
    points = np.asarray(points_W, dtype=float)
    if points.ndim != 2 or points.shape[1] != 3:
        raise _fail(name, f"expected an (N, 3) array of points in W, got shape {points.shape}")
    points = points[np.all(np.isfinite(points), axis=1)]
    if len(points) < config.min_points:
        raise _fail(name, f"{len(points)} points seen, needs at least {config.min_points} (hidden or out of view?)")
    seen = len(points)
    if support_z is not None:
        below = points[:, 2] < support_z - config.below_support_tolerance_m
        if below.mean() > config.max_below_fraction:
            raise _fail(name, f"{below.mean():.0%} of its points lie more than "
                              f"{config.below_support_tolerance_m * 1000:g} mm below the support it rests on "
                              f"(z = {support_z:.3f} m in W): wrong support height?")
        points = points[points[:, 2] >= support_z + config.support_band_m]
    if len(points) >= config.outlier_neighbours + 1:
        distance, _ = cKDTree(points).query(points, k=config.outlier_neighbours + 1)
        limit = max(config.outlier_distance_m, config.outlier_spacing_factor * float(np.median(distance[:, -1])))
        points = _main_piece(points[distance[:, -1] <= limit], limit, config.max_gap_m)
    if len(points) < config.min_points:
        raise _fail(name, f"{seen} points seen but only {len(points)} are above its support and not outliers, "
                          f"needs at least {config.min_points} (hidden, out of view or scattered noise?)")
    span = points.max(axis=0) - points.min(axis=0)
    if span.max() > config.max_extent_m:
        raise _fail(name, f"its cloud spans {_extent_text(span)}, more than {config.max_extent_m:g} m across: "
                          "implausible for a tabletop object; are the points in metres (not millimetres), and is "
                          "the segmentation of this object alone?")
    return points


def _thicknesses(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Spans (largest first) of the points along their principal axes, and those axes (rows)."""
    centred = points - points.mean(axis=0)
    _, _, axes = np.linalg.svd(centred, full_matrices=False)
    projected = centred @ axes.T
    return projected.max(axis=0) - projected.min(axis=0), axes


def _hull(points: np.ndarray) -> trimesh.Trimesh:
    """The convex hull as a closed volume. Near-coincident points can leave qhull's facets open once
    trimesh merges them: then the points are merged at a micrometre first, and the input joggled last."""
    mesh = trimesh.convex.convex_hull(points)
    if not mesh.is_volume:
        points = np.unique(np.round(points, 6), axis=0)
        mesh = trimesh.convex.convex_hull(points)
    if not mesh.is_volume:
        mesh = trimesh.convex.convex_hull(points, qhull_options="QbB Pp Qt QJ")
    return mesh


def _closed_down(points_O: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
    """The points with the projections onto z = 0 (the support in O) of those in `mask` (all if None)."""
    floor = points_O if mask is None else points_O[mask]
    return np.concatenate([points_O, floor * [1.0, 1.0, 0.0]])


def _whole_hull(name: str, points_O: np.ndarray, on_support: bool, config: EstimateConfig) -> trimesh.Trimesh:
    completed = _closed_down(points_O) if on_support else points_O
    spans, _ = _thicknesses(completed)
    if spans[1] < config.min_thickness_m:
        raise _fail(name, f"its {len(points_O)} points lie on a line ({spans[1] * 1000:.2f} mm wide), "
                          "no volume to estimate a shape from")
    if spans[2] < config.min_thickness_m:
        raise _fail(name, f"its {len(points_O)} points lie on a plane ({spans[2] * 1000:.2f} mm thick)"
                          f"{' even closed down to its support' if on_support else ''}, no volume to estimate a "
                          "shape from")
    return _hull(completed)


def _padded_hull(points: np.ndarray, min_thickness_m: float) -> trimesh.Trimesh:
    """The hull of `points`, padded to `min_thickness_m` along each principal axis where it is thinner
    (a cluster on one face of a box is flat, yet it is part of a solid)."""
    spans, axes = _thicknesses(points)
    for span, axis in zip(spans, axes):
        if span < min_thickness_m:
            offset = 0.5 * (min_thickness_m - span) * axis
            points = np.concatenate([points - offset, points + offset])
    return _hull(points)


def _cluster_hulls(name: str, points_O: np.ndarray, on_support: bool, config: EstimateConfig) -> list[trimesh.Trimesh]:
    k = int(min(config.max_parts, len(points_O) // config.min_points_per_part))
    if k <= 1:
        return [_whole_hull(name, points_O, on_support, config)]
    _whole_hull(name, points_O, on_support, config)  # the same degeneracy checks as the single hull
    _, labels = kmeans2(points_O, k, minit="++", seed=config.seed)
    projected = np.ones(len(points_O), dtype=bool)
    if on_support:
        # A point's column down to the support belongs to another part when that part is seen below it
        # (a mug's floor under its rim, the table under a raised handle is *not* seen and stays filled).
        pairs = cKDTree(points_O[:, :2]).query_pairs(config.shadow_radius_m, output_type="ndarray")
        pairs = np.concatenate([pairs, pairs[:, ::-1]])  # (upper, lower) both ways round
        upper, lower = pairs[:, 0], pairs[:, 1]
        below = (labels[upper] != labels[lower]) & (points_O[lower, 2] < points_O[upper, 2] - config.shadow_gap_m)
        projected[upper[below]] = False
    # Hulls of a partition's cells leave slits between them about a point spacing wide: each cell also
    # takes the points of other cells that close to its own.
    spacing = float(np.median(cKDTree(points_O).query(points_O, k=2)[0][:, 1]))
    near = cKDTree(points_O).query_pairs(config.overlap_spacing_factor * spacing, output_type="ndarray")
    near = np.concatenate([near, near[:, ::-1]])

    def part(label: int) -> trimesh.Trimesh:
        mine = labels == label
        mine[near[labels[near[:, 0]] == label, 1]] = True
        cluster = _closed_down(points_O[mine], projected[mine]) if on_support else points_O[mine]
        return _padded_hull(cluster, config.min_thickness_m)

    hulls = {int(label): part(label) for label in np.unique(labels)}
    if config.split_rise_m is None:
        return list(hulls.values())
    cells, tops = _seen_tops(points_O, config.split_cell_m)
    queue = sorted(hulls)
    while queue and len(hulls) < config.max_split_parts:
        label = queue.pop(0)
        mine = np.flatnonzero(labels == label)
        if len(mine) < 2 * config.min_points_per_part or _rise(hulls[label], cells, tops) <= config.split_rise_m:
            continue
        _, halves = kmeans2(points_O[mine], 2, minit="++", seed=config.seed)
        if halves.min() == halves.max():
            continue
        new = int(labels.max()) + 1
        labels[mine[halves == 1]] = new
        hulls[label], hulls[new] = part(label), part(new)
        queue += [label, new]
    return list(hulls.values())


def _seen_tops(points_O: np.ndarray, cell_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Centres (M, 2) of the xy cells holding seen points and the highest seen z in each (M,)."""
    ij = np.floor(points_O[:, :2] / cell_m).astype(np.int64)
    cells, inverse = np.unique(ij, axis=0, return_inverse=True)
    tops = np.full(len(cells), -np.inf)
    np.maximum.at(tops, inverse.ravel(), points_O[:, 2])
    return (cells + 0.5) * cell_m, tops


def _rise(hull: trimesh.Trimesh, cells: np.ndarray, tops: np.ndarray) -> float:
    """How far the hull's upper surface rises above the highest seen point, over the seen cells whose
    centres lie under the hull (0 when none does): space the cameras saw into, filled by the hull."""
    normals, offsets = hull.face_normals, np.einsum("ij,ij->i", hull.face_normals, hull.triangles[:, 0])
    up, down = normals[:, 2] > 1e-6, normals[:, 2] < -1e-6
    # z where each facet's plane passes over the cell: the upper facets bound z from above, the lower from below
    z = (offsets[None, :] - cells @ normals[:, :2].T) / np.where(np.abs(normals[:, 2]) > 1e-6, normals[:, 2], 1.0)
    side = ~(up | down)
    inside = np.all(cells @ normals[side, :2].T <= offsets[side] + 1e-9, axis=1)
    top, bottom = z[:, up].min(axis=1), z[:, down].max(axis=1) if down.any() else np.full(len(cells), -np.inf)
    under = inside & (top > bottom)
    return float((top[under] - tops[under]).max()) if under.any() else 0.0


def estimate_model(name: str, points_W: np.ndarray, support_z: float | None,
                   config: EstimateConfig | None = None, touched_W: np.ndarray | None = None) -> EstimatedModel:
    """The model of object `name` from its fused partial cloud `points_W` (N, 3) in W alone.

    `support_z`: the height in W of the surface it rests on (the table top, z = 0, or the top of what
    it rests on, see `support_height`); None for an object in the gripper, whose cloud is not
    completed. `touched_W` (K, 3): points known to be on its surface that no camera saw (where the
    fingers touch an object in the gripper: they hide it there), added to the cleaned cloud.
    Raises `PerceptionError` naming the object when the cloud is too sparse, degenerate,
    implausibly large or reaches well below its support.
    """
    config = config or EstimateConfig()
    points_W = clean_cloud(name, points_W, support_z, config)
    if touched_W is not None:
        points_W = np.concatenate([points_W, np.asarray(touched_W, dtype=float).reshape(-1, 3)])
    lo, hi = points_W.min(axis=0), points_W.max(axis=0)
    p_WO = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2] if support_z is None else support_z])
    points_O = points_W - p_WO
    on_support = support_z is not None
    if config.shape == "hull":
        meshes = [_whole_hull(name, points_O, on_support, config)]
    else:
        meshes = _cluster_hulls(name, points_O, on_support, config)
    solid = meshes[0].copy() if len(meshes) == 1 else trimesh.boolean.union(meshes, engine="manifold")
    volume = float(solid.volume)
    density = config.prior_mass_kg / volume
    solid.density = density
    X_WO = np.eye(4)
    X_WO[:3, 3] = p_WO
    mesh = trimesh.util.concatenate(meshes)
    lo_O, hi_O = mesh.bounds
    key = hashlib.sha1(points_O.tobytes() + repr(config).encode() + np.float64(support_z or np.nan).tobytes())
    return EstimatedModel(
        object_name=name, name=f"{name}_{key.hexdigest()[:12]}", parts=tuple(Part(m, density) for m in meshes),
        mesh=mesh, mass_kg=config.prior_mass_kg,
        p_OScm=np.asarray(solid.center_mass, dtype=float), I_SScm_O=np.asarray(solid.moment_inertia, dtype=float),
        extents_m=tuple(float(e) for e in hi_O - lo_O), X_WO=X_WO, points_O=points_O,
        support_z=None if support_z is None else float(support_z), volume_m3=volume, method=config.shape)


__all__ = ["SHAPES", "EstimateConfig", "EstimatedModel", "clean_cloud", "estimate_model"]
