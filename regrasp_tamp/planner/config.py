"""The planner's configuration, one frozen dataclass per concern, nested in `PlannerConfig`.

`PlannerConfig.from_dict` builds one from nested mappings (a YAML file's contents);
`PlannerConfig.with_overrides(["turnover.faces=8"])` changes fields by dotted name (the CLI's
`--planner SECTION.FIELD=VALUE`), each value parsed as YAML and checked against the field's type.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from dataclasses import dataclass, field, replace

import yaml


@dataclass(frozen=True)
class SearchConfig:
    algorithm: str = "best_first"  # or "dfs" (the paper's)
    max_depth: int = 3  # pick-and-place edges before the final pick
    sibling_penalty: float = 0.1  # best-first: added to a node's key per child it has already yielded


@dataclass(frozen=True)
class PlacementQueryConfig:
    num_samples: int = 32  # placement proposals per (object, support) query
    threshold: float = 0.65  # the fine-tuned classifier scores the teaser's leaning spoon 0.65-0.8
    per_support: int = 12  # certified placements (children) per mover and support
    distinct: int = 12  # sampler placements kept per query before the yaw turns
    table_spots_xy: tuple[tuple[float, float], ...] = ((0.45, 0.22), (0.45, -0.22), (0.32, 0.0), (0.58, 0.05))
    table_yaws: int = 8  # a placement on the table is tried at this many turns about z_W (all as stable)
    resting_views: int = 2  # resting orientations of the cloud's hull tried as sampler views (`views`)


@dataclass(frozen=True)
class GraspConfig:
    per_edge: int = 48  # grasp candidates screened for one edge
    source: str = "cloud+model"  # the observed clouds' grasps, then the models' (`GraspStream`); "cloud", "model"
    max_com_offset_m: float = 0.03  # picks: the object's centre of mass this close to the finger axis
    fallback_com_offset_m: float | None = 0.05  # if the streams run dry, search again with picks this close
    # ... and before that, with the arm this close to the table at grasps and placements (else the
    # IK's 1 mm): a pinch of a thin object lying on the table reaches down to it
    fallback_table_clearance_m: float | None = 0.0001
    table_clearance_m: float | None = None  # the arm's clearance from the table there in this search
    min_approach_down: float = 0.3  # a grasp "points down" when its approach has z_W below minus this


@dataclass(frozen=True)
class CertificationConfig:
    enabled: bool = True  # physics-check each placement before its edge is built (`certified`)
    max_settle_shift_m: float = 0.05  # a placement that settles farther than this in physics is dropped
    recovery_tilt_deg: float = 3.0  # a placement must come back from this tilt (`BulletOracle.recovers`); 0: off
    drake_check_plans: bool = False  # a candidate plan's placements must also hold in Drake's physics (slow)
    drake_agreement: tuple[float, float] = (0.005, 5.0)  # m, deg: Drake's rest pose this close to the planned one


@dataclass(frozen=True)
class TurnOverConfig:
    faces: int = 10  # resting faces of an object's hull in its `TurnGraph`, at least this probable:
    face_probability: float = 0.001  # (a screwdriver lands on its end, the face linking its sides, in 1 of 120)
    views: int = 2  # faces on the way to the goal shown to the sampler (`views`)
    grasps: int = 16  # the target's picks: beyond the best `GraspConfig.per_edge`, this many that turn it
    yaws: int = 4  # turns about z_W at which a grasp is screened on each resting face


@dataclass(frozen=True)
class SupportGoalConfig:
    per_support: int = 4  # goals sought on each support where no face leads to a goal (`GoalSteering`); 0: off
    seed_grid: int = 3  # seeds for goals and the held target on supports: a grid x grid lattice (0: off)
    seed_yaws: int = 12  # ... each seed orientation turned about z_W this many times
    seed_proposals: int = 24  # the best-scored seeds kept per support


@dataclass(frozen=True)
class MotionStepConfig:
    time_limit_s: float = 5.0  # RRT-Connect's time per transit or transfer motion


@dataclass(frozen=True)
class PlannerConfig:
    search: SearchConfig = field(default_factory=SearchConfig)
    placements: PlacementQueryConfig = field(default_factory=PlacementQueryConfig)
    grasps: GraspConfig = field(default_factory=GraspConfig)
    certification: CertificationConfig = field(default_factory=CertificationConfig)
    turnover: TurnOverConfig = field(default_factory=TurnOverConfig)
    goals: SupportGoalConfig = field(default_factory=SupportGoalConfig)
    motion: MotionStepConfig = field(default_factory=MotionStepConfig)

    def __post_init__(self):
        if self.search.algorithm not in ("best_first", "dfs"):
            raise ValueError(f"unknown search '{self.search.algorithm}' (best_first or dfs)")

    @staticmethod
    def from_dict(data: dict) -> PlannerConfig:
        """From nested mappings, {section: {field: value}} (a YAML file's contents)."""
        out = PlannerConfig()
        for section, values in (data or {}).items():
            if not isinstance(values, dict):
                raise ValueError(f"planner config: section '{section}' must be a mapping of fields")
            for name, value in values.items():
                out = out._with(section, name, value, f"{section}.{name}")
        return out

    def with_overrides(self, items: list[str]) -> PlannerConfig:
        """This config with each "SECTION.FIELD=VALUE" applied (VALUE parsed as YAML)."""
        out = self
        for item in items:
            key, sep, text = item.partition("=")
            section, _, name = key.partition(".")
            if not sep:
                raise ValueError(f"planner option {item!r}: expected SECTION.FIELD=VALUE")
            out = out._with(section, name, yaml.safe_load(text), item)
        return out

    def _with(self, section: str, name: str, value, item: str) -> PlannerConfig:
        """This config with `section.name` set to `value`, checked against the field's type."""
        sub = getattr(self, section) if section in _SECTIONS else None
        if sub is None or name not in {f.name for f in dataclasses.fields(sub)}:
            raise ValueError(f"planner option {item!r}: unknown field; one of {_field_names()}")
        value = _typed(value, typing.get_type_hints(type(sub))[name], item)
        return replace(self, **{section: replace(sub, **{name: value})})

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


_SECTIONS = tuple(f.name for f in dataclasses.fields(PlannerConfig))


def _field_names() -> list[str]:
    return [f"{s}.{f.name}" for s in _SECTIONS for f in dataclasses.fields(getattr(PlannerConfig(), s))]


def _typed(value, hint, item: str):
    """`value` (parsed YAML) as a value of the type `hint`, or a ValueError naming `item`."""
    options = typing.get_args(hint) if isinstance(hint, types.UnionType) else (hint,)
    if value is None and type(None) in options:
        return None
    for kind in options:
        origin = typing.get_origin(kind) or kind
        if origin is tuple and isinstance(value, list):
            return tuple(tuple(v) if isinstance(v, list) else v for v in value)
        if origin is float and isinstance(value, int) and not isinstance(value, bool):
            return float(value)
        if origin is int and isinstance(value, bool):
            continue
        if isinstance(origin, type) and origin is not type(None) and isinstance(value, origin):
            return value
    names = " or ".join("None" if k is type(None) else getattr(typing.get_origin(k) or k, "__name__", str(k))
                        for k in options)
    raise ValueError(f"planner option {item!r}: must be of type {names}")


__all__ = ["CertificationConfig", "GraspConfig", "MotionStepConfig", "PlacementQueryConfig", "PlannerConfig",
           "SearchConfig", "SupportGoalConfig", "TurnOverConfig"]
