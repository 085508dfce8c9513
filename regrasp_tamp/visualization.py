"""MeshCat views of the station: the scene, point clouds, and self-contained HTML exports."""

from __future__ import annotations

import colorsys
import sys
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat, MeshcatParams, Rgba
from pydrake.perception import BaseField, Fields, PointCloud

DEFAULT_PORT = 7000


def start_meshcat(port: int | None = DEFAULT_PORT) -> Meshcat:
    """A Drake MeshCat server on localhost; prints its URL. With `port` taken, the next free one is used."""
    try:
        meshcat = Meshcat(MeshcatParams(port=port)) if port is not None else Meshcat()
    except RuntimeError:
        meshcat = Meshcat()
    print(f"MeshCat is listening at {meshcat.web_url()}", file=sys.stderr, flush=True)
    return meshcat


def object_colour(index: int) -> Rgba:
    r, g, b = colorsys.hsv_to_rgb((0.13 + 0.61803 * index) % 1.0, 0.8, 0.95)
    return Rgba(r, g, b, 1.0)


def show_point_cloud(meshcat: Meshcat, path: str, points_W: np.ndarray, rgba: Rgba, point_size: float = 0.004):
    cloud = PointCloud(len(points_W), Fields(BaseField.kXYZs))
    cloud.mutable_xyzs()[:] = np.asarray(points_W, dtype=np.float32).T
    meshcat.SetObject(path, cloud, point_size=point_size, rgba=rgba)


def show_point_clouds(meshcat: Meshcat, clouds_W: dict[str, np.ndarray], prefix: str = "point_clouds") -> None:
    for i, (name, points) in enumerate(sorted(clouds_W.items())):
        if len(points):
            show_point_cloud(meshcat, f"{prefix}/{name}", points, object_colour(i))


def export_html(meshcat: Meshcat, path: str | Path) -> Path:
    """Write MeshCat's current scene (and any published recording) as one offline HTML file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(meshcat.StaticHtml())
    return path


def show_gripper(meshcat: Meshcat, path: str, X_WG: np.ndarray, opening_m: float, rgba: Rgba) -> None:
    """Boxes of the gripper's palm and fingers with its grasp frame G at X_WG (4x4), fingers opening_m apart."""
    from pydrake.geometry import Box
    from pydrake.math import RigidTransform

    from regrasp_tamp.grasp_synthesis import GripperGeometry

    g = GripperGeometry()
    finger_z = 0.5 * (g.finger_z_range_m[0] + g.finger_z_range_m[1])
    finger_h = g.finger_z_range_m[1] - g.finger_z_range_m[0]
    palm_z = 0.5 * (g.palm_z_range_m[0] + g.palm_z_range_m[1])
    palm_h = g.palm_z_range_m[1] - g.palm_z_range_m[0]
    boxes = {
        "palm": (Box(g.palm_size_m[0], g.palm_size_m[1], palm_h), [0.0, 0.0, palm_z]),
        "left_finger": (Box(g.finger_thickness_m, g.finger_width_m, finger_h),
                        [-(opening_m + g.finger_thickness_m) / 2, 0.0, finger_z]),
        "right_finger": (Box(g.finger_thickness_m, g.finger_width_m, finger_h),
                         [(opening_m + g.finger_thickness_m) / 2, 0.0, finger_z]),
    }
    for name, (box, p_GB) in boxes.items():
        meshcat.SetObject(f"{path}/{name}", box, rgba)
        meshcat.SetTransform(f"{path}/{name}", RigidTransform(p_GB))
    meshcat.SetTransform(path, RigidTransform(np.asarray(X_WG, dtype=float)))
