"""The perceived world model: object models from the cameras' segmented partial clouds alone.

For planning without the true models (`knowledge="perceived"`): each object's shape, centre of
mass and a stated prior mass are estimated from its cloud fused from all cameras (`estimate_model`,
`estimate_scene`), and after a move its pose is estimated again from a new view by ICP
(`reestimate_pose`, from a guess; `relocalize_pose`, without one), never read from the simulator;
`perceive_scene` writes a scene again in the estimated frames for the planner. Nothing here looks
up the asset library: an `EstimatedModel` is an `ObjectModel` (name, parts, mesh, p_OScm, I_SScm_O,
mass_kg, extents_m, colour, cache_folder), plus the pose X_WO of its frame when it was seen.

Frames: W world (z up, z = 0 on the table top); clouds are in W. O the estimated object frame, following
the asset library's convention at observation time: axes parallel to W, origin at the centre of the
cloud's xy bounding box and at the height of the surface the object rests on (z = 0 in O is its lowest
point). Every failure is a `PerceptionError` (a `ValueError`) whose message names the object and the cause.
"""

from regrasp_tamp.world.errors import PerceptionError
from regrasp_tamp.world.estimate import SHAPES, EstimateConfig, EstimatedModel, clean_cloud, estimate_model
from regrasp_tamp.world.perceived_scene import PerceivedScene, perceive_scene
from regrasp_tamp.world.scene_model import TABLE_Z, estimate_objects, estimate_scene, support_height
from regrasp_tamp.world.tracking import TrackedPose, TrackingConfig, reestimate_pose, relocalize_pose

__all__ = [
    "SHAPES", "TABLE_Z", "EstimateConfig", "EstimatedModel", "PerceivedScene", "PerceptionError", "TrackedPose",
    "TrackingConfig", "clean_cloud", "estimate_model", "estimate_objects", "estimate_scene", "perceive_scene",
    "reestimate_pose", "relocalize_pose", "support_height",
]
