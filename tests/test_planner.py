"""The regrasp planner: empty plans, the teaser, fast failures, plan structure and JSON."""

import json
import time

import numpy as np
import pytest
import yaml

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.gripper import grasps_match
from regrasp_tamp.manip.motion import MotionConfig
from regrasp_tamp.physics.bullet import bullet_oracle
from regrasp_tamp.physics.protocol import pose_change
from regrasp_tamp.placement import HeuristicSampler
from regrasp_tamp.plan import TABLE, Plan, Support
from regrasp_tamp.planner import solve_regrasp
from regrasp_tamp.scene import Scene


def _scene_with(teaser_path, tmp_path, mutate) -> Scene:
    data = yaml.safe_load(teaser_path.read_text())
    mutate(data)
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(data))
    return Scene.from_yaml(path)


def test_already_satisfied_target_gives_an_empty_plan(teaser_path, tmp_path):
    scene = _scene_with(teaser_path, tmp_path, lambda d: d["target"].update(grasp=d["objects"][0]["grasp"]))
    plan = solve_regrasp(scene, sampler=HeuristicSampler())
    assert plan.success and plan.steps == () and "already held" in plan.reason


def test_target_grasp_wider_than_the_gripper_fails_fast(teaser_path, tmp_path):
    wide = {"p": [0.0, -0.05, 0.01], "q": [0.0, 0.05, 0.01], "d": [0.0, 0.0, 1.0]}
    scene = _scene_with(teaser_path, tmp_path, lambda d: d["target"].update(grasp=wide))
    plan = solve_regrasp(scene, sampler=HeuristicSampler())
    assert not plan.success and "infeasible for the gripper" in plan.reason and "100.0 mm" in plan.reason
    assert plan.timings_s["perception"] == 0.0 and plan.graph == {}  # refused before perceiving or searching


def test_target_grasp_off_the_object_fails_with_reason(teaser_path, tmp_path):
    off = {"p": [0.3, -0.01, 0.01], "q": [0.3, 0.01, 0.01], "d": [0.0, 0.0, 1.0]}
    plan = solve_regrasp(_scene_with(teaser_path, tmp_path, lambda d: d["target"].update(grasp=off)),
                         sampler=HeuristicSampler())
    assert not plan.success and "from the surface" in plan.reason


def test_teaser_needs_an_intermediate_placement(teaser_plan):
    scene, plan = teaser_plan
    assert plan.success, plan.reason
    assert plan.num_placements >= 1
    kinds = [s.kind for s in plan.steps]
    assert kinds[0] == "place" and kinds[-1] == "pick"  # the spoon starts in the hand
    assert all(a != b for a, b in zip(kinds[:-1], kinds[1:]))  # pick and place alternate
    last = plan.steps[-1]
    assert last.object_name == "spoon" and grasps_match(last.grasp, scene.target_grasp)
    assert set(plan.timings_s) >= {"placement_sampling", "grasps", "edges", "motion", "total"}
    assert plan.graph["nodes"] >= 2


def test_trajectories_are_continuous_and_within_limits(teaser_plan):
    _, plan = teaser_plan
    q_prev = None
    for step in plan.steps:
        traj = step.trajectory
        assert np.all(np.diff(traj.times) > 0)
        velocity = np.abs(np.diff(traj.q, axis=0)) / np.diff(traj.times)[:, None]
        assert velocity.max() <= np.pi + 1e-6  # the UR5's joint speed limit
        if q_prev is not None:
            np.testing.assert_allclose(traj.q[0], q_prev, atol=1e-6)  # each step starts where the last ended
        q_prev = traj.q[-1]


def test_the_arm_slows_down_while_it_holds_an_object(teaser_plan):
    _, plan = teaser_plan
    carry = MotionConfig().carry_velocity_limit_rad_s
    for step in plan.steps:
        traj = step.trajectory
        held = traj.opening <= step.grasp.width + 1e-9  # the fingers at (or inside) the grasp width
        velocity = np.abs(np.diff(traj.q, axis=0)).max(axis=1) / np.diff(traj.times)
        both = held[:-1] & held[1:]
        assert velocity[both].max() <= carry + 1e-6


def test_planned_placements_are_where_physics_brings_them_to_rest(teaser_plan):
    """`certified` replaces a proposal by its resting pose: the plan's placements do not move."""
    scene, plan = teaser_plan
    for step in plan.steps:
        if step.kind != "place":
            continue
        obj = get_asset(scene.object(step.object_name).asset)
        if step.support == TABLE:
            support, X_WS = None, np.eye(4)
            X_WS[2, 3] = scene.X_WT[2, 3]
        else:
            support, X_WS = get_asset(scene.object(step.support).asset), scene.object(step.support).X_WO
        X_SO = np.linalg.inv(X_WS) @ step.X_WO
        result = bullet_oracle().check(obj, support, X_SO)
        shift_m, turn_deg = pose_change(X_SO, result.X_SO_rest)
        assert result.stable and shift_m < 0.003 and turn_deg < 2.0, (step.describe(), shift_m, turn_deg)


def test_plan_round_trips_through_json(teaser_plan, tmp_path):
    _, plan = teaser_plan
    plan.to_json(tmp_path / "plan.json")
    again = Plan.from_dict(json.loads((tmp_path / "plan.json").read_text()))
    assert again.success and [s.kind for s in again.steps] == [s.kind for s in plan.steps]
    np.testing.assert_allclose(again.steps[0].X_WO, plan.steps[0].X_WO, atol=1e-6)
    np.testing.assert_allclose(again.steps[-1].trajectory.q, plan.steps[-1].trajectory.q, atol=1e-6)


def test_every_trajectory_passes_the_dense_collision_recheck(teaser_plan):
    from regrasp_tamp.planner.plan_check import recheck_plan

    scene, plan = teaser_plan
    assert recheck_plan(plan, scene) == []


def test_the_recheck_catches_a_trajectory_through_an_obstacle(teaser_plan):
    import dataclasses

    from regrasp_tamp.planner.plan_check import recheck_plan

    scene, plan = teaser_plan
    first = plan.steps[0]  # the held spoon's transfer: swing the upper arm down through the table
    q = first.trajectory.q.copy()
    q[len(q) // 3:len(q) // 2, 1:3] = [0.5, 0.0]
    bad = dataclasses.replace(first, trajectory=dataclasses.replace(first.trajectory, q=q))
    problems = recheck_plan(dataclasses.replace(plan, steps=(bad, *plan.steps[1:])), scene)
    assert problems and problems[0].startswith("step 1")


def test_plan_is_reproducible_under_a_seed(teaser_plan):
    """The same plan, arm motions included, whatever the process planned before (OMPL is seeded
    per motion query): another motion is planned in between."""
    from regrasp_tamp.manip.collision import CollisionWorld
    from regrasp_tamp.manip.motion import plan_motion

    scene, plan = teaser_plan
    q_far = plan.steps[0].trajectory.q[-1]
    between = plan_motion(CollisionWorld(scene), plan.steps[-1].trajectory.q[-1], q_far)
    assert between.failure is None and len(between.waypoints) >= 2, between.message
    again = solve_regrasp(scene, time_limit=120.0, seed=0, knowledge="models")
    assert [(s.kind, s.object_name, s.support) for s in again.steps] == \
        [(s.kind, s.object_name, s.support) for s in plan.steps]
    for a, b in zip(again.steps, plan.steps):
        np.testing.assert_allclose(a.X_WO, b.X_WO, atol=1e-9)
        np.testing.assert_allclose(a.grasp.p_Op, b.grasp.p_Op, atol=1e-9)
        for field in ("times", "q", "opening"):
            assert np.array_equal(getattr(a.trajectory, field), getattr(b.trajectory, field)), (a.describe(), field)


def test_an_object_the_cameras_barely_see_is_left_out_and_a_barely_seen_target_fails_naming_it(teaser_path):
    """A support whose cloud is too small for the sampler is skipped, with why in the plan's graph;
    the target seen too little fails the plan at once, naming it."""
    from regrasp_tamp.sim.perception import observe_scene

    scene = Scene.from_yaml(teaser_path)
    _, clouds = observe_scene(scene)
    hidden_mug = {**clouds, "mug": clouds["mug"][:40]}
    plan = solve_regrasp(scene, sampler=HeuristicSampler(), time_limit=15.0, clouds_W=hidden_mug, knowledge="models")
    assert "40 points" in plan.graph["unusable"]["support"]["mug"]
    assert "mug" not in plan.graph["unusable"]["moved"]  # it may still be moved
    assert all(step.support != "mug" for step in plan.steps)
    hidden_spoon = {**clouds, "spoon": clouds["spoon"][:10]}
    plan = solve_regrasp(scene, sampler=HeuristicSampler(), clouds_W=hidden_spoon, knowledge="models")
    assert not plan.success and plan.reason.startswith("'spoon' cannot be planned with: the cameras see 10 points")


def test_planner_settings_from_the_command_line(tmp_path, capsys):
    from regrasp_tamp.cli import main

    out = tmp_path / "bench.json"
    args = ["bench", "regrasp", "--scenes", "1", "--methods", "random", "--time-limit", "0.1"]
    assert main([*args, "--planner", "certification.recovery_tilt_deg=5", "--planner", "search.max_depth=2",
                 "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    planner = result["planner"]
    assert planner["certification"]["recovery_tilt_deg"] == 5.0 and planner["search"]["max_depth"] == 2
    for when in ("before", "after"):  # the machine's speed, timed around the run
        reference = result["machine_reference_s"][when]
        assert 0.0 < reference["python"] < reference["total"]
        parts = reference["python"] + reference["numpy"] + reference["torch"]
        assert reference["total"] == pytest.approx(parts, abs=1e-3)
    machine = result["machine"]  # and what it is: the CPU and the libraries' versions
    assert machine["cores"] >= 1 and machine["cpu"] and machine["packages"]["numpy"] == np.__version__
    assert main([*args, "--planner", "search.no_such_setting=1"]) == 2
    assert main([*args, "--planner", "search.max_depth=deep"]) == 2
    captured = capsys.readouterr()
    assert "machine reference workload" in captured.out
    assert "no_such_setting" in captured.err and "search.max_depth=deep': must be of type int" in captured.err


def test_edges_check_picks_in_full_only_where_the_cheap_screens_pass():
    """At the start of a benchmark scene, the target's picks screened where it lies serve a small move
    on the table; a pose out of the arm's reach has no pick, and nothing is checked in full for it."""
    from regrasp_tamp.assets.user import true_models
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.plan import Placement, Support
    from regrasp_tamp.planner import PlannerConfig
    from regrasp_tamp.planner.search import RegraspSearch
    from regrasp_tamp.planner.streams import StageTimer
    from regrasp_tamp.sim.perception import observe_scene

    scene = Scene.from_yaml(BENCH_SCENES_DIR / "bench_15.yaml")
    observed, clouds = observe_scene(scene)
    search = RegraspSearch(scene, HeuristicSampler(), true_models(scene), PlannerConfig(), 0,
                           time.perf_counter() + 120, StageTimer(), clouds, observed)
    root = search.root
    target = scene.target_object
    X_now = observed[target]
    assert search.picks.pick_grasps(root, target) and search.picks.graspable_at(root, target, X_now)
    checked = dict(search.picks._picks)
    ops = list(checked.values())  # full checks stop at the first valid pick
    assert ops[-1] is not None and all(op is None for op in ops[:-1])
    far = X_now.copy()
    far[0, 3] += 3.0
    assert not search.picks.graspable_at(root, target, far)
    assert search.picks.make_edge(root, target, Placement(target, Support.table(), far, 1.0)) is None
    assert search.picks._picks == checked  # no full grasp check was spent on it
    moved = X_now.copy()
    moved[1, 3] += 0.05
    pick, place = search.picks.make_edge(root, target, Placement(target, Support.table(), moved, 1.0))
    assert pick.success and place.success
    assert any(grasps_match(pick.grasp, g) for g in search.picks.pick_grasps(root, target))


def test_dry_streams_search_again_with_picks_farther_from_the_centre_of_mass():
    """bench_26, with grasps from the hammer's cloud only: no pick within 3 cm of its centre of mass
    leads to a placement (the steel head, 2.6 cm tall, puts the fingers into the table near it), so
    the streams run dry; the planner then searches again with picks up to 5 cm away and plans with
    one. With the model's grasps too (the default) a nearer pick exists and the first search plans."""
    from regrasp_tamp.gripper import axis_distance
    from regrasp_tamp.paths import BENCH_SCENES_DIR
    from regrasp_tamp.placement import make_sampler
    from regrasp_tamp.planner import PlannerConfig

    scene = Scene.from_yaml(BENCH_SCENES_DIR / "bench_26.yaml")
    sampler = make_sampler("learned")
    cloud = PlannerConfig().with_overrides(["grasps.source=cloud", "grasps.fallback_table_clearance_m=null"])
    dry = solve_regrasp(scene, sampler=sampler, time_limit=60, knowledge="models",
                        config=cloud.with_overrides(["grasps.fallback_com_offset_m=null"]))
    assert not dry.success and "ran dry" in dry.reason and dry.graph["searches"] == 1
    plan = solve_regrasp(scene, sampler=sampler, time_limit=60, config=cloud, knowledge="models")
    assert plan.success, plan.reason
    assert plan.graph["searches"] == 2
    p_OScm = get_asset(scene.object(scene.target_object).asset).p_OScm
    offsets = [axis_distance(s.grasp, p_OScm) for s in plan.steps if s.kind == "pick" and s.object_name == "target"]
    assert max(offsets) > PlannerConfig().grasps.max_com_offset_m
    with_model = solve_regrasp(scene, sampler=sampler, time_limit=60, knowledge="models")
    assert with_model.success and with_model.graph["searches"] == 1, with_model.reason


def test_dry_streams_search_again_with_the_fingers_nearer_the_table():
    """bench_19: the spatula lies flat on the table, and its picks from there bring a finger within
    the IK's 1 mm of the table top, so the first search has no edge from the start and runs dry. The
    planner searches again with the arm allowed 0.1 mm from the table at the grasp and place
    configurations (only there, and only from the table) and plans: pick, place in the bowl, pick
    in the target grasp."""
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.manip.collision import TABLE_BODY, CollisionWorld
    from regrasp_tamp.manip.operations import OperationChecker, OperationConfig, OperationFailure
    from regrasp_tamp.planner import PlannerConfig

    scene = Scene.from_yaml(BENCH_SCENES_DIR / "bench_19.yaml")
    plan = solve_regrasp(scene, time_limit=60, knowledge="models")
    assert plan.success, plan.reason
    assert plan.graph["searches"] == 2
    first = plan.steps[0]
    assert first.kind == "pick" and first.object_name == scene.target_object
    world = CollisionWorld(scene)
    strict = OperationChecker(world).check_grasp(first.object_name, first.grasp, X_WO=first.X_WO)
    assert strict.failure is OperationFailure.GRASP_IN_COLLISION and TABLE_BODY in strict.message
    nearer = OperationConfig(table_clearance_at_object_m=PlannerConfig().grasps.fallback_table_clearance_m)
    op = OperationChecker(world, config=nearer).check_grasp(first.object_name, first.grasp, X_WO=first.X_WO)
    assert op.success, op.message
    close = world.contacts(op.q_grasp, 0.001)
    assert close and {c.other_body for c in close} == {TABLE_BODY}
    assert min(c.distance_m for c in close) >= nearer.table_clearance_at_object_m - 1e-5
    assert world.clearance_m(op.q_pregrasp) >= 0.001 - 1e-5 and world.clearance_m(op.q_lift) >= 0.001 - 1e-5


def test_goals_on_supports_and_the_grasps_that_lead_to_them():
    """bench_02: the screwdriver's target grasp works only with it on a mug, and no resting face on
    the table leads to a goal. The search finds goals on the mugs once (certified placements where
    the target grasp is a valid operation), the bridge grasps that pass their screen at one of them,
    offers the goals while their mug stands where it started, and counts the placements still
    needed in the best-first key. A scene steered over resting faces (bench_25) is left alone."""
    from regrasp_tamp.assets.user import true_models
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.placement import make_sampler
    from regrasp_tamp.plan import Node
    from regrasp_tamp.planner import PlannerConfig
    from regrasp_tamp.planner.search import RegraspSearch
    from regrasp_tamp.planner.streams import StageTimer
    from regrasp_tamp.sim.perception import observe_scene

    sampler = make_sampler("learned")

    def start(name):
        scene = Scene.from_yaml(BENCH_SCENES_DIR / f"{name}.yaml")
        observed, clouds = observe_scene(scene)
        search = RegraspSearch(scene, sampler, true_models(scene), PlannerConfig(), 0, time.perf_counter() + 120,
                               StageTimer(), clouds, observed)
        return search, search.root

    search, root = start("bench_02")
    target = search.target
    assert search.goals.steers_to_supports()
    goals = search.goals.support_goals()
    assert goals and all(g.support.name.startswith("mug") for g in goals)
    for goal in goals:
        assert search.goal_operation(search.goals.with_target_at(root, goal)) is not None
    assert search.goals.bridges
    for grasp in search.goals.bridges:
        ok = []
        for goal in goals:
            with search.world.at(search.goals.with_target_at(root, goal).poses):
                ok.append(search.checker.screen_grasp(target, grasp, goal.X_WO) is None)
        assert any(ok)
    support = goals[0].support
    assert search.goals.goals_on(root, support)
    moved = dict(root.poses)
    moved[support.name] = moved[support.name].copy()
    moved[support.name][0, 3] += 0.05
    assert not search.goals.goals_on(Node(-1, moved, root.id, 1, supports=root.supports), support)
    assert search.goals.goal_placements_needed(root) == 2.0
    orientations = search.goals.bridge_orientations(root, root.poses[target], search.picks.pick_grasps(root, target))
    assert orientations and all(np.allclose(R.T @ R, np.eye(3), atol=1e-9) for R in orientations)

    turning, turning_root = start("bench_25")
    assert turning.turnover.turning and not turning.goals.steers_to_supports()
    here = turning.picks.pick_grasps(turning_root, turning.target)
    assert turning.goals.bridge_orientations(turning_root, turning_root.poses[turning.target], here) == []
    assert turning.goals._goals is None and turning.goals.goal_placements_needed(turning_root) == 0.0


def test_seeds_find_goals_on_a_support_where_the_sampler_proposes_none():
    """bench_09: the spatula's target grasp works only with it on the box, in an orientation the
    learned generator does not propose there (it puts the spatula on the box's floor). Seeds, the
    spatula turned so that the target grasp comes from above and dropped onto the box at a lattice
    of spots and turns, judged by the sampler's classifier, hold goals; without them none is found."""
    from regrasp_tamp.assets.user import true_models
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.placement import make_sampler
    from regrasp_tamp.planner import PlannerConfig
    from regrasp_tamp.planner.goal_steering import seed_poses
    from regrasp_tamp.planner.search import RegraspSearch
    from regrasp_tamp.planner.streams import StageTimer
    from regrasp_tamp.sim.perception import observe_scene

    sampler = make_sampler("learned")
    scene = Scene.from_yaml(BENCH_SCENES_DIR / "bench_09.yaml")
    observed, clouds = observe_scene(scene)

    def start(config):
        search = RegraspSearch(scene, sampler, true_models(scene), config, 0, time.perf_counter() + 120,
                               StageTimer(), clouds, observed)
        return search, search.root

    unseeded, _ = start(PlannerConfig().with_overrides(["goals.seed_grid=0"]))
    assert unseeded.goals.steers_to_supports() and unseeded.goals.support_goals() == []
    search, root = start(PlannerConfig())
    goals = search.goals.support_goals()
    assert goals and all(g.support == Support("box_1") for g in goals)
    for goal in goals:
        assert search.goal_operation(search.goals.with_target_at(root, goal)) is not None
    assert search.goals.bridges

    target, box = search.models[search.target], search.models["box_1"]
    R_WO = search.views(root, search.target, on_table=False)[1][:3, :3]
    table_z = float(scene.X_WT[2, 3])
    seeds = seed_poses(target, [R_WO], clouds["box_1"], [(box, observed["box_1"])], table_z, yaws=4, grid=3)
    assert seeds
    vertices = np.asarray(target.mesh.vertices)
    for X in seeds:
        assert (vertices @ X[:3, :3].T + X[:3, 3])[:, 2].min() > table_z + 0.005  # on the box, not the table
        assert np.allclose(X[2, :3], R_WO[2])  # turned about the vertical only


def test_a_pick_of_what_the_plan_placed_aims_where_drake_lets_it_rest():
    """bench_09 (pick the target, place it on the box, pick it in the target grasp): the last pick
    finds the target where Drake brings it to rest, a few mm into the box and the box into the
    table (`PhysicsCertification.aimed_pick`), not at the certified (PyBullet) pose it was set down
    at; its fingers close there, and the plan passes the dense re-check with that pose."""
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.gripper import X_OG_from_grasp
    from regrasp_tamp.manip.collision import CollisionWorld
    from regrasp_tamp.planner.plan_check import recheck_plan

    scene = Scene.from_yaml(BENCH_SCENES_DIR / "bench_09.yaml")
    plan = solve_regrasp(scene, time_limit=60.0, seed=0, knowledge="models")
    assert plan.success, plan.reason
    place, pick = plan.steps[-2:]
    assert (place.kind, pick.kind, place.object_name, pick.object_name) == ("place", "pick", *2 * [scene.target_object])
    shift_m, turn_deg = pose_change(place.X_WO, pick.X_WO)
    assert place.X_WO[2, 3] - pick.X_WO[2, 3] > 0.001 and shift_m < 0.006 and turn_deg < 3.0
    closed = int(np.flatnonzero(pick.trajectory.opening <= pick.grasp.width + 1e-4)[0])
    X_WG = CollisionWorld(scene).X_WG(pick.trajectory.q[closed])
    np.testing.assert_allclose(X_WG[:3, 3], (pick.X_WO @ X_OG_from_grasp(pick.grasp))[:3, 3], atol=0.001)
    assert recheck_plan(plan, scene) == []
