"""Antipodal grasp synthesis from an object's partial point cloud.

1. Normals: open3d estimates them by local PCA, propagates one orientation over the cloud
   (`orient_normals_consistent_tangent_plane`) and then flips each connected piece of the cloud so
   that its normals face the cameras (the points were seen by them, so the outward side faces them).
2. Contact pairs (p, q): two cloud points whose connecting segment lies inside both friction cones,
   half-angle atan(mu) about the inward normals (Nguyen's two-contact force-closure condition for
   soft-finger contacts), at a distance between the minimum width and the widest grasp the open
   gripper can reach with some clearance. Pairs are thinned out (non-maximum suppression).
3. Approaches: as in the paper, 36 approach directions d evenly spaced in the plane perpendicular to
   q - p through its midpoint; direction 0 is the one closest to straight down in the world.
4. A cheap gripper check against the cloud itself, in the grasp frame G: no point may lie in the
   palm, and within the finger pads' footprint no point may stick out beyond the contacts (the
   closing fingers would touch it first), so the contacts are the extremes the pads will meet.
5. Ranking (heuristic, each term in [0, 1]): score = 0.3 friction-cone margin + 0.3 top-down
   approach + 0.1 closeness of the grasp centre to the cloud centroid (a proxy for the centre of
   mass) + 0.3 support clearance: how far the open gripper stays above the cloud's lowest point,
   which is where a resting object meets its support (1 if above it, 0 if 2 cm or more below)
   + 0.3 pad coverage: the area of the object's faces at the contacts that the finger pads cover
   (1 from 3 cm^2). A pinch on the top edge of a handle, a few millimetres of pad on the object,
   holds no torque about the closing axis and lets a heavy head turn the object in the fingers.
   Pairs are ranked before the approaches by margin, centrality and height above that point.

Scene-level validity (reachability, collisions with everything else) is `operations.py`'s job.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import open3d as o3d

from regrasp_tamp.gripper import GripperGeometry
from regrasp_tamp.scene import Grasp, default_cameras
from regrasp_tamp.sim.perception import check_point_cloud

NUM_APPROACH_DIRECTIONS = 36
SUPPORT_CLEARANCE_SCALE_M = 0.02
PAD_COVERAGE_SCALE_M2 = 3e-4


@dataclass(frozen=True)
class GraspSynthesisConfig:
    friction_coefficient: float = 0.5
    min_width_m: float = 0.003
    approach_clearance_m: float = 0.005  # each open finger clears its contact by at least this much
    num_approach_directions: int = NUM_APPROACH_DIRECTIONS
    normal_radius_m: float | None = None  # None: 3x the cloud's median point spacing, in [2.5, 10] mm
    normal_max_nn: int = 10
    orientation_knn: int = 10
    max_seed_points: int = 500
    max_pairs: int = 64
    pair_spacing_m: float = 0.004  # non-maximum suppression between pair midpoints
    contact_tolerance_m: float = 0.003  # how far a cloud point may stick out beyond a contact
    gripper: GripperGeometry = field(default_factory=GripperGeometry)
    seed: int = 0

    @property
    def max_width_m(self) -> float:
        return self.gripper.max_opening_m - 2.0 * self.approach_clearance_m


@dataclass(frozen=True)
class ContactPair:
    """Two contact points and their outward surface normals, in the object frame O."""

    p_O: np.ndarray = field(repr=False)
    q_O: np.ndarray = field(repr=False)
    n_p_O: np.ndarray = field(repr=False)
    n_q_O: np.ndarray = field(repr=False)
    cone_margin_rad: float  # atan(mu) minus the larger angle between the segment and an inward normal

    @property
    def width(self) -> float:
        return float(np.linalg.norm(self.q_O - self.p_O))


@dataclass(frozen=True)
class GraspCandidate:
    """A ranked grasp G = (p, q, d) in the object frame O."""

    grasp: Grasp
    score: float
    cone_margin_rad: float
    pair_index: int
    approach_index: int


@dataclass(frozen=True)
class GraspSynthesis:
    """Every candidate that passed the cloud checks, best first, with counts and timing."""

    candidates: tuple[GraspCandidate, ...]
    num_points: int
    num_pairs: int
    num_rejected_by_cloud: int
    time_s: float


def is_force_closure(p: np.ndarray, n_p: np.ndarray, q: np.ndarray, n_q: np.ndarray,
                     friction_coefficient: float) -> bool:
    """Two-contact force closure: segment p-q inside both friction cones (outward normals n_p, n_q)."""
    return friction_cone_margin(p, n_p, q, n_q, friction_coefficient) >= 0.0


def friction_cone_margin(p, n_p, q, n_q, friction_coefficient: float) -> float:
    """atan(mu) minus the larger of the angles between the segment and the inward normals (rad)."""
    p, q = np.asarray(p, float), np.asarray(q, float)
    n_p, n_q = np.asarray(n_p, float) / np.linalg.norm(n_p), np.asarray(n_q, float) / np.linalg.norm(n_q)
    u = q - p
    if np.linalg.norm(u) < 1e-9:
        return -np.pi
    u /= np.linalg.norm(u)
    worst = max(np.arccos(np.clip(-n_p @ u, -1, 1)), np.arccos(np.clip(n_q @ u, -1, 1)))
    return float(np.arctan(friction_coefficient) - worst)


def _median_spacing(points: np.ndarray) -> float:
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    return float(np.median(np.asarray(cloud.compute_nearest_neighbor_distance())))


def estimate_normals(points_W: np.ndarray, viewpoints_W: np.ndarray | None = None,
                     config: GraspSynthesisConfig | None = None) -> np.ndarray:
    """Outward unit normals (N, 3) of a world-frame cloud seen from `viewpoints_W` (K, 3).

    Default viewpoints: the eyes of `scene.default_cameras()`.
    """
    config = config or GraspSynthesisConfig()
    points_W = check_point_cloud(points_W, "grasp synthesis cloud", min_points=config.normal_max_nn + 1)
    eyes = np.array([c.X_WC[:3, 3] for c in default_cameras()]) if viewpoints_W is None else np.atleast_2d(viewpoints_W)
    radius = config.normal_radius_m or float(np.clip(3.0 * _median_spacing(points_W), 0.0025, 0.01))
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points_W))
    cloud.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=radius, max_nn=config.normal_max_nn))
    cloud.orient_normals_consistent_tangent_plane(config.orientation_knn)
    normals = np.asarray(cloud.normals).copy()
    labels = np.asarray(cloud.cluster_dbscan(eps=2.0 * radius, min_points=1))
    for label in np.unique(labels):
        sel = labels == label
        view = eyes[None, :, :] - points_W[sel][:, None, :]
        view /= np.linalg.norm(view, axis=2, keepdims=True)
        if np.einsum("nk,nck->", normals[sel], view) < 0.0:
            normals[sel] *= -1.0
    return normals / np.linalg.norm(normals, axis=1, keepdims=True)


def antipodal_pairs(points: np.ndarray, normals: np.ndarray, config: GraspSynthesisConfig | None = None,
                    centroid: np.ndarray | None = None, up: np.ndarray | None = None) -> list[ContactPair]:
    """Force-closure contact pairs of a cloud (any frame), thinned out, best first.

    Rank: friction-cone margin, closeness to the centroid and, with `up` (the world's up direction in
    the cloud's frame), height above the cloud's lowest point (room for the fingertips).
    """
    config = config or GraspSynthesisConfig()
    rng = np.random.default_rng(config.seed)
    n = len(points)
    seeds = rng.choice(n, size=min(n, config.max_seed_points), replace=False)
    cos_cone = np.cos(np.arctan(config.friction_coefficient))
    found_i, found_j, margins = [], [], []
    for chunk in np.array_split(seeds, max(1, len(seeds) // 100)):
        delta = points[None, :, :] - points[chunk][:, None, :]  # p_j - p_i
        dist = np.linalg.norm(delta, axis=2)
        with np.errstate(invalid="ignore", divide="ignore"):
            u = delta / dist[..., None]
        cos_i = -np.einsum("ik,ijk->ij", normals[chunk], u)
        cos_j = np.einsum("jk,ijk->ij", normals, u)
        ok = (dist >= config.min_width_m) & (dist <= config.max_width_m) & (cos_i >= cos_cone) & (cos_j >= cos_cone)
        ii, jj = np.nonzero(ok)
        found_i.append(chunk[ii])
        found_j.append(jj)
        margins.append(np.arctan(config.friction_coefficient)
                       - np.arccos(np.clip(np.minimum(cos_i[ii, jj], cos_j[ii, jj]), -1, 1)))
    if not found_i or not sum(len(f) for f in found_i):
        return []
    i, j, margin = np.concatenate(found_i), np.concatenate(found_j), np.concatenate(margins)
    centroid = points.mean(axis=0) if centroid is None else centroid
    mid = 0.5 * (points[i] + points[j])
    axes = points[j] - points[i]
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    extent = max(float(np.linalg.norm(points.max(0) - points.min(0))), 1e-6)
    centrality = 1.0 - np.linalg.norm(mid - centroid, axis=1) / extent
    rank = margin / np.arctan(config.friction_coefficient) + 0.5 * centrality
    if up is not None:
        height = (mid - points[np.argmin(points @ up)]) @ up
        rank += 0.5 * np.clip(height / SUPPORT_CLEARANCE_SCALE_M, 0.0, 1.0)
    kept: list[int] = []
    cos_similar = np.cos(np.radians(20.0))
    for k in np.argsort(-rank):
        if kept:
            near = np.linalg.norm(mid[kept] - mid[k], axis=1) < config.pair_spacing_m
            if np.any(near & (np.abs(axes[kept] @ axes[k]) > cos_similar)):
                continue
        kept.append(int(k))
        if len(kept) >= config.max_pairs:
            break
    return [ContactPair(points[i[k]].copy(), points[j[k]].copy(), normals[i[k]].copy(), normals[j[k]].copy(),
                        float(margin[k])) for k in kept]


def approach_directions(p: np.ndarray, q: np.ndarray, num: int = NUM_APPROACH_DIRECTIONS,
                        down: np.ndarray | None = None) -> np.ndarray:
    """`num` unit approach directions (num, 3) evenly spaced in the plane perpendicular to q - p.

    Direction 0 is the in-plane direction closest to `down` (default -z of the points' frame).
    """
    x = (np.asarray(q, float) - p) / np.linalg.norm(np.asarray(q, float) - p)
    down = np.array([0.0, 0.0, -1.0]) if down is None else np.asarray(down, float)
    e1 = down - (down @ x) * x
    if np.linalg.norm(e1) < 1e-6:  # the contact axis is vertical: any perpendicular will do
        e1 = np.cross(x, [1.0, 0.0, 0.0]) if abs(x[0]) < 0.9 else np.cross(x, [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(x, e1)
    angles = 2.0 * np.pi * np.arange(num) / num
    return np.cos(angles)[:, None] * e1 + np.sin(angles)[:, None] * e2


def _cloud_blocks_gripper(points_O: np.ndarray, centre_O: np.ndarray, x_O: np.ndarray, d_O: np.ndarray,
                          width: float, config: GraspSynthesisConfig) -> np.ndarray:
    """For each approach d (k, 3): does a cloud point lie in the palm, or would it meet a closing
    finger before its contact (it sticks out beyond the contacts within the pads' footprint)?"""
    g = config.gripper
    local = points_O - centre_O
    x = np.abs(local @ x_O)[:, None]  # (N, 1): the closing axis is shared by every approach
    y = np.abs(local @ np.cross(d_O, x_O).T)  # (N, k)
    z = local @ d_O.T
    palm = (x <= g.palm_size_m[0] / 2) & (y <= g.palm_size_m[1] / 2) & (z >= g.palm_z_range_m[0]) \
        & (z <= g.palm_z_range_m[1])
    swept = (x > width / 2 + config.contact_tolerance_m) & (x <= g.max_opening_m / 2 + g.finger_thickness_m)
    pads = (y <= g.finger_width_m / 2) & (z >= g.finger_z_range_m[0]) & (z <= g.finger_z_range_m[1]) & swept
    return np.any(palm | pads, axis=0)


def pad_coverage(points_O: np.ndarray, normals_O: np.ndarray, centre_O: np.ndarray, x_O: np.ndarray,
                 d_O: np.ndarray, width: float, spacing_m: float, config: GraspSynthesisConfig) -> np.ndarray:
    """For each approach d (k, 3): the area (m^2) of the object's faces at the contacts that a finger
    pad covers, estimated as (face points inside the pad's footprint) x `spacing_m`^2 (the cloud's
    median point spacing) on the better-seen side. Face points lie within `contact_tolerance_m` of a contact
    plane with their normal in the friction cone about the closing axis (not the faces beside an edge)."""
    g = config.gripper
    local = points_O - centre_O
    facing = np.abs(normals_O @ x_O) >= np.cos(np.arctan(config.friction_coefficient))
    local = local[facing & (np.abs(np.abs(local @ x_O) - width / 2) <= config.contact_tolerance_m)]
    y = local @ np.cross(d_O, x_O).T  # (M, k)
    z = local @ d_O.T
    inside = (np.abs(y) <= g.finger_width_m / 2) & (z >= g.finger_z_range_m[0]) & (z <= g.finger_z_range_m[1])
    positive = (local @ x_O > 0)[:, None]
    count = np.maximum((inside & positive).sum(axis=0), (inside & ~positive).sum(axis=0))
    return count * spacing_m ** 2


def synthesize_grasps(points: np.ndarray, X_WO: np.ndarray | None = None, *, points_in_world: bool = True,
                      viewpoints_W: np.ndarray | None = None, normals_O: np.ndarray | None = None,
                      config: GraspSynthesisConfig | None = None) -> GraspSynthesis:
    """Ranked antipodal grasps, in the object frame O, from the object's partial cloud.

    `points` are in W (and X_WO gives the object's pose) or, with `points_in_world=False`, in O
    (X_WO still orients the normals and the approach ranking; identity if None). `normals_O`: the
    points' outward unit normals in O where they are known (a cloud sampled on the object's model);
    by default they are estimated from the cloud as seen from `viewpoints_W`.
    """
    start = time.perf_counter()
    config = config or GraspSynthesisConfig()
    X_WO = np.eye(4) if X_WO is None else np.asarray(X_WO, float)
    points = check_point_cloud(points, "grasp synthesis cloud", min_points=config.normal_max_nn + 1)
    R_WO, p_WO = X_WO[:3, :3], X_WO[:3, 3]
    points_W = points if points_in_world else points @ R_WO.T + p_WO
    if normals_O is None:
        normals_O = estimate_normals(points_W, viewpoints_W, config) @ R_WO
    elif np.shape(normals_O) != points.shape:
        raise ValueError(f"grasp synthesis normals: shape {np.shape(normals_O)}, the points' is {points.shape}")
    points_O = (points_W - p_WO) @ R_WO
    centroid_O = points_O.mean(axis=0)
    down_O = R_WO.T @ np.array([0.0, 0.0, -1.0])
    pairs = antipodal_pairs(points_O, normals_O, config, centroid_O, up=-down_O)
    floor = float(np.min(points_O @ -down_O))  # height (along up) of the cloud's lowest point
    corners_G = config.gripper.corners_G(config.gripper.max_opening_m)
    extent = max(float(np.linalg.norm(points_O.max(0) - points_O.min(0))), 1e-6)
    spacing = _median_spacing(points_O)
    candidates, rejected = [], 0
    for k, pair in enumerate(pairs):
        x = (pair.q_O - pair.p_O) / pair.width
        centre = 0.5 * (pair.p_O + pair.q_O)
        s_fc = pair.cone_margin_rad / np.arctan(config.friction_coefficient)
        s_centre = 1.0 - min(1.0, np.linalg.norm(centre - centroid_O) / extent)
        directions = approach_directions(pair.p_O, pair.q_O, config.num_approach_directions, down_O)
        blocked = _cloud_blocks_gripper(points_O, centre, x, directions, pair.width, config)
        rejected += int(blocked.sum())
        free = np.flatnonzero(~blocked)
        coverage = pad_coverage(points_O, normals_O, centre, x, directions[free], pair.width, spacing, config)
        s_pads = np.clip(coverage / PAD_COVERAGE_SCALE_M2, 0.0, 1.0)
        d = directions[free]
        R_OGs = np.stack([np.broadcast_to(x, d.shape), np.cross(d, x), d], axis=2)  # (k, 3, 3), one per approach
        lowest = np.min((corners_G @ R_OGs.transpose(0, 2, 1) + centre) @ -down_O, axis=1) - floor
        s_support = np.clip(1.0 + lowest / SUPPORT_CLEARANCE_SCALE_M, 0.0, 1.0)
        s_top = 0.5 * (1.0 + (d * down_O).sum(axis=1))  # rounds as one dot product per approach
        scores = 0.3 * s_fc + 0.3 * s_top + 0.1 * s_centre + 0.3 * s_support + 0.3 * s_pads
        candidates += [GraspCandidate(Grasp(pair.p_O, pair.q_O, d_a), float(score), pair.cone_margin_rad, k, int(a))
                       for a, d_a, score in zip(free, d, scores)]
    candidates.sort(key=lambda c: -c.score)
    return GraspSynthesis(tuple(candidates), len(points), len(pairs), rejected, time.perf_counter() - start)
