"""The UR5 arm (ROS-Industrial `ur_description`, shipped by `example-robot-data`) made loadable by Drake.

Drake reads OBJ meshes, so the STL collision and DAE visual meshes are converted once with trimesh
into the cache, and the URDF's `package://` URIs are rewritten to point at the converted files.
The URDF's own `world` link and `world_joint` are removed: the station welds `base_link` at the
scene's `X_WB`.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from regrasp_tamp.paths import CACHE_PACKAGE, cache_dir

ARM_JOINTS = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
# UR5 (CB3) user manual, technical specifications: working range +-360 deg and 180 deg/s on every joint.
JOINT_POSITION_LIMIT_RAD = 2.0 * np.pi
JOINT_VELOCITY_LIMIT_RAD_S = np.pi
# Published UR5 Denavit-Hartenberg parameters (Universal Robots), metres.
UR5_DH_D = (0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823)
UR5_DH_A = (0.0, -0.425, -0.39225, 0.0, 0.0, 0.0)
UR5_DH_ALPHA = (np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0)
# A configuration with the flange pointing down over the table in front of the robot.
HOME_Q = (0.0, -1.9, 1.9, -1.571, -1.571, 0.0)

_CONVERSION_VERSION = "ur5-v1"


@dataclass(frozen=True)
class RobotModel:
    """Paths of the converted UR5 model."""

    urdf_path: Path
    mesh_dir: Path


def _ur_description_dir() -> Path:
    import cmeel  # installed with example-robot-data

    root = Path(cmeel.__file__).resolve().parent.parent / "cmeel.prefix" / "share" / "example-robot-data"
    path = root / "robots" / "ur_description"
    if not path.is_dir():
        raise FileNotFoundError(f"example-robot-data's ur_description is missing (looked in {path})")
    return path


def _convert_mesh(source: Path, target: Path) -> None:
    import trimesh

    loaded = trimesh.load(source, force="scene")
    mesh = loaded.to_mesh() if isinstance(loaded, trimesh.Scene) else loaded
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_suffix(f".{os.getpid()}.tmp.obj")  # per process: two may fill the cache at once
    mesh.export(tmp, file_type="obj", include_normals=True, include_texture=False)
    tmp.replace(target)


def ur5_model() -> RobotModel:
    """Convert (once, deterministically) and return the Drake-loadable UR5 URDF in the cache."""
    out_dir = cache_dir() / _CONVERSION_VERSION
    urdf_path = out_dir / "ur5.urdf"
    mesh_dir = out_dir / "meshes"
    if urdf_path.exists():
        return RobotModel(urdf_path, mesh_dir)
    source_dir = _ur_description_dir()
    for kind, ext in (("visual", "dae"), ("collision", "stl")):
        for source in sorted((source_dir / "meshes" / "ur5" / kind).glob(f"*.{ext}")):
            _convert_mesh(source, mesh_dir / kind / f"{source.stem}.obj")
    text = (source_dir / "urdf" / "ur5_robot.urdf").read_text()
    text = re.sub(
        r"package://example-robot-data/robots/ur_description/meshes/ur5/(visual|collision)/(\w+)\.(dae|stl)",
        lambda m: f"package://{CACHE_PACKAGE}/{_CONVERSION_VERSION}/meshes/{m.group(1)}/{m.group(2)}.obj",
        text,
    )
    text = re.sub(r"<gazebo>.*?</gazebo>", "", text, flags=re.S)
    text = re.sub(r'<link name="world"/>', "", text)
    text = re.sub(r'<joint name="world_joint".*?</joint>', "", text, flags=re.S)
    # Joint limits from the UR5 manual (the URDF limits the elbow to +-pi and speeds to 3.15-3.2 rad/s).
    text = re.sub(
        r'lower="[-0-9.]+" upper="[-0-9.]+" velocity="[0-9.]+"',
        f'lower="{-JOINT_POSITION_LIMIT_RAD:.11f}" upper="{JOINT_POSITION_LIMIT_RAD:.11f}" '
        f'velocity="{JOINT_VELOCITY_LIMIT_RAD_S:.11f}"',
        text,
    )
    out_dir.mkdir(parents=True, exist_ok=True)
    tmp = urdf_path.with_suffix(f".{os.getpid()}.tmp")
    tmp.write_text(text)
    tmp.replace(urdf_path)
    return RobotModel(urdf_path, mesh_dir)


def _dh_terms() -> np.ndarray:
    """Per joint, the constant, cos(theta) and sin(theta) parts (3, 4, 4) of its DH transform."""
    terms = np.zeros((6, 3, 4, 4))
    for j, (d, a, alpha) in enumerate(zip(UR5_DH_D, UR5_DH_A, UR5_DH_ALPHA)):
        ca, sa = np.cos(alpha), np.sin(alpha)
        terms[j, 0, 2, 1:] = sa, ca, d
        terms[j, 0, 3, 3] = 1.0
        terms[j, 1, 0, 0], terms[j, 1, 1, 1], terms[j, 1, 1, 2], terms[j, 1, 0, 3] = 1.0, ca, -sa, a
        terms[j, 2, 1, 0], terms[j, 2, 0, 1], terms[j, 2, 0, 2], terms[j, 2, 1, 3] = 1.0, -ca, sa, a
    return terms


_DH_TERMS = _dh_terms()


def ur5_dh_forward_kinematics(q: np.ndarray) -> np.ndarray:
    """Pose (4x4) of the flange in the UR5 DH base frame from the published DH parameters; q of
    shape (..., 6) gives poses (..., 4, 4)."""
    q = np.asarray(q, float)[..., None, None]
    c, s = np.cos(q), np.sin(q)
    X = None
    for j, (C, A, B) in enumerate(_DH_TERMS):
        T = C + c[..., j, :, :] * A + s[..., j, :, :] * B
        X = T if X is None else X @ T
    return X
