"""Simulated execution (`regrasp_tamp.execution.open_loop`): real plans run on the Drake station, held by friction.

Two real plans: the teaser's (learned sampler) and a one-step pick of a spoon resting with its
handle over the edge of a box (a pose it really rests in: taken from a Drake settle of the scene).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from regrasp_tamp.execution.open_loop import Execution, ExecutionConfig, GripperController, execute
from regrasp_tamp.placement import HeuristicSampler
from regrasp_tamp.plan import Plan, Trajectory
from regrasp_tamp.planner import solve_regrasp
from regrasp_tamp.scene import Scene, SceneObject
from regrasp_tamp.sim.visualization import export_html

# spoon_05 at rest on box_01, tipped 10 deg onto the box's edge, its handle over the edge.
BOX_SCENE = {
    "name": "pick_from_box",
    "objects": [
        {"name": "spoon", "asset": "spoon_05",
         "X_WO": {"translation": [0.52156, 0.1, 0.04802], "rpy_deg": [0.005, 10.169, 0.012]}},
        {"name": "box", "asset": "box_01", "X_WO": {"translation": [0.45, 0.1, 0.0], "rpy_deg": [0.0, 0.0, 0.0]}},
    ],
    "target": {"object": "spoon",
               "grasp": {"p": [0.06, -0.0048, 0.020], "q": [0.06, 0.0048, 0.020], "d": [0.0, 0.0, -1.0]}},
}


@pytest.fixture(scope="module")
def teaser(teaser_plan) -> tuple[Scene, Plan]:
    scene, plan = teaser_plan
    assert plan.success, plan.reason
    return scene, plan


@pytest.fixture(scope="module")
def teaser_execution(teaser) -> Execution:
    scene, plan = teaser
    return execute(plan, scene)


@pytest.fixture(scope="module")
def box_pick() -> tuple[Scene, Plan]:
    scene = Scene.from_dict(BOX_SCENE)
    plan = solve_regrasp(scene, sampler=HeuristicSampler(), time_limit=60, seed=0, knowledge="models")
    assert plan.success and [s.kind for s in plan.steps] == ["pick"], plan.summary_lines()
    return scene, plan


def _without_closing(plan: Plan, index: int) -> Plan:
    """The plan with step `index` (0-based) tampered: the gripper stays fully open throughout."""
    steps = list(plan.steps)
    traj = steps[index].trajectory
    opened = Trajectory(traj.times, traj.q, np.full_like(traj.opening, traj.opening.max()))
    steps[index] = dataclasses.replace(steps[index], trajectory=opened)
    return dataclasses.replace(plan, steps=tuple(steps[:index + 1]))


def test_teaser_plan_executes_or_fails_with_a_reason(teaser, teaser_execution):
    scene, plan = teaser
    execution = teaser_execution
    assert execution.steps and execution.steps[0].index == 1
    assert execution.sim_time_s > 0.0
    off_plan = [r for r in execution.steps if not r.success]
    if off_plan:  # the physics disagrees with the plan somewhere: the reason says where, naming the object
        assert off_plan[0].reason in execution.reason
        assert any(o.name in off_plan[0].reason for o in scene.objects), off_plan[0].reason
    if not execution.success:
        assert "spoon" in execution.reason, execution.reason


@pytest.mark.xfail(strict=True, reason="known: the teaser's plan on the true models sets the spoon on the mug's rim "
                   "at PyBullet's rest pose, and in Drake it turns ~80 deg there, so its open-loop run ends off the "
                   "target grasp; the closed loop re-aims the pick and reaches it (docs/planner.md)")
def test_teaser_plan_executes_open_loop_to_the_target_grasp(teaser, teaser_execution):
    scene, plan = teaser
    execution = teaser_execution
    assert execution.success, execution.reason
    assert len(execution.steps) == len(plan.steps)
    assert execution.grasp_position_error_m <= 0.005 and execution.grasp_angle_error_deg <= 5.0


def test_held_spoon_is_carried_by_friction(teaser, teaser_execution):
    """Step 1 places the spoon the teaser starts with in the hand: it must stay put in the fingers
    over the whole transfer and descent (no weld: only the squeeze of the fingers holds it)."""
    scene, plan = teaser
    first = teaser_execution.steps[0]
    assert plan.steps[0].kind == "place" and first.object_name == "spoon"
    # ~7 mm of slip over the learned plan's transfer (the heuristic plan's slipped < 5 mm): carried,
    # not dropped, well inside the 2 cm that counts as out of the hand.
    assert first.in_hand and first.slip_m < 0.01 and first.slip_deg < 3.0
    # Carried from ~0.3 m above the table to (near) its placement, and let go of: the fingers opened.
    assert first.position_error_m < 0.1 and first.X_WO_actual[2, 3] < 0.15 and first.opening_m > 0.08


def test_spoon_dropped_when_the_hand_opens_during_transfer(teaser):
    scene, plan = teaser
    execution = execute(_without_closing(plan, 0), scene)
    assert not execution.success
    assert "spoon" in execution.reason and "step 1" in execution.reason, execution.reason
    assert not execution.steps[0].in_hand


def test_a_failing_simulation_is_a_failed_execution_with_its_reason(teaser, monkeypatch):
    import regrasp_tamp.execution.open_loop as execution_module

    def diverge(*args, **kwargs):
        raise RuntimeError("SceneGraph encountered a non-finite value\non a pose input port")

    monkeypatch.setattr(execution_module, "_run_step", diverge)
    scene, plan = teaser
    run = execute(plan, scene)
    assert not run.success and run.steps == ()
    assert run.reason.startswith("the simulation failed during step 1") and "non-finite" in run.reason


def test_pick_lifts_the_spoon_by_friction_and_reaches_the_target_grasp(box_pick, tmp_path):
    from pydrake.geometry import Meshcat

    scene, plan = box_pick
    meshcat = Meshcat()
    execution = execute(plan, scene, meshcat=meshcat)
    assert execution.success, execution.reason
    (pick,) = execution.steps
    assert pick.in_hand and pick.slip_m < 0.003
    assert pick.rise_m == pytest.approx(pick.hand_rise_m, abs=0.003) and pick.hand_rise_m > 0.04
    assert 0.0 < pick.opening_m < scene.target_grasp.width  # squeezed, not closed on nothing
    assert execution.grasp_position_error_m < 0.003 and execution.grasp_angle_error_deg < 3.0
    html = export_html(meshcat, tmp_path / "execution.html")
    assert html.stat().st_size > 100_000


@pytest.mark.parametrize("grip_force_n", [100.0, 40.0])
def test_the_closed_hand_squeezes_with_the_grip_force(grip_force_n):
    """Fingers commanded past the contact push (inward, negative opening force) with the grip force,
    not more; centred fingers push alike. Off centre (both shifted 3 mm along +x_G, as gravity along
    the closing axis pulls them), the squeezing hand still pushes back towards G: the centring force
    comes on top of the grip force, within the actuators' limit."""
    config = ExecutionConfig(grip_force_n=grip_force_n)
    controller = GripperController(config, grip_force_n=grip_force_n, effort_limit_n=235.0)
    context = controller.CreateDefaultContext()
    width, shift = 0.02, 0.003
    controller.command_input_port().FixValue(context, [width - 2 * config.squeeze_m, 0.0])
    controller.state_input_port().FixValue(context, [width / 2, width / 2, 0.0, 0.0])
    np.testing.assert_allclose(controller.get_output_port().Eval(context), [-grip_force_n, -grip_force_n])
    controller.state_input_port().FixValue(context, [width / 2 - shift, width / 2 + shift, 0.0, 0.0])
    f_left, f_right = controller.get_output_port().Eval(context)
    # Joint forces open each finger; the left finger opens along -x_G, the right along +x_G.
    assert f_right - f_left == pytest.approx(-config.centring_kp * shift, rel=1e-6)
    assert min(f_left, f_right) < -grip_force_n and max(abs(f_left), abs(f_right)) <= 235.0


def test_pick_without_closing_fails_naming_the_object(box_pick):
    scene, plan = box_pick
    execution = execute(_without_closing(plan, 0), scene)
    assert not execution.success and not execution.steps[0].in_hand
    assert execution.reason.startswith("spoon was not lifted with the hand in step 1"), execution.reason


def test_drift_stops_the_run_and_the_state_becomes_a_scene(teaser):
    from regrasp_tamp.execution.closed_loop import execute_closed_loop, scene_at_state
    from regrasp_tamp.execution.open_loop import ExecutionConfig

    scene, plan = teaser
    # A placement tolerance of zero: every placement is "off plan", so the run stops after step 1.
    strict = ExecutionConfig(stop_on_drift=True, placement_tol_m=0.0)
    run = execute(plan, scene, config=strict)
    assert run.drifted and len(run.steps) == 1 and run.steps[0].kind == "place" and not run.success
    state = scene_at_state(scene, run, 1)
    assert state.held_object is None and state.target_grasp is scene.target_grasp
    assert np.allclose(state.q0, run.final_q)
    for obj in state.objects:
        np.testing.assert_allclose(obj.X_WO, run.final_X_WO[obj.name])
    assert abs(state.object("spoon").X_WO[2, 3] - run.steps[0].X_WO_actual[2, 3]) < 1e-9
    # Without re-aims and re-plans the closed loop is the open-loop run.
    once = execute_closed_loop(plan, scene, max_replans=0, reaim=False, knowledge="models")
    assert len(once.segments) == 1 and once.success == execute(plan, scene).success


def test_a_dwell_after_a_place_holds_the_arm_still_and_measures_the_placement_after_it(teaser):
    scene, plan = teaser
    place = plan.steps[0]
    assert place.kind == "place"
    config = ExecutionConfig(stop_on_drift=True, placement_tol_m=0.0)
    runs = [execute(plan, scene, config=dataclasses.replace(config, place_dwell_s=dwell)) for dwell in (0.0, 0.5)]
    for run, dwell in zip(runs, (0.0, 0.5)):
        step = run.steps[0]
        assert step.t_end_s - step.t_start_s == pytest.approx(place.trajectory.duration + dwell, abs=1e-6)
        np.testing.assert_allclose(run.final_q, place.trajectory.q[-1], atol=0.01)  # the arm waited where it let go
    assert runs[1].sim_time_s == pytest.approx(runs[0].sim_time_s + 0.5, abs=1e-6)


def test_a_reaimed_pick_starts_where_the_arm_is_grasps_the_real_pose_and_rejoins_the_plan(teaser):
    from regrasp_tamp.execution.closed_loop import reaimed
    from regrasp_tamp.execution.open_loop import still_configuration
    from regrasp_tamp.gripper import X_OG_from_grasp
    from regrasp_tamp.manip.collision import CollisionWorld

    scene, plan = teaser
    # The state after the first step (the spoon put down) had it come to rest 2 mm off along x_W.
    place, planned = plan.steps[:2]
    assert place.kind == "place" and planned.kind == "pick" and planned.object_name == place.object_name
    real = place.X_WO.copy()
    real[0, 3] += 0.002
    state = dataclasses.replace(scene, q0=tuple(place.trajectory.q[-1]), objects=tuple(
        SceneObject(o.name, o.asset, X_WO=real if o.name == place.object_name else o.X_WO) for o in scene.objects))
    rest = plan.steps[1:]
    steps = reaimed(rest, state)
    assert steps is not None and len(steps) == len(rest)
    pick = steps[0]
    assert pick.kind == "pick" and pick.grasp is planned.grasp
    np.testing.assert_allclose(pick.X_WO, real)
    np.testing.assert_allclose(pick.trajectory.q[0], state.q0)
    # The hand closes at the real pose with the planned grasp: G at X_WO X_OG while the arm is still.
    X_WG = CollisionWorld(state).X_WG(still_configuration(pick))
    np.testing.assert_allclose(X_WG[:3, 3], (real @ X_OG_from_grasp(pick.grasp))[:3, 3], atol=1e-3)
    # With steps after it, the re-aimed pick carries the object on to the planned lift, where they start.
    later = plan.steps[0]
    joined = reaimed((planned, later), state)
    assert joined is not None and joined[1] is later
    np.testing.assert_allclose(joined[0].trajectory.q[-1], planned.trajectory.q[-1])
    # The object out of reach (2 m along x_W): no re-aimed pick.
    X_far = real.copy()
    X_far[0, 3] += 2.0
    far = dataclasses.replace(state, objects=tuple(dataclasses.replace(o, X_WO=X_far) if o.name == planned.object_name
                                                   else o for o in state.objects))
    assert reaimed(rest, far) is None



def test_a_place_reaimed_for_the_grasp_really_held_puts_the_object_where_planned(teaser):
    from regrasp_tamp.execution.closed_loop import reaimed_place
    from regrasp_tamp.execution.open_loop import still_configuration
    from regrasp_tamp.gripper import X_OG_from_grasp, grasp_from_X_OG
    from regrasp_tamp.manip.collision import CollisionWorld

    scene, plan = teaser
    place, pick = plan.steps[:2]
    assert place.kind == "place" and pick.kind == "pick" and pick.object_name == place.object_name
    name = pick.object_name
    # The spoon held turned 5 deg about the finger axis x_G and 2 mm along y_G off the grasp it was picked with.
    c, s = np.cos(np.radians(5.0)), np.sin(np.radians(5.0))
    X_OG = X_OG_from_grasp(pick.grasp) @ np.array([[1, 0, 0, 0], [0, c, -s, 0.002], [0, s, c, 0], [0, 0, 0, 1]])
    held = grasp_from_X_OG(X_OG, pick.grasp.width)
    state = dataclasses.replace(scene, q0=tuple(pick.trajectory.q[-1]), objects=tuple(
        SceneObject(o.name, o.asset, grasp=held) if o.name == name else
        SceneObject(o.name, o.asset, X_WO=o.X_WO) for o in scene.objects))
    steps = reaimed_place((place, pick), state)
    assert steps is not None and steps[1] is pick
    back = steps[0]
    assert back.kind == "place" and back.grasp is held and back.support == place.support
    np.testing.assert_allclose(back.X_WO, place.X_WO)
    np.testing.assert_allclose(back.trajectory.q[0], state.q0)
    # The hand lets go where the planned placement needs it with the grasp really held: G at X_WO X_OG.
    X_WG = CollisionWorld(state).X_WG(still_configuration(back))
    np.testing.assert_allclose(X_WG[:3, 3], (place.X_WO @ X_OG)[:3, 3], atol=1e-3)
    # A placement out of the arm's reach (2 m along x_W): no re-aimed place.
    X_far = place.X_WO.copy()
    X_far[0, 3] += 2.0
    assert reaimed_place((dataclasses.replace(place, X_WO=X_far), pick), state) is None


def test_a_pick_that_leaves_its_object_off_the_planned_grasp_stops_the_run_with_the_grasp_held(box_pick):
    from regrasp_tamp.execution.closed_loop import scene_at_state

    scene, plan = box_pick
    pick = plan.steps[0]
    # Then the spoon put back: the pick's motion run backwards, the fingers opening where they closed.
    traj = pick.trajectory
    back = dataclasses.replace(pick, kind="place", support="box", trajectory=Trajectory(
        traj.times[-1] - traj.times[::-1], traj.q[::-1], traj.opening[::-1]))
    two = dataclasses.replace(plan, steps=(pick, back))
    # No tolerance for how the picked spoon sits in the hand: the run stops after the pick.
    run = execute(two, scene, config=ExecutionConfig(stop_on_drift=True, grasp_drift_tol_m=0.0))
    assert run.drifted and len(run.steps) == 1 and run.final_held is not None, run.reason
    record = run.steps[0]
    assert record.in_hand and not record.success and record.reason.startswith("spoon is held"), record.reason
    assert 0.0 < record.grasp_off_m < 0.005 and record.grasp_off_deg < 5.0
    assert run.final_held.width == pytest.approx(record.opening_m, abs=1e-9)  # the fingers' opening then
    state = scene_at_state(scene, run, 1)
    assert state.held_object.name == "spoon" and state.held_object.grasp is run.final_held
    assert state.held_object.X_WO is None and np.allclose(state.q0, run.final_q)
    np.testing.assert_allclose(state.object("box").X_WO, run.final_X_WO["box"])
    # With its tolerance the pick is on plan, and the run goes on to put the spoon back.
    whole = execute(two, scene, config=ExecutionConfig(stop_on_drift=True))
    assert not whole.drifted and len(whole.steps) == 2 and whole.final_held is None
