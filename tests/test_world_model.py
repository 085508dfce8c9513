"""The perceived world model (`regrasp_tamp.world`) against the true models of rendered scenes.

The estimates see only the clouds; the asset library is used here to get the true meshes to compare
with. Bounds (resting objects, the convex hull of the completed cloud; `benchmarks/world_model_errors.py`
measures them on 32 scenes, docs/world_model.md):
- the hull contains >= 97 % of the true volume (it holds every seen surface point and the column
  beneath it down to the support; only what no camera sees and no seen point covers can be missed),
  so its volume is >= 0.97 of the true volume; and it lies inside the hull of the true mesh completed
  the same way (seen points lie on the true surface), give or take the rendered depth's error (4 mm:
  on 69 resting objects at most 2.9 mm);
- its centroid is within 20 mm of the true shape's centroid at uniform density (the hull fills cavities:
  up to 14 mm for a mug or an open box); for objects of one material that is the true centre of mass;
- its xy extents are within a point spacing (at least 5 mm) of the true ones.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import trimesh
from scipy.spatial import ConvexHull, cKDTree
from scipy.spatial.transform import Rotation

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
from regrasp_tamp.paths import SCENES_DIR
from regrasp_tamp.scene import Scene
from regrasp_tamp.sim.perception import PerceptionConfig, observe_objects, observe_scene
from regrasp_tamp.sim.station import build_station
from regrasp_tamp.world import (
    EstimateConfig,
    PerceptionError,
    estimate_model,
    estimate_scene,
    reestimate_pose,
    relocalize_pose,
    support_height,
)

SINGLE_MATERIAL = ("mug", "bowl", "box", "spoon")  # the asset categories whose parts share one density


@pytest.fixture(scope="module")
def teaser():
    scene = Scene.from_yaml(SCENES_DIR / "teaser.yaml")
    return (scene, *observe_scene(scene))


@pytest.fixture(scope="module")
def bench():
    """bench_00: a hammer (wood and steel), a mug and an open box on the table."""
    scene = Scene.from_yaml(BENCH_SCENES_DIR / "bench_00.yaml")
    return (scene, *observe_scene(scene))


def _inside(points: np.ndarray, vertices: np.ndarray, tolerance: float = 1e-6) -> np.ndarray:
    equations = ConvexHull(vertices).equations
    return np.all(points @ equations[:, :3].T + equations[:, 3] <= tolerance, axis=1)


def _truth(scene: Scene, X_WO_true: dict, name: str):
    """(asset, true parts in W, true centre of mass in W, true uniform-density centroid in W)."""
    asset = get_asset(scene.object(name).asset)
    X = X_WO_true[name]
    parts_W = [p.mesh.copy().apply_transform(X) for p in asset.parts]
    volumes = np.array([m.volume for m in parts_W])
    centroid_W = (volumes[:, None] * [m.center_mass for m in parts_W]).sum(0) / volumes.sum()
    return asset, parts_W, X[:3, :3] @ asset.p_OScm + X[:3, 3], centroid_W


def _contained(model, parts_W, rng) -> float:
    """Fraction of the true volume (uniform samples of its convex parts) inside the estimate's parts."""
    volumes = np.array([m.volume for m in parts_W])
    samples = []
    for mesh, volume in zip(parts_W, volumes):
        n = max(1, int(3000 * volume / volumes.sum()))
        lo, hi = mesh.bounds
        candidates = rng.uniform(lo, hi, (int(8 * n * np.prod(hi - lo) / volume) + 8, 3))
        samples.append(candidates[_inside(candidates, mesh.vertices)][:n])
    samples_O = np.concatenate(samples) - model.X_WO[:3, 3]
    inside = np.zeros(len(samples_O), dtype=bool)
    for part in model.parts:
        inside |= _inside(samples_O, part.mesh.vertices)
    return float(inside.mean())


@pytest.mark.parametrize("which, name", [("teaser", "mug"), ("bench", "target"), ("bench", "mug_1"),
                                         ("bench", "box_2")])
def test_hull_estimate_against_true_model(request, which, name):
    scene, X_WO_true, clouds_W = request.getfixturevalue(which)
    asset, parts_W, p_WScm_true, centroid_W = _truth(scene, X_WO_true, name)
    model = estimate_model(name, clouds_W[name], 0.0)
    p_WScm = model.X_WO[:3, 3] + model.p_OScm
    geometric_mm = 1000 * np.linalg.norm(p_WScm - centroid_W)
    com_mm = 1000 * np.linalg.norm(p_WScm - p_WScm_true)
    true_volume = sum(m.volume for m in parts_W)
    print(f"{scene.name} {name} ({asset.name}): centre of mass {com_mm:.1f} mm from the true one, "
          f"{geometric_mm:.1f} mm from the true shape's centroid; volume {model.volume_m3 / true_volume:.2f} x true")
    assert geometric_mm <= 20.0
    if asset.category in SINGLE_MATERIAL:
        assert com_mm <= 20.0
    contained = _contained(model, parts_W, np.random.default_rng(0))
    assert contained >= 0.97
    assert model.volume_m3 >= 0.97 * true_volume
    true_vertices = np.concatenate([m.vertices for m in parts_W])
    completed_true = ConvexHull(np.concatenate([true_vertices, true_vertices * [1, 1, 0]])).equations
    outside_m = (model.mesh.vertices + model.X_WO[:3, 3]) @ completed_true[:, :3].T + completed_true[:, 3]
    assert outside_m.max() <= 0.004
    spacing = float(np.median(cKDTree(clouds_W[name]).query(clouds_W[name], k=2)[0][:, 1]))
    true_xy = np.ptp(true_vertices[:, :2], axis=0)
    assert np.all(np.abs(np.array(model.extents_m[:2]) - true_xy) <= max(0.005, spacing))


def test_grown_masks_do_not_grow_the_estimate(bench):
    """Masks grown by 2 px take in table pixels, some far behind each object: the support band drops them."""
    scene, X_WO_true, _ = bench
    station = build_station(scene)
    clouds_W = observe_objects(station, station.diagram.CreateDefaultContext(), PerceptionConfig(mask_error_px=2))
    for name, model in estimate_scene(clouds_W).items():
        _, parts_W, _, centroid_W = _truth(scene, X_WO_true, name)
        true_vertices = np.concatenate([m.vertices for m in parts_W])
        assert np.all(np.abs(np.array(model.extents_m[:2]) - np.ptp(true_vertices[:, :2], axis=0)) <= 0.01)
        assert 1000 * np.linalg.norm(model.X_WO[:3, 3] + model.p_OScm - centroid_W) <= 20.0


def test_model_frame_and_mass_properties(bench):
    _, _, clouds_W = bench
    config = EstimateConfig(prior_mass_kg=0.25)
    model = estimate_model("mug_1", clouds_W["mug_1"], 0.0, config)
    cloud = clouds_W["mug_1"]
    # O: axes of W, centred on the cloud's xy bounding box, z = 0 on the support.
    assert np.allclose(model.X_WO[:3, :3], np.eye(3))
    centre_xy = 0.5 * (cloud[:, :2].min(0) + cloud[:, :2].max(0))
    assert np.allclose(model.X_WO[:2, 3], centre_xy, atol=1e-3)
    assert model.X_WO[2, 3] == 0.0 and model.support_z == 0.0
    lo, hi = model.mesh.bounds
    assert abs(lo[2]) < 1e-9 and np.allclose(lo[:2], -hi[:2], atol=1e-3)
    assert np.allclose(model.extents_m, hi - lo)
    distance, _ = cKDTree(cloud).query(model.points_O + model.X_WO[:3, 3])  # the cleaned cloud, carried into O
    assert np.all(distance < 1e-9) and len(model.points_O) >= 0.95 * len(cloud)
    # Mass: the stated prior, spread uniformly; inertia from trimesh at that mass.
    hull = trimesh.convex.convex_hull(model.mesh.vertices)
    hull.density = config.prior_mass_kg / hull.volume
    assert model.mass_kg == 0.25 and np.isclose(model.volume_m3, hull.volume)
    assert np.allclose(model.p_OScm, hull.center_mass, atol=1e-6)
    assert np.allclose(model.I_SScm_O, hull.moment_inertia, rtol=1e-6)
    assert np.all(np.linalg.eigvalsh(model.I_SScm_O) > 0)
    assert np.isclose(model.parts[0].density_kg_m3 * model.volume_m3, 0.25)


def test_held_object_is_not_completed(teaser):
    scene, X_WO_true, clouds_W = teaser
    _, _, _, centroid_W = _truth(scene, X_WO_true, "spoon")
    model = estimate_model("spoon", clouds_W["spoon"], None)
    assert model.support_z is None and np.isclose(model.X_WO[2, 3], clouds_W["spoon"][:, 2].min())
    assert abs(model.mesh.bounds[0, 2]) < 1e-9
    error_mm = 1000 * np.linalg.norm(model.X_WO[:3, 3] + model.p_OScm - centroid_W)
    print(f"teaser spoon (held): centroid {error_mm:.1f} mm from the true one")
    assert error_mm <= 20.0


def test_cluster_parts_keep_cavities_open(bench):
    scene, X_WO_true, clouds_W = bench
    for name in ("mug_1", "box_2"):
        hull = estimate_model(name, clouds_W[name], 0.0)
        clusters = estimate_model(name, clouds_W[name], 0.0, EstimateConfig(shape="clusters"))
        _, parts_W, _, centroid_W = _truth(scene, X_WO_true, name)
        assert clusters.method == "clusters" and 2 <= len(clusters.parts) <= 6
        assert clusters.volume_m3 <= 0.9 * hull.volume_m3  # the inside is partly left open
        assert _contained(clusters, parts_W, np.random.default_rng(0)) >= 0.9
        assert 1000 * np.linalg.norm(clusters.X_WO[:3, 3] + clusters.p_OScm - centroid_W) <= 20.0
        assert clusters.mesh.bounds[0, 2] > -1e-9


def test_split_parts_open_the_cavities_the_cameras_saw_into(bench):
    """Splitting the parts that rise above what was seen under them (a mug's and an open box's
    inside) takes a quarter or more off the estimate's volume and none of the true object."""
    scene, X_WO_true, clouds_W = bench
    for name in ("mug_1", "box_2"):
        whole = estimate_model(name, clouds_W[name], 0.0, EstimateConfig(shape="clusters"))
        config = EstimateConfig(shape="clusters", split_rise_m=0.004)
        split = estimate_model(name, clouds_W[name], 0.0, config)
        _, parts_W, _, _ = _truth(scene, X_WO_true, name)
        assert len(whole.parts) < len(split.parts) <= config.max_split_parts
        assert split.volume_m3 <= 0.8 * whole.volume_m3
        assert _contained(split, parts_W, np.random.default_rng(0)) >= 0.9
        assert split.name != whole.name  # another estimate, another model (and SDF cache folder)


def test_bad_clouds_name_the_object(bench):
    _, _, clouds_W = bench
    mug = clouds_W["mug_1"]
    with pytest.raises(PerceptionError, match=r"^object 'mug': 12 points seen, needs at least 64 \(hidden or out of "
                                              r"view\?\)$"):
        estimate_model("mug", mug[:12], 0.0)
    assert issubclass(PerceptionError, ValueError)
    line = np.linspace([0.3, 0.0, 0.05], [0.4, 0.1, 0.05], 200)
    with pytest.raises(PerceptionError, match="object 'pen': .* lie on a line"):
        estimate_model("pen", line, None)
    upright = np.random.default_rng(0).uniform([0.3, 0.0, 0.01], [0.4, 0.0, 0.05], (300, 3))  # closed down: flat
    with pytest.raises(PerceptionError, match="object 'card': .* lie on a plane"):
        estimate_model("card", upright, 0.0)
    with pytest.raises(PerceptionError, match="object 'card': 300 points seen but only 0 are above its support"):
        estimate_model("card", upright * [1, 1, 0], 0.0)
    with pytest.raises(PerceptionError, match="object 'mug': .* more than 1 m across.*metres"):
        estimate_model("mug", mug * 1000.0, 0.0)
    with pytest.raises(PerceptionError, match="object 'mug': .* below the support"):
        estimate_model("mug", mug, 0.05)
    with pytest.raises(PerceptionError, match="object 'box_2': 0 points seen") as err:
        estimate_scene({**clouds_W, "box_2": np.zeros((0, 3))})
    assert "mug_1" not in str(err.value)


def test_support_heights_from_the_clouds(bench):
    _, _, clouds_W = bench
    others = {n: c for n, c in clouds_W.items() if n != "target"}
    assert support_height(clouds_W["target"], others) == 0.0  # on the table, beside the others
    models = estimate_scene(clouds_W)
    assert all(m.support_z == 0.0 for m in models.values())
    # The hammer's cloud lifted onto the box's rim, over its middle: it rests on the box.
    box = clouds_W["box_2"]
    hammer = clouds_W["target"] - clouds_W["target"].mean(0) * [1, 1, 0] + box.mean(0) * [1, 1, 0]
    hammer[:, 2] += box[:, 2].max() - hammer[:, 2].min() + 0.0005
    height = support_height(hammer, {"box_2": box, "mug_1": clouds_W["mug_1"]})
    assert abs(height - box[:, 2].max()) < 0.003
    assert estimate_model("target", hammer, height).X_WO[2, 3] == height


def _moved(X: np.ndarray, dp, yaw_deg: float) -> np.ndarray:
    """X turned by yaw_deg about the vertical through its own origin and shifted by dp (W)."""
    out = X.copy()
    out[:3, :3] = Rotation.from_euler("z", yaw_deg, degrees=True).as_matrix() @ X[:3, :3]
    out[:3, 3] = X[:3, 3] + dp
    return out


def _pose_error(X_a: np.ndarray, X_b: np.ndarray) -> tuple[float, float]:
    E = np.linalg.inv(X_a) @ X_b
    return 1000 * float(np.linalg.norm(E[:3, 3])), float(np.degrees(Rotation.from_matrix(E[:3, :3]).magnitude()))


def test_icp_recovers_a_move_from_a_new_view(bench):
    """The hammer moved 5 cm and turned 20 deg, seen again by the cameras (a new rendering)."""
    scene, X_WO_true, clouds_W = bench
    dp = 0.05 * np.array([np.cos(0.5), np.sin(0.5), 0.0])
    objects = tuple(dataclasses.replace(o, X_WO=_moved(o.X_WO, dp, 20.0)) if o.name == "target" else o
                    for o in scene.objects)
    X_WO_true_new, clouds_new = observe_scene(dataclasses.replace(scene, objects=objects))
    model = estimate_model("target", clouds_W["target"], 0.0)
    move_W = X_WO_true_new["target"] @ np.linalg.inv(X_WO_true["target"])
    X_WO_expected = move_W @ model.X_WO
    planned = _moved(X_WO_expected, [0.01, -0.005, 0.0], 5.0)  # a plan that missed by 1 cm and 5 deg
    for guess in (model.X_WO, planned):  # from where it was, and from where the plan put it
        tracked = reestimate_pose(clouds_W["target"], model.X_WO, clouds_new["target"], guess, name="target")
        mm, deg = _pose_error(X_WO_expected, tracked.X_WO)
        print(f"ICP: {mm:.2f} mm, {deg:.2f} deg off; fitness {tracked.fitness:.2f}, RMSE "
              f"{tracked.inlier_rmse_m * 1000:.1f} mm")
        assert mm <= 3.0 and deg <= 1.0 and tracked.fitness >= 0.9


def test_an_object_moved_far_is_found_again_without_a_guess(bench):
    """The hammer moved 14 cm and turned 150 deg (a fall or a roll no plan expected), seen again: ICP
    from its old pose is refused, the search over the whole view finds it (`relocalize_pose`)."""
    scene, X_WO_true, clouds_W = bench
    objects = tuple(dataclasses.replace(o, X_WO=_moved(o.X_WO, [0.12, -0.08, 0.0], 150.0)) if o.name == "target"
                    else o for o in scene.objects)
    X_WO_true_new, clouds_new = observe_scene(dataclasses.replace(scene, objects=objects))
    model = estimate_model("target", clouds_W["target"], 0.0)
    X_WO_expected = X_WO_true_new["target"] @ np.linalg.inv(X_WO_true["target"]) @ model.X_WO
    with pytest.raises(PerceptionError, match="moved too far from the guess"):
        reestimate_pose(clouds_W["target"], model.X_WO, clouds_new["target"], model.X_WO, name="target")
    found = relocalize_pose(clouds_W["target"], model.X_WO, clouds_new["target"], name="target")
    mm, deg = _pose_error(X_WO_expected, found.X_WO)
    assert mm <= 3.0 and deg <= 1.0 and found.fitness >= 0.9
    with pytest.raises(PerceptionError, match="object 'target': its new view does not match .* from 312 orientations"):
        relocalize_pose(clouds_W["target"], model.X_WO, clouds_new["box_2"], name="target")


def test_icp_recovers_a_move_of_a_noisy_resampled_cloud(bench):
    _, _, clouds_W = bench
    rng = np.random.default_rng(1)
    box = clouds_W["box_2"]
    X_WO = np.eye(4)
    X_WO[:3, 3] = box.mean(0) * [1, 1, 0]
    X_WO_new = _moved(X_WO, [0.03, 0.04, 0.0], -20.0)
    seen = box[rng.permutation(len(box))[:700]]  # another subset of the surface, with 1 mm noise
    new_W = (seen - X_WO[:3, 3]) @ X_WO_new[:3, :3].T + X_WO_new[:3, 3] + rng.normal(0.0, 0.001, seen.shape)
    tracked = reestimate_pose(box, X_WO, new_W, X_WO, name="box_2")
    mm, deg = _pose_error(X_WO_new, tracked.X_WO)
    assert mm <= 3.0 and deg <= 1.0


def test_icp_refuses_a_mismatch(bench):
    _, X_WO_true, clouds_W = bench
    X_mug = estimate_model("mug_1", clouds_W["mug_1"], 0.0).X_WO
    X_box = estimate_model("box_2", clouds_W["box_2"], 0.0).X_WO
    with pytest.raises(PerceptionError, match="object 'mug_1': its new view does not match"):
        reestimate_pose(clouds_W["mug_1"], X_mug, clouds_W["box_2"], X_box, name="mug_1")
    with pytest.raises(PerceptionError, match="object 'mug_1': 10 points in its new view"):
        reestimate_pose(clouds_W["mug_1"], X_mug, clouds_W["mug_1"][:10], X_mug, name="mug_1")
