"""The stability protocol shared by the physics engines: its thresholds, trial dynamics and verdicts.

Protocol (the paper's released evaluation, with a simulated-time limit instead of wall-clock time):
the support is dynamic and settled on the ground first; the object starts at the queried pose
X_SO (object frame O in the settled support frame S), raised 1 cm; an initial penetration deeper
than `penetration_tol_m` fails; the world is simulated until the object's linear speed is below
0.005 m/s and its angular speed below 0.1 rad/s, or `max_sim_time_s` of simulated time passes.
Unstable if the object moved more than 3 cm or turned more than 30 deg, or the support moved more
than 2 cm or turned more than 10 deg; a pose that ends on the ground instead of the support is not
a placement on the support.

Two engines implement it: PyBullet (`physics.bullet`: fast; labels the dataset) and Drake
hydroelastic (`physics.drake`: the engine the robot executes in). `benchmarks/bench_oracle.py`
measures how often their verdicts agree.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from regrasp_tamp.placement.data import GROUND, REASONS

__all__ = ["GROUND", "NOMINAL", "REASONS", "Dynamics", "OracleConfig", "StabilityResult", "pose_change", "verdict"]

RAISE_M = 0.01
TILT_AXES = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]])  # `recovers`, in W


@dataclass(frozen=True)
class OracleConfig:
    raise_m: float = RAISE_M
    penetration_tol_m: float = 0.002
    max_sim_time_s: float = 3.0
    min_sim_time_s: float = 0.1
    settle_linear_m_s: float = 0.005
    settle_angular_rad_s: float = 0.1
    settled_steps: int = 10
    max_object_translation_m: float = 0.03
    max_object_rotation_deg: float = 30.0
    max_support_translation_m: float = 0.02
    max_support_rotation_deg: float = 10.0
    time_step_s: float = 1.0 / 240.0
    friction: float = 0.5
    spinning_friction: float = 0.001
    rolling_friction: float = 0.0001


@dataclass(frozen=True)
class Dynamics:
    """Physical parameters of one trial (nominal unless randomised)."""

    mass_scale: float = 1.0
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.81)
    friction: float | None = None  # None: the config's nominal values
    spinning_friction: float | None = None
    rolling_friction: float | None = None

    @staticmethod
    def randomised(rng: np.random.Generator, config: OracleConfig = OracleConfig()) -> Dynamics:
        """The paper's randomisation: mass x U[0.9, 1.1], gravity (+-0.1, +-0.1, -9.81 +- 0.1),
        friction U[0.3, 0.7]. PyBullet's spinning and rolling coefficients are lengths, not
        ratios: they get the same U[0.3, 0.7] factor relative to their nominal values, since 0.5
        itself would stop any rolling."""
        factor = rng.uniform(0.3, 0.7, 2) / 0.5
        return Dynamics(
            mass_scale=float(rng.uniform(0.9, 1.1)),
            gravity=(float(rng.uniform(-0.1, 0.1)), float(rng.uniform(-0.1, 0.1)),
                     float(-9.81 + rng.uniform(-0.1, 0.1))),
            friction=float(rng.uniform(0.3, 0.7)),
            spinning_friction=float(config.spinning_friction * factor[0]),
            rolling_friction=float(config.rolling_friction * factor[1]),
        )


NOMINAL = Dynamics()


@dataclass(frozen=True, eq=False)
class StabilityResult:
    """The oracle's verdict. Poses are in the settled support frame S (the world for the ground)."""

    stable: bool
    reason: str
    X_SO_rest: np.ndarray = field(repr=False)
    contacts_S: np.ndarray = field(repr=False)  # (k, 3) object-support contact points on the support
    object_translation_m: float
    object_rotation_deg: float
    support_translation_m: float
    support_rotation_deg: float
    sim_time_s: float

    def to_dict(self) -> dict:
        return {
            "stable": self.stable,
            "reason": self.reason,
            "X_SO_rest": np.round(self.X_SO_rest, 6).tolist(),
            "num_contacts": len(self.contacts_S),
            "object_translation_m": round(self.object_translation_m, 5),
            "object_rotation_deg": round(self.object_rotation_deg, 3),
            "support_translation_m": round(self.support_translation_m, 5),
            "support_rotation_deg": round(self.support_rotation_deg, 3),
            "sim_time_s": round(self.sim_time_s, 3),
        }


def pose_change(X_a: np.ndarray, X_b: np.ndarray) -> tuple[float, float]:
    """Translation (m) and rotation angle (deg) between two poses."""
    dR = X_a[:3, :3].T @ X_b[:3, :3]
    angle = np.degrees(np.arccos(np.clip((np.trace(dR) - 1.0) / 2.0, -1.0, 1.0)))
    return float(np.linalg.norm(X_b[:3, 3] - X_a[:3, 3])), float(angle)


def verdict(config: OracleConfig, X_WO_target: np.ndarray, X_WO_rest: np.ndarray, X_WS_start: np.ndarray,
            X_WS_rest: np.ndarray, touches_support: bool, touches_ground: bool, settled: bool,
            has_support: bool) -> tuple[bool, str, float, float, float, float]:
    """Apply the protocol's thresholds to a finished trial (shared by both engines)."""
    dp, dth = pose_change(X_WO_target, X_WO_rest)
    sp, sth = pose_change(X_WS_start, X_WS_rest) if has_support else (0.0, 0.0)
    if has_support and (sp > config.max_support_translation_m or sth > config.max_support_rotation_deg):
        reason = "support_moved"
    elif has_support and touches_ground and not touches_support:
        reason = "fell_off"
    elif dp > config.max_object_translation_m or dth > config.max_object_rotation_deg:
        if dth > config.max_object_rotation_deg:
            reason = "toppled"
        elif X_WO_target[2, 3] - X_WO_rest[2, 3] > config.max_object_translation_m:
            reason = "floating"
        else:
            reason = "slid"
    elif not settled:
        reason = "not_settled"
    else:
        reason = "stable"
    return reason == "stable", reason, dp, dth, sp, sth
