"""Every object's estimated model from the scene's segmented clouds, supports found from the clouds.

Frames: W world, z = 0 on the table top (the scene's convention); clouds in W. Which object is in the
gripper is the robot's own state, not perception, so the caller says so (`held`).
"""

from __future__ import annotations

from collections.abc import Collection, Mapping

import numpy as np
from scipy.spatial import cKDTree

from regrasp_tamp.world.errors import PerceptionError
from regrasp_tamp.world.estimate import EstimateConfig, EstimatedModel, estimate_model

TABLE_Z = 0.0  # W's table top


def support_height(points_W: np.ndarray, others_W: Mapping[str, np.ndarray], table_z: float = TABLE_Z, *,
                   radius_m: float = 0.01, band_m: float = 0.01) -> float:
    """The height in W of the surface the object of cloud `points_W` rests on.

    The highest point of another object's cloud that lies under the object's lowest band of points
    (within `radius_m` in xy of a point less than `band_m` above its lowest one, and not above that
    lowest point by more than a millimetre), if it is clearly above the table; else `table_z`. Points
    of a neighbour standing beside the object on the table are below `table_z + band_m` and do not count.
    """
    points_W = np.asarray(points_W, dtype=float).reshape(-1, 3)
    points_W = points_W[np.all(np.isfinite(points_W), axis=1)]
    if len(points_W) == 0:
        return table_z
    z_low = float(points_W[:, 2].min())
    bottom = points_W[points_W[:, 2] < z_low + band_m]
    tree = cKDTree(bottom[:, :2])
    height = table_z
    for cloud in others_W.values():
        cloud = np.asarray(cloud, dtype=float).reshape(-1, 3)
        candidates = cloud[(cloud[:, 2] > table_z + band_m) & (cloud[:, 2] <= z_low + 0.001)]
        if len(candidates) == 0:
            continue
        distance, _ = tree.query(candidates[:, :2], distance_upper_bound=radius_m)
        under = candidates[np.isfinite(distance)]
        if len(under):
            height = max(height, float(under[:, 2].max()))
    return height


def estimate_objects(clouds_W: Mapping[str, np.ndarray], held: Collection[str] = (), table_z: float = TABLE_Z,
                     config: EstimateConfig | None = None, touched_W: Mapping[str, np.ndarray] | None = None
                     ) -> tuple[dict[str, EstimatedModel], dict[str, str]]:
    """Each object's `EstimatedModel` from its cloud in W, by name, and the objects that could not be
    estimated, with why (the `PerceptionError`'s message); objects in `held` are not completed.
    `touched_W`: by name, surface points no camera saw (`estimate_model`)."""
    models, failures = {}, {}
    for name, points in clouds_W.items():
        try:
            support_z = None
            if name not in held:
                others = {other: c for other, c in clouds_W.items() if other != name and other not in held}
                valid = np.ndim(points) == 2 and np.shape(points)[1] == 3
                support_z = support_height(points, others, table_z) if valid else table_z
            models[name] = estimate_model(name, points, support_z, config, (touched_W or {}).get(name))
        except PerceptionError as err:
            failures[name] = str(err)
    return models, failures


def estimate_scene(clouds_W: Mapping[str, np.ndarray], held: Collection[str] = (), table_z: float = TABLE_Z,
                   config: EstimateConfig | None = None) -> dict[str, EstimatedModel]:
    """Each object's `EstimatedModel` from its cloud in W, by name; objects in `held` are not completed.

    Raises one `PerceptionError` naming every object that could not be estimated, with each cause.
    """
    models, failures = estimate_objects(clouds_W, held, table_z, config)
    if failures:
        raise PerceptionError("; ".join(failures.values()))
    return models


__all__ = ["TABLE_Z", "estimate_objects", "estimate_scene", "support_height"]
