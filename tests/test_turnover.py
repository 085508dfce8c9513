"""The turn-over graph: resting faces of a hull, which faces one pick-and-place links, and how
many placements a turn-over needs."""

import itertools

import numpy as np

from regrasp_tamp.planner.turnover import TurnGraph, resting_faces

# A 20 x 10 x 6 cm box (O at its centre).
CORNERS_O = np.array(list(itertools.product((-0.1, 0.1), (-0.05, 0.05), (-0.03, 0.03))))


def test_a_box_rests_on_its_six_faces_largest_first():
    faces = resting_faces(CORNERS_O)
    assert len(faces) == 6
    up_O = [X_PO[:3, :3].T @ [0.0, 0.0, 1.0] for X_PO in faces]
    assert abs(up_O[0][2]) > 0.99 and abs(up_O[1][2]) > 0.99  # the 20 x 10 cm faces
    for X_PO in faces:  # each pose rests on the plane z_P = 0
        assert abs((CORNERS_O @ X_PO[:3, :3].T + X_PO[:3, 3])[:, 2].min()) < 1e-6


# Faces 0 upright, 1 on its side, 2 upside down; grasp 0 works upright and on the side, grasp 1
# on the side and upside down; the goal grasp only upside down.
GRASP_OK = np.array([[True, False], [True, True], [False, True]])
GOAL_OK = np.array([False, False, True])


def test_turning_over_takes_two_placements_through_the_side():
    graph = TurnGraph(GRASP_OK, GOAL_OK)
    np.testing.assert_array_equal(graph.to_goal, [2, 1, 0])
    upright = graph.reachable([True, False])  # resting upright, only grasp 0 is usable
    np.testing.assert_array_equal(upright, [True, True, False])
    assert graph.placements_needed(False, upright) == 2.0
    assert graph.next_faces(upright) == [1]
    assert graph.placements_needed(True, upright) == 0.0  # the goal grasp usable where it is
    np.testing.assert_array_equal(graph.progress, [1, 0])  # grasp 1 can put it on the goal face


def test_without_a_grasp_for_the_side_there_is_no_turn_over():
    graph = TurnGraph(GRASP_OK[:, :1], GOAL_OK)
    upright = graph.reachable([True])
    assert graph.placements_needed(False, upright) == np.inf
    assert graph.next_faces(upright) == []
    assert graph.progress[0] == np.inf


def _search(scene_path, sampler=None, config=None):
    import time

    from regrasp_tamp.assets.user import true_models
    from regrasp_tamp.placement import HeuristicSampler
    from regrasp_tamp.planner import PlannerConfig
    from regrasp_tamp.planner.search import RegraspSearch
    from regrasp_tamp.planner.streams import StageTimer
    from regrasp_tamp.scene import Scene
    from regrasp_tamp.sim.perception import observe_scene

    scene = Scene.from_yaml(scene_path)
    observed, clouds = observe_scene(scene)
    search = RegraspSearch(scene, sampler or HeuristicSampler(), true_models(scene), config or PlannerConfig(), 0,
                           time.perf_counter() + 120, StageTimer(), clouds, observed)
    return scene, search, search.root


def test_the_search_steers_a_turn_over_onto_faces_nearer_the_goal():
    """bench_06: the hammer lies on a face where the target grasp would pass through the table; the
    search's turn graph over the faces of the hammer's model shows the sampler a face nearer a goal
    face and ranks placements on it first."""
    from regrasp_tamp.assets.library import get_asset
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.plan import Placement, Support

    scene, search, root = _search(BENCH_SCENES_DIR / "bench_06.yaml")
    target = scene.target_object
    graph = search.turnover.turn_graph(target)
    faces = search.turnover.faces(target)
    vertices_O = np.asarray(get_asset(scene.object(target).asset).mesh.vertices)
    for X_WO in faces:  # every face pose rests on the table top
        assert abs((vertices_O @ X_WO[:3, :3].T + X_WO[:3, 3])[:, 2].min() - scene.X_WT[2, 3]) < 1e-6
    start = search.turnover.resting_face(target, root.poses[target])
    assert search.turnover.turning and graph.goal_ok.any() and not graph.goal_ok[start]
    next_faces = search.turnover.next_faces(root, target)
    assert next_faces and all(graph.to_goal[k] < graph.to_goal[start] for k in next_faces)
    assert all(search.turnover.reachable_faces(root, target)[next_faces])
    assert search.turnover.placements_needed(root) == 1 + graph.to_goal[next_faces[0]]
    views = search.views(root, target, on_table=True)
    R_next = faces[next_faces[0]][:3, :3]
    assert any(np.allclose(V[:3, :3], R_next) for V in views)
    # A placement on the nearer face comes before one on the start face, whatever the scores.
    X_next = root.poses[target].copy()
    X_next[:3, :3] = R_next
    ranked = search.turnover.faces_to_goal(root, target, [Placement(target, Support.table(), root.poses[target], 0.9),
                                                          Placement(target, Support.table(), X_next, 0.5)])
    assert ranked[1] < ranked[0]
    # On the mug the table's faces say nothing: as far from a goal as where the hammer lies now.
    on_mug = search.turnover.faces_to_goal(root, target, [Placement(target, Support("mug_1"), X_next, 0.5)])
    assert on_mug == [graph.to_goal[start]]


def test_a_turning_search_tries_the_supports_in_turn():
    """bench_23: the hammer can be turned over on the table (two placements), but the open box comes
    first among its supports, and its placements there (where the target grasp passes the cheap
    screen and fails the full check) used to fill the root's first twelve children. The supports
    now take turns, one child each."""
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.placement import make_sampler

    scene, search, root = _search(BENCH_SCENES_DIR / "bench_23.yaml", make_sampler("learned"))
    assert search.turnover.turning
    children = search.children(root, target_only=True)
    supports = [search.graph.edges[next(children).id].placement.support.name for _ in range(2)]
    assert sorted(supports) == ["box_1", "table"]


def test_the_search_does_not_steer_when_no_face_leads_to_a_goal(teaser_path):
    """The teaser's spoon has no face on the table where the target grasp passes: its goal is on the
    mug, so the search ranks by steps alone."""
    scene, search, root = _search(teaser_path)
    graph = search.turnover.turn_graph(scene.target_object)
    assert not graph.goal_ok.any() and not search.turnover.turning
    assert search.turnover.faces_to_goal(root, scene.target_object, []) == []


def test_placements_on_a_face_ruled_out_for_the_target_grasp_do_not_rank_as_goals():
    """bench_06: on the hammer's start face the target grasp passes its cheap screen at some turns
    about the vertical, but the face graph rules the face out (`goal_ok`); ranked as possible goals,
    such placements used up every table spot's placements before those on the face one step from the
    goal. They now rank by their face's distance to the goal like any other. (The face graph
    of the grasps from the hammer's cloud: the model's grasps link more faces.)"""
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.plan import Placement, Support
    from regrasp_tamp.planner import PlannerConfig

    cloud_grasps = PlannerConfig().with_overrides(["grasps.source=cloud"])
    scene, search, root = _search(BENCH_SCENES_DIR / "bench_06.yaml", config=cloud_grasps)
    target = scene.target_object
    graph = search.turnover.turn_graph(target)
    faces = search.turnover.faces(target)
    start = search.turnover.resting_face(target, root.poses[target])
    near = search.turnover.next_faces(root, target)[0]
    goal = int(np.flatnonzero(graph.goal_ok)[0])
    on = [Placement(target, Support.table(0), faces[k], 0.9) for k in (start, near, goal)]
    on_mug = Placement(target, Support("mug_1"), faces[start], 0.9)
    assert search.turnover.on_non_goal_face(target, on + [on_mug]) == [True, True, False, False]
    spot_xy = scene.table_spots_W(search.config.placements.table_spots_xy)[0]
    ranked = search.candidates(root, target, on[:2], Support.table(0), spot_xy)
    ranked_faces = [search.turnover.resting_face(target, p.X_WO) for p in ranked]
    assert set(ranked_faces) == {start, near}
    with search.world.at(root.poses):
        assert any(search.checker.screen_grasp(target, scene.target_grasp, p.X_WO) is None
                   for p, k in zip(ranked, ranked_faces) if k == start)  # the screen alone would rank these first
    assert max(i for i, k in enumerate(ranked_faces) if k == near) < min(i for i, k in enumerate(ranked_faces)
                                                                          if k == start)


def test_a_placements_physics_checks_are_shared_by_the_nodes_that_share_its_support(monkeypatch):
    """The oracle sees the object and its support only: at another node where the support stands where
    it did, the same proposal gets the same verdict without simulating it again."""
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.physics import bullet
    from regrasp_tamp.plan import Placement, Support

    scene, search, root = _search(BENCH_SCENES_DIR / "bench_06.yaml")
    target = scene.target_object
    search.turnover.turn_graph(target)
    X_WO = search.turnover.faces(target)[search.turnover.resting_face(target, root.poses[target])].copy()
    X_WO[2, 3] += 0.003
    oracle, calls = bullet.bullet_oracle(), []
    check = oracle.check
    monkeypatch.setattr(oracle, "check", lambda *a, **k: calls.append(a) or check(*a, **k))
    first = search.certification.certified(root, Placement(target, Support.table(0), X_WO, 0.9))
    assert first is not None and calls
    moved = dict(root.poses)
    moved["mug_1"] = moved["mug_1"].copy()
    moved["mug_1"][1, 3] += 0.05
    child = search.graph.add_node(moved, root.id, 1, supports=root.supports)
    n = len(calls)
    again = search.certification.certified(child, Placement(target, Support.table(1), X_WO, 0.5))
    assert len(calls) == n and np.array_equal(again.X_WO, first.X_WO) and again.score == 0.5
    elsewhere = X_WO.copy()
    elsewhere[0, 3] += 0.01
    search.certification.certified(child, Placement(target, Support.table(1), elsewhere, 0.5))
    assert len(calls) > n


def test_a_placement_holds_in_drake_where_drake_brings_it_to_rest_there():
    """`holds_in_drake` (a candidate plan's placements, with `drake_check_plans`): a face of the
    target resting on the table holds; the same pose 4 cm up is where it would fall from, not rest."""
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.plan import Placement, Support

    scene, search, root = _search(BENCH_SCENES_DIR / "bench_06.yaml")
    target = scene.target_object
    search.turnover.turn_graph(target)
    X_WO = search.turnover.faces(target)[search.turnover.resting_face(target, root.poses[target])].copy()
    X_WO[2, 3] += 0.002
    resting = search.certification.certified(root, Placement(target, Support.table(0), X_WO, 0.9))
    assert resting is not None and search.certification.holds_in_drake(root, 1, resting)
    lifted = resting.X_WO.copy()
    lifted[2, 3] += 0.04
    assert not search.certification.holds_in_drake(root, 2, Placement(target, Support.table(0), lifted, 0.9))
    # a child's verdict is kept
    assert search.certification.holds_in_drake(root, 1, Placement(target, Support.table(0), lifted, 0.9))


def test_a_pick_of_what_the_plan_placed_is_aimed_where_drake_brings_it_to_rest():
    """`aimed_pick`: the target set on the table at PyBullet's rest pose sinks in Drake (the library's
    compliant contact); the pick of it is a valid operation at Drake's rest pose, the same grasp
    in the object; none is predicted where it falls farther than a placement may settle, or on a
    support that lies tipped over."""
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.gripper import grasps_match
    from regrasp_tamp.physics.protocol import pose_change
    from regrasp_tamp.plan import TABLE, Placement, Support

    scene, search, root = _search(BENCH_SCENES_DIR / "bench_06.yaml")
    target = scene.target_object
    search.turnover.turn_graph(target)
    X_WO = search.turnover.faces(target)[search.turnover.resting_face(target, root.poses[target])].copy()
    resting = search.certification.certified(root, Placement(target, Support.table(0), X_WO, 0.9))
    poses = {**root.poses, target: resting.X_WO}
    X_WO_drake = search.certification.drake_rest_pose(poses, target, TABLE)
    shift_m, turn_deg = pose_change(resting.X_WO, X_WO_drake)
    assert 0.0003 < resting.X_WO[2, 3] - X_WO_drake[2, 3] and shift_m < 0.005 and turn_deg < 3.0
    child = search.graph.add_node(poses, root.id, 1, supports=root.supports)
    op = next(search.picks.pick(child, target, k) for k in range(len(search.picks.pick_grasps(child, target)))
              if search.picks.pick(child, target, k) is not None)
    aimed_poses, aimed = search.certification.aimed_pick(child.poses, op, TABLE)
    assert aimed.success and np.allclose(aimed.X_WO, X_WO_drake) and np.allclose(aimed_poses[target], X_WO_drake)
    assert grasps_match(aimed.grasp, op.grasp, position_tol_m=1e-9, angle_tol_deg=1e-6)
    dropped = {**child.poses, target: resting.X_WO.copy()}
    dropped[target][2, 3] += 0.08  # let go 8 cm up, it falls farther than `max_settle_shift_m`
    assert search.certification.drake_rest_pose(dropped, target, TABLE) is None
    kept_poses, kept = search.certification.aimed_pick(dropped, op, TABLE)
    assert kept_poses is dropped and kept is op
    support = next(n for n in root.poses if n != target)
    tipped = dict(poses)
    tipped[support] = root.poses[support] @ np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])
    assert search.certification.drake_rest_pose(tipped, target, support) is None


def test_two_tilts_are_checked_as_an_edge_is_built_and_the_other_two_for_a_candidate_plan(monkeypatch):
    """`recovers` drops the resting pose from the +-x_W tilts when `certified` builds an edge, and from
    the +-y_W tilts only when `realise` takes it into a candidate plan, which drops the child whose
    placement one of them topples (before any motion is planned); each verdict is simulated once."""
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.plan import Placement, Support
    from regrasp_tamp.planner import certification
    from regrasp_tamp.planner.graph import Edge

    scene, search, root = _search(BENCH_SCENES_DIR / "bench_06.yaml")
    target = scene.target_object
    search.turnover.turn_graph(target)
    X_WO = search.turnover.faces(target)[search.turnover.resting_face(target, root.poses[target])].copy()
    X_WO[2, 3] += 0.002
    axes = []
    monkeypatch.setattr(certification, "tilt_verdicts",  # -y_W topples it
                        lambda obj, support, X_SO, todo, tilt: axes.extend(todo) or {a: a != 3 for a in todo})
    resting = search.certification.certified(root, Placement(target, Support.table(0), X_WO, 0.9))
    assert resting is not None and axes == [0, 1]
    child = search.graph.add_node({**root.poses, target: resting.X_WO}, root.id, 1, supports=root.supports)
    search.graph.add_edge(Edge(root.id, child.id, target, resting, None, None))
    assert search.realiser.realise(child, None) is None and child.id in search.graph.dead
    assert axes == [0, 1, 2, 3]
    checks = search.certification
    assert not checks.recovers(root, resting, all_tilts=True) and checks.recovers(root, resting)
    assert axes == [0, 1, 2, 3]


def test_a_screwdriver_stands_on_its_end_to_roll_onto_another_side():
    """bench_22: the held screwdriver's octagonal handle must roll 135 deg, from one side to
    another, and no grasp near its centre of mass passes on two of its sides: standing it on its
    end links them all. The sampler proposes no such pose, so the face itself is offered at a
    table spot, where physics certifies it."""
    from regrasp_tamp.assets.library import get_asset
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.placement import make_sampler
    from regrasp_tamp.plan import Support

    scene, search, root = _search(BENCH_SCENES_DIR / "bench_22.yaml", make_sampler("learned"))
    target = scene.target_object
    graph = search.turnover.turn_graph(target)
    faces = search.turnover.faces(target)
    ends = [k for k, X_WO in enumerate(faces) if abs(X_WO[2, 0]) > 0.99]  # the handle's axis x_O vertical
    assert len(ends) == 1
    end, sides = ends[0], [k for k in range(len(faces)) if k != ends[0]]
    assert search.turnover.turning and graph.linked[end, sides].all()
    assert not (graph.linked[np.ix_(sides, sides)] & ~np.eye(len(sides), dtype=bool)).any()
    # The held grasp puts it down on a side two placements from a goal face: the end is next.
    node = next(search.children(root, target_only=True))
    assert graph.to_goal[search.turnover.resting_face(target, node.poses[target])] == 2
    assert search.turnover.next_faces(node, target) == [end]
    xy = np.array(search.config.placements.table_spots_xy[1])
    offered = search.turnover.face_placements(node, target, Support.table(1), xy, [])
    assert [search.turnover.resting_face(target, p.X_WO) for p in offered] == [end]
    X_WO, asset = offered[0].X_WO, get_asset(scene.object(target).asset)
    vertices_W = np.asarray(asset.mesh.vertices) @ X_WO[:3, :3].T + X_WO[:3, 3]
    assert abs(vertices_W[:, 2].min() - scene.X_WT[2, 3]) < 1e-6  # on the table top, its centre of mass over the spot
    np.testing.assert_allclose((X_WO[:3, :3] @ asset.p_OScm + X_WO[:3, 3])[:2], xy, atol=1e-9)
    assert search.certification.certified(node, offered[0]) is not None
    assert search.turnover.face_placements(node, target, Support.table(1), xy, offered) == []  # proposed already
