"""The planner's configuration, one frozen dataclass per concern, nested in `PlannerConfig`.

`PlannerConfig.from_yaml(path)` / `from_dict` build one from nested mappings (the CLI's `--config
FILE`); `PlannerConfig.with_overrides(["turnover.faces=8"])` changes fields by dotted name (the
CLI's `--planner SECTION.FIELD=VALUE`), each value parsed as YAML and checked against the field's
type. Every section checks its values' ranges when it is made (a `ConfigError`, also a ValueError,
naming the field).
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from dataclasses import dataclass, field, replace
from pathlib import Path

import yaml

from regrasp_tamp.errors import InputError
from regrasp_tamp.scene import load_yaml, yaml_problem
from regrasp_tamp.world.estimate import SHAPES, EstimateConfig


class ConfigError(InputError):
    """A planner setting that cannot be used, naming the file, the field or the option."""


def _require(section: str, **checks: tuple[bool, str]) -> None:
    """Raise a ConfigError naming the first field whose check fails: checks = {field: (ok, what it must be)}."""
    for name, (ok, must) in checks.items():
        if not ok:
            raise ConfigError(f"planner config: {section}.{name} must be {must}")


def _count(value, least: int = 0) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= least


def _positive(value) -> bool:
    return value is not None and math.isfinite(value) and value > 0


GRASP_SOURCES = ("cloud", "model", "cloud+model")  # where `GraspStream` takes grasps from


@dataclass(frozen=True)
class SearchConfig:
    algorithm: str = "best_first"  # or "dfs" (the paper's)
    max_depth: int = 3  # pick-and-place edges before the final pick
    sibling_penalty: float = 0.1  # best-first: added to a node's key per child it has already yielded

    def __post_init__(self):
        _require("search",
                 algorithm=(self.algorithm in ("best_first", "dfs"), f"best_first or dfs, not {self.algorithm!r}"),
                 max_depth=(_count(self.max_depth), "an integer >= 0"),
                 sibling_penalty=(math.isfinite(self.sibling_penalty) and self.sibling_penalty >= 0, "finite and >= 0"))


@dataclass(frozen=True)
class PlacementQueryConfig:
    num_samples: int = 32  # placement proposals per (object, support) query
    threshold: float = 0.65  # the fine-tuned classifier scores the teaser's leaning spoon 0.65-0.8
    per_support: int = 12  # certified placements (children) per mover and support
    distinct: int = 12  # sampler placements kept per query before the yaw turns
    # table spots as (x, y) in the robot's base frame B; those off the table are dropped (`Scene.table_spots_W`)
    table_spots_xy: tuple[tuple[float, float], ...] = ((0.45, 0.22), (0.45, -0.22), (0.32, 0.0), (0.58, 0.05))
    table_yaws: int = 8  # a placement on the table is tried at this many turns about z_W (all as stable)
    resting_views: int = 2  # resting orientations of the cloud's hull tried as sampler views (`views`)
    # With no physics in the planner (`certification.enabled` false), the sampler's classifier judges every
    # candidate where it will be (settled into contact, turned, from a face or a seed) against `threshold`
    # (off: on a fresh scene set it planned and executed no more, docs/world_model.md).
    judge_final: bool = False

    def __post_init__(self):
        _require("placements", num_samples=(_count(self.num_samples, 1), "an integer >= 1"),
                 threshold=(0.0 <= self.threshold <= 1.0, f"in [0, 1], not {self.threshold}"),
                 per_support=(_count(self.per_support, 1), "an integer >= 1"),
                 distinct=(_count(self.distinct, 1), "an integer >= 1"),
                 table_spots_xy=(len(self.table_spots_xy) > 0 and all(
                     len(xy) == 2 and all(math.isfinite(v) for v in xy) for xy in self.table_spots_xy),
                     "a non-empty list of finite [x, y] pairs"),
                 table_yaws=(_count(self.table_yaws, 1), "an integer >= 1"),
                 resting_views=(_count(self.resting_views), "an integer >= 0"))


@dataclass(frozen=True)
class WorldConfig:
    """The perceived world model (`knowledge="perceived"`, `world.perceive_scene`)."""

    shape: str = "clusters"  # `world.EstimateConfig.shape`: a few convex parts (a spoon's handle stays thin
    # enough to grasp; the hull fills it out towards the bowl) or "hull"
    max_parts: int = 6  # clusters: at most this many convex parts
    # How far an estimate's surface may lie outside the true one (the rendered depth's error, measured
    # at most 2.9 mm, docs/world_model.md): the robot, and what it holds, may come this far into an
    # estimate (`CollisionWorld(object_padding_m=-this)`), so a grasp on the true surface is not blocked
    surface_tolerance_m: float = 0.003
    # ... and the fingers this much farther into the estimate of the object they close on or let go of
    # (`OperationConfig.grip_tolerance_m`): there the hulls bridge the seen points of a curved handle, and
    # the target grasp's fingers met its estimate 0.1-0.8 mm past the surface tolerance (docs/world_model.md)
    grip_tolerance_m: float = 0.002
    # clusters: split a part that rises this far above what the cameras saw under it (a cavity seen into;
    # `world.EstimateConfig.split_rise_m`), up to `max_split_parts` parts; None: no splitting
    split_rise_m: float | None = None
    max_split_parts: int = 16
    # Physics in the planner on the estimated shapes (`certification`, at the mass prior). Off: the paper's
    # setting, the sampler's classifier the only stability judge; on the benchmark it plans more scenes,
    # 4x faster, and executes as many (docs/world_model.md). With the true models `certification` decides.
    physics_checks: bool = False
    # A placement must stand on what the cameras saw (`manip.support`): forces at the seen contacts (other
    # objects' cloud points within `seen_contact_m` of it, its vertices within `seen_table_contact_m` of the
    # table), in friction cones, must carry its weight at its estimated centre of mass, also moved
    # `seen_com_margin_m` plus its height above the lowest contact times tan(`seen_tilt_deg`) along x and y.
    # An estimate's unseen parts (a bowl's inside, filled by its hulls) hold nothing up; a placement
    # settled onto one corner tips over; a tall one needs a wider base. Off: against the true objects it keeps
    # placements that stand 2-3 times as often as those that fall, but on a fresh scene set it planned fewer
    # scenes, 4x slower, and executed no more (docs/world_model.md)
    seen_support: bool = False
    seen_contact_m: float = 0.008
    seen_table_contact_m: float = 0.02
    seen_com_margin_m: float = 0.003
    seen_friction: float = 0.5
    seen_tilt_deg: float = 5.0
    # On the table, a placement only on the face the object was seen resting on (turned about z): its
    # estimate's other faces are guesses (the completion's vertical walls, the hull of a curved top); of
    # the certified table placements of two fresh scene sets, 10 % of those on the seen face fell for the
    # true objects, 82 % of the others. Off: it takes the turn-overs on the table away, and on a third
    # fresh set it planned fewer scenes and executed no more (docs/world_model.md)
    observed_face_only: bool = False
    observed_face_deg: float = 15.0

    def __post_init__(self):
        _require("world", shape=(self.shape in SHAPES, f"one of {', '.join(SHAPES)}, not {self.shape!r}"),
                 max_parts=(_count(self.max_parts, 1), "an integer >= 1"),
                 split_rise_m=(self.split_rise_m is None or _positive(self.split_rise_m), "None or a distance > 0 (m)"),
                 max_split_parts=(_count(self.max_split_parts, self.max_parts), "an integer >= max_parts"),
                 surface_tolerance_m=(math.isfinite(self.surface_tolerance_m) and self.surface_tolerance_m >= 0,
                                      "a distance >= 0 (m)"),
                 grip_tolerance_m=(math.isfinite(self.grip_tolerance_m) and self.grip_tolerance_m >= 0,
                                   "a distance >= 0 (m)"),
                 seen_contact_m=(_positive(self.seen_contact_m), "a positive distance (m)"),
                 seen_table_contact_m=(_positive(self.seen_table_contact_m), "a positive distance (m)"),
                 seen_com_margin_m=(math.isfinite(self.seen_com_margin_m) and self.seen_com_margin_m >= 0,
                                    "a distance >= 0 (m)"),
                 seen_friction=(_positive(self.seen_friction), "a positive friction coefficient"),
                 seen_tilt_deg=(math.isfinite(self.seen_tilt_deg) and 0 <= self.seen_tilt_deg < 90,
                                "an angle in [0, 90) degrees"),
                 observed_face_deg=(math.isfinite(self.observed_face_deg) and 0 < self.observed_face_deg < 90,
                                    "an angle in (0, 90) degrees"))

    def estimate_config(self) -> EstimateConfig:
        return EstimateConfig(shape=self.shape, max_parts=self.max_parts, split_rise_m=self.split_rise_m,
                              max_split_parts=self.max_split_parts)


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

    def __post_init__(self):
        _require("grasps", per_edge=(_count(self.per_edge, 1), "an integer >= 1"),
                 source=(self.source in GRASP_SOURCES, f"one of {GRASP_SOURCES}, not {self.source!r}"),
                 max_com_offset_m=(_positive(self.max_com_offset_m), "a positive distance (m)"),
                 fallback_com_offset_m=(self.fallback_com_offset_m is None or _positive(self.fallback_com_offset_m),
                                        "a positive distance (m) or null"),
                 fallback_table_clearance_m=(self.fallback_table_clearance_m is None
                                             or _positive(self.fallback_table_clearance_m),
                                             "a positive distance (m) or null"),
                 table_clearance_m=(self.table_clearance_m is None or _positive(self.table_clearance_m),
                                    "a positive distance (m) or null"),
                 min_approach_down=(-1.0 <= self.min_approach_down <= 1.0, "in [-1, 1]"))


@dataclass(frozen=True)
class CertificationConfig:
    enabled: bool = True  # physics in the planner: each placement checked before its edge is built (`certified`),
    # tilts, aimed picks; false: none (the paper's setting, the sampler's classifier the only judge)
    max_settle_shift_m: float = 0.05  # a placement that settles farther than this in physics is dropped
    recovery_tilt_deg: float = 3.0  # a placement must come back from this tilt (`BulletOracle.recovers`); 0: off
    drake_check_plans: bool = False  # a candidate plan's placements must also hold in Drake's physics (slow)
    drake_agreement: tuple[float, float] = (0.005, 5.0)  # m, deg: Drake's rest pose this close to the planned one

    def __post_init__(self):
        _require("certification", max_settle_shift_m=(_positive(self.max_settle_shift_m), "a positive distance (m)"),
                 recovery_tilt_deg=(math.isfinite(self.recovery_tilt_deg) and self.recovery_tilt_deg >= 0,
                                    "an angle >= 0 (deg; 0: off)"),
                 drake_agreement=(len(self.drake_agreement) == 2 and all(_positive(v) for v in self.drake_agreement),
                                  "[positive m, positive deg]"))


@dataclass(frozen=True)
class TurnOverConfig:
    faces: int = 10  # resting faces of an object's hull in its `TurnGraph`, at least this probable:
    face_probability: float = 0.001  # (a screwdriver lands on its end, the face linking its sides, in 1 of 120)
    views: int = 2  # faces on the way to the goal shown to the sampler (`views`)
    grasps: int = 16  # the target's picks: beyond the best `GraspConfig.per_edge`, this many that turn it
    yaws: int = 4  # turns about z_W at which a grasp is screened on each resting face

    def __post_init__(self):
        _require("turnover", faces=(_count(self.faces, 1), "an integer >= 1"),
                 face_probability=(0.0 <= self.face_probability <= 1.0, "in [0, 1]"),
                 views=(_count(self.views), "an integer >= 0"), grasps=(_count(self.grasps), "an integer >= 0"),
                 yaws=(_count(self.yaws, 1), "an integer >= 1"))


@dataclass(frozen=True)
class SupportGoalConfig:
    per_support: int = 4  # goals sought on each support where no face leads to a goal (`GoalSteering`); 0: off
    seed_grid: int = 3  # seeds for goals and the held target on supports: a grid x grid lattice (0: off)
    seed_yaws: int = 12  # ... each seed orientation turned about z_W this many times
    seed_proposals: int = 24  # the best-scored seeds kept per support

    def __post_init__(self):
        _require("goals", per_support=(_count(self.per_support), "an integer >= 0"),
                 seed_grid=(_count(self.seed_grid), "an integer >= 0"), seed_yaws=(_count(self.seed_yaws, 1),
                                                                                   "an integer >= 1"),
                 seed_proposals=(_count(self.seed_proposals), "an integer >= 0"))


@dataclass(frozen=True)
class MotionStepConfig:
    time_limit_s: float = 5.0  # RRT-Connect's time per transit or transfer motion

    def __post_init__(self):
        _require("motion", time_limit_s=(_positive(self.time_limit_s), "a positive time (s)"))


@dataclass(frozen=True)
class PlannerConfig:
    search: SearchConfig = field(default_factory=SearchConfig)
    placements: PlacementQueryConfig = field(default_factory=PlacementQueryConfig)
    grasps: GraspConfig = field(default_factory=GraspConfig)
    certification: CertificationConfig = field(default_factory=CertificationConfig)
    turnover: TurnOverConfig = field(default_factory=TurnOverConfig)
    goals: SupportGoalConfig = field(default_factory=SupportGoalConfig)
    motion: MotionStepConfig = field(default_factory=MotionStepConfig)
    world: WorldConfig = field(default_factory=WorldConfig)

    @staticmethod
    def from_yaml(path: str | Path) -> PlannerConfig:
        """From a YAML file of {section: {field: value}}; a ConfigError naming the file and the field."""
        path = Path(path)
        try:
            data = load_yaml(path.read_text())
        except OSError as err:
            raise ConfigError(f"{path}: cannot read the planner config ({err.strerror})") from None
        except yaml.YAMLError as err:
            raise ConfigError(f"{path}: not valid YAML ({yaml_problem(err)})") from None
        if data is not None and not isinstance(data, dict):
            raise ConfigError(f"{path}: expected a mapping of sections, e.g. 'search: {{max_depth: 2}}'")
        try:
            return PlannerConfig.from_dict(data or {})
        except ValueError as err:
            raise ConfigError(f"{path}: {err}") from None

    @staticmethod
    def from_dict(data: dict) -> PlannerConfig:
        """From nested mappings, {section: {field: value}} (a YAML file's contents)."""
        out = PlannerConfig()
        for section, values in (data or {}).items():
            if not isinstance(values, dict):
                raise ConfigError(f"planner config: section '{section}' must be a mapping of fields")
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
                raise ConfigError(f"planner option {item!r}: expected SECTION.FIELD=VALUE")
            out = out._with(section, name, yaml.safe_load(text), item)
        return out

    def _with(self, section: str, name: str, value, item: str) -> PlannerConfig:
        """This config with `section.name` set to `value`, checked against the field's type."""
        sub = getattr(self, section) if section in _SECTIONS else None
        if sub is None or name not in {f.name for f in dataclasses.fields(sub)}:
            raise ConfigError(f"planner option {item!r}: unknown field; one of {_field_names()}")
        value = _typed(value, typing.get_type_hints(type(sub))[name], item)
        return replace(self, **{section: replace(sub, **{name: value})})

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


_SECTIONS = tuple(f.name for f in dataclasses.fields(PlannerConfig))


def _field_names() -> list[str]:
    return [f"{s}.{f.name}" for s in _SECTIONS for f in dataclasses.fields(getattr(PlannerConfig(), s))]


def _typed(value, hint, item: str):
    """`value` (parsed YAML) as a value of the type `hint`, or a ConfigError naming `item`."""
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
    raise ConfigError(f"planner option {item!r}: must be of type {names}")


__all__ = ["CertificationConfig", "GraspConfig", "MotionStepConfig", "PlacementQueryConfig", "PlannerConfig",
           "SearchConfig", "SupportGoalConfig", "TurnOverConfig", "WorldConfig"]
