"""The regrasp scene: typed value types and their YAML form (see README, "Scene YAML").

Frames: W world (z up, z = 0 on the table top), B robot base (`base_link`), O object, G gripper
grasp frame, C camera (Drake convention: z along the optical axis, x right, y down).
This module imports nothing else of the project but `errors`: `regrasp_tamp.assets.scene_asset`
turns an object into its model (a library asset or a user's mesh) and `sim.station.build_station`
adds the checks that need the geometry.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml
from scipy.spatial.transform import Rotation

from regrasp_tamp.errors import InputError

ARM_DOF = 6
DEFAULT_X_WT = np.array([[1.0, 0, 0, 0.35], [0, 1.0, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]])  # table top centre
DEFAULT_TABLE_SIZE_M = (1.4, 1.0)  # the table top's extent along x_T and y_T
MESH_SUFFIXES = (".obj", ".stl", ".ply", ".glb")
MODEL_SUFFIXES = {"sdf": (".sdf",), "urdf": (".urdf",)}


class SceneError(InputError):
    """A scene that cannot be used, with the file and field that are wrong."""


class _StrictLoader(yaml.SafeLoader):
    """YAML's safe loader, refusing a mapping that holds the same key twice (it would keep the last)."""

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"key {key!r} appears twice (lines {seen[key] + 1} and {key_node.start_mark.line + 1})",
                    key_node.start_mark)
            seen[key] = key_node.start_mark.line
        return super().construct_mapping(node, deep=deep)


def load_yaml(text: str):
    """`yaml.safe_load` of `text`, with a mapping that repeats a key refused (yaml.YAMLError)."""
    return yaml.load(text, Loader=_StrictLoader)


def yaml_problem(err: yaml.YAMLError) -> str:
    """The line of a YAML error that says what is wrong."""
    problem = getattr(err, "problem", None)
    mark = getattr(err, "problem_mark", None)
    if problem:
        return f"{problem} at line {mark.line + 1}" if mark is not None and "line" not in problem else problem
    return str(err).splitlines()[0]


def _fail(source: str, where: str, message: str) -> SceneError:
    return SceneError(f"{source}: {where}: {message}")


@dataclass(frozen=True, eq=False)
class Grasp:
    """Grasp pose G = (p, q, d) in the object frame: two contact points and the approach direction."""

    p_Op: np.ndarray
    p_Oq: np.ndarray
    d_O: np.ndarray

    @property
    def width(self) -> float:
        return float(np.linalg.norm(self.p_Oq - self.p_Op))

    def to_yaml_dict(self) -> dict:
        return {"p": _floats(self.p_Op), "q": _floats(self.p_Oq), "d": _floats(self.d_O)}


@dataclass(frozen=True)
class Camera:
    """An RGB-D camera: pose X_WC, image size and vertical field of view."""

    name: str
    X_WC: np.ndarray = field(repr=False)
    width: int = 320
    height: int = 240
    fov_y_deg: float = 55.0


@dataclass(frozen=True)
class ObjectSource:
    """A user's own object: a mesh file (`kind` "mesh": OBJ, STL, PLY or GLB) or a single-link SDFormat
    or URDF model (`kind` "sdf" / "urdf"), as given in the scene.

    `path` is resolved against the scene file's folder; `written` is the path as the YAML gave it.
    `scale` multiplies the file's coordinates (per axis); `mass_kg` is required for a mesh (a model's
    own <inertial> is used when it is None); `com_m` overrides the centre of mass, in the file's
    frame after scaling. `digest` is a hash of the file's bytes and these settings: the object's
    asset name is its file's stem and this digest (`SceneObject.asset`), so one name is one model.
    `regrasp_tamp.assets.scene_asset` turns it into an `Asset`.
    """

    kind: str
    path: Path
    written: str
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)
    mass_kg: float | None = None
    com_m: tuple[float, float, float] | None = None
    digest: str = ""
    context: str = ""  # "scene file: objects[i]", the prefix of messages about this object

    def to_yaml_dict(self) -> dict:
        out: dict = {self.kind: str(self.path)}
        if self.scale != (1.0, 1.0, 1.0):
            out["scale"] = self.scale[0] if len(set(self.scale)) == 1 else _floats(self.scale)
        if self.mass_kg is not None:
            out["mass_kg"] = float(self.mass_kg)
        if self.com_m is not None:
            out["com_m"] = _floats(self.com_m)
        return out


@dataclass(frozen=True)
class SceneObject:
    """An object of the scene: resting at X_WO, or held in the gripper with `grasp`.

    `asset` names a library asset, or, for a user's own object (`source`), the name its model gets.
    `settle`: drop the object in physics from X_WO and plan from where it comes to rest
    (`regrasp_tamp.physics.resting`); without it, an object that floats above or sinks into what is
    under it is refused.
    """

    name: str
    asset: str
    X_WO: np.ndarray | None = field(default=None, repr=False)
    grasp: Grasp | None = None
    source: ObjectSource | None = None
    settle: bool = False

    @property
    def in_gripper(self) -> bool:
        return self.grasp is not None


@dataclass(frozen=True)
class Scene:
    name: str
    objects: tuple[SceneObject, ...]
    target_object: str
    target_grasp: Grasp
    X_WB: np.ndarray = field(default_factory=lambda: np.eye(4), repr=False)
    q0: tuple[float, ...] = (0.0, -1.9, 1.9, -1.571, -1.571, 0.0)
    X_WT: np.ndarray = field(default_factory=lambda: DEFAULT_X_WT.copy(), repr=False)
    cameras: tuple[Camera, ...] = ()
    seed: int = 0
    source: str = "<scene>"
    table_size_m: tuple[float, float] = DEFAULT_TABLE_SIZE_M

    def table_spots_W(self, spots_xy_B, margin_m: float = 0.05) -> np.ndarray:
        """Spots given as (x, y) in the robot's base frame B (the planner's `table_spots_xy`), on the
        table top, as (x, y) in W (N, 2): they follow the robot (X_WB); those that fall off the table
        (X_WT, `table_size_m`; nearer its edge than `margin_m`) are left out."""
        xy_B = np.asarray(spots_xy_B, float).reshape(-1, 2)
        p_W = np.c_[xy_B, np.zeros(len(xy_B))] @ self.X_WB[:3, :3].T + self.X_WB[:3, 3]
        p_T = (p_W - self.X_WT[:3, 3]) @ self.X_WT[:3, :3]
        half = np.asarray(self.table_size_m) / 2 - margin_m
        return p_W[np.all(np.abs(p_T[:, :2]) <= half, axis=1), :2]

    def camera_specs(self) -> tuple[Camera, ...]:
        """The scene's cameras, or the default four placed for its robot and table (`default_cameras`)."""
        return self.cameras or default_cameras(self.X_WB, self.X_WT)

    def object(self, name: str) -> SceneObject:
        for obj in self.objects:
            if obj.name == name:
                return obj
        raise KeyError(name)

    @property
    def held_object(self) -> SceneObject | None:
        return next((o for o in self.objects if o.in_gripper), None)

    @classmethod
    def from_yaml(cls, path: str | Path) -> Scene:
        path = Path(path)
        if not path.is_file():
            raise SceneError(f"{path}: scene file not found")
        try:
            data = load_yaml(path.read_text())
        except yaml.YAMLError as err:
            raise SceneError(f"{path}: not valid YAML ({yaml_problem(err)})") from None
        return cls.from_dict(data, source=str(path))

    @classmethod
    def from_dict(cls, data: object, source: str = "<scene>") -> Scene:
        return _parse_scene(data, source)

    def to_dict(self) -> dict:
        objects = []
        for obj in self.objects:
            entry: dict = {"name": obj.name}
            entry.update(obj.source.to_yaml_dict() if obj.source is not None else {"asset": obj.asset})
            if obj.grasp is not None:
                entry["grasp"] = obj.grasp.to_yaml_dict()
            else:
                entry["X_WO"] = pose_to_dict(obj.X_WO)
            if obj.settle:
                entry["settle"] = True
            objects.append(entry)
        return {
            "name": self.name,
            "seed": self.seed,
            "table": {"X_WT": pose_to_dict(self.X_WT), "size_m": _floats(self.table_size_m)},
            "robot": {"X_WB": pose_to_dict(self.X_WB), "q0": _floats(self.q0)},
            "objects": objects,
            "target": {"object": self.target_object, "grasp": self.target_grasp.to_yaml_dict()},
            "cameras": [
                {"name": c.name, "X_WC": pose_to_dict(c.X_WC), "width": c.width, "height": c.height,
                 "fov_y_deg": c.fov_y_deg}
                for c in self.cameras
            ],
        }

    def to_yaml(self) -> str:
        return yaml.safe_dump(self.to_dict(), sort_keys=False, default_flow_style=None)


# ---------------------------------------------------------------------------------------------
# Parsing helpers: every failure names the source file and the field.


def _floats(values) -> list[float]:
    return [float(round(float(v), 9)) for v in values]


def pose_to_dict(X: np.ndarray) -> dict:
    rpy = Rotation.from_matrix(X[:3, :3]).as_euler("xyz", degrees=True)
    return {"translation": _floats(X[:3, 3]), "rpy_deg": _floats(rpy)}


def _vector(value, n: int, source: str, where: str) -> np.ndarray:
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise _fail(source, where, f"expected {n} numbers, got {value!r}") from None
    if array.shape != (n,):
        raise _fail(source, where, f"expected {n} numbers, got {value!r}")
    if not np.all(np.isfinite(array)):
        raise _fail(source, where, f"non-finite value in {value!r}")
    return array


def _mapping(value, source: str, where: str, required=(), optional=()) -> dict:
    if not isinstance(value, dict):
        raise _fail(source, where, f"expected a mapping, got {type(value).__name__}")
    unknown = set(value) - set(required) - set(optional)
    if unknown:
        raise _fail(source, where, f"unknown field(s) {sorted(unknown)}; allowed: {sorted([*required, *optional])}")
    missing = [k for k in required if k not in value]
    if missing:
        raise _fail(source, where, f"missing field(s) {missing}")
    return value


def parse_pose(value, source: str, where: str) -> np.ndarray:
    """A pose written as {translation: [x, y, z], rpy_deg: [r, p, y]} or {.., quaternion_wxyz: [..]}."""
    d = _mapping(value, source, where, required=("translation",), optional=("rpy_deg", "quaternion_wxyz"))
    X = np.eye(4)
    X[:3, 3] = _vector(d["translation"], 3, source, f"{where}.translation")
    if "rpy_deg" in d and "quaternion_wxyz" in d:
        raise _fail(source, where, "give either rpy_deg or quaternion_wxyz, not both")
    if "rpy_deg" in d:
        rpy = _vector(d["rpy_deg"], 3, source, f"{where}.rpy_deg")
        X[:3, :3] = Rotation.from_euler("xyz", rpy, degrees=True).as_matrix()
    elif "quaternion_wxyz" in d:
        wxyz = _vector(d["quaternion_wxyz"], 4, source, f"{where}.quaternion_wxyz")
        if abs(np.linalg.norm(wxyz) - 1.0) > 1e-3:
            raise _fail(source, f"{where}.quaternion_wxyz", f"not a unit quaternion (norm {np.linalg.norm(wxyz):.4f})")
        X[:3, :3] = Rotation.from_quat(wxyz[[1, 2, 3, 0]]).as_matrix()
    return X


def parse_grasp(value, source: str, where: str) -> Grasp:
    d = _mapping(value, source, where, required=("p", "q", "d"))
    p = _vector(d["p"], 3, source, f"{where}.p")
    q = _vector(d["q"], 3, source, f"{where}.q")
    approach = _vector(d["d"], 3, source, f"{where}.d")
    if abs(np.linalg.norm(approach) - 1.0) > 1e-3:
        norm = np.linalg.norm(approach)
        raise _fail(source, f"{where}.d", f"approach direction must be a unit vector (norm {norm:.4f})")
    segment = q - p
    if np.linalg.norm(segment) < 1e-4:
        raise _fail(source, where, "contact points p and q coincide")
    cos = abs(np.dot(segment / np.linalg.norm(segment), approach))
    if cos > 0.02:
        raise _fail(source, f"{where}.d", f"approach direction must be perpendicular to q - p (|cos| = {cos:.3f})")
    return Grasp(p, q, approach)


def _parse_camera(value, source: str, where: str) -> Camera:
    d = _mapping(value, source, where, required=("name", "X_WC"), optional=("width", "height", "fov_y_deg"))
    width, height = d.get("width", 320), d.get("height", 240)
    for key, v in (("width", width), ("height", height)):
        if not isinstance(v, int) or v <= 0:
            raise _fail(source, f"{where}.{key}", f"expected a positive integer, got {v!r}")
    fov = d.get("fov_y_deg", 55.0)
    if not isinstance(fov, (int, float)) or not 1.0 <= fov <= 170.0:
        raise _fail(source, f"{where}.fov_y_deg", f"expected a number in [1, 170], got {fov!r}")
    return Camera(str(d["name"]), parse_pose(d["X_WC"], source, f"{where}.X_WC"), width, height, float(fov))


def _parse_scene(data: object, source: str) -> Scene:
    d = _mapping(data, source, "scene", required=("name", "objects", "target"),
                 optional=("seed", "table", "robot", "cameras"))
    if not isinstance(d["objects"], list) or not d["objects"]:
        raise _fail(source, "objects", "expected a non-empty list of objects")
    base = Path(source).resolve().parent if Path(source).is_file() else Path.cwd()
    objects = [_parse_object(entry, source, f"objects[{i}]", base) for i, entry in enumerate(d["objects"])]
    names = [o.name for o in objects]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise _fail(source, "objects", f"duplicate object name(s) {duplicates}")
    if sum(o.in_gripper for o in objects) > 1:
        raise _fail(source, "objects", "at most one object can be held in the gripper")

    target = _mapping(d["target"], source, "target", required=("object", "grasp"))
    if target["object"] not in names:
        raise _fail(source, "target.object", f"'{target['object']}' is not an object of the scene {names}")
    target_grasp = parse_grasp(target["grasp"], source, "target.grasp")

    table = _mapping(d.get("table", {}), source, "table", optional=("X_WT", "size_m"))
    size = tuple(float(v) for v in _vector(table["size_m"], 2, source, "table.size_m")) if "size_m" in table \
        else DEFAULT_TABLE_SIZE_M
    if not all(0.1 <= v <= 10.0 for v in size):
        raise _fail(source, "table.size_m", f"expected two lengths in metres in [0.1, 10], got {list(size)}")
    robot = _mapping(d.get("robot", {}), source, "robot", optional=("X_WB", "q0"))
    q0 = tuple(_vector(robot["q0"], ARM_DOF, source, "robot.q0")) if "q0" in robot else Scene.q0
    cameras_data = d.get("cameras", [])
    if not isinstance(cameras_data, list):
        raise _fail(source, "cameras", "expected a list of cameras")
    cameras = tuple(_parse_camera(c, source, f"cameras[{i}]") for i, c in enumerate(cameras_data))
    seed = d.get("seed", 0)
    if not isinstance(seed, int):
        raise _fail(source, "seed", f"expected an integer, got {seed!r}")
    return Scene(
        name=str(d["name"]),
        objects=tuple(objects),
        target_object=str(target["object"]),
        target_grasp=target_grasp,
        X_WB=parse_pose(robot["X_WB"], source, "robot.X_WB") if "X_WB" in robot else np.eye(4),
        q0=q0,
        X_WT=parse_pose(table["X_WT"], source, "table.X_WT") if "X_WT" in table else DEFAULT_X_WT.copy(),
        cameras=cameras,
        seed=seed,
        source=source,
        table_size_m=size,
    )


_SOURCE_KEYS = ("mesh", "sdf", "urdf")


def _parse_object(entry, source: str, where: str, base: Path) -> SceneObject:
    """One entry of `objects`: a library `asset`, or a user's `mesh` / `sdf` / `urdf` with its settings."""
    e = _mapping(entry, source, where, required=("name",),
                 optional=("asset", *_SOURCE_KEYS, "scale", "mass_kg", "com_m", "X_WO", "grasp", "settle"))
    given = [k for k in ("asset", *_SOURCE_KEYS) if k in e]
    if len(given) != 1:
        raise _fail(source, where, f"give exactly one of asset, mesh, sdf or urdf (got {given or 'none'})")
    if ("X_WO" in e) == ("grasp" in e):
        raise _fail(source, where, "give exactly one of X_WO (resting pose) or grasp (held in the gripper)")
    X_WO = parse_pose(e["X_WO"], source, f"{where}.X_WO") if "X_WO" in e else None
    grasp = parse_grasp(e["grasp"], source, f"{where}.grasp") if "grasp" in e else None
    settle = e.get("settle", False)
    if not isinstance(settle, bool):
        raise _fail(source, f"{where}.settle", f"expected true or false, got {settle!r}")
    if settle and grasp is not None:
        raise _fail(source, f"{where}.settle", "an object held in the gripper cannot be settled")
    if given[0] == "asset":
        extra = [k for k in ("scale", "mass_kg", "com_m") if k in e]
        if extra:
            raise _fail(source, where, f"{extra} apply to mesh, sdf or urdf objects, not to a library asset")
        return SceneObject(str(e["name"]), str(e["asset"]), X_WO, grasp, settle=settle)
    obj_source = _parse_source(e, given[0], source, where, base)
    return SceneObject(str(e["name"]), _source_asset_name(obj_source), X_WO, grasp, obj_source, settle)


def _parse_source(e: dict, kind: str, source: str, where: str, base: Path) -> ObjectSource:
    written = e[kind]
    if not isinstance(written, str) or not written:
        raise _fail(source, f"{where}.{kind}", f"expected a file path, got {written!r}")
    path = (base / written).resolve()
    suffixes = MESH_SUFFIXES if kind == "mesh" else MODEL_SUFFIXES[kind]
    if path.suffix.lower() not in suffixes:
        raise _fail(source, f"{where}.{kind}", f"'{written}': expected a {' / '.join(suffixes)} file")
    try:
        data = path.read_bytes()
    except OSError as err:
        raise _fail(source, f"{where}.{kind}", f"cannot read '{written}' ({path}: {err.strerror or err})") from None
    if not data:
        raise _fail(source, f"{where}.{kind}", f"'{written}' is empty")
    scale = e.get("scale", 1.0)
    if isinstance(scale, (int, float)) and not isinstance(scale, bool):
        scale = (float(scale),) * 3
    scale = tuple(float(v) for v in _vector(scale, 3, source, f"{where}.scale"))
    if min(scale) <= 0.0:
        raise _fail(source, f"{where}.scale", f"expected positive factors, got {list(scale)}")
    mass = e.get("mass_kg")
    if mass is None and kind == "mesh":
        raise _fail(source, f"{where}.mass_kg", "a mesh object needs its mass (mass_kg: kilograms)")
    if mass is not None:
        if isinstance(mass, bool) or not isinstance(mass, (int, float)) or not np.isfinite(mass) or mass <= 0:
            raise _fail(source, f"{where}.mass_kg", f"expected a mass > 0 kg, got {mass!r}")
        mass = float(mass)
    com = tuple(float(v) for v in _vector(e["com_m"], 3, source, f"{where}.com_m")) if "com_m" in e else None
    key = repr((kind, scale, mass, com)).encode()
    digest = hashlib.sha256(data + b"\0" + key).hexdigest()[:10]
    return ObjectSource(kind, path, written, scale, mass, com, digest, f"{source}: {where}")


def _source_asset_name(obj_source: ObjectSource) -> str:
    """The model name of a user's object: its file's stem (letters, digits, _) and its digest."""
    stem = re.sub(r"[^A-Za-z0-9_]", "_", obj_source.path.stem) or "object"
    return f"{stem}_{obj_source.digest}"


def look_at(eye, target, up=(0.0, 0.0, 1.0)) -> np.ndarray:
    """Camera pose X_WC (Drake camera axes: z forward, x right, y down) looking from eye at target."""
    eye, target, up = (np.asarray(v, float) for v in (eye, target, up))
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, up)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    X = np.eye(4)
    X[:3, :3] = np.stack([x, y, z], axis=1)
    X[:3, 3] = eye
    return X


WORKSPACE_P_BC = (0.45, 0.0)  # the default cameras' centre: this far ahead of the robot base (x_B, y_B)


def workspace_centre(X_WB: np.ndarray | None = None, X_WT: np.ndarray | None = None) -> np.ndarray:
    """The point the default cameras look at, in W: `WORKSPACE_P_BC` in the robot's base frame B,
    at the height of the table top T."""
    X_WB = np.eye(4) if X_WB is None else np.asarray(X_WB, float)
    X_WT = DEFAULT_X_WT if X_WT is None else np.asarray(X_WT, float)
    p_W = X_WB[:3, :3] @ np.array([*WORKSPACE_P_BC, 0.0]) + X_WB[:3, 3]
    return np.array([p_W[0], p_W[1], X_WT[2, 3]])


def default_cameras(X_WB: np.ndarray | None = None, X_WT: np.ndarray | None = None, *, radius: float = 0.6,
                    height: float = 0.55) -> tuple[Camera, ...]:
    """Four cameras around the workspace, as in the paper's four views: on a circle of `radius` about
    `workspace_centre(X_WB, X_WT)`, `height` above the table top, at 45 + 90 k degrees from the robot's
    x_B axis (its yaw in W), each looking at the centre. The defaults (robot at the origin, table at
    `DEFAULT_X_WT`) give cameras around (0.45, 0, 0)."""
    X_WB = np.eye(4) if X_WB is None else np.asarray(X_WB, float)
    centre = workspace_centre(X_WB, X_WT)
    yaw = float(np.arctan2(X_WB[1, 0], X_WB[0, 0]))
    cams = []
    for k, angle in enumerate(np.deg2rad([0.0, 90.0, 180.0, 270.0]) + np.deg2rad(45.0) + yaw):
        eye = centre + [radius * np.cos(angle), radius * np.sin(angle), height]
        cams.append(Camera(f"camera_{k}", look_at(eye, centre)))
    return tuple(cams)
