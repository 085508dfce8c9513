"""The planner's vocabulary: placements, graph nodes, trajectories, steps and plans (value types).

Frames: X_WO is an object's pose in the world W; q are the six UR5 joint angles (rad).

A plan file (`Plan.to_json`, `Plan.from_json`) carries `schema_version` (`PLAN_SCHEMA_VERSION`),
the scene's name and `scene_hash`, the SHA-256 of the scene's canonical content (`scene_hash`), so
that a plan is executed only in the scene it was made for (`Plan.check_made_for`).
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from regrasp_tamp.errors import InputError
from regrasp_tamp.scene import Grasp, Scene

TABLE = "table"  # the name of the table as a support
# 2: schema_version and scene_hash added (the files before carry neither; they count as version 1).
PLAN_SCHEMA_VERSION = 2
HASH_DECIMALS = 6  # the scene's numbers are rounded to this many decimals before hashing (µm, µrad)


class PlanError(InputError):
    """A plan file that cannot be used: unreadable, of another schema version, or for another scene."""


def _canonical(value):
    """`value` (a Scene.to_dict tree) with floats rounded to `HASH_DECIMALS` and -0.0 made 0.0."""
    if isinstance(value, float):
        return round(value, HASH_DECIMALS) + 0.0 if math.isfinite(value) else repr(value)
    if isinstance(value, dict):
        return {str(k): _canonical(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_canonical(v) for v in value]
    return value


def scene_hash(scene: Scene) -> str:
    """The SHA-256 (hex) of the scene's content: `Scene.to_dict` with its numbers rounded to
    `HASH_DECIMALS`, as JSON with sorted keys. The file it came from and its formatting do not count."""
    text = json.dumps(_canonical(scene.to_dict()), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


@dataclass(frozen=True)
class Support:
    """What a placement rests on: an object of the scene (`name`), or the table (`name == TABLE`),
    optionally at one of the planner's table spots (`spot`, an index into its table spots)."""

    name: str
    spot: int | None = None

    @staticmethod
    def table(spot: int | None = None) -> Support:
        return Support(TABLE, spot)

    @property
    def is_table(self) -> bool:
        return self.name == TABLE

    def __str__(self) -> str:
        return self.name if self.spot is None else f"{self.name}@{self.spot}"


@dataclass(frozen=True, eq=False)
class Placement:
    """A stable pose X_WO of `object_name` on `support`."""

    object_name: str
    support: Support
    X_WO: np.ndarray = field(repr=False)
    score: float


@dataclass(frozen=True, eq=False)
class Node:
    """A regrasp-graph node: the resting pose of every object not in the hand.

    Only the start node may hold an object (`held`, with its grasp)."""

    id: int
    poses: dict[str, np.ndarray] = field(repr=False)
    parent: int | None
    depth: int
    held: str | None = None
    held_grasp: Grasp | None = None
    supports: dict[str, str] = field(default_factory=dict)  # object name -> what it rests on


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A time-parameterised arm motion: joint angles q (N, 6) at `times` (N,), and the finger
    opening (N,) in metres (the gripper closes or opens between knots)."""

    times: np.ndarray
    q: np.ndarray
    opening: np.ndarray

    @property
    def duration(self) -> float:
        return float(self.times[-1] - self.times[0]) if len(self.times) else 0.0

    def to_dict(self) -> dict:
        return {"times": np.round(self.times, 5).tolist(), "q": np.round(self.q, 6).tolist(),
                "opening": np.round(self.opening, 5).tolist()}

    @staticmethod
    def from_dict(d: dict) -> Trajectory:
        return Trajectory(np.asarray(d["times"], float), np.asarray(d["q"], float).reshape(-1, 6),
                          np.asarray(d["opening"], float))

    @staticmethod
    def concatenate(parts: list[Trajectory]) -> Trajectory:
        times, qs, openings, offset = [], [], [], 0.0
        for i, part in enumerate(parts):
            skip = 1 if i > 0 else 0  # each part starts where the previous one ended
            times.append(part.times[skip:] - part.times[0] + offset)
            qs.append(part.q[skip:])
            openings.append(part.opening[skip:])
            offset = times[-1][-1] if len(times[-1]) else offset
        return Trajectory(np.concatenate(times), np.concatenate(qs), np.concatenate(openings))


@dataclass(frozen=True, eq=False)
class Step:
    """One operation: `pick` (grasp `object_name` resting at X_WO) or `place` (put it down at X_WO)."""

    kind: str
    object_name: str
    grasp: Grasp
    X_WO: np.ndarray = field(repr=False)
    trajectory: Trajectory = field(repr=False)
    support: str = ""

    def describe(self) -> str:
        if self.kind == "pick":
            return f"pick {self.object_name}"
        return f"place {self.object_name} on {self.support}" if self.support else f"place {self.object_name}"

    def to_dict(self) -> dict:
        return {"kind": self.kind, "object": self.object_name, "support": self.support,
                "grasp": self.grasp.to_yaml_dict(), "X_WO": np.round(self.X_WO, 6).tolist(),
                "trajectory": self.trajectory.to_dict()}


@dataclass(frozen=True, eq=False)
class Plan:
    """The planner's answer: steps that end with the target held in the target grasp, or a reason.

    `scene` is the scene's name, `scene_hash` its content's hash (`scene_hash(scene)`; empty for a
    plan made without one)."""

    scene: str
    success: bool
    steps: tuple[Step, ...] = ()
    reason: str = ""
    timings_s: dict = field(default_factory=dict)
    graph: dict = field(default_factory=dict)
    search: str = "best_first"
    sampler: str = ""
    scene_hash: str = ""

    @property
    def num_steps(self) -> int:
        return len(self.steps)

    @property
    def num_placements(self) -> int:
        """Intermediate placements: how many times an object was put down."""
        return sum(step.kind == "place" for step in self.steps)

    def step_labels(self) -> list[str]:
        """"2/5 place spoon on mug" for every step."""
        return [f"{i}/{len(self.steps)} {step.describe()}" for i, step in enumerate(self.steps, start=1)]

    def summary_lines(self) -> list[str]:
        if not self.success:
            return [f"no plan for '{self.scene}': {self.reason}"]
        lines = [f"plan for '{self.scene}': {len(self.steps)} steps "
                 f"({self.num_placements} placements), {self.timings_s.get('total', 0.0):.1f} s"]
        for label, step in zip(self.step_labels(), self.steps):
            lines.append(f"  {label} ({step.trajectory.duration:.1f} s motion)")
        return lines

    def check_made_for(self, scene: Scene, source: str = "plan") -> None:
        """A PlanError (naming `source`) unless this plan was made for `scene`: its name and content hash."""
        if self.scene != scene.name:
            raise PlanError(f"{source}: made for scene '{self.scene}', not for '{scene.name}' ({scene.source})")
        if not self.scene_hash:
            raise PlanError(f"{source}: carries no scene hash, so the scene it was made for cannot be checked; "
                            f"plan again with `regrasp solve {scene.source} --json PLAN.json`")
        digest = scene_hash(scene)
        if self.scene_hash != digest:
            raise PlanError(f"{source}: made for another version of scene '{scene.name}' (scene hash "
                            f"{self.scene_hash[:12]}, {scene.source} has {digest[:12]}): plan again with "
                            f"`regrasp solve {scene.source}`")

    def to_dict(self) -> dict:
        return {"schema_version": PLAN_SCHEMA_VERSION, "scene": self.scene, "scene_hash": self.scene_hash,
                "success": self.success, "reason": self.reason, "search": self.search,
                "sampler": self.sampler, "num_steps": self.num_steps, "num_placements": self.num_placements,
                "timings_s": {k: round(v, 4) for k, v in self.timings_s.items()}, "graph": self.graph,
                "steps": [s.to_dict() for s in self.steps]}

    def to_json(self, path: str | Path | None = None) -> str:
        text = json.dumps(self.to_dict(), indent=1)
        if path is not None:
            Path(path).parent.mkdir(parents=True, exist_ok=True)
            Path(path).write_text(text + "\n")
        return text

    @staticmethod
    def from_dict(d: dict, source: str = "plan") -> Plan:
        """The plan of `to_dict`'s mapping; a PlanError naming `source` for another schema version or
        a missing or malformed field."""
        if not isinstance(d, dict):
            raise PlanError(f"{source}: not a plan (expected a JSON object)")
        version = d.get("schema_version", 1)
        if version != PLAN_SCHEMA_VERSION:
            raise PlanError(f"{source}: plan schema version {version}, this regrasp_tamp reads version "
                            f"{PLAN_SCHEMA_VERSION}: plan again with `regrasp solve`")
        try:
            steps = tuple(Step(s["kind"], s["object"], Grasp(*(np.asarray(s["grasp"][k], float) for k in "pqd")),
                               np.asarray(s["X_WO"], float).reshape(4, 4), Trajectory.from_dict(s["trajectory"]),
                               s["support"])
                          for s in d["steps"])
            return Plan(d["scene"], d["success"], steps, d["reason"], d["timings_s"], d["graph"], d["search"],
                        d["sampler"], d["scene_hash"])
        except KeyError as err:
            raise PlanError(f"{source}: not a plan file: field {err} is missing") from None
        except (TypeError, ValueError) as err:
            raise PlanError(f"{source}: malformed plan ({err})") from None

    @staticmethod
    def from_json(path: str | Path) -> Plan:
        """The plan in a file written by `to_json` (`regrasp solve --json`); a PlanError naming the file."""
        path = Path(path)
        if not path.is_file():
            raise PlanError(f"{path}: plan file not found")
        try:
            data = json.loads(path.read_text())
        except (OSError, UnicodeDecodeError) as err:
            raise PlanError(f"{path}: cannot read the plan ({err})") from None
        except json.JSONDecodeError as err:
            raise PlanError(f"{path}: truncated or not JSON ({err.msg} at line {err.lineno})") from None
        return Plan.from_dict(data, str(path))
