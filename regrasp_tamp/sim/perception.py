"""Segmented partial point clouds of the scene's objects, in the world frame W.

Depth and label images come from the station's RGB-D cameras (`RenderEngineVtk`); each object's
pixels are back-projected with open3d, merged across cameras and downsampled by farthest point
sampling. Real sensor data enters through `load_point_cloud` (.ply / .pcd / .npy).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import open3d as o3d
from scipy import ndimage

from regrasp_tamp.errors import CloudError

NUM_POINTS = 1024


@dataclass(frozen=True)
class PerceptionConfig:
    """Point-cloud options; the noise terms are for robustness studies (paper, Appendix E)."""

    num_points: int = NUM_POINTS
    depth_noise_std_m: float = 0.0
    mask_error_px: int = 0  # > 0 grows each object's mask by that many pixels, < 0 shrinks it
    max_depth_m: float = 3.0


@dataclass(frozen=True)
class CameraImages:
    """One camera's depth (metres, inf where nothing) and label images, with its intrinsics and X_WC."""

    name: str
    depth: np.ndarray
    label: np.ndarray
    K: np.ndarray
    X_WC: np.ndarray


def render_cameras(station, context) -> list[CameraImages]:
    """Render every camera of the station in the given root context."""
    images = []
    for spec in station.camera_specs:
        sensor = station.cameras[spec.name]
        sensor_context = sensor.GetMyContextFromRoot(context)
        depth = np.array(sensor.depth_image_32F_output_port().Eval(sensor_context).data, dtype=np.float32)[..., 0]
        label = np.array(sensor.label_image_output_port().Eval(sensor_context).data)[..., 0]
        info = sensor.default_depth_render_camera().core().intrinsics()
        X_WC = sensor.body_pose_in_world_output_port().Eval(sensor_context).GetAsMatrix4()
        images.append(CameraImages(spec.name, depth, label.astype(np.int32), info.intrinsic_matrix(), X_WC))
    return images


def _backproject(depth: np.ndarray, mask: np.ndarray, K: np.ndarray, X_WC: np.ndarray, max_depth: float) -> np.ndarray:
    masked = np.where(mask & np.isfinite(depth), depth, 0.0).astype(np.float32)
    h, w = depth.shape
    intrinsic = o3d.camera.PinholeCameraIntrinsic(w, h, K[0, 0], K[1, 1], K[0, 2], K[1, 2])
    cloud = o3d.geometry.PointCloud.create_from_depth_image(
        o3d.geometry.Image(masked), intrinsic, np.linalg.inv(X_WC), depth_scale=1.0, depth_trunc=max_depth)
    return np.asarray(cloud.points)


def farthest_point_downsample(points: np.ndarray, num_points: int) -> np.ndarray:
    """Farthest point sampling (open3d) down to `num_points`; fewer points are returned unchanged."""
    if len(points) <= num_points:
        return points
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    return np.asarray(cloud.farthest_point_down_sample(num_points).points)


def segmented_point_clouds(images: list[CameraImages], label_to_name: dict[int, str],
                           config: PerceptionConfig | None = None,
                           rng: np.random.Generator | None = None) -> dict[str, np.ndarray]:
    """World-frame partial point cloud (N, 3) of each labelled object, N <= config.num_points.

    An object seen by no camera gets an empty (0, 3) array.
    """
    config = config or PerceptionConfig()
    rng = rng or np.random.default_rng(0)
    clouds: dict[str, list[np.ndarray]] = {name: [] for name in label_to_name.values()}
    for cam in images:
        depth = cam.depth
        if config.depth_noise_std_m > 0:
            depth = depth + rng.normal(0.0, config.depth_noise_std_m, depth.shape).astype(np.float32)
        for label, name in label_to_name.items():
            mask = cam.label == label
            if config.mask_error_px > 0:
                mask = ndimage.binary_dilation(mask, iterations=config.mask_error_px)
            elif config.mask_error_px < 0:
                mask = ndimage.binary_erosion(mask, iterations=-config.mask_error_px)
            if mask.any():
                clouds[name].append(_backproject(depth, mask, cam.K, cam.X_WC, config.max_depth_m))
    return {
        name: farthest_point_downsample(np.concatenate(parts), config.num_points) if parts else np.zeros((0, 3))
        for name, parts in clouds.items()
    }


def observe_objects(station, context, config: PerceptionConfig | None = None,
                    rng: np.random.Generator | None = None) -> dict[str, np.ndarray]:
    """Render the station's cameras and return each scene object's partial cloud in W."""
    return segmented_point_clouds(render_cameras(station, context), station.body_to_object(), config, rng)


def observe_scene(scene, clouds_W: dict[str, np.ndarray] | None = None, *,
                  check_scene: bool = True) -> tuple[dict, dict]:
    """Each object's pose X_WO in the scene (held ones: in the hand) and its partial cloud in W
    (`clouds_W` if given, else rendered from the scene's cameras; a cloud may be small or empty where
    the cameras see little of an object: the planner decides what it can do with it). `check_scene`
    False: a simulator's state, not checked for interpenetration (`StationConfig.check_scene`)."""
    from regrasp_tamp.sim.station import StationConfig, build_station

    station = build_station(scene, StationConfig(check_scene=check_scene))
    context = station.diagram.CreateDefaultContext()
    plant_context = station.plant.GetMyContextFromRoot(context)
    observed = {name: station.plant.EvalBodyPoseInWorld(plant_context, station.object_body(name)).GetAsMatrix4()
                for name in station.objects}
    if clouds_W is None:
        clouds_W = observe_objects(station, context)
    return observed, clouds_W


def check_point_cloud(points: np.ndarray, what: str = "point cloud", min_points: int = 1) -> np.ndarray:
    """Return `points` as a float (N, 3) array or raise a CloudError saying what is wrong."""
    points = np.asarray(points, dtype=float)
    if points.ndim != 2 or points.shape[1] != 3:
        raise CloudError(f"{what}: expected an (N, 3) array, got shape {points.shape}")
    if len(points) < min_points:
        raise CloudError(f"{what}: has {len(points)} points, needs at least {min_points}")
    if not np.all(np.isfinite(points)):
        raise CloudError(f"{what}: contains {int((~np.isfinite(points)).any(axis=1).sum())} NaN or infinite points")
    return points


def load_point_cloud(path: str | Path) -> np.ndarray:
    """Read a real sensor's cloud (.ply, .pcd, .xyz via open3d; .npy as an (N, 3) array), in metres;
    a CloudError naming the file where it is missing, unreadable, empty or not (N, 3) numbers."""
    path = Path(path)
    if not path.is_file():
        raise CloudError(f"{path}: point cloud file not found" if not path.exists() else f"{path}: not a file")
    suffix = path.suffix.lower()
    if suffix == ".npy":
        try:
            points = np.load(path, allow_pickle=False)
        except (OSError, ValueError, EOFError) as err:
            raise CloudError(f"{path}: unreadable .npy file ({str(err).splitlines()[0]})") from None
        if not isinstance(points, np.ndarray) or not np.issubdtype(points.dtype, np.number):
            raise CloudError(f"{path}: holds {getattr(points, 'dtype', type(points).__name__)} values, not numbers")
    elif suffix in (".ply", ".pcd", ".xyz"):
        with path.open("rb") as f:
            magic = f.read(3)
        if suffix == ".ply" and magic != b"ply":
            raise CloudError(f"{path}: not a PLY file (it does not start with 'ply')")
        with o3d.utility.VerbosityContextManager(o3d.utility.VerbosityLevel.Error):
            points = np.asarray(o3d.io.read_point_cloud(str(path)).points)
        if len(points) == 0:
            raise CloudError(f"{path}: no points read (an empty or unreadable {suffix} file)")
    else:
        raise CloudError(f"{path}: unsupported point cloud format '{path.suffix}' (use .ply, .pcd, .xyz or .npy)")
    return check_point_cloud(points, str(path))
