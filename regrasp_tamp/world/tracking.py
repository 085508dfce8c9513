"""Re-perception after a move: an object's new pose X_WO from its previous cloud and a new view (ICP).

Frames: W world; O the object's frame (e.g. an `EstimatedModel`'s, fixed to the object). The previous
cloud, seen when O was at `X_WO_previous`, is carried into O and registered onto the new cloud in W with
open3d's point-to-point ICP, starting from a guess of the new pose (the planned one, while executing a
plan); the transform found is the new X_WO. Coarse-to-fine correspondence distances let a guess a few
centimetres and tens of degrees off converge.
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


def reestimate_pose(previous_points_W: np.ndarray, X_WO_previous: np.ndarray, new_points_W: np.ndarray,
                    X_guess: np.ndarray, *, name: str = "object", config: TrackingConfig | None = None) -> TrackedPose:
    """The object's new pose X_WO from its previous cloud (in W, taken at `X_WO_previous`) and its new
    cloud (in W), by ICP from the guess `X_guess` of the new X_WO.

    Raises `PerceptionError` naming the object when either cloud is too sparse or the fit is poor (too
    few points of either cloud explained by the other, or too large an inlier RMSE): the new view is of
    another object, or the object moved too far from the guess to be found.
    """
    config = config or TrackingConfig()
    X_WO_previous = _rigid(name, X_WO_previous, "X_WO_previous")
    X_guess = _rigid(name, X_guess, "X_guess")
    previous_W = _cloud(name, previous_points_W, "previous", config.min_points)
    target = _cloud(name, new_points_W, "new", config.min_points)
    source = previous_W.transform(np.linalg.inv(X_WO_previous))  # the previous view, carried into O
    estimation = o3d.pipelines.registration.TransformationEstimationPointToPoint()
    criteria = o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=config.max_iterations)
    X_WO = X_guess
    for distance in config.max_correspondence_m:
        X_WO = o3d.pipelines.registration.registration_icp(source, target, distance, X_WO, estimation,
                                                           criteria).transformation
    X_WO = np.array(X_WO)
    moved = o3d.geometry.PointCloud(source).transform(X_WO)
    inlier_m = max(config.inlier_distance_m, config.inlier_spacing_factor * max(_spacing(source), _spacing(target)))
    fitness_previous = _fraction_within(moved, target, inlier_m)
    fitness_new = _fraction_within(target, moved, inlier_m)
    distances = np.asarray(moved.compute_point_cloud_distance(target))
    inliers = distances[distances <= inlier_m]
    rmse = float(np.sqrt(np.mean(inliers ** 2))) if len(inliers) else float("inf")
    fitness = min(fitness_previous, fitness_new)
    result = TrackedPose(X_WO, fitness, rmse, fitness_previous, fitness_new, inlier_m)
    max_rmse = config.max_rmse_fraction * inlier_m
    if fitness < config.min_fitness or rmse > max_rmse:
        raise PerceptionError(
            f"object '{name}': its new view does not match its previous one (ICP from the guess: "
            f"{fitness_previous:.0%} of the previous and {fitness_new:.0%} of the new points within "
            f"{inlier_m * 1000:.1f} mm, needs {config.min_fitness:.0%}; inlier RMSE {rmse * 1000:.1f} mm, at most "
            f"{max_rmse * 1000:.1f} mm): another object, or moved too far from the guess?")
    return result


__all__ = ["TrackedPose", "TrackingConfig", "reestimate_pose"]
