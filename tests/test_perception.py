"""Point clouds are partial views of the right object, in the world frame, downsampled to 1024."""

import numpy as np
import pytest

from regrasp_tamp.assets import get_asset
from regrasp_tamp.scene import Scene
from regrasp_tamp.sim.perception import PerceptionConfig, check_point_cloud, load_point_cloud, observe_objects
from regrasp_tamp.sim.station import build_station

from .conftest import distance_to_mesh


@pytest.fixture(scope="module")
def observed(tabletop_path):
    station = build_station(Scene.from_yaml(tabletop_path))
    context = station.diagram.CreateDefaultContext()
    return station, context, observe_objects(station, context)


def _world_mesh(station, context, name):
    plant = station.plant
    X_WO = plant.EvalBodyPoseInWorld(plant.GetMyContextFromRoot(context), station.object_body(name)).GetAsMatrix4()
    mesh = get_asset(station.scene.object(name).asset).mesh.copy()
    mesh.apply_transform(X_WO)
    return mesh


def test_clouds_lie_on_their_own_object(observed):
    station, context, clouds = observed
    assert set(clouds) == {"spoon", "bowl", "box"}
    for name, points in clouds.items():
        assert 100 < len(points) <= 1024
        own = distance_to_mesh(_world_mesh(station, context, name), points)
        assert np.percentile(own, 99) < 0.004, name
        for other in set(clouds) - {name}:
            assert np.median(distance_to_mesh(_world_mesh(station, context, other), points)) > 0.03


def test_clouds_are_partial(observed):
    station, context, clouds = observed
    for name in ("bowl", "box"):
        mesh = _world_mesh(station, context, name)
        surface = mesh.sample(4000, seed=0)
        # the underside rests on the table and is never seen, while much of the surface lies there
        assert np.mean(surface[:, 2] < 0.001) > 0.1, name
        assert np.mean(clouds[name][:, 2] < 0.001) < 0.01, name


def test_noise_and_segmentation_errors_perturb_clouds(observed):
    station, context, clean = observed
    noisy = observe_objects(station, context, PerceptionConfig(depth_noise_std_m=0.005), np.random.default_rng(1))
    mesh = _world_mesh(station, context, "box")
    assert np.median(distance_to_mesh(mesh, noisy["box"])) > 2 * np.median(distance_to_mesh(mesh, clean["box"]))
    grown = observe_objects(station, context, PerceptionConfig(mask_error_px=3))
    assert np.percentile(distance_to_mesh(_world_mesh(station, context, "spoon"), grown["spoon"]), 95) > 0.004


def test_load_real_point_clouds(tmp_path, observed):
    import open3d as o3d

    points = observed[2]["bowl"]
    np.save(tmp_path / "cloud.npy", points)
    np.testing.assert_allclose(load_point_cloud(tmp_path / "cloud.npy"), points)
    o3d.io.write_point_cloud(str(tmp_path / "cloud.ply"), o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points)))
    np.testing.assert_allclose(load_point_cloud(tmp_path / "cloud.ply"), points, atol=1e-6)


@pytest.mark.parametrize("points, message", [
    (np.zeros((0, 3)), "has 0 points"),
    (np.full((10, 3), np.nan), "NaN"),
    (np.zeros((10, 2)), "shape"),
])
def test_bad_point_clouds_are_refused(points, message):
    with pytest.raises(ValueError, match=message):
        check_point_cloud(points, "object cloud")
