"""MeshCat views of the station: the scene, point clouds, and self-contained HTML exports."""

from __future__ import annotations

import colorsys
import logging
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat, MeshcatParams, Rgba
from pydrake.perception import BaseField, Fields, PointCloud

DEFAULT_PORT = 7000
# Step labels: a vertical panel beyond the table, facing -y_W, text along +x_W (MeshCat's default
# camera looks along +y_W with x_W to the right); the panel's own frame L has it facing +x_L.
X_WL = np.array([[0.0, 1.0, 0.0, 0.35], [-1.0, 0.0, 0.0, 0.5], [0.0, 0.0, 1.0, 0.7], [0.0, 0.0, 0.0, 1.0]])
LABEL_HEIGHT_M = 0.12
# The view `frame_workspace` sets, in the table frame T for the default 1.4 m x 1.0 m table (scaled
# with the workspace): the camera in front of the table (-y_T) and above it, looking at a point
# above the table's centre, so that the table and the arm fill an 800 x 600 view (docs/cli.md).
p_TC_VIEW = np.array([0.0, -1.0, 0.8])  # camera position
p_TA_VIEW = np.array([0.0, 0.05, 0.2])  # the point it looks at (A)
VIEW_TABLE_M = (1.4, 1.0)  # the workspace extent these two are for

_log = logging.getLogger(__name__)


def start_meshcat(port: int | None = DEFAULT_PORT) -> Meshcat:
    """A Drake MeshCat server on localhost (Drake logs its URL). With `port` taken, the next free one is used."""
    try:
        meshcat = Meshcat(MeshcatParams(port=port)) if port is not None else Meshcat()
    except RuntimeError:
        meshcat = Meshcat()
    _log.debug("MeshCat is listening at %s", meshcat.web_url())
    return meshcat


def workspace_view(X_WT: np.ndarray, table_size_m=VIEW_TABLE_M, X_WB: np.ndarray | None = None) -> tuple:
    """(p_WC, p_WA): a camera position C and the point A it looks at, in W, framing the table top
    (frame T at X_WT, `table_size_m` along x_T and y_T) and the robot base B (at X_WB): the view
    `p_TC_VIEW`, `p_TA_VIEW` centred on the box around both in T, its distance scaled with the box."""
    X_WT = np.asarray(X_WT, dtype=float)
    sx, sy = (float(v) for v in table_size_m)
    corners_T = np.array([[x, y] for x in (-sx / 2, sx / 2) for y in (-sy / 2, sy / 2)])
    points_T = corners_T
    if X_WB is not None:
        p_TB = np.linalg.inv(X_WT) @ np.append(np.asarray(X_WB, dtype=float)[:3, 3], 1.0)
        points_T = np.vstack([corners_T, p_TB[:2]])
    lo, hi = points_T.min(axis=0), points_T.max(axis=0)
    scale = max((hi[0] - lo[0]) / VIEW_TABLE_M[0], (hi[1] - lo[1]) / VIEW_TABLE_M[1])
    centre_T = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0.0])
    p_TC = centre_T + scale * p_TC_VIEW
    p_TA = centre_T + np.array([scale * p_TA_VIEW[0], scale * p_TA_VIEW[1], p_TA_VIEW[2]])
    to_W = lambda p_T: X_WT[:3, :3] @ p_T + X_WT[:3, 3]  # noqa: E731
    return to_W(p_TC), to_W(p_TA)


def frame_workspace(meshcat: Meshcat, scene) -> None:
    """Point MeshCat's camera at the scene's workspace (`workspace_view` of its table and robot base),
    for the live view and for any HTML exported after."""
    p_WC, p_WA = workspace_view(scene.X_WT, getattr(scene, "table_size_m", VIEW_TABLE_M), scene.X_WB)
    meshcat.SetCameraPose(p_WC, p_WA)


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

    from regrasp_tamp.gripper import GripperGeometry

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


def score_colour(score: float) -> Rgba:
    """Red (score 0) through yellow to green (score 1)."""
    s = float(np.clip(score, 0.0, 1.0))
    return Rgba(min(1.0, 2.0 * (1.0 - s)), min(1.0, 2.0 * s), 0.1, 1.0)


def show_candidate_placements(meshcat: Meshcat, path: str, object_points_W: np.ndarray, poses: np.ndarray,
                              scores: np.ndarray, point_size: float = 0.003) -> None:
    """The object's cloud moved by each candidate placement (poses (K, 4, 4) in W), coloured by score."""
    meshcat.Delete(path)
    for k, (T, score) in enumerate(zip(poses, scores)):
        show_point_cloud(meshcat, f"{path}/{k:03d}_{score:.2f}", object_points_W @ T[:3, :3].T + T[:3, 3],
                         score_colour(score), point_size)


def label_mesh(text: str, directory: Path, height_m: float = LABEL_HEIGHT_M):
    """A flat panel showing `text`: a textured rectangle (OBJ + MTL + PNG written to `directory`) in
    the y-z plane of its frame, facing +x, text along +y."""
    from PIL import Image, ImageDraw, ImageFont
    from pydrake.geometry import Mesh

    font = ImageFont.load_default(size=48)
    left, top, right, bottom = font.getbbox(text)
    image = Image.new("RGB", (right - left + 40, bottom - top + 24), (255, 255, 255))
    ImageDraw.Draw(image).text((20 - left, 12 - top), text, fill=(20, 20, 20), font=font)
    directory.mkdir(parents=True, exist_ok=True)
    stem = f"label_{abs(hash(text)) % 10**10}"
    image.save(directory / f"{stem}.png")
    w, h = height_m * image.width / image.height, height_m
    (directory / f"{stem}.mtl").write_text(f"newmtl label\nKa 1 1 1\nKd 1 1 1\nmap_Kd {stem}.png\n")
    (directory / f"{stem}.obj").write_text(
        f"mtllib {stem}.mtl\nusemtl label\n"
        f"v 0 {-w / 2} {-h / 2}\nv 0 {w / 2} {-h / 2}\nv 0 {w / 2} {h / 2}\nv 0 {-w / 2} {h / 2}\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 1 0 0\nf 1/1/1 2/2/1 3/3/1 4/4/1\n")
    return Mesh(str(directory / f"{stem}.obj"))


def show_step_label(meshcat: Meshcat, text: str, directory: Path, path: str = "step_label/current") -> None:
    """Live: replace the label panel with `text` ("2/5 place spoon on mug")."""
    from pydrake.math import RigidTransform

    meshcat.SetObject(path, label_mesh(text, directory))
    meshcat.SetTransform(path, RigidTransform(X_WL))


def record_step_labels(meshcat: Meshcat, labels: list[str], start_times: list[float], end_time: float,
                       directory: Path) -> None:
    """In the recording being made: label i is visible from start_times[i] until the next label starts."""
    from pydrake.math import RigidTransform

    ends = [*start_times[1:], end_time]
    for i, (text, t0, t1) in enumerate(zip(labels, start_times, ends)):
        path = f"step_label/{i:02d}"
        meshcat.SetObject(path, label_mesh(text, directory))
        meshcat.SetTransform(path, RigidTransform(X_WL))
        meshcat.SetProperty(path, "visible", False, time_in_recording=0.0)
        meshcat.SetProperty(path, "visible", True, time_in_recording=t0)
        if i < len(labels) - 1:
            meshcat.SetProperty(path, "visible", False, time_in_recording=t1)
