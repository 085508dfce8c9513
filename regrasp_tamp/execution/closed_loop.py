"""Closed-loop execution: when a step drifts in physics, re-aim the next pick or place, or re-plan.

    run = execute_closed_loop(plan, scene, sampler=sampler)

The plan is executed (`execution.execute`) until a placement goes off plan by more than
`REAIM_TOL` (2 mm / 2 deg: a pick whose fingers close off centre pushes a light object over, most
of all one resting on a rim), or a pick leaves its object in the hand more than `REGRIP_TOL`
(5 mm / 5 deg) off the planned grasp (the object turns as the fingers close on it), or a step
pushes another object. The simulation's state there (every resting object's pose, the held
object's grasp after a pick, the arm's joint angles) becomes a new scene. Then, in this order:

1. *Re-aim*: after a place, the next pick (`reaimed`), with its planned grasp, at where its object
   really is (a new grasping operation and motion); its lift goes on, object in hand, to the
   planned lift. After a pick, the next place (`reaimed_place`), at its planned placement, with
   the grasp the object is really held with (a new placement operation and transfer). Either way
   the plan's later steps run unchanged (the objects where and as they assume).
2. If that fails and the drift is beyond the target grasp's own tolerance (5 mm / 5 deg, or a
   support was pushed): *re-plan* from the state (the planner perceives it through the scene's
   cameras), with the same target and target grasp; at most `max_replans` times.
3. Otherwise, or when the re-plan finds nothing, the plan's remaining steps run as they are (after
   a drift of a centimetre or two the fingers may still close on the object and centre it).

The run succeeds when the last segment ends with the target grasp.

Where the state comes from: with `knowledge="models"` from the simulator (a perfect pose tracker
is assumed). With `knowledge="perceived"` (the default) the run stops after every step and looks
again (`reperception.look_again`): the cameras' new view, each object's pose tracked by ICP from its
last view, the held object's grasp from its tracked pose and the hand; drift is judged on that, and
re-aims are made on shapes estimated from the new view (`world.perceive_scene`), checked with the
planner's tolerances for estimates (`WorldConfig.surface_tolerance_m`, `grip_tolerance_m`), re-plans
from it. A step that loses its object (a pick that lifts nothing, a slip) then stops the segment too
(`ExecutionConfig.stop_on_loss` off): the hand is empty if its fingers closed on nothing; the run
re-plans from what it sees, and ends there only when no re-plan is left or it finds nothing.
The simulator's state is then only the world the next segment's physics runs in.
"""

from __future__ import annotations

import dataclasses
import logging
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from regrasp_tamp.execution.open_loop import Execution, ExecutionConfig, StepRecord, execute, still_configuration
from regrasp_tamp.execution.reperception import Look, first_look, look_again, seen_drift
from regrasp_tamp.manip.collision import CollisionWorld
from regrasp_tamp.manip.operations import OperationChecker, OperationConfig
from regrasp_tamp.object_model import ObjectModel
from regrasp_tamp.plan import Plan, Step
from regrasp_tamp.planner import PlannerConfig, solve_regrasp
from regrasp_tamp.planner.config import WorldConfig
from regrasp_tamp.planner.motion_steps import MotionSteps
from regrasp_tamp.planner.streams import StageTimer
from regrasp_tamp.scene import Scene, SceneError
from regrasp_tamp.sim.perception import observe_scene
from regrasp_tamp.world import perceive_scene

log = logging.getLogger(__name__)

REAIM_TOL = (0.002, 2.0)  # m, deg: a placement this far off plan gets its next pick re-aimed
REGRIP_TOL = (0.005, 5.0)  # m, deg: an object held this far off its planned grasp gets its next place re-aimed
PLACE_DWELL_S = 1.0  # the arm waits this long after each place, so a drifted state is measured at rest
MAX_SEGMENTS = 12  # a bound on stops; each re-aim is one pick further along, so plans never reach it


@dataclass(frozen=True)
class ClosedLoopExecution:
    """Every (plan, execution) segment run, how each segment's plan came about ("planned",
    "re-aimed", "re-planned", "continued"), and the outcome of the last."""

    success: bool
    reason: str
    segments: tuple[tuple[Plan, Execution], ...]
    origins: tuple[str, ...] = ()

    @property
    def replans(self) -> int:
        return self.origins.count("re-planned")

    @property
    def reaims(self) -> int:
        return self.origins.count("re-aimed")

    def summary_lines(self) -> list[str]:
        head = "executed" if self.success else f"execution failed: {self.reason}"
        lines = [f"{head} ({self.reaims} re-aimed picks or places, {self.replans} re-plans)"]
        for k, ((plan, run), origin) in enumerate(zip(self.segments, self.origins)):
            lines.append(f" segment {k + 1} ({origin}): {len(plan.steps)} steps, {len(run.steps)} run"
                         + (f", drifted: {run.reason}" if run.drifted else ""))
        return lines


def scene_at_state(scene: Scene, run: Execution, index: int) -> Scene:
    """`scene` with every object where `run` left it (resting, or, after a pick, the picked object
    in the hand with the grasp it is really held with) and the robot starting at the arm
    configuration it ended in."""
    held = run.steps[-1].object_name if run.final_held is not None else None
    objects = tuple(dataclasses.replace(o, X_WO=None, grasp=run.final_held, settle=False) if o.name == held
                    else dataclasses.replace(o, X_WO=run.final_X_WO[o.name], grasp=None, settle=False)
                    for o in scene.objects)  # the same objects (library or own), where they really are
    return dataclasses.replace(scene, objects=objects, q0=tuple(float(q) for q in run.final_q),
                               source=f"{scene.source} (state after segment {index})")


def _checker(scene: Scene, models: Mapping[str, ObjectModel] | None,
             estimates: WorldConfig | None) -> tuple[CollisionWorld, OperationChecker]:
    """The collision world and operation checker of `scene`; with `estimates` (the models are
    estimated), with the planner's tolerances for them (`RegraspSearch`)."""
    if estimates is None:
        world = CollisionWorld(scene, models)
        return world, OperationChecker(world)
    world = CollisionWorld(scene, models, object_padding_m=-estimates.surface_tolerance_m)
    return world, OperationChecker(world, config=OperationConfig(grip_tolerance_m=estimates.grip_tolerance_m))


def reaimed(steps: tuple[Step, ...], scene: Scene, motion_time_limit_s: float = 5.0,
            models: Mapping[str, ObjectModel] | None = None,
            estimates: WorldConfig | None = None) -> tuple[Step, ...] | None:
    """`steps` (the rest of a plan, a pick first) with that pick re-aimed at its object's pose in
    `scene` (the real state): the same grasp X_OG, a new grasping operation and transit from
    `scene.q0`, and, if steps follow, a carrying motion from the new lift to the planned one.
    None if the grasp is not valid there, would swap the fingers (the later steps hold the object
    as planned), or a motion fails. `models`: the objects' (default the true ones); `estimates`:
    the planner's world config when they are estimates, whose tolerances the checks then take."""
    pick, later = steps[0], steps[1:]
    world, checker = _checker(scene, models, estimates)
    poses = {o.name: o.X_WO for o in scene.objects}
    world.set_arrangement(poses)
    q_lift = pick.trajectory.q[-1]
    op = checker.check_grasp(pick.object_name, pick.grasp, X_WO=poses[pick.object_name],
                             q_ref=still_configuration(pick))
    if not op.success or (later and op.grasp is not pick.grasp):
        return None
    motion = MotionSteps(world, checker, StageTimer(), motion_time_limit_s)
    step = motion.pick_step(np.asarray(scene.q0, float), op, poses, q_rejoin=q_lift if later else None)
    return None if step is None else (step, *later)


def reaimed_place(steps: tuple[Step, ...], scene: Scene, motion_time_limit_s: float = 5.0,
                  models: Mapping[str, ObjectModel] | None = None,
                  estimates: WorldConfig | None = None) -> tuple[Step, ...] | None:
    """`steps` (the rest of a plan, a place first) with that place re-aimed for the grasp its
    object is really held with in `scene`: the same placement X_WO (so the later steps find the
    object where they assume), a new placement operation and transfer from `scene.q0`. None if
    the placement is not valid with that grasp or the transfer fails. `models`, `estimates`: as
    for `reaimed`."""
    place, later = steps[0], steps[1:]
    held = scene.held_object
    world, checker = _checker(scene, models, estimates)
    poses = {o.name: o.X_WO for o in scene.objects if not o.in_gripper}
    world.set_arrangement(poses)
    op = checker.check_place(held.name, held.grasp, place.X_WO, q_ref=still_configuration(place))
    if not op.success:
        return None
    motion = MotionSteps(world, checker, StageTimer(), motion_time_limit_s)
    step = motion.place_step(np.asarray(scene.q0, float), op, held.grasp, poses, place.support)
    return None if step is None else (step, *later)


def _beyond(record: StepRecord, config: ExecutionConfig) -> bool:
    """Whether a step went off plan by more than the final grasp's tolerance (a placement's pose,
    a picked object's pose in the hand), or pushed another object by more than the disturbance
    tolerance."""
    pushed = any(d_m > config.disturbance_tol_m or d_deg > config.disturbance_tol_deg for _, d_m, d_deg in record.moved)
    if record.kind == "pick":
        off_m, off_deg = record.grasp_off_m, record.grasp_off_deg
    else:
        off_m, off_deg = record.position_error_m, record.rotation_error_deg
    return pushed or off_m > config.grasp_tol_m or off_deg > config.grasp_tol_deg


def execute_closed_loop(plan: Plan, scene: Scene, *, sampler=None, max_replans: int = 2, reaim: bool = True,
                        time_limit: float = 30.0, seed: int = 0, planner: PlannerConfig | None = None,
                        config: ExecutionConfig | None = None, knowledge: str = "perceived") -> ClosedLoopExecution:
    """Run `plan`, re-aiming picks after placements that drift more than `REAIM_TOL` and re-planning
    (with `sampler`, `time_limit` per re-plan) when that fails after a larger drift. Without
    `reaim`, the run stops only for the larger drifts and re-plans; with `max_replans=0` too, it is
    the open-loop run. `knowledge`: the re-plans' (`solve_regrasp`); with "perceived" the run stops
    after every step and looks again (`reperception`): drift, re-aims and re-plans are judged and
    made from what the cameras see, not from the simulator's state."""
    config = config or ExecutionConfig()
    planner = planner or PlannerConfig()
    perceiving = knowledge == "perceived"
    stop_m, stop_deg = REAIM_TOL if reaim else (config.grasp_tol_m, config.grasp_tol_deg)
    watchful = dataclasses.replace(config, placement_tol_m=min(config.placement_tol_m, stop_m),
                                   placement_tol_deg=min(config.placement_tol_deg, stop_deg),
                                   grasp_drift_tol_m=min(config.grasp_drift_tol_m, REGRIP_TOL[0]),
                                   grasp_drift_tol_deg=min(config.grasp_drift_tol_deg, REGRIP_TOL[1]),
                                   place_dwell_s=max(config.place_dwell_s, PLACE_DWELL_S),
                                   stop_on_loss=config.stop_on_loss and not perceiving)
    look = first_look(scene) if perceiving else None
    segments: list[tuple[Plan, Execution]] = []
    origins, origin = [], "planned"
    while True:
        last = len(segments) + 1 == MAX_SEGMENTS or (not reaim and origins.count("re-planned") >= max_replans)
        run = execute(plan, scene, seed=seed, config=dataclasses.replace(  # after a stop, `scene` is a simulated state
            watchful, stop_on_drift=not last, stop_after_each_step=perceiving and not last, check_scene=not segments))
        segments.append((plan, run))
        origins.append(origin)

        def outcome(success: bool, reason: str) -> ClosedLoopExecution:
            return ClosedLoopExecution(success, reason, tuple(segments), tuple(origins))

        if not run.drifted:
            return outcome(run.success, run.reason)
        done, rest = plan.steps[:len(run.steps)], plan.steps[len(run.steps):]
        why = run.reason or f"step {done[-1].describe()}"
        lost = not run.steps[-1].in_hand  # a pick that lifted nothing, an object that slipped: re-plan
        try:
            scene = scene_at_state(scene, run, len(segments))  # the world, for the next segment's physics
            if perceiving:
                previous = look
                look = look_again(scene, previous, done, None if run.final_held is None else run.final_held.width)
                off_m, off_deg, pushed_m, pushed_deg = seen_drift(look, previous, done)
                tol = REGRIP_TOL if done[-1].kind == "pick" else REAIM_TOL
                pushed = pushed_m > config.disturbance_tol_m or pushed_deg > config.disturbance_tol_deg
                if off_m <= tol[0] and off_deg <= tol[1] and not pushed and not lost:
                    plan, origin = dataclasses.replace(plan, steps=rest), "continued"
                    continue
                beyond = lost or pushed or off_m > config.grasp_tol_m or off_deg > config.grasp_tol_deg
                steps = _reaimed_as_seen(rest, look, planner) if reaim and not lost else None
            else:
                beyond = _beyond(run.steps[-1], config)
                steps = None if not reaim else (reaimed if rest[0].kind == "pick" else reaimed_place)(rest, scene)
        except (SceneError, ValueError) as err:  # PerceptionError is a ValueError
            return outcome(False, f"after '{why}', the state could not be re-planned from: {err}")
        if steps is not None:
            plan, origin = dataclasses.replace(plan, steps=steps), "re-aimed"
            continue
        if origins.count("re-planned") >= max_replans or not beyond:
            if lost:
                return outcome(False, why)
            plan, origin = dataclasses.replace(plan, steps=rest), "continued"
            continue
        try:
            if perceiving:
                believed, clouds_W, X_WO = look.scene, look.clouds_W, look.X_WO
            else:
                believed, (X_WO, clouds_W) = scene, observe_scene(scene, check_scene=False)
            replanned = solve_regrasp(believed, sampler=sampler, time_limit=time_limit, seed=seed, config=planner,
                                      knowledge=knowledge, clouds_W=clouds_W, X_WO=X_WO)
        except (SceneError, ValueError) as err:
            return outcome(False, f"after '{why}', the state could not be re-planned from: {err}")
        if replanned.success:
            plan, origin = replanned, "re-planned"
        elif lost:
            return outcome(False, f"{why}; re-planning from there failed: {replanned.reason}")
        else:  # the plan's own steps may still get there (the final grasp's tolerance decides)
            log.info("after '%s', re-planning failed (%s): the plan goes on as it is", why, replanned.reason)
            plan, origin = dataclasses.replace(plan, steps=rest), "continued"


def _reaimed_as_seen(rest: tuple[Step, ...], look: Look, planner: PlannerConfig) -> tuple[Step, ...] | None:
    """`reaimed` / `reaimed_place` of `rest` on the objects as the cameras see them: shapes estimated
    from the new view, poses tracked (`look`); the steps go through the estimated frames and back."""
    view = perceive_scene(look.scene, look.clouds_W, look.X_WO, planner.world.estimate_config())
    reaim = reaimed if rest[0].kind == "pick" else reaimed_place
    steps = reaim(tuple(view.in_estimated_frames(rest)), view.scene, models=view.models, estimates=planner.world)
    return None if steps is None else tuple(view.in_scene_frames(steps))


__all__ = ["REAIM_TOL", "REGRIP_TOL", "ClosedLoopExecution", "execute_closed_loop", "reaimed", "reaimed_place",
           "scene_at_state"]
