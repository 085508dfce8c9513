"""Planning from perception alone (`knowledge="perceived"`): the boundary, frames, failures, re-perception."""

import dataclasses
import types

import numpy as np
import pytest
import trimesh

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.assets.shapes import Part
from regrasp_tamp.execution.reperception import first_look, look_again
from regrasp_tamp.gripper import grasps_match
from regrasp_tamp.manip.operations import target_grasp_infeasibility
from regrasp_tamp.placement import HeuristicSampler
from regrasp_tamp.planner import PlannerConfig, solve_regrasp
from regrasp_tamp.scene import Grasp, Scene
from regrasp_tamp.world import perceive_scene


@pytest.fixture(scope="module")
def teaser(teaser_path):
    scene = Scene.from_yaml(teaser_path)
    return scene, first_look(scene)


def test_perceived_scene_is_in_the_estimated_frames_and_hands_plans_back(teaser):
    """The planner's view: objects at the estimates' frames, the held grasp and the target grasp in
    them; a step converted to the estimated frames and back is unchanged."""
    from regrasp_tamp.plan import Step, Trajectory

    scene, look = teaser
    view = perceive_scene(scene, look.clouds_W, look.X_WO)
    assert {o.name for o in view.scene.objects} == {o.name for o in scene.objects} and not view.unusable
    for obj in view.scene.objects:
        model = view.models[obj.name]
        assert obj.asset == model.name and model.name.startswith(obj.name + "_")
        if obj.in_gripper:  # the same hand pose seen from both frames: X_WO X_OG = X_WOe X_OeG
            from regrasp_tamp.gripper import X_OG_from_grasp

            X_WG = look.X_WO[obj.name] @ X_OG_from_grasp(scene.object(obj.name).grasp)
            assert np.allclose(model.X_WO @ X_OG_from_grasp(obj.grasp), X_WG, atol=1e-9)
        else:
            assert np.allclose(obj.X_WO, model.X_WO)
    # the estimated frame's axes are W's at observation: only the asset frame's turn about z and an offset
    X = view.X_OeO[scene.target_object]
    assert abs(X[2, 2] - 1.0) < 1e-6 and np.linalg.norm(X[:3, 3]) < 0.05
    step = Step("place", "mug", scene.target_grasp, look.X_WO["mug"], Trajectory(np.zeros(1), np.zeros((1, 6)),
                                                                                 np.zeros(1)))
    back = view.in_scene_frames(view.in_estimated_frames([step]))[0]
    assert np.allclose(back.X_WO, step.X_WO) and grasps_match(back.grasp, step.grasp, position_tol_m=1e-9)


def test_after_perception_the_planner_looks_up_no_asset_and_still_plans_the_teaser(teaser, monkeypatch):
    """The boundary: once the cameras have rendered the scene, every asset look-up raises; the
    perceived planner still plans the teaser (physics checks in this process, on the estimates),
    and its plan ends with the target grasp in the scene's frame."""
    import regrasp_tamp.assets.library as library
    import regrasp_tamp.physics.worker as worker

    scene, look = teaser
    monkeypatch.setattr(worker, "_worker", lambda: None)  # every physics check runs here, under the patch

    def no_lookup(name):
        raise AssertionError(f"asset '{name}' looked up while planning from perception")

    monkeypatch.setattr(library, "_asset", no_lookup)
    with pytest.raises(AssertionError, match="looked up"):
        library.get_asset(scene.object("mug").asset)
    physics = PlannerConfig().with_overrides(["world.physics_checks=true"])  # the estimates simulated too
    plan = solve_regrasp(scene, clouds_W=look.clouds_W, X_WO=look.X_WO, time_limit=120.0, config=physics)
    assert plan.success, plan.reason
    assert plan.steps[-1].kind == "pick" and plan.steps[-1].object_name == scene.target_object
    assert grasps_match(plan.steps[-1].grasp, scene.target_grasp)


def test_by_default_the_perceived_planner_simulates_nothing(teaser, monkeypatch):
    """`world.physics_checks` off (the default): no physics oracle, in this process or the worker, is
    asked anything while the teaser is planned from its clouds; the classifier judges alone."""
    import regrasp_tamp.planner.certification as certification

    def no_physics(*args, **kwargs):
        raise AssertionError("the planner ran a physics check on the estimates")

    for name in ("bullet_oracle", "drake_oracle", "in_worker", "tilt_verdicts"):
        monkeypatch.setattr(certification, name, no_physics)
    scene, look = teaser
    plan = solve_regrasp(scene, clouds_W=look.clouds_W, X_WO=look.X_WO, time_limit=60.0)
    assert plan.success, plan.reason


def test_a_target_seen_too_little_fails_naming_it(teaser):
    scene, look = teaser
    clouds = {**look.clouds_W, "spoon": look.clouds_W["spoon"][:20]}
    plan = solve_regrasp(scene, sampler=HeuristicSampler(), clouds_W=clouds, X_WO=look.X_WO)
    assert not plan.success and "'spoon'" in plan.reason and "20 points" in plan.reason and plan.graph == {}


def test_a_support_that_cannot_be_estimated_is_left_out_with_why(teaser):
    """An object the sampler could still use but whose cloud is degenerate (all points on a line) is
    left out of the planner's world, with the estimate's reason (closed down, a line is a flat plane)."""
    scene, look = teaser
    line = np.zeros((200, 3))
    line[:, 0] = np.linspace(0.3, 0.4, 200)
    line[:, 2] = 0.05
    view = perceive_scene(scene, {**look.clouds_W, "mug": line}, look.X_WO)
    assert "mug" not in view.models and "mug" not in {o.name for o in view.scene.objects}
    assert "'mug'" in view.unusable["mug"] and "no volume" in view.unusable["mug"]


def test_a_target_grasp_off_the_estimated_surface_is_rejected_with_that_reason(teaser):
    scene, look = teaser
    off = dataclasses.replace(scene, target_grasp=Grasp(np.array([0.06, -0.005, 0.06]), np.array([0.06, 0.005, 0.06]),
                                                        np.array([0.0, 0.0, 1.0])))
    plan = solve_regrasp(off, sampler=HeuristicSampler(), clouds_W=look.clouds_W, X_WO=look.X_WO)
    assert not plan.success and "from the surface of 'spoon' as modelled (spoon_" in plan.reason


def test_the_fingers_contacts_join_the_held_objects_estimate(teaser):
    """The fingers hide where they touch the held spoon; the robot knows those points are its surface."""
    scene, look = teaser
    view = perceive_scene(scene, look.clouds_W, look.X_WO)
    grasp, model = view.scene.held_object.grasp, view.models["spoon"]
    contacts_O = np.stack([grasp.p_Op, grasp.p_Oq])
    assert np.min(np.linalg.norm(model.points_O[:, None] - contacts_O[None], axis=2), axis=0).max() < 1e-9
    inside = np.any([part.mesh.contains(contacts_O) for part in model.parts], axis=0)
    _, distance, _ = trimesh.proximity.closest_point(model.mesh, contacts_O)
    assert np.all(inside | (distance < 1e-3))


def test_a_target_grasp_inside_an_estimate_is_on_it():
    """An estimate covers its object and more (a filled cavity): a contact inside one of its parts
    counts as on it; on a true model, contacts must be on the surface."""
    box = trimesh.creation.box(extents=(0.04, 0.04, 0.04))
    model = types.SimpleNamespace(name="box_estimate", mesh=box, parts=(Part(box, 100.0),))
    inside = Grasp(np.array([-0.005, 0.0, 0.0]), np.array([0.005, 0.0, 0.0]), np.array([0.0, 0.0, -1.0]))
    outside = Grasp(np.array([0.03, 0.0, 0.0]), np.array([0.03, 0.01, 0.0]), np.array([0.0, 0.0, -1.0]))
    scene = types.SimpleNamespace(target_grasp=inside, target_object="box")
    refused = target_grasp_infeasibility(scene, model)
    assert "lies 15.0 mm from the surface of 'box' as modelled (box_estimate)" in refused
    assert target_grasp_infeasibility(scene, model, covering=True) is None
    scene.target_grasp = outside
    assert "lies 10.0 mm from the surface" in target_grasp_infeasibility(scene, model, covering=True)


def test_looking_again_tracks_a_moved_object_from_the_new_view(teaser):
    """Re-perception after a move: the mug moved 3 cm and turned 15 deg in the world is found again by
    ICP from where the plan expected it (1 cm off), within 3 mm and 2 deg; no pose is read from the
    simulator (the world scene is only rendered)."""
    from regrasp_tamp.execution.open_loop import pose_error
    from regrasp_tamp.plan import Step, Trajectory

    scene, look = teaser
    X_true = look.X_WO["mug"].copy()
    c, s = np.cos(np.radians(15.0)), np.sin(np.radians(15.0))
    X_true[:3, :3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]]) @ X_true[:3, :3]
    X_true[:2, 3] += [0.03, 0.0]
    X_planned = X_true.copy()
    X_planned[:2, 3] += [0.01, 0.0]
    world = dataclasses.replace(scene, objects=tuple(dataclasses.replace(o, X_WO=X_true) if o.name == "mug" else o
                                                     for o in scene.objects))
    held = scene.held_object
    step = Step("place", "mug", held.grasp, X_planned, Trajectory(np.zeros(1), np.zeros((1, 6)), np.zeros(1)))
    seen = look_again(world, look, (step,), None)
    d_m, d_deg = pose_error(seen.X_WO["mug"], X_true)
    assert d_m < 0.003 and d_deg < 2.0 and not seen.lost
    assert np.allclose(seen.scene.object("mug").X_WO, seen.X_WO["mug"])


def test_estimates_against_the_true_meshes(teaser):
    """Shape and centre of mass from the clouds alone against the library's true models (used here
    only): each centroid within 20 mm of the true centre of mass."""
    scene, look = teaser
    view = perceive_scene(scene, look.clouds_W, look.X_WO)
    for name, model in view.models.items():
        true = get_asset(scene.object(name).asset)
        X_OeO = view.X_OeO[name]
        p_Oe_true = X_OeO[:3, :3] @ true.p_OScm + X_OeO[:3, 3]
        error_mm = 1000 * np.linalg.norm(model.p_OScm - p_Oe_true)
        print(f"{name}: centre of mass {error_mm:.1f} mm from the true one")
        assert error_mm < 20.0, name
