"""The regrasp scene: typed value types and their YAML form (see README, "Scene YAML").

Frames: W world (z up, z = 0 on the table top), B robot base (`base_link`), O object, G gripper
grasp frame, C camera (Drake convention: z along the optical axis, x right, y down).
This module imports nothing else of the project; `regrasp_tamp.station.check_scene` adds the
checks that need the asset library and the geometry.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml
from scipy.spatial.transform import Rotation

ARM_DOF = 6
DEFAULT_X_WT = np.array([[1.0, 0, 0, 0.35], [0, 1.0, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]])  # table top centre


class SceneError(ValueError):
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
class SceneObject:
    """An object of the scene: resting at X_WO, or held in the gripper with `grasp`."""

    name: str
    asset: str
    X_WO: np.ndarray | None = field(default=None, repr=False)
    grasp: Grasp | None = None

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
            entry: dict = {"name": obj.name, "asset": obj.asset}
            if obj.grasp is not None:
                entry["grasp"] = obj.grasp.to_yaml_dict()
            else:
                entry["X_WO"] = pose_to_dict(obj.X_WO)
            objects.append(entry)
        return {
            "name": self.name,
            "seed": self.seed,
            "table": {"X_WT": pose_to_dict(self.X_WT)},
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
    objects = []
    if not isinstance(d["objects"], list) or not d["objects"]:
        raise _fail(source, "objects", "expected a non-empty list of objects")
    for i, entry in enumerate(d["objects"]):
        where = f"objects[{i}]"
        e = _mapping(entry, source, where, required=("name", "asset"), optional=("X_WO", "grasp"))
        if ("X_WO" in e) == ("grasp" in e):
            raise _fail(source, where, "give exactly one of X_WO (resting pose) or grasp (held in the gripper)")
        X_WO = parse_pose(e["X_WO"], source, f"{where}.X_WO") if "X_WO" in e else None
        grasp = parse_grasp(e["grasp"], source, f"{where}.grasp") if "grasp" in e else None
        objects.append(SceneObject(str(e["name"]), str(e["asset"]), X_WO, grasp))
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

    table = _mapping(d.get("table", {}), source, "table", optional=("X_WT",))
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
    )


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


def default_cameras(center=(0.45, 0.0, 0.0), radius: float = 0.6, height: float = 0.55) -> tuple[Camera, ...]:
    """Four cameras around the workspace, as in the paper's four views."""
    cams = []
    for k, angle in enumerate(np.deg2rad([0.0, 90.0, 180.0, 270.0]) + np.deg2rad(45.0)):
        eye = np.asarray(center) + [radius * np.cos(angle), radius * np.sin(angle), height]
        cams.append(Camera(f"camera_{k}", look_at(eye, center)))
    return tuple(cams)
