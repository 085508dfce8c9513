"""Single-link SDFormat and URDF models read as geometry and mass properties (for `assets.user`).

What is read: the one `<link>`'s collision geometries (its visual ones where it has none): meshes
(OBJ, STL, PLY, GLB; `<scale>` / `scale=`), boxes, cylinders and spheres, each at its pose in the
link frame L; and its `<inertial>` (mass, centre of mass, inertia about it in L's axes), if given.
Mesh URIs may be relative to the model file, absolute, `file://`, or `package://` / `model://` with
the file found under the model's folder or the folders above it. Anything else is an error naming
the file and element.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh
from scipy.spatial.transform import Rotation

from regrasp_tamp.scene import SceneError


@dataclass(frozen=True)
class Geometry:
    """One collision (or visual) geometry of the link, in the link frame L (before the scene's `scale`)."""

    mesh: trimesh.Trimesh
    primitive: bool  # a box, cylinder or sphere: convex as it is, no decomposition needed
    file: Path | None  # the mesh file it was read from (part of the cache key)


@dataclass(frozen=True)
class LinkModel:
    """The link's geometries and, when the file gives one, its `<inertial>` (in L)."""

    geometries: tuple[Geometry, ...]
    mass_kg: float | None
    p_LScm: np.ndarray | None
    I_SScm_L: np.ndarray | None


def _pose(xyz, rpy) -> np.ndarray:
    X = np.eye(4)
    X[:3, :3] = Rotation.from_euler("xyz", rpy).as_matrix()  # SDFormat and URDF: fixed-axis roll, pitch, yaw
    X[:3, 3] = xyz
    return X


def _numbers(text: str | None, n: int, where: str) -> np.ndarray:
    try:
        values = np.array([float(v) for v in (text or "").split()])
    except ValueError:
        values = np.zeros(0)
    if len(values) != n:
        raise SceneError(f"{where}: expected {n} numbers, got {text!r}")
    return values


def _find_file(uri: str, model_path: Path, where: str) -> Path:
    if uri.startswith("file://"):
        candidates = [Path(uri.removeprefix("file://"))]
    elif uri.startswith(("package://", "model://")):
        rest = Path(uri.split("://", 1)[1])
        tail = Path(*rest.parts[1:]) if len(rest.parts) > 1 else rest  # without the package's name
        candidates = [folder / part for folder in [model_path.parent, *model_path.parents[:3]]
                      for part in (tail, rest)]
    else:
        candidates = [model_path.parent / uri]
    for path in candidates:
        if path.is_file():
            return path.resolve()
    raise SceneError(f"{where}: mesh '{uri}' not found (looked for {candidates[0]})")


def _load_mesh(path: Path, where: str) -> trimesh.Trimesh:
    try:
        mesh = trimesh.load(path, force="mesh")
    except Exception as err:  # trimesh raises many kinds for a file it cannot parse
        raise SceneError(f"{where}: cannot read '{path.name}' as a mesh ({type(err).__name__}: {err})") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise SceneError(f"{where}: cannot read '{path.name}' as a mesh: it holds no triangles")
    return mesh


def load_mesh(path: Path, where: str) -> trimesh.Trimesh:
    """A mesh file (OBJ, STL, PLY, GLB; a GLB's scene flattened) as one triangle mesh."""
    return _load_mesh(path, where)


def _primitive(kind: str, dims: dict[str, np.ndarray]) -> trimesh.Trimesh:
    if kind == "box":
        return trimesh.creation.box(dims["size"])
    if kind == "cylinder":
        return trimesh.creation.cylinder(radius=float(dims["radius"][0]), height=float(dims["length"][0]), sections=32)
    return trimesh.creation.icosphere(subdivisions=2, radius=float(dims["radius"][0]))


def read_link_model(path: Path, kind: str, where: str) -> LinkModel:
    """The single link of the SDFormat (`kind` "sdf") or URDF ("urdf") file at `path`."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as err:
        raise SceneError(f"{where}: '{path.name}' is not valid XML ({err})") from None
    links = root.findall(".//link")
    if len(links) != 1:
        raise SceneError(f"{where}: '{path.name}' has {len(links)} links; only single-link models are supported")
    link = links[0]
    read = _read_sdf if kind == "sdf" else _read_urdf
    return read(link, path, f"{where} ('{path.name}', link '{link.get('name')}')")


def _read_sdf(link: ET.Element, path: Path, where: str) -> LinkModel:
    def pose_of(element: ET.Element) -> np.ndarray:
        text = element.findtext("pose")
        if text is None:
            return np.eye(4)
        values = _numbers(text, 6, f"{where}: <pose>")
        return _pose(values[:3], values[3:])

    geometries = []
    elements = link.findall("collision") or link.findall("visual")
    for element in elements:
        geometry = element.find("geometry")
        X_LG = pose_of(element)
        shape = next(iter(geometry), None) if geometry is not None else None
        if shape is None:
            raise SceneError(f"{where}: <{element.tag} name='{element.get('name')}'> has no geometry")
        if shape.tag == "mesh":
            file = _find_file((shape.findtext("uri") or "").strip(), path, where)
            mesh = _load_mesh(file, where)
            if shape.findtext("scale"):
                mesh.apply_scale(_numbers(shape.findtext("scale"), 3, f"{where}: <scale>"))
            primitive = False
        elif shape.tag in ("box", "cylinder", "sphere"):
            dims = {child.tag: _numbers(child.text, 3 if child.tag == "size" else 1, f"{where}: <{child.tag}>")
                    for child in shape}
            mesh, file, primitive = _primitive(shape.tag, dims), None, True
        else:
            raise SceneError(f"{where}: <{shape.tag}> geometry is not supported (mesh, box, cylinder, sphere)")
        mesh.apply_transform(X_LG)
        geometries.append(Geometry(mesh, primitive, file))
    if not geometries:
        raise SceneError(f"{where}: no <collision> or <visual> geometry")
    inertial = link.find("inertial")
    mass = p = I = None
    if inertial is not None and inertial.findtext("mass") is not None:
        mass = float(_numbers(inertial.findtext("mass"), 1, f"{where}: <inertial><mass>")[0])
        X_LI = pose_of(inertial)
        p = X_LI[:3, 3]
        tensor = inertial.find("inertia")
        if tensor is not None:
            get = {k: float(tensor.findtext(k) or 0.0) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
            I_I = np.array([[get["ixx"], get["ixy"], get["ixz"]], [get["ixy"], get["iyy"], get["iyz"]],
                            [get["ixz"], get["iyz"], get["izz"]]])
            I = X_LI[:3, :3] @ I_I @ X_LI[:3, :3].T
    return LinkModel(tuple(geometries), mass, p, I)


def _read_urdf(link: ET.Element, path: Path, where: str) -> LinkModel:
    def origin_of(element: ET.Element) -> np.ndarray:
        origin = element.find("origin")
        if origin is None:
            return np.eye(4)
        return _pose(_numbers(origin.get("xyz", "0 0 0"), 3, f"{where}: <origin xyz>"),
                     _numbers(origin.get("rpy", "0 0 0"), 3, f"{where}: <origin rpy>"))

    geometries = []
    for element in link.findall("collision") or link.findall("visual"):
        geometry = element.find("geometry")
        shape = next(iter(geometry), None) if geometry is not None else None
        if shape is None:
            raise SceneError(f"{where}: <{element.tag}> has no geometry")
        if shape.tag == "mesh":
            file = _find_file(shape.get("filename", ""), path, where)
            mesh = _load_mesh(file, where)
            if shape.get("scale"):
                mesh.apply_scale(_numbers(shape.get("scale"), 3, f"{where}: <mesh scale>"))
            primitive = False
        elif shape.tag in ("box", "cylinder", "sphere"):
            dims = {k: _numbers(shape.get(k), 3 if k == "size" else 1, f"{where}: <{shape.tag} {k}>")
                    for k in ("size", "radius", "length") if shape.get(k) is not None}
            mesh, file, primitive = _primitive(shape.tag, dims), None, True
        else:
            raise SceneError(f"{where}: <{shape.tag}> geometry is not supported (mesh, box, cylinder, sphere)")
        mesh.apply_transform(origin_of(element))
        geometries.append(Geometry(mesh, primitive, file))
    if not geometries:
        raise SceneError(f"{where}: no <collision> or <visual> geometry")
    inertial = link.find("inertial")
    mass = p = I = None
    if inertial is not None and inertial.find("mass") is not None:
        mass = float(_numbers(inertial.find("mass").get("value"), 1, f"{where}: <mass value>")[0])
        X_LI = origin_of(inertial)
        p = X_LI[:3, 3]
        tensor = inertial.find("inertia")
        if tensor is not None:
            get = {k: float(tensor.get(k, 0.0)) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
            I_I = np.array([[get["ixx"], get["ixy"], get["ixz"]], [get["ixy"], get["iyy"], get["iyz"]],
                            [get["ixz"], get["iyz"], get["izz"]]])
            I = X_LI[:3, :3] @ I_I @ X_LI[:3, :3].T
    return LinkModel(tuple(geometries), mass, p, I)


__all__ = ["Geometry", "LinkModel", "load_mesh", "read_link_model"]
