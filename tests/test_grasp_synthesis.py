"""Antipodal grasps from partial clouds: force closure, 36 approaches, and rejection by the scene."""

import dataclasses
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import trimesh

from regrasp_tamp.assets import get_asset
from regrasp_tamp.gripper import X_OG_from_grasp, X_OGs_from_grasps, closes_on, closes_on_each
from regrasp_tamp.manip.collision import CollisionWorld
from regrasp_tamp.manip.grasp_synthesis import (
    GraspSynthesisConfig,
    GripperGeometry,
    approach_directions,
    friction_cone_margin,
    is_force_closure,
    pad_coverage,
    synthesize_grasps,
)
from regrasp_tamp.manip.operations import OperationChecker, OperationConfig, OperationFailure
from regrasp_tamp.paths import SDF_DIR
from regrasp_tamp.scene import Grasp, Scene, default_cameras
from regrasp_tamp.sim.perception import PerceptionConfig, observe_objects
from regrasp_tamp.sim.station import build_station

SPOON = "spoon_05"


def handle_contacts(x: float):
    """The two side points of the spoon's handle at O-frame x, at mid-height, with mesh normals."""
    mesh = get_asset(SPOON).mesh
    hits, _, _ = mesh.ray.intersects_location([[x, 0.0, 0.1]], [[0.0, 0.0, -1.0]])
    z = 0.5 * (hits[:, 2].min() + hits[:, 2].max())
    side, _, tri = mesh.ray.intersects_location([[x, 0.1, z], [x, -0.1, z]], [[0, -1.0, 0], [0, 1.0, 0]])
    order = np.argsort(-side[:, 1])  # +y side first
    return side[order[0]], mesh.face_normals[tri[order[0]]], side[order[-1]], mesh.face_normals[tri[order[-1]]]


def test_grasp_across_the_handle_is_force_closure_and_one_face_is_not():
    p, n_p, q, n_q = handle_contacts(0.06)
    assert n_p[1] > 0.95 and n_q[1] < -0.95  # the handle's two side faces
    assert is_force_closure(p, n_p, q, n_q, 0.5)
    assert friction_cone_margin(p, n_p, q, n_q, 0.5) > np.radians(20)
    # two points of the same (top) face: the segment is tangent to the face, outside both cones
    mesh = get_asset(SPOON).mesh
    hits, _, tri = mesh.ray.intersects_location([[0.05, 0, 0.1], [0.07, 0, 0.1]], [[0, 0, -1.0]] * 2)
    top = [np.argmax(np.where(np.isclose(hits[:, 0], x), hits[:, 2], -1)) for x in (0.05, 0.07)]
    (a, b), (n_a, n_b) = hits[top], mesh.face_normals[tri[top]]
    assert n_a[2] > 0.9 and n_b[2] > 0.9
    assert not is_force_closure(a, n_a, b, n_b, 0.5)
    # a segment 30 degrees off the normals is closure with mu = 1 (45 deg cones), not with mu = 0.5
    tilt = np.array([0.0, np.cos(np.radians(30)), np.sin(np.radians(30))])
    assert is_force_closure(q, n_q, q + 0.01 * tilt, n_p, 1.0)
    assert not is_force_closure(q, n_q, q + 0.01 * tilt, n_p, 0.5)


def test_36_approach_directions_around_the_contact_axis():
    p, q = np.array([0.0, -0.01, 0.02]), np.array([0.01, 0.01, 0.02])
    d = approach_directions(p, q)
    assert d.shape == (36, 3)
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1.0)
    np.testing.assert_allclose(d @ (q - p), 0.0, atol=1e-12)
    angles = np.degrees(np.arccos(np.clip(np.sum(d * np.roll(d, -1, axis=0), axis=1), -1, 1)))
    np.testing.assert_allclose(angles, 10.0, atol=1e-9)
    assert d[0] @ [0, 0, -1] == pytest.approx(1.0)  # direction 0 points straight down here


def test_gripper_geometry_matches_the_sdf():
    g = GripperGeometry()
    root = ET.fromstring((SDF_DIR / "gripper.sdf").read_text().replace("drake:", "drake_"))  # no xmlns in SDF
    links = {link.get("name"): link for link in root.iter("link")}
    G_z = float(next(f for f in root.iter("frame") if f.get("name") == "grasp_frame").find("pose").text.split()[2])
    finger = links["left_finger"].find("collision")
    size = [float(v) for v in finger.find("geometry/box/size").text.split()]
    centre_z = float(finger.find("pose").text.split()[2])
    assert (g.finger_thickness_m, g.finger_width_m) == pytest.approx(size[:2])
    assert g.finger_z_range_m == pytest.approx((centre_z - size[2] / 2 - G_z, centre_z + size[2] / 2 - G_z))
    palm = links["gripper_base"].find("collision")
    palm_size = [float(v) for v in palm.find("geometry/box/size").text.split()]
    palm_z = float(palm.find("pose").text.split()[2])
    assert g.palm_size_m == pytest.approx(palm_size[:2])
    assert g.palm_z_range_m == pytest.approx((palm_z - palm_size[2] / 2 - G_z, palm_z + palm_size[2] / 2 - G_z))


@pytest.fixture(scope="module")
def spoon_cloud(tabletop_path):
    scene = Scene.from_yaml(tabletop_path)
    cameras = tuple(dataclasses.replace(c, width=640, height=480) for c in default_cameras())
    station = build_station(dataclasses.replace(scene, cameras=cameras))
    clouds = observe_objects(station, station.diagram.CreateDefaultContext(), PerceptionConfig(num_points=4096))
    return scene.object("spoon").X_WO, clouds["spoon"]


def test_synthesis_from_the_partial_cloud_finds_handle_grasps(spoon_cloud):
    X_WO, cloud_W = spoon_cloud
    config = GraspSynthesisConfig()
    result = synthesize_grasps(cloud_W, X_WO, config=config)  # its time: benchmarks/bench_grasp_motion.py
    assert result.num_pairs > 0 and len(result.candidates) > 10
    scores = [c.score for c in result.candidates]
    assert scores == sorted(scores, reverse=True)
    mesh = get_asset(SPOON).mesh
    per_pair: dict[int, set[int]] = {}
    for c in result.candidates:
        g = c.grasp
        assert config.min_width_m <= g.width <= config.max_width_m
        assert abs(g.d_O @ (g.p_Oq - g.p_Op)) < 1e-9
        per_pair.setdefault(c.pair_index, set()).add(c.approach_index)
    assert all(len(a) <= 36 for a in per_pair.values())
    contacts = np.array([[c.grasp.p_Op, c.grasp.p_Oq] for c in result.candidates]).reshape(-1, 3)
    _, distance, _ = trimesh.proximity.closest_point(mesh, contacts)
    assert distance.max() < 0.003  # contacts are on the real surface
    best = result.candidates[0].grasp
    _, _, tri = trimesh.proximity.closest_point(mesh, np.array([best.p_Op, best.p_Oq]))
    normals = mesh.face_normals[tri]
    handle = get_asset(SPOON).parts[-1].mesh  # the spoon's last convex part is its handle
    assert trimesh.proximity.closest_point(handle, np.array([best.p_Op, best.p_Oq]))[1].max() < 0.0015
    assert is_force_closure(best.p_Op, normals[0], best.p_Oq, normals[1], 0.5)  # by the true normals
    # the same cloud given in the object frame gives the same grasps
    again = synthesize_grasps((cloud_W - X_WO[:3, 3]) @ X_WO[:3, :3], X_WO, points_in_world=False, config=config)
    np.testing.assert_allclose(again.candidates[0].grasp.p_Op, best.p_Op, atol=1e-9)


def test_pads_cover_more_of_a_handle_the_deeper_they_reach_and_the_ranking_prefers_it():
    """A 24 x 18 mm handle on the table (z = 0), seen from above and both sides: the pads of a grasp at
    its top edge cover a few millimetres of the side faces; lower down they cover more, and the best
    ranked grasp is pinched below mid-height (without the pad term, 5 mm under the top edge)."""
    handle = trimesh.creation.box([0.2, 0.024, 0.018])
    handle.apply_translation([0.0, 0.0, 0.009])
    points, faces = trimesh.sample.sample_surface_even(handle, 3000, seed=0)
    normals = handle.face_normals[faces]
    seen = normals[:, 2] > -0.5
    points, normals = points[seen], normals[seen]
    config = GraspSynthesisConfig()
    across, down = np.array([0.0, 1.0, 0.0]), np.array([[0.0, 0.0, -1.0]])
    coverage = [pad_coverage(points, normals, np.array([0.0, 0.0, z]), across, down, 0.024, 0.002, config)[0]
                for z in (0.017, 0.013, 0.010, 0.007)]
    assert np.all(np.diff(coverage) > 0) and coverage[-1] > 2.0 * coverage[0]
    best = synthesize_grasps(points, np.eye(4), viewpoints_W=np.array([[0.3, 0.3, 0.5], [0.3, -0.3, 0.5]]),
                             config=config).candidates[0].grasp
    assert 0.5 * (best.p_Op + best.p_Oq)[2] < 0.009


@pytest.fixture(scope="module")
def checker(tabletop_path):
    return OperationChecker(CollisionWorld(Scene.from_yaml(tabletop_path)))


def test_grasp_whose_gripper_would_hit_the_table_is_rejected(checker):
    world = checker.world
    X_WO = world.object_pose("spoon")
    p, _, q, _ = handle_contacts(0.08)
    above = Grasp(p, q, np.array([0.0, 0.0, -1.0]))  # from above, at the end of the handle
    op = checker.check_grasp("spoon", above)
    assert op.success, op.message
    X_WG = world.X_WG(op.q_grasp)
    np.testing.assert_allclose(X_WG, X_WO @ X_OG_from_grasp(op.grasp), atol=1e-3)
    assert world.X_WG(op.q_pregrasp)[2, 3] == pytest.approx(X_WG[2, 3] + 0.05, abs=1e-3)
    assert world.X_WG(op.q_lift)[2, 3] == pytest.approx(X_WG[2, 3] + 0.05, abs=1e-3)
    # from the side along the handle, the palm (50 mm tall here) reaches below the table top
    p, _, q, _ = handle_contacts(0.06)
    side = Grasp(p, q, np.array([-1.0, 0.0, 0.0]))
    assert checker.screen_grasp("spoon", side) is OperationFailure.GRASP_IN_COLLISION
    op = checker.check_grasp("spoon", side)
    assert op.failure is OperationFailure.GRASP_IN_COLLISION and "table_top" in op.message
    # from below the spoon: through the table
    below = Grasp(p, q, np.array([0.0, 0.0, 1.0]))
    assert not checker.check_grasp("spoon", below).success


def test_the_grip_tolerance_lets_the_fingers_into_the_object_they_close_on_only(checker):
    """A model whose surface stands out of the grasp's contacts (as an estimate's does) blocks the
    closing fingers, which are checked at openings in 2 mm steps down to 2 mm short of each contact:
    with contacts 3 mm inside the 10.2 mm handle the last opening checked (9 mm) is 0.6 mm into
    it; `grip_tolerance_m` = 1 mm lets the fingers that far into the object they close on, and no
    farther (contacts 4.5 mm inside: the 7 mm opening is 1.6 mm into it)."""
    p, _, q, _ = handle_contacts(0.08)
    inward = (q - p) / np.linalg.norm(q - p)

    def narrowed(k):
        return Grasp(p + k * inward, q - k * inward, np.array([0.0, 0.0, -1.0]))

    assert checker.check_grasp("spoon", narrowed(0.0)).success
    op = checker.check_grasp("spoon", narrowed(0.003))
    assert op.failure is OperationFailure.FINGERS_BLOCKED and "vs spoon" in op.message
    tolerant = OperationChecker(checker.world, config=OperationConfig(grip_tolerance_m=0.001))
    assert tolerant.check_grasp("spoon", narrowed(0.003)).success
    assert tolerant.check_grasp("spoon", narrowed(0.0045)).failure is OperationFailure.FINGERS_BLOCKED


def test_gripper_probe_rejects_only_grasps_the_collision_checker_rejects(checker, monkeypatch):
    """The open gripper alone (`GripperProbe`, no IK) in collision means no arm configuration
    reaching the grasp is free: over the spoon's handle grasps at 36 approaches, with the spoon where
    it lies and moved onto the box and into the bowl, every probe rejection is a rejection of the
    full screen (closed-form IK + Drake's checker on every solution), and the probe rejects some."""
    world = checker.world
    full_screen = OperationChecker(world)
    monkeypatch.setattr(full_screen, "gripper_collides", lambda X_WG, arrangement: False)
    X_start = world.object_pose("spoon")
    poses = [X_start]
    for other in ("box", "bowl"):
        X = X_start.copy()
        X[:3, 3] = world.object_pose(other)[:3, 3] + [0.0, 0.0, 0.04]
        poses.append(X)
    probed = agreed = 0
    for X_WO in poses:
        for x in (0.03, 0.06, 0.08):
            p, _, q, _ = handle_contacts(x)
            for d in approach_directions(p, q, 36):
                grasp = Grasp(p, q, d)
                X_WG = X_WO @ X_OG_from_grasp(grasp)
                if checker.gripper_in_table(X_WG):
                    continue
                if checker.gripper_collides(X_WG, {**world.arrangement(), "spoon": X_WO}):
                    probed += 1
                    agreed += full_screen.screen_grasp("spoon", grasp, X_WO) is not None
    assert probed > 20 and agreed == probed


def test_placing_screen_rejects_only_placements_the_full_check_rejects(checker):
    """`screen_place` adds the hand closed on the object (at the grasp's width) to `screen_grasp`:
    over the spoon's handle grasps at 36 approaches with the spoon set into the bowl and onto the
    box, every placement it rejects where `screen_grasp` passes fails `check_place` (the fingers
    in the support), and there are some."""
    world = checker.world
    X_start = world.object_pose("spoon")
    extra = failed = 0
    for other, dz in (("bowl", 0.03), ("box", 0.04)):
        X_WO = X_start.copy()
        X_WO[:3, 3] = world.object_pose(other)[:3, 3] + [0.0, 0.0, dz]
        for x in (0.03, 0.06, 0.08):
            p, _, q, _ = handle_contacts(x)
            for d in approach_directions(p, q, 36):
                grasp = Grasp(p, q, d)
                if checker.screen_grasp("spoon", grasp, X_WO) is not None:
                    continue
                if checker.screen_place("spoon", grasp, X_WO) is not None:
                    extra += 1
                    op = checker.check_place("spoon", grasp, X_WO)
                    failed += not op.success
    assert extra > 5 and failed == extra


def test_screening_many_grasps_at_once_gives_each_pairs_verdict(checker):
    """`screen_grasps` over (grasp, pose) pairs, with and without `placing`, gives what one call
    per pair gives (verdicts of every kind among them), and `until_pass` stops at the first pass."""
    world = checker.world
    X_start = world.object_pose("spoon")
    grasps, poses = [], []
    far = X_start.copy()
    far[:3, 3] = [1.5, 0.0, 0.1]  # out of the arm's reach
    for other, dz in (("bowl", 0.03), ("box", 0.04), ("spoon", 0.0), (None, 0.0)):
        X_WO = far.copy() if other is None else X_start.copy()
        if other is not None:
            X_WO[:3, 3] = world.object_pose(other)[:3, 3] + [0.0, 0.0, dz]
        for x in (0.03, 0.06, 0.08):
            p, _, q, _ = handle_contacts(x)
            for d in approach_directions(p, q, 36):
                grasps.append(Grasp(p, q, d))
                poses.append(X_WO)
    for placing in (False, True):
        batch = checker.screen_grasps("spoon", grasps, poses, placing=placing)
        screen = checker.screen_place if placing else checker.screen_grasp
        assert batch == [screen("spoon", g, X) for g, X in zip(grasps, poses)]
        assert {None, OperationFailure.GRASP_IN_COLLISION, OperationFailure.UNREACHABLE} <= set(batch)
        assert placing == (OperationFailure.PLACE_IN_COLLISION in batch)
    first = checker.screen_grasps("spoon", grasps, poses, until_pass=True)
    assert first[-1] is None and None not in first[:-1] and first == batch[:len(first)]
    X_OGs = X_OGs_from_grasps(grasps)
    for grasp, X_OG in zip(grasps, X_OGs):
        np.testing.assert_allclose(X_OG, X_OG_from_grasp(grasp), atol=1e-12)
        np.testing.assert_allclose(X_OG[:3, :3] @ X_OG[:3, :3].T, np.eye(3), atol=1e-12)
        np.testing.assert_allclose(X_OG[:3, 0] * grasp.width, grasp.p_Oq - grasp.p_Op, atol=1e-12)


def yaw_pose(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    X = np.eye(4)
    X[:2, :2] = [[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]]
    X[:3, 3] = [x, y, z]
    return X


def test_placement_operation_checks_the_held_object(checker):
    world = checker.world
    p, _, q, _ = handle_contacts(0.08)
    pick = checker.check_grasp("spoon", Grasp(p, q, np.array([0.0, 0.0, -1.0])))
    assert pick.success, pick.message
    free_spot = yaw_pose(0.55, 0.2, 0.0, 0.3)
    place = checker.check_place("spoon", pick.grasp, free_spot, q_ref=pick.q_lift)
    assert place.success, place.message
    X_WG = world.X_WG(place.q_place)
    np.testing.assert_allclose(X_WG, free_spot @ X_OG_from_grasp(pick.grasp), atol=1e-3)
    assert world.X_WG(place.q_preplace)[2, 3] == pytest.approx(X_WG[2, 3] + 0.05, abs=1e-3)
    np.testing.assert_allclose(world.X_WG(place.q_retreat)[:3, 3], X_WG[:3, 3] - 0.05 * X_WG[:3, 2], atol=1e-3)
    # G over the middle of the open box, the spoon's scoop end through its wall: only the held object collides
    box = world.object_pose("box")
    into_wall = yaw_pose(0.0, 0.0, 0.03, 0.0)
    into_wall[:3, 3] = box[:3, 3] + [-0.085, 0.0, 0.03]
    bad = checker.check_place("spoon", pick.grasp, into_wall)
    assert bad.failure is OperationFailure.DESCENT_IN_COLLISION and "held spoon vs box" in bad.message
    assert world.held is None and "spoon" in world.arrangement()  # the checks leave the world as it was


def test_a_grasp_closes_only_on_the_object_between_its_contacts():
    """`closes_on`: the finger axis must meet the model between the contacts (2 mm margin): across a
    2 cm box it does; 1.5 mm outside its faces still does; beside the box, or with both contacts
    on one side of it, the fingers close on nothing. `closes_on_each` gives the same verdicts at once."""
    box = trimesh.creation.box([0.02, 0.04, 0.02])
    down = np.array([0.0, 0.0, -1.0])
    grasps = [Grasp(np.array([-0.01, 0.0, 0.0]), np.array([0.01, 0.0, 0.0]), down),
              Grasp(np.array([0.03, 0.0, 0.0]), np.array([0.05, 0.0, 0.0]), down),
              Grasp(np.array([-0.0115, 0.0, 0.0]), np.array([0.0115, 0.0, 0.0]), down),
              Grasp(np.array([-0.01, 0.0, 0.015]), np.array([0.01, 0.0, 0.015]), down)]
    assert [closes_on(box, g) for g in grasps] == [True, False, True, False]
    assert closes_on_each(box, grasps).tolist() == [True, False, True, False]
    assert closes_on_each(box, []).shape == (0,)


def test_grasps_from_the_model_reach_sides_the_cameras_do_not_see():
    """A knife lying on the table is seen from above: grasps from its cloud touch it where the cloud
    has points; grasps from its model also touch its unseen underside (bench_18's hammer, stood on
    its edge, needs such a grasp), and their fingers close on it."""
    from scipy.spatial import cKDTree

    from regrasp_tamp.assets.user import true_models
    from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
    from regrasp_tamp.planner.streams import GraspStream, StageTimer
    from regrasp_tamp.sim.perception import observe_scene

    scene = Scene.from_yaml(BENCH_SCENES_DIR / "bench_08.yaml")
    observed, clouds = observe_scene(scene)
    models = true_models(scene)
    X_WO = observed["target"]
    seen_O = cKDTree((clouds["target"] - X_WO[:3, 3]) @ X_WO[:3, :3])

    def farthest_contact_m(stream: GraspStream) -> float:
        contacts = np.array([p for c in stream.candidates("target") for p in (c.grasp.p_Op, c.grasp.p_Oq)])
        return float(seen_O.query(contacts)[0].max())

    assert farthest_contact_m(GraspStream(clouds, observed, StageTimer())) < 1e-6
    from_model = GraspStream(clouds, observed, StageTimer(), models, "model")
    assert farthest_contact_m(from_model) > 0.005
    mesh = models["target"].mesh
    assert all(closes_on(mesh, c.grasp) for c in from_model.candidates("target")[:20])


def test_grasp_synthesis_refuses_normals_that_do_not_match_the_points():
    points = get_asset(SPOON).mesh.sample(256, seed=0)
    with pytest.raises(ValueError, match="normals"):
        synthesize_grasps(points, points_in_world=False, normals_O=np.zeros((255, 3)))
