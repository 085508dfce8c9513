"""Looking again between the segments of a closed-loop run (`knowledge="perceived"`).

The state a re-aim or a re-plan starts from comes from the robot's own sensors and its cameras, never
from the simulator: the robot knows its joint angles (so the hand's pose X_WG) and, after a pick, how
far apart its fingers are; where the objects are it learns from the cameras. Each object's pose is
tracked by ICP (`world.reestimate_pose`) from its last view (cloud and pose) onto the new view,
starting from where the plan expects it (a mug, nearly symmetric about z, can only be tracked from a
good guess: docs/world_model.md); one that is not found there (it fell or rolled away) is searched for
in its whole new view (`world.relocalize_pose`). The held object's grasp is its tracked pose seen from the hand.

Frames: W world; O each object's frame as the scene gives it (the run keeps it throughout).
The simulator's state is used only to render what the cameras see.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, replace

import numpy as np

from regrasp_tamp.execution.open_loop import pose_error
from regrasp_tamp.gripper import X_OG_from_grasp, grasp_from_X_OG
from regrasp_tamp.plan import Step
from regrasp_tamp.scene import Scene
from regrasp_tamp.sim.perception import observe_objects
from regrasp_tamp.sim.station import StationConfig, build_station
from regrasp_tamp.world import PerceptionError, reestimate_pose, relocalize_pose

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Look:
    """What the robot believes after looking: `scene`, the objects at their tracked poses (the held
    one in the hand with its perceived grasp) and the arm where it is; each object's cloud in W
    (`clouds_W`) and the pose X_WO it was seen at (the held one's too); `lost`: objects ICP could not
    find again (kept where the plan expected them), with why."""

    scene: Scene
    clouds_W: dict[str, np.ndarray]
    X_WO: dict[str, np.ndarray]
    lost: dict[str, str]


def _view(state: Scene, check_scene: bool) -> tuple[dict[str, np.ndarray], np.ndarray, dict[str, np.ndarray]]:
    """The cameras' clouds of `state` (the world), the hand's pose X_WG from the arm's joint angles,
    and the objects' poses (which only the first look, of the scene as given, may take as known).
    `check_scene`: refuse interpenetrating objects (the scene as given; not a simulator's state)."""
    station = build_station(state, StationConfig(check_scene=check_scene))
    context = station.diagram.CreateDefaultContext()
    plant_context = station.plant.GetMyContextFromRoot(context)
    X_WG = station.plant.CalcRelativeTransform(plant_context, station.plant.world_frame(),
                                               station.grasp_frame()).GetAsMatrix4()
    X_WO = {name: station.plant.EvalBodyPoseInWorld(plant_context, station.object_body(name)).GetAsMatrix4()
            for name in station.objects}
    return observe_objects(station, context), X_WG, X_WO


def first_look(scene: Scene) -> Look:
    """The scene as given (its poses are the task's statement, as for the planner)."""
    clouds_W, _, X_WO = _view(scene, check_scene=True)
    return Look(scene, clouds_W, X_WO, {})


def expected_poses(previous: Look, steps: tuple[Step, ...], X_WG: np.ndarray, holding: bool = True
                   ) -> dict[str, np.ndarray]:
    """Where the executed `steps` should have left every object: placed ones at their planned X_WO,
    the one picked last in the hand at X_WG X_GO of its planned grasp (where it was picked from if
    the hand is not `holding` it: the fingers closed on nothing), the rest where last seen."""
    expected = dict(previous.X_WO)
    for step in steps:
        expected[step.object_name] = step.X_WO
    if steps and steps[-1].kind == "pick" and holding:
        expected[steps[-1].object_name] = X_WG @ np.linalg.inv(X_OG_from_grasp(steps[-1].grasp))
    return expected


def look_again(world: Scene, previous: Look, steps: tuple[Step, ...], held_width_m: float | None) -> Look:
    """The state after `steps` were executed, from a new view of `world` (the real state, rendered
    only). `held_width_m`: the fingers' opening when the last step was a pick that holds its object
    (None: the hand is empty, after a place or a pick that closed on nothing). Raises
    `PerceptionError` when the target or the held object is lost."""
    clouds_W, X_WG, _ = _view(world, check_scene=False)
    expected = expected_poses(previous, steps, X_WG, holding=held_width_m is not None)
    held = steps[-1].object_name if steps and steps[-1].kind == "pick" and held_width_m is not None else None
    X_WO, lost = {}, {}
    for obj in previous.scene.objects:
        name = obj.name
        try:
            X_WO[name] = _tracked(name, previous, clouds_W[name], expected[name], search=name != held)
        except PerceptionError as err:
            if name in (world.target_object, held):
                raise PerceptionError(f"lost track of '{name}' after {steps[-1].describe()}: {err}") from None
            X_WO[name], lost[name] = expected[name], str(err)
            log.warning("%s: kept where the plan put it", err)
    objects = []
    for obj in previous.scene.objects:
        if obj.name == held:
            grasp = grasp_from_X_OG(np.linalg.inv(X_WO[obj.name]) @ X_WG, held_width_m)
            objects.append(replace(obj, X_WO=None, grasp=grasp))
        else:
            objects.append(replace(obj, X_WO=X_WO[obj.name], grasp=None))
    belief = replace(previous.scene, objects=tuple(objects), q0=world.q0, source=f"{world.source} (as seen)")
    return Look(belief, clouds_W, X_WO, lost)


SURE_FITNESS = 0.9  # a fit from the plan's guess explaining less of either view is checked against a search
SEARCH_MARGIN = 0.05  # the search's fit replaces the guess's only when this much better (symmetric shapes tie)


def _tracked(name: str, previous: Look, new_points_W: np.ndarray, X_expected: np.ndarray,
             search: bool = True) -> np.ndarray:
    """`name`'s pose X_WO in the new view: ICP from where the plan expects it; with `search`, when
    that fails or fits loosely (the object fell or rolled away, and ICP found a wrong pose that half
    overlaps), also searched for without a guess (`relocalize_pose`), the better fit kept. (Not for
    the object in the hand: the hand says where it is, and the fingers hide part of it, so a search
    would find a symmetric tool turned over as readily.)"""
    args = previous.clouds_W[name], previous.X_WO[name], new_points_W
    if not search:
        return reestimate_pose(*args, X_expected, name=name).X_WO
    try:
        local = reestimate_pose(*args, X_expected, name=name)
    except PerceptionError as err:
        log.info("%s: searching the whole view", err)
        return relocalize_pose(*args, name=name).X_WO
    if local.fitness >= SURE_FITNESS:
        return local.X_WO
    try:
        found = relocalize_pose(*args, name=name)
    except PerceptionError:
        return local.X_WO
    return found.X_WO if found.fitness > local.fitness + SEARCH_MARGIN else local.X_WO


def seen_drift(look: Look, previous: Look, steps: tuple[Step, ...]) -> tuple[float, float, float, float]:
    """How far the last of `steps` went off plan as seen in `look`: (m, deg) of its object's pose
    against the planned placement, or after a pick of the perceived grasp against the planned one;
    and the largest (m, deg) by which another object moved from where it was expected."""
    step = steps[-1]
    if step.kind == "pick" and look.scene.held_object is not None:
        off = pose_error(X_OG_from_grasp(step.grasp), X_OG_from_grasp(look.scene.held_object.grasp))
    else:
        off = pose_error(step.X_WO, look.X_WO[step.object_name])
    expected = expected_poses(previous, steps[:-1], np.eye(4))
    moved = [pose_error(expected[n], look.X_WO[n]) for n in look.X_WO if n != step.object_name and n in expected
             and look.scene.object(n).X_WO is not None]
    pushed = (max(d for d, _ in moved), max(a for _, a in moved)) if moved else (0.0, 0.0)
    return (*off, *pushed)


__all__ = ["Look", "expected_poses", "first_look", "look_again", "seen_drift"]
