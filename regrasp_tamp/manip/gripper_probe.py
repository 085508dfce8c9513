"""The open gripper alone among the scene's table and objects: a collision test without IK."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from pydrake.math import RigidTransform

from regrasp_tamp.assets.library import asset_sdf
from regrasp_tamp.assets.table import table_sdf
from regrasp_tamp.manip.collision import TABLE_BODY
from regrasp_tamp.object_model import ObjectModel
from regrasp_tamp.paths import SDF_DIR
from regrasp_tamp.scene import Scene
from regrasp_tamp.sim.station import GRIPPER_JOINTS

PROBE_PARKED_P_WO = np.array([0.0, 0.0, -20.0])  # the probe's objects absent from an arrangement


class GripperProbe:
    """The gripper alone (open, or at a given opening), as a free body, among the scene's table and
    objects (a Drake SceneGraph of the same shapes the collision checker uses): does it meet any of
    them with G at X_WG? The gripper's shape is the same in every arm configuration (and when G is
    flipped), so a grasp whose gripper collides can be rejected without IK."""

    def __init__(self, scene: Scene, models: Mapping[str, ObjectModel], opening_m: float):
        from pydrake.geometry import CollisionFilterDeclaration, GeometrySet
        from pydrake.planning import RobotDiagramBuilder

        builder = RobotDiagramBuilder(time_step=0.0)
        plant, parser = builder.plant(), builder.parser()
        parser.SetAutoRenaming(True)
        gripper = parser.AddModels(str(SDF_DIR / "gripper.sdf"))[0]
        table = parser.AddModels(str(table_sdf(scene.table_size_m)))[0]
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName(TABLE_BODY, table), RigidTransform(scene.X_WT))
        instances = {o.name: parser.AddModels(str(asset_sdf(models[o.name])))[0] for o in scene.objects}
        plant.Finalize()
        self._diagram = builder.Build()
        self._plant = plant
        self._bodies = {name: plant.GetBodyByName(models[name].name, instance) for name, instance in instances.items()}
        environment = GeometrySet()
        for body in [plant.GetBodyByName(TABLE_BODY, table), *self._bodies.values()]:
            environment.Add(plant.GetCollisionGeometriesForBody(body))
        self._diagram.scene_graph().collision_filter_manager().Apply(
            CollisionFilterDeclaration().ExcludeWithin(environment))  # only the gripper's contacts count
        self._context = self._diagram.CreateDefaultContext()
        self._plant_context = plant.GetMyContextFromRoot(self._context)
        self._scene_graph_context = self._diagram.scene_graph().GetMyContextFromRoot(self._context)
        self._fingers = [plant.GetJointByName(joint, gripper) for joint in GRIPPER_JOINTS]
        self._opening_m = opening_m
        self._base = plant.GetBodyByName("gripper_base", gripper)
        X_BG = plant.GetFrameByName("grasp_frame", gripper).GetFixedPoseInBodyFrame().GetAsMatrix4()
        self._X_GB = np.linalg.inv(X_BG)

    def collides(self, X_WG: np.ndarray, arrangement: Mapping[str, np.ndarray], opening_m: float | None = None) -> bool:
        """Does the gripper with G at X_WG (fingers at `opening_m`, default the open hand) meet the
        table or an object of `arrangement` (name -> X_WO; the others are away)?"""
        plant, context = self._plant, self._plant_context
        for joint in self._fingers:
            joint.set_translation(context, 0.5 * (self._opening_m if opening_m is None else opening_m))
        plant.SetFreeBodyPose(context, self._base, RigidTransform(X_WG @ self._X_GB))
        for name, body in self._bodies.items():
            X_WO = arrangement.get(name)
            plant.SetFreeBodyPose(context, body, RigidTransform(PROBE_PARKED_P_WO) if X_WO is None
                                  else RigidTransform(np.asarray(X_WO, float)))
        query = self._diagram.scene_graph().get_query_output_port().Eval(self._scene_graph_context)
        return query.HasCollisions()


__all__ = ["GripperProbe"]
