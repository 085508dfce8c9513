"""Re-perception after a move: an object's new pose X_WO from its previous cloud and a new view (ICP).

Frames: W world; O the object's frame (e.g. an `EstimatedModel`'s, fixed to the object). The previous
cloud, seen when O was at `X_WO_previous`, is carried into O and registered onto the new cloud in W with
open3d's point-to-point ICP, starting from a guess of the new pose (the planned one, while executing a
plan); the transform found is the new X_WO. Coarse-to-fine correspondence distances let a guess a few
centimetres and tens of degrees off converge. An object that fell or rolled away from any guess is
found again by `relocalize_pose`, ICP from many orientations about the new view's centroid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import open3d as o3d

from regrasp_tamp.world.errors import PerceptionError


@dataclass(frozen=True)
class TrackingConfig:
    """Options of `reestimate_pose`; lengths in metres."""

    max_correspondence_m: tuple[float, ...] = (0.04, 0.02, 0.01, 0.005)  # one ICP stage each, coarse to fine
    max_iterations: int = 60  # per stage
    min_points: int = 64
    # A point with a partner in the other cloud this close is explained: the larger of a floor and a multiple
    # of the clouds' point spacing (a fixed number of points spreads thin over a large box).
    inlier_distance_m: float = 0.004
    inlier_spacing_factor: float = 1.2
    min_fitness: float = 0.5  # of the *smaller* of the two clouds' explained fractions
    max_rmse_fraction: float = 0.75  # the inliers' RMSE, as a fraction of the inlier distance
    # `relocalize_pose` (no guess): ICP from the new cloud's centroid in this many orientations (a
    # Fibonacci sphere of the previous cloud's long axis times yaws about it), each coarse stage on
    # clouds thinned to `coarse_points`; the best `refine_best` go through every stage.
    global_axes: int = 26
    global_yaws: int = 12
    coarse_points: int = 256
    refine_best: int = 6
    # An object found by the search has often fallen over and shows sides its previous view never saw,
    # so less of either view is explained than after a planned move; swapping two objects' views of
    # bench_00 explains at most 19 % (benchmarks/world_model_errors.py --icp).
    search_min_fitness: float = 0.35


@dataclass(frozen=True)
class TrackedPose:
    """The re-estimated pose of O in W and how well the previous cloud fits the new one there."""

    X_WO: np.ndarray
    fitness: float  # the smaller of: previous points explained by the new cloud, new points by the previous
    inlier_rmse_m: float
    fitness_previous: float  # fraction of the previous cloud within `inlier_distance_m` of the new one
    fitness_new: float  # fraction of the new cloud within `inlier_distance_m` of the previous one
    inlier_distance_m: float  # the distance used (see `TrackingConfig`)


def _cloud(name: str, points: np.ndarray, what: str, min_points: int) -> o3d.geometry.PointCloud:
    points = np.asarray(points, dtype=float)
    if points.ndim != 2 or points.shape[1] != 3:
        raise PerceptionError(f"object '{name}': {what} cloud must be an (N, 3) array, got shape {points.shape}")
    points = points[np.all(np.isfinite(points), axis=1)]
    if len(points) < min_points:
        raise PerceptionError(f"object '{name}': {len(points)} points in its {what} view, needs at least "
                              f"{min_points} to track it (hidden or out of view?)")
    return o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))


def _rigid(name: str, X: np.ndarray, what: str) -> np.ndarray:
    X = np.asarray(X, dtype=float)
    if X.shape != (4, 4) or not np.allclose(X[:3, :3] @ X[:3, :3].T, np.eye(3), atol=1e-6):
        raise PerceptionError(f"object '{name}': {what} must be a 4x4 rigid transform")
    return X


def _spacing(cloud: o3d.geometry.PointCloud) -> float:
    """Median distance from a point to its nearest neighbour in the same cloud."""
    return float(np.median(np.asarray(cloud.compute_nearest_neighbor_distance())))


def _fraction_within(source: o3d.geometry.PointCloud, target: o3d.geometry.PointCloud, distance: float) -> float:
    return float(np.mean(np.asarray(source.compute_point_cloud_distance(target)) <= distance))


def _icp(source: o3d.geometry.PointCloud, target: o3d.geometry.PointCloud, X_start: np.ndarray,
         distances: tuple[float, ...], max_iterations: int) -> np.ndarray:
    """Point-to-point ICP of `source` onto `target` from X_start, one stage per correspondence distance."""
    estimation = o3d.pipelines.registration.TransformationEstimationPointToPoint()
    criteria = o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=max_iterations)
    X = np.asarray(X_start, dtype=float)
    for distance in distances:
        X = o3d.pipelines.registration.registration_icp(source, target, distance, X, estimation,
                                                        criteria).transformation
    return np.array(X)


def _prepared(name: str, previous_points_W, X_WO_previous, new_points_W, config: TrackingConfig):
    """The previous view carried into O and the new view in W, as open3d clouds (checked)."""
    X_WO_previous = _rigid(name, X_WO_previous, "X_WO_previous")
    previous_W = _cloud(name, previous_points_W, "previous", config.min_points)
    target = _cloud(name, new_points_W, "new", config.min_points)
    return previous_W.transform(np.linalg.inv(X_WO_previous)), target


def reestimate_pose(previous_points_W: np.ndarray, X_WO_previous: np.ndarray, new_points_W: np.ndarray,
                    X_guess: np.ndarray, *, name: str = "object", config: TrackingConfig | None = None) -> TrackedPose:
    """The object's new pose X_WO from its previous cloud (in W, taken at `X_WO_previous`) and its new
    cloud (in W), by ICP from the guess `X_guess` of the new X_WO.

    Raises `PerceptionError` naming the object when either cloud is too sparse or the fit is poor (too
    few points of either cloud explained by the other, or too large an inlier RMSE): the new view is of
    another object, or the object moved too far from the guess to be found (`relocalize_pose` then).
    """
    config = config or TrackingConfig()
    X_guess = _rigid(name, X_guess, "X_guess")
    source, target = _prepared(name, previous_points_W, X_WO_previous, new_points_W, config)
    X_WO = _icp(source, target, X_guess, config.max_correspondence_m, config.max_iterations)
    return _judged(name, source, target, X_WO, config, "ICP from the guess",
                   "another object, or moved too far from the guess?")


def relocalize_pose(previous_points_W: np.ndarray, X_WO_previous: np.ndarray, new_points_W: np.ndarray, *,
                    name: str = "object", config: TrackingConfig | None = None) -> TrackedPose:
    """The object's new pose X_WO from its previous cloud (in W, at `X_WO_previous`) and its new cloud
    (in W) without a guess: for an object that fell or rolled far from where it was put, which the
    segmentation still tells apart. ICP starts from the new cloud's centroid in `global_axes` x
    `global_yaws` orientations (coarse stage on thinned clouds), the best fits are refined through
    every stage, and the best of those is judged as in `reestimate_pose`.

    A shape symmetric under some turn (a mug about its axis, a flat spatula flipped) is found in one
    of its equivalent poses. Accepted from `search_min_fitness` explained (a fallen object shows new
    sides); raises `PerceptionError` naming the object when no start fits that well."""
    config = config or TrackingConfig()
    source, target = _prepared(name, previous_points_W, X_WO_previous, new_points_W, config)
    coarse_source = _thinned(source, config.coarse_points)
    coarse_target = _thinned(target, config.coarse_points)
    p_Oc = coarse_source.get_center()
    p_Wc = coarse_target.get_center()
    coarse = config.max_correspondence_m[:1]
    inlier_m = _inlier_distance(source, target, config)
    scored = []
    for R in _orientations(np.asarray(coarse_source.points) - p_Oc, config.global_axes, config.global_yaws):
        X = np.eye(4)
        X[:3, :3], X[:3, 3] = R, p_Wc - R @ p_Oc
        X = _icp(coarse_source, coarse_target, X, coarse, config.max_iterations)
        moved = o3d.geometry.PointCloud(coarse_source).transform(X)
        scored.append((min(_fraction_within(moved, coarse_target, inlier_m),
                           _fraction_within(coarse_target, moved, inlier_m)), X))
    scored.sort(key=lambda fx: -fx[0])
    best = None
    for _, X in scored[:config.refine_best]:
        X = _icp(source, target, X, config.max_correspondence_m[1:], config.max_iterations)
        fit = _fit(source, target, X, inlier_m)
        if best is None or fit[0] > best[1][0]:
            best = (X, fit)
    return _judged(name, source, target, best[0], config, f"ICP from {len(scored)} orientations",
                   "another object, or hidden?", config.search_min_fitness)


def _thinned(cloud: o3d.geometry.PointCloud, points: int) -> o3d.geometry.PointCloud:
    n = len(cloud.points)
    return cloud if n <= points else cloud.select_by_index(np.linspace(0, n - 1, points).astype(int).tolist())


def _orientations(centred: np.ndarray, axes: int, yaws: int) -> list[np.ndarray]:
    """Rotations taking the cloud's principal axis onto `axes` directions spread over the sphere
    (Fibonacci), each followed by `yaws` turns about that direction."""
    _, _, Vt = np.linalg.svd(centred, full_matrices=False)
    R_P = Vt.T if np.linalg.det(Vt) > 0 else Vt.T @ np.diag([1.0, 1.0, -1.0])  # columns: principal axes in O
    out = []
    for k in range(axes):
        z = 1.0 - 2.0 * (k + 0.5) / axes
        phi = k * np.pi * (3.0 - np.sqrt(5.0))
        a = np.array([np.sqrt(1.0 - z * z) * np.cos(phi), np.sqrt(1.0 - z * z) * np.sin(phi), z])
        helper = np.array([1.0, 0.0, 0.0]) if abs(a[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        b = np.cross(a, helper)
        b /= np.linalg.norm(b)
        R_A = np.column_stack([a, b, np.cross(a, b)])  # x onto a
        for j in range(yaws):
            t = 2.0 * np.pi * j / yaws
            R_x = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(t), -np.sin(t)], [0.0, np.sin(t), np.cos(t)]])
            out.append(R_A @ R_x @ R_P.T)
    return out


def _inlier_distance(source, target, config: TrackingConfig) -> float:
    return max(config.inlier_distance_m, config.inlier_spacing_factor * max(_spacing(source), _spacing(target)))


def _fit(source, target, X_WO: np.ndarray, inlier_m: float) -> tuple[float, float, float, float]:
    """(smaller explained fraction, inlier RMSE, previous explained, new explained) at X_WO."""
    moved = o3d.geometry.PointCloud(source).transform(X_WO)
    fitness_previous = _fraction_within(moved, target, inlier_m)
    fitness_new = _fraction_within(target, moved, inlier_m)
    distances = np.asarray(moved.compute_point_cloud_distance(target))
    inliers = distances[distances <= inlier_m]
    rmse = float(np.sqrt(np.mean(inliers ** 2))) if len(inliers) else float("inf")
    return min(fitness_previous, fitness_new), rmse, fitness_previous, fitness_new


def _judged(name: str, source, target, X_WO: np.ndarray, config: TrackingConfig, how: str, hint: str,
            min_fitness: float | None = None) -> TrackedPose:
    """The fit at X_WO as a `TrackedPose`, or `PerceptionError` when it is too poor (`TrackingConfig`;
    `min_fitness` default `config.min_fitness`)."""
    min_fitness = config.min_fitness if min_fitness is None else min_fitness
    inlier_m = _inlier_distance(source, target, config)
    fitness, rmse, fitness_previous, fitness_new = _fit(source, target, X_WO, inlier_m)
    max_rmse = config.max_rmse_fraction * inlier_m
    if fitness < min_fitness or rmse > max_rmse:
        raise PerceptionError(
            f"object '{name}': its new view does not match its previous one ({how}: "
            f"{fitness_previous:.0%} of the previous and {fitness_new:.0%} of the new points within "
            f"{inlier_m * 1000:.1f} mm, needs {min_fitness:.0%}; inlier RMSE {rmse * 1000:.1f} mm, at most "
            f"{max_rmse * 1000:.1f} mm): {hint}")
    return TrackedPose(X_WO, fitness, rmse, fitness_previous, fitness_new, inlier_m)


__all__ = ["TrackedPose", "TrackingConfig", "reestimate_pose", "relocalize_pose"]
