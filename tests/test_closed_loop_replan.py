"""The closed loop's re-plan path (`execution.closed_loop.execute_closed_loop`), on the true models.

The plan: the one-step pick of the spoon resting with its handle over the edge of a box
(tests/test_execution.py), then the spoon put back (the pick run backwards) and picked again. The
put-back's planned pose is declared 1 cm along x_W from where its motion really puts the spoon,
so in physics that placement is 1 cm off plan: beyond the target grasp's tolerance (5 mm). Without
re-aims the loop must then stop, take the simulator's state as a new scene, re-plan from it and
run the new plan: all of that is the real code.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from regrasp_tamp.execution.closed_loop import execute_closed_loop, scene_at_state
from regrasp_tamp.execution.open_loop import ExecutionConfig
from regrasp_tamp.placement import HeuristicSampler
from regrasp_tamp.plan import Plan, Trajectory, scene_hash
from regrasp_tamp.planner import solve_regrasp
from regrasp_tamp.scene import Scene
from tests.test_execution import BOX_SCENE

OFF_M = 0.01  # how far the put-back's planned pose is from where it really puts the spoon


@pytest.fixture(scope="module")
def drifting() -> tuple[Scene, Plan]:
    scene = Scene.from_dict(BOX_SCENE)
    plan = solve_regrasp(scene, sampler=HeuristicSampler(), time_limit=60, seed=0, knowledge="models")
    assert plan.success and [s.kind for s in plan.steps] == ["pick"], plan.summary_lines()
    pick = plan.steps[0]
    traj = pick.trajectory
    declared = pick.X_WO.copy()
    declared[0, 3] += OFF_M
    back = dataclasses.replace(pick, kind="place", support="box", X_WO=declared, trajectory=Trajectory(
        traj.times[-1] - traj.times[::-1], traj.q[::-1], traj.opening[::-1]))
    return scene, dataclasses.replace(plan, steps=(pick, back, pick))


def test_a_drift_beyond_the_target_grasps_tolerance_is_replanned_from_the_state_and_reaches_the_target(drifting):
    scene, plan = drifting
    looped = execute_closed_loop(plan, scene, sampler=HeuristicSampler(), reaim=False, max_replans=1,
                                 time_limit=30.0, knowledge="models")
    assert looped.origins == ("planned", "re-planned"), looped.summary_lines()
    assert looped.replans == 1 and looped.reaims == 0 and len(looped.segments) == 2
    # Segment 1 stopped after the put-back, the step that drifted, saying where and by how much.
    (planned, first), (replanned, second) = looped.segments
    assert planned is plan and first.drifted and not first.success
    assert [r.kind for r in first.steps] == ["pick", "place"] and first.steps[0].success
    put_back = first.steps[1]
    assert not put_back.success and put_back.position_error_m == pytest.approx(OFF_M, abs=0.002)
    assert put_back.position_error_m > ExecutionConfig().grasp_tol_m
    assert first.reason == put_back.reason and first.reason.startswith("placement of spoon on box off by 1.0 cm")
    assert "in step 2 (place spoon on box)" in first.reason
    # Segment 2 ran a new plan, made for the state segment 1 ended in (the scene `scene_at_state`
    # makes of it): from the arm where it stopped, picking the spoon where it really rests.
    assert replanned.success and replanned is not plan and replanned.steps[0] is not plan.steps[2]
    assert replanned.scene_hash == scene_hash(scene_at_state(scene, first, 1)) != scene_hash(scene)
    assert [s.kind for s in replanned.steps] == ["pick"]
    np.testing.assert_allclose(replanned.steps[0].trajectory.q[0], first.final_q, atol=1e-6)
    np.testing.assert_allclose(replanned.steps[0].X_WO, first.final_X_WO["spoon"], atol=1e-9)
    # It ran to the end (no re-plan left) and ended with the target grasp: the run succeeds.
    assert not second.drifted and len(second.steps) == 1 and second.success, second.reason
    assert looped.success and looped.reason == second.reason
    assert second.grasp_position_error_m <= ExecutionConfig().grasp_tol_m
    lines = looped.summary_lines()
    assert lines[0] == "executed (0 re-aimed picks or places, 1 re-plans)"
    assert lines[1].startswith(" segment 1 (planned): 3 steps, 2 run, drifted: placement of spoon on box")
    assert lines[2] == " segment 2 (re-planned): 1 steps, 1 run"


def test_when_the_replan_finds_nothing_the_plan_goes_on_as_it_is(drifting, monkeypatch):
    """After a drift beyond the tolerance, a re-plan that finds nothing (here: a planner that fails)
    leaves the plan's own steps to run: the spoon 1 cm off, the last pick still closes on it."""
    import regrasp_tamp.execution.closed_loop as closed_loop

    scene, plan = drifting
    asked = []

    def failing(state, **kwargs):
        asked.append(state)
        return Plan(state.name, False, reason="the streams ran dry")

    monkeypatch.setattr(closed_loop, "solve_regrasp", failing)
    looped = execute_closed_loop(plan, scene, sampler=HeuristicSampler(), reaim=False, max_replans=1,
                                 time_limit=30.0, knowledge="models")
    assert len(asked) == 1 and asked[0].source.endswith("(state after segment 1)")
    assert looped.origins == ("planned", "continued"), looped.summary_lines()
    (_, first), (continued, second) = looped.segments
    assert continued.steps == plan.steps[2:] and [r.kind for r in second.steps] == ["pick"]


def test_a_pick_that_closes_on_nothing_is_seen_and_replanned_from_where_the_object_lies(drifting, monkeypatch):
    """Planning from perception, a pick whose fingers never close (its opening held wide) lifts
    nothing: the loop does not run the plan on, empty-handed; it looks again (the fingers closed on
    nothing, so the hand is empty and the spoon is found where it lay) and re-plans from there."""
    import regrasp_tamp.execution.closed_loop as closed_loop

    scene, plan = drifting
    pick = plan.steps[0]
    wide = dataclasses.replace(pick, trajectory=dataclasses.replace(
        pick.trajectory, opening=np.full_like(pick.trajectory.opening, pick.trajectory.opening.max())))
    asked = []

    def failing(state, **kwargs):
        asked.append((state, kwargs["X_WO"]))
        return Plan(state.name, False, reason="the streams ran dry")

    monkeypatch.setattr(closed_loop, "solve_regrasp", failing)
    looped = execute_closed_loop(dataclasses.replace(plan, steps=(wide, *plan.steps[1:])), scene,
                                 sampler=HeuristicSampler(), max_replans=1, time_limit=30.0)
    assert looped.origins == ("planned",) and not looped.success, looped.summary_lines()
    (_, first), = looped.segments
    assert [r.kind for r in first.steps] == ["pick"] and not first.steps[0].in_hand
    assert first.drifted and first.final_held is None
    assert looped.reason.startswith("spoon was not lifted with the hand in step 1 (pick spoon)")
    assert looped.reason.endswith("re-planning from there failed: the streams ran dry")
    (believed, X_WO), = asked
    assert believed.held_object is None  # the hand is empty
    np.testing.assert_allclose(X_WO["spoon"][:3, 3], pick.X_WO[:3, 3], atol=0.01)  # tracked where it lies
