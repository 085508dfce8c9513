"""Collision-free, time-parameterised arm motions: OMPL RRT-Connect, shortcutting, Drake Toppra.

`plan_motion` plans in the `CollisionWorld`'s current state (arrangement, finger opening, held
object); `plan_transit` (empty hand, fingers open) and `plan_transfer` (object in hand) set that
state for the call. Steps:

1. Start and goal must lie in the planning joint box (`kinematics.PLANNING_Q_LOWER/UPPER`: every
   joint in [-pi, pi], the shoulder lift in [-pi, 0]) and be collision-free.
2. OMPL RRT-Connect in that box, the Drake checker as state validity test, motions checked every
   `validity_resolution_rad` (L2 in joint space); then OMPL's `PathSimplifier` (shortcutting,
   vertex reduction, B-spline smoothing, all collision-checked).
3. Timing: a C2 cubic spline through the waypoints (arc length as path parameter, at rest at both
   ends; continuous second derivatives keep the accelerations continuous between Toppra's grid
   points) is timed by Drake's `Toppra` within the joint velocity limit (the UR5 manual's pi rad/s)
   and an acceleration limit, both scaled by `toppra_limit_fraction` because Toppra enforces them at
   grid points only.
4. Re-check: the returned trajectory itself is sampled in time so that, by `CollisionWorld.sweep_radii`,
   no point of the robot or the held object moves more than `recheck_step_m` (1 mm) between samples;
   every sample must be collision-free (`CollisionWorld.first_collision_certified`: each sample is
   either checked or certified free by the clearance measured at an earlier one) and within the
   joint box, and velocities and accelerations within the full limits. If the smooth curve fails,
   the waypoints are densified (the curve then hugs the checked polyline) and it is retried; last,
   the polyline itself is timed rest-to-rest, segment by segment, and if that fails too RRT-Connect
   plans again with a finer motion check. A trajectory that fails is never returned.
"""

from __future__ import annotations

import enum
import functools
import time
import zlib
from dataclasses import dataclass, field, replace

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou
from pydrake.multibody.optimization import CalcGridPointsOptions, Toppra
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant
from pydrake.trajectories import CompositeTrajectory, PathParameterizedTrajectory, PiecewisePolynomial, Trajectory

from regrasp_tamp.gripper import GRIPPER_MAX_OPENING_M
from regrasp_tamp.manip.collision import DEFAULT_STEP_M, CollisionWorld, HeldObject
from regrasp_tamp.manip.kinematics import PLANNING_Q_LOWER, PLANNING_Q_UPPER, ArmIK, IkFailure
from regrasp_tamp.paths import CACHE_PACKAGE, cache_dir
from regrasp_tamp.sim.robot import JOINT_VELOCITY_LIMIT_RAD_S, ur5_model

ou.setLogLevel(ou.LOG_WARN)
OMPL_SEED = 2021


def _seed_ompl(q_start: np.ndarray, q_goal: np.ndarray, resolution_rad: float) -> None:
    """Seed OMPL's generator (its samplers draw their seeds from it) from the query itself, so that
    the same query plans the same path whatever was planned before in the process."""
    key = np.concatenate([q_start, q_goal, [resolution_rad]]).round(9).tobytes()
    ou.setLogLevel(ou.LOG_NONE)  # OMPL warns that a reseed after the first draw is not its own determinism
    ou.RNG.setSeed(zlib.crc32(key, OMPL_SEED) or OMPL_SEED)
    ou.setLogLevel(ou.LOG_WARN)


class MotionFailure(enum.Enum):
    UNREACHABLE = "unreachable"  # a configuration outside the planning box, or no IK for a goal pose
    START_IN_COLLISION = "start_in_collision"
    GOAL_IN_COLLISION = "goal_in_collision"
    TIMED_OUT = "timed_out"  # RRT-Connect found no path in the time allowed
    TIMING_FAILED = "timing_failed"  # Toppra found no time parameterisation
    RECHECK_FAILED = "recheck_failed"  # every candidate trajectory failed the dense re-check


@dataclass(frozen=True)
class MotionConfig:
    planning_time_s: float = 5.0
    simplify_time_s: float = 0.2
    validity_resolution_rad: float = 0.05  # OMPL's motion checks; attempt k uses this / 4^(k - 1)
    recheck_step_m: float = DEFAULT_STEP_M
    velocity_limit_rad_s: float = JOINT_VELOCITY_LIMIT_RAD_S
    acceleration_limit_rad_s2: float = 3.0  # not in the UR5 manual; a moderate value
    toppra_limit_fraction: float = 0.95
    # Carrying an object held by friction alone: at full speed a long tool is flung out of the fingers.
    carry_velocity_limit_rad_s: float = 1.0
    carry_acceleration_limit_rad_s2: float = 1.0
    carry_clearance_m: float = 0.02  # transfers: palm and held object this far from the environment
    max_refinements: int = 2  # densifications of the smooth curve before the rest-to-rest polyline
    max_attempts: int = 2  # plans (each finer) when even the polyline fails the re-check

    def carrying(self) -> MotionConfig:
        """These settings with the carrying limits as the velocity and acceleration limits."""
        return replace(self, velocity_limit_rad_s=self.carry_velocity_limit_rad_s,
                       acceleration_limit_rad_s2=self.carry_acceleration_limit_rad_s2)


@dataclass(frozen=True)
class Recheck:
    """Outcome of the dense re-check of one trajectory."""

    ok: bool
    num_samples: int
    max_step_m: float  # bound on any robot point's displacement between consecutive samples
    max_velocity_ratio: float  # max |qdot| over the limit
    max_acceleration_ratio: float
    first_collision_time_s: float | None
    message: str


@dataclass(frozen=True)
class MotionPlan:
    """A checked trajectory q(t) (6 joints) from start to goal, or a failure with its reason."""

    failure: MotionFailure | None
    message: str
    trajectory: Trajectory | None = field(default=None, repr=False)
    waypoints: np.ndarray | None = field(default=None, repr=False)  # simplified RRT-Connect path (K, 6)
    duration_s: float = float("nan")
    smooth: bool = False  # False: the waypoint polyline, timed rest-to-rest per segment
    planning_time_s: float = 0.0
    timing_time_s: float = 0.0
    recheck_time_s: float = 0.0
    recheck: Recheck | None = None
    attempts: int = 0

    @property
    def success(self) -> bool:
        return self.failure is None

    def sample(self, dt: float = 0.01) -> tuple[np.ndarray, np.ndarray]:
        """(times (N,), configurations (N, 6)) every dt seconds, the end included."""
        if self.trajectory is None:
            raise ValueError(f"no trajectory: {self.message}")
        times = np.append(np.arange(0.0, self.duration_s, dt), self.duration_s)
        return times, self.trajectory.vector_values(times).T


@functools.cache
def _timing_plant() -> MultibodyPlant:
    """The bare UR5 (6 positions, no geometry): Toppra rejects plants with floating bodies."""
    plant = MultibodyPlant(0.0)
    parser = Parser(plant)
    parser.package_map().Add(CACHE_PACKAGE, str(cache_dir()))
    parser.AddModels(str(ur5_model().urdf_path))
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link"))
    plant.Finalize()
    return plant


def _toppra(path: Trajectory, config: MotionConfig) -> PiecewisePolynomial | None:
    v = config.velocity_limit_rad_s * config.toppra_limit_fraction * np.ones(6)
    a = config.acceleration_limit_rad_s2 * config.toppra_limit_fraction * np.ones(6)
    options = CalcGridPointsOptions()
    options.max_seg_length = 0.02
    toppra = Toppra(path, _timing_plant(), Toppra.CalcGridPoints(path, options))
    toppra.AddJointVelocityLimit(-v, v)
    toppra.AddJointAccelerationLimit(-a, a)
    return toppra.SolvePathParameterization()


def _arc_breaks(waypoints: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(waypoints, axis=0), axis=1))])


def time_parameterize(waypoints: np.ndarray, config: MotionConfig | None = None,
                      smooth: bool = True) -> Trajectory | None:
    """Toppra timing of a joint path (K, 6): through a smooth curve, or rest-to-rest along segments."""
    config = config or MotionConfig()
    waypoints = np.asarray(waypoints, float)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(waypoints, axis=0), axis=1) > 1e-9])
    waypoints = waypoints[keep]
    if len(waypoints) < 2:  # nowhere to go: hold still for a millisecond
        return PiecewisePolynomial.FirstOrderHold([0.0, 1e-3], np.stack([waypoints[0], waypoints[0]], axis=1))
    if smooth:
        if len(waypoints) == 2:
            waypoints = _densify(waypoints)  # the spline needs 3 points; it stays on the line
        path = PiecewisePolynomial.CubicWithContinuousSecondDerivatives(_arc_breaks(waypoints), waypoints.T,
                                                                         np.zeros(6), np.zeros(6))
        s_of_t = _toppra(path, config)
        return None if s_of_t is None else PathParameterizedTrajectory(path, s_of_t)
    pieces, t0 = [], 0.0
    for a, b in zip(waypoints[:-1], waypoints[1:]):
        path = PiecewisePolynomial.FirstOrderHold([0.0, float(np.linalg.norm(b - a))], np.stack([a, b], axis=1))
        s_of_t = _toppra(path, config)
        if s_of_t is None:
            return None
        s_of_t.shiftRight(t0)
        pieces.append(PathParameterizedTrajectory(path, s_of_t))
        t0 = s_of_t.end_time()
    return pieces[0] if len(pieces) == 1 else CompositeTrajectory(pieces)


def recheck_trajectory(world: CollisionWorld, trajectory: Trajectory, config: MotionConfig | None = None) -> Recheck:
    """Dense collision, joint-box, velocity and acceleration check of q(t) in the world's current state."""
    config = config or MotionConfig()
    radii, step = world.sweep_radii(), config.recheck_step_m
    t0, t1 = trajectory.start_time(), trajectory.end_time()
    if not np.isfinite(t1 - t0):  # Toppra can return an unbounded parameterisation
        return Recheck(False, 0, float("inf"), float("inf"), float("inf"), None,
                       f"trajectory duration is not finite ({t1 - t0})")
    times = np.linspace(t0, t1, max(2, int((t1 - t0) / 0.01) + 1))
    qs = trajectory.vector_values(times).T
    for _ in range(4):
        steps = np.abs(np.diff(qs, axis=0)) @ radii
        if len(steps) == 0 or steps.max() <= step:
            break
        counts = np.maximum(1, np.ceil(steps / step * 1.25)).astype(int)
        times = np.concatenate([np.linspace(a, b, n, endpoint=False) for a, b, n in zip(times[:-1], times[1:], counts)]
                               + [[t1]])
        qs = trajectory.vector_values(times).T
    steps = np.abs(np.diff(qs, axis=0)) @ radii
    max_step = float(steps.max()) if len(steps) else 0.0
    v = np.abs(trajectory.MakeDerivative(1).vector_values(times)).max() / config.velocity_limit_rad_s
    a = np.abs(trajectory.MakeDerivative(2).vector_values(times)).max() / config.acceleration_limit_rad_s2
    in_box = np.all((qs >= PLANNING_Q_LOWER - 1e-9) & (qs <= PLANNING_Q_UPPER + 1e-9))
    bad = world.first_collision_certified(qs)
    first = None if bad is None else float(times[bad])
    problems = []
    if max_step > step * (1 + 1e-6):
        problems.append(f"samples {max_step * 1000:.2f} mm apart")
    if not in_box:
        problems.append("leaves the planning joint box")
    if v > 1.0 + 1e-6 or a > 1.0 + 1e-6:
        problems.append(f"exceeds the limits (velocity x{v:.3f}, acceleration x{a:.3f})")
    if first is not None:
        problems.append(f"collides at t = {first:.3f} s: {world.describe_collision(qs[bad])}")
    return Recheck(not problems, len(qs), max_step, float(v), float(a), first, "; ".join(problems) or "ok")


def _ompl_path(world: CollisionWorld, q_start: np.ndarray, q_goal: np.ndarray, config: MotionConfig,
               resolution_rad: float) -> tuple[np.ndarray | None, float]:
    """RRT-Connect + PathSimplifier in the planning box; (waypoints or None, seconds)."""
    start_time = time.perf_counter()
    space = ob.RealVectorStateSpace(6)
    bounds = ob.RealVectorBounds(6)
    for i in range(6):
        bounds.setLow(i, float(PLANNING_Q_LOWER[i]))
        bounds.setHigh(i, float(PLANNING_Q_UPPER[i]))
    space.setBounds(bounds)
    setup = og.SimpleSetup(space)
    setup.setStateValidityChecker(lambda state: world.is_collision_free(np.array([state[i] for i in range(6)])))
    info = setup.getSpaceInformation()
    info.setStateValidityCheckingResolution(resolution_rad / space.getMaximumExtent())
    start, goal = space.allocState(), space.allocState()
    for i in range(6):
        start[i], goal[i] = float(q_start[i]), float(q_goal[i])
    setup.setStartAndGoalStates(start, goal)
    _seed_ompl(q_start, q_goal, resolution_rad)
    setup.setPlanner(og.RRTConnect(info))
    setup.solve(config.planning_time_s)
    if not setup.haveExactSolutionPath():
        return None, time.perf_counter() - start_time
    path = setup.getSolutionPath()
    og.PathSimplifier(info).simplify(path, config.simplify_time_s)
    waypoints = np.array([[path.getState(k)[i] for i in range(6)] for k in range(path.getStateCount())])
    waypoints[0], waypoints[-1] = q_start, q_goal
    return waypoints, time.perf_counter() - start_time


def _densify(waypoints: np.ndarray) -> np.ndarray:
    """The waypoints with the midpoint of every segment added."""
    out = np.empty((2 * len(waypoints) - 1, 6))
    out[0::2], out[1::2] = waypoints, 0.5 * (waypoints[:-1] + waypoints[1:])
    return out


def plan_motion(world: CollisionWorld, q_start: np.ndarray, q_goal: np.ndarray,
                config: MotionConfig | None = None) -> MotionPlan:
    """A re-checked trajectory from q_start to q_goal in the world's current state."""
    config = config or MotionConfig()
    q_start, q_goal = np.asarray(q_start, float), np.asarray(q_goal, float)
    for name, q in (("start", q_start), ("goal", q_goal)):
        if q.shape != (6,) or np.any(q < PLANNING_Q_LOWER - 1e-9) or np.any(q > PLANNING_Q_UPPER + 1e-9):
            return MotionPlan(MotionFailure.UNREACHABLE, f"{name} {np.round(q, 3).tolist()} is outside the planning "
                                                         "joint box")
    if not world.is_collision_free(q_start):
        return MotionPlan(MotionFailure.START_IN_COLLISION, f"start in collision: {world.describe_collision(q_start)}")
    if not world.is_collision_free(q_goal):
        return MotionPlan(MotionFailure.GOAL_IN_COLLISION, f"goal in collision: {world.describe_collision(q_goal)}")
    planning = timing = rechecking = 0.0
    last = None
    if np.allclose(q_start, q_goal, rtol=0.0, atol=1e-9):
        trajectory = time_parameterize(q_start[None, :], config)
        return MotionPlan(None, "already at the goal", trajectory, q_start[None, :], trajectory.end_time(), False,
                          recheck=recheck_trajectory(world, trajectory, config))
    for attempt in range(1, config.max_attempts + 1):
        resolution = config.validity_resolution_rad / 4.0 ** (attempt - 1)
        waypoints, seconds = _ompl_path(world, q_start, q_goal, config, resolution)
        planning += seconds
        if waypoints is None:
            return MotionPlan(MotionFailure.TIMED_OUT, f"RRT-Connect found no path in {config.planning_time_s:.1f} s",
                              planning_time_s=planning, attempts=attempt)
        candidates = [(waypoints, True)]
        for _ in range(config.max_refinements):
            candidates.append((_densify(candidates[-1][0]), True))
        candidates.append((waypoints, False))
        for points, smooth in candidates:
            t = time.perf_counter()
            trajectory = time_parameterize(points, config, smooth)
            timing += time.perf_counter() - t
            if trajectory is None:
                last = (MotionFailure.TIMING_FAILED, "Toppra found no time parameterisation")
                continue
            t = time.perf_counter()
            check = recheck_trajectory(world, trajectory, config)
            rechecking += time.perf_counter() - t
            if check.ok:
                duration = trajectory.end_time() - trajectory.start_time()
                return MotionPlan(None, "planned", trajectory, waypoints, duration, smooth, planning, timing,
                                  rechecking, check, attempt)
            last = (MotionFailure.RECHECK_FAILED, f"dense re-check failed: {check.message}")
    failure, message = last
    return MotionPlan(failure, message, planning_time_s=planning, timing_time_s=timing, recheck_time_s=rechecking,
                      attempts=config.max_attempts)


def plan_transit(world: CollisionWorld, q_start: np.ndarray, q_goal: np.ndarray, *,
                 gripper_opening_m: float = GRIPPER_MAX_OPENING_M, config: MotionConfig | None = None) -> MotionPlan:
    """Empty-hand motion with the fingers at `gripper_opening_m` (fully open by default)."""
    with world.scoped():
        world.set_held(None)
        world.set_gripper_opening(gripper_opening_m)
        return plan_motion(world, q_start, q_goal, config)


def plan_transfer(world: CollisionWorld, q_start: np.ndarray, q_goal: np.ndarray, held: HeldObject, *,
                  config: MotionConfig | None = None) -> MotionPlan:
    """Motion holding `held` (attached to the gripper, fingers at its grasp width)."""
    with world.scoped():
        world.set_held(held)
        return plan_motion(world, q_start, q_goal, config)


def plan_to_pose(world: CollisionWorld, ik: ArmIK, q_start: np.ndarray, X_WG: np.ndarray,
                 config: MotionConfig | None = None) -> MotionPlan:
    """Plan to an arm configuration putting G at X_WG (IK nearest q_start's branch)."""
    result = ik.solve(X_WG, q_ref=q_start)
    if not result.success:
        unreachable = result.failure is IkFailure.UNREACHABLE
        failure = MotionFailure.UNREACHABLE if unreachable else MotionFailure.GOAL_IN_COLLISION
        return MotionPlan(failure, f"goal pose: {result.message}")
    return plan_motion(world, q_start, result.q, config)
