import numpy as np
import open3d as o3d
import pytest

from regrasp_tamp.paths import SCENES_DIR


@pytest.fixture(scope="session")
def teaser_path():
    return SCENES_DIR / "teaser.yaml"


@pytest.fixture(scope="session")
def tabletop_path():
    return SCENES_DIR / "tabletop.yaml"


def distance_to_mesh(mesh, points: np.ndarray) -> np.ndarray:
    """Unsigned distance from each point to a trimesh surface (open3d raycasting scene)."""
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(mesh.vertices.astype(np.float32)),
                        o3d.core.Tensor(mesh.faces.astype(np.uint32)))
    return scene.compute_distance(o3d.core.Tensor(np.asarray(points, dtype=np.float32))).numpy()


@pytest.fixture(scope="session")
def teaser_plan(teaser_path):
    """The teaser scene and its plan with the default (learned) sampler and the library's models
    (shared: planning takes a while). The tests of the planner's and the execution's mechanisms use
    it: they compare with physics on the true models; tests/test_perceived.py plans from perception."""
    from regrasp_tamp.planner import solve_regrasp
    from regrasp_tamp.scene import Scene

    scene = Scene.from_yaml(teaser_path)
    return scene, solve_regrasp(scene, time_limit=120.0, seed=0, knowledge="models")


@pytest.fixture(scope="session")
def physics_worker():
    """The planner's second physics process (`stability_worker`), ready for requests."""
    import os
    import time

    from regrasp_tamp.physics import worker as stability_worker

    turned_off = os.environ.get("REGRASP_PHYSICS_WORKER", "1") == "0"
    if turned_off and os.environ.get("REGRASP_CI") != "1":
        pytest.skip("the physics worker is turned off (REGRASP_PHYSICS_WORKER=0)")
    worker = stability_worker._worker()
    assert worker is not None, "the physics worker could not be started (or is turned off in CI)"
    deadline = time.monotonic() + 60.0
    while not worker.available() and time.monotonic() < deadline:
        time.sleep(0.2)
    assert worker.available(), "the physics worker did not start"
    return worker
