"""Concave supports collide as their real shape, not their convex hull: objects rest inside them."""

import numpy as np
import pytest
import trimesh
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from regrasp_tamp.assets import asset_library, asset_sdf, get_asset
from regrasp_tamp.paths import SDF_DIR


def drop(support: str, obj: str, X_WO_start: RigidTransform, seconds: float = 1.5):
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlant(MultibodyPlantConfig(time_step=0.002, contact_model="hydroelastic_with_fallback",
                                                      discrete_contact_approximation="lagged"), builder)
    parser = Parser(plant)
    parser.AddModels(str(SDF_DIR / "table.sdf"))
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("table_top"))
    parser.AddModels(str(asset_sdf(get_asset(support))))
    parser.AddModels(str(asset_sdf(get_asset(obj))))
    plant.Finalize()
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    plant.SetFreeBodyPose(plant_context, plant.GetBodyByName(support), RigidTransform())
    plant.SetFreeBodyPose(plant_context, plant.GetBodyByName(obj), X_WO_start)
    Simulator(diagram, context).AdvanceTo(seconds)
    X_WO = plant.GetBodyByName(obj).EvalPoseInWorld(plant_context)
    v = plant.GetBodyByName(obj).EvalSpatialVelocityInWorld(plant_context)
    return X_WO, np.linalg.norm(v.translational())


@pytest.mark.parametrize("support", ["bowl_00", "mug_00"])
def test_object_rests_inside_concave_support(support):
    spec = get_asset(support)
    rim = spec.extents_m[2]
    obj = "spoon_00"
    # bowl: the spoon tilted scoop-first above the centre; mug: dropped handle-up into the opening
    if support == "bowl_00":
        start = RigidTransform(RollPitchYaw(0, -0.5, 0), [0.0, 0, rim + 0.03])
    else:
        start = RigidTransform(RollPitchYaw(0, -np.pi / 2 + 0.15, 0), [0.0, 0, rim - 0.02])
    X_WO, speed = drop(support, obj, start)
    points = get_asset(obj).mesh.vertices @ X_WO.rotation().matrix().T + X_WO.translation()
    assert speed < 0.02
    # the object's lowest point is well below the rim: it is inside, not lying on a hull's lid
    assert points[:, 2].min() < rim - 0.02, (points[:, 2].min(), rim)
    assert np.linalg.norm(points[np.argmin(points[:, 2]), :2]) < 0.5 * spec.extents_m[0]


def test_box_cavity_is_free_space():
    """The middle of an open box is outside every collision piece (a hull would contain it)."""
    box = next(a for _, a in sorted(asset_library().items()) if a.category == "box" and len(a.parts) > 1)
    centre = np.array([[0.0, 0.0, box.extents_m[2] * 0.6]])
    assert not any(trimesh.convex.is_convex(p.mesh) and p.mesh.contains(centre)[0] for p in box.parts)
    assert trimesh.convex.convex_hull(box.mesh.vertices).contains(centre)[0]
