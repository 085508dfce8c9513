"""The two-finger gripper: grasp poses G = (p, q, d), the gripper frame G they define, its opening
and the boxes of its palm and fingers.

Frame G (the gripper's `grasp_frame`): origin at the midpoint of the contact points, x along q - p
(the closing axis), z along the approach direction d, y = z x x.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from regrasp_tamp.scene import Grasp

GRIPPER_MAX_OPENING_M = 0.085
FINGER_CLEARANCE_M = 0.002  # each finger clears its contact by this much as it closes
# The widest grasp the open fingers can close on with that clearance: a target grasp wider is infeasible.
MAX_GRASP_WIDTH_M = GRIPPER_MAX_OPENING_M - 2 * FINGER_CLEARANCE_M



@dataclass(frozen=True)
class GripperGeometry:
    """Gripper boxes in the grasp frame G, as in resources/sdf/gripper.sdf (G: 0.10 m from the flange, 5 mm inside
    the fingertips)."""

    max_opening_m: float = GRIPPER_MAX_OPENING_M
    finger_thickness_m: float = 0.012  # along x_G
    finger_width_m: float = 0.022  # along y_G
    finger_z_range_m: tuple[float, float] = (-0.055, 0.005)  # along z_G, relative to G
    palm_size_m: tuple[float, float] = (0.13, 0.05)  # along x_G, y_G
    palm_z_range_m: tuple[float, float] = (-0.1, -0.055)

    def corners_G(self, opening_m: float) -> np.ndarray:
        """Corners (24, 3) of the palm's and the two fingers' boxes, fingers `opening_m` apart, in G."""
        boxes = [((-self.palm_size_m[0] / 2, self.palm_size_m[0] / 2), self.palm_size_m[1] / 2, self.palm_z_range_m)]
        for side in (-1.0, 1.0):
            xs = tuple(sorted((side * opening_m / 2, side * (opening_m / 2 + self.finger_thickness_m))))
            boxes.append((xs, self.finger_width_m / 2, self.finger_z_range_m))
        return np.array([[x, y, z] for xs, half_y, zs in boxes for x in xs for y in (-half_y, half_y) for z in zs])

def X_OG_from_grasp(grasp: Grasp) -> np.ndarray:
    """Pose of the gripper frame G in the object frame O (4x4) for the grasp."""
    return X_OGs_from_grasps([grasp])[0]


def X_OGs_from_grasps(grasps: Sequence[Grasp]) -> np.ndarray:
    """`X_OG_from_grasp` for each grasp (N, 4, 4)."""
    p = np.array([g.p_Op for g in grasps], float).reshape(-1, 3)
    q = np.array([g.p_Oq for g in grasps], float).reshape(-1, 3)
    d = np.array([g.d_O for g in grasps], float).reshape(-1, 3)
    x = (q - p) / np.linalg.norm(q - p, axis=1, keepdims=True)
    z = d - np.einsum("ij,ij->i", d, x)[:, None] * x
    z /= np.linalg.norm(z, axis=1, keepdims=True)
    X = np.tile(np.eye(4), (len(p), 1, 1))
    y = np.stack([z[:, 1] * x[:, 2] - z[:, 2] * x[:, 1], z[:, 2] * x[:, 0] - z[:, 0] * x[:, 2],
                  z[:, 0] * x[:, 1] - z[:, 1] * x[:, 0]], axis=1)  # z x x (np.cross is slow on small arrays)
    X[:, :3, 0], X[:, :3, 1], X[:, :3, 2] = x, y, z
    X[:, :3, 3] = 0.5 * (p + q)
    return X


def grasp_from_X_OG(X_OG: np.ndarray, width: float) -> Grasp:
    """The grasp whose contact points lie `width` apart along G's x axis, approaching along G's z."""
    x, z, c = X_OG[:3, 0], X_OG[:3, 2], X_OG[:3, 3]
    return Grasp(c - 0.5 * width * x, c + 0.5 * width * x, z.copy())


def grasp_in_frame(X_AO: np.ndarray, grasp: Grasp) -> Grasp:
    """`grasp` (in O) expressed in frame A, given the pose X_AO of O in A (both body-fixed)."""
    R, p = X_AO[:3, :3], X_AO[:3, 3]
    return Grasp(R @ grasp.p_Op + p, R @ grasp.p_Oq + p, R @ grasp.d_O)


def grasps_match(a: Grasp, b: Grasp, *, position_tol_m: float = 0.005, angle_tol_deg: float = 5.0) -> bool:
    """True when the contact points agree within `position_tol_m` (either finger order) and the
    approach directions within `angle_tol_deg`."""
    same = max(np.linalg.norm(a.p_Op - b.p_Op), np.linalg.norm(a.p_Oq - b.p_Oq))
    swapped = max(np.linalg.norm(a.p_Op - b.p_Oq), np.linalg.norm(a.p_Oq - b.p_Op))
    cos = np.clip(np.dot(a.d_O, b.d_O) / (np.linalg.norm(a.d_O) * np.linalg.norm(b.d_O)), -1.0, 1.0)
    return min(same, swapped) <= position_tol_m and np.degrees(np.arccos(cos)) <= angle_tol_deg


def axis_distance(grasp: Grasp, p_O: np.ndarray) -> float:
    """Distance from the point p_O to the line through the grasp's contact points (frame O): for the
    centre of mass, gravity's lever arm about the finger axis, which only the pads' torsional
    friction resists."""
    u = (grasp.p_Oq - grasp.p_Op) / max(grasp.width, 1e-9)
    r = np.asarray(p_O, float) - grasp.p_Op
    return float(np.linalg.norm(r - (r @ u) * u))


def closes_on(mesh, grasp: Grasp, margin_m: float = 0.002) -> bool:
    """Does the finger axis of `grasp` (object frame O) meet the object's surface `mesh` (trimesh, in O)
    between its contact points, within `margin_m` beyond each? A grasp synthesised from a partial
    cloud can sit on points that are not the object's (noise, a support's points at its edge):
    then the fingers close on nothing."""
    return bool(closes_on_each(mesh, [grasp], margin_m)[0])


def closes_on_each(mesh, grasps: list[Grasp], margin_m: float = 0.002) -> np.ndarray:
    """`closes_on` for each of `grasps` (bool array), with one batched ray cast."""
    if not grasps:
        return np.zeros(0, bool)
    p_Op = np.array([g.p_Op for g in grasps], float)
    axes = np.array([g.p_Oq for g in grasps], float) - p_Op
    widths = np.linalg.norm(axes, axis=1)
    axes /= widths[:, None]
    starts = p_Op - margin_m * axes
    hits, rays, _ = mesh.ray.intersects_location(starts, axes)
    hits, rays = np.reshape(hits, (-1, 3)), np.asarray(rays, int)
    along = np.einsum("ij,ij->i", hits - starts[rays], axes[rays])
    out = np.zeros(len(grasps), bool)
    out[rays[along <= widths[rays] + 2 * margin_m]] = True
    return out
