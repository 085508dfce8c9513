"""The planner's view of a scene from its cameras alone (`knowledge="perceived"`).

`perceive_scene` estimates every seen object's model from its cloud (`estimate_objects`) and writes
the scene again in the estimated frames: each resting object at its estimate's pose X_WOe, the held
object's grasp in its estimated frame, and the task's target grasp in the target's estimated frame.

Frames: W world; O an object's frame as the scene gives it (its `X_WO`, or for the held object the
hand's pose and its grasp); Oe its estimated frame (`EstimatedModel.X_WO` at observation time).
Nothing of the true objects' geometry enters: O is used only to say the task (the target grasp) and
the held grasp in Oe, through X_OeO = X_WOe^-1 X_WO, and to hand the plan back in the scene's frames.
For the held object X_WO = X_WG X_GO is the hand's pose (the robot's own state) composed with the
grasp the scene states, so X_OeG = X_OeO X_OG is the hand seen from the estimated frame.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np

from regrasp_tamp.gripper import grasp_in_frame
from regrasp_tamp.plan import Step
from regrasp_tamp.scene import Scene
from regrasp_tamp.world.errors import PerceptionError
from regrasp_tamp.world.estimate import EstimateConfig, EstimatedModel
from regrasp_tamp.world.scene_model import estimate_objects


@dataclass(frozen=True)
class PerceivedScene:
    """A scene as the cameras see it.

    `scene`: the objects that could be estimated, each at its estimated frame (resting: `X_WO` =
    X_WOe; held: its grasp in Oe), `asset` naming its model's body; the target grasp in the target's
    Oe. `models`: the estimates by object name. `X_OeO`: each object's scene frame O in its estimated
    frame. `unusable`: the objects no estimate could be made of (left out of the planner's world),
    with why.
    """

    scene: Scene
    models: dict[str, EstimatedModel]
    X_OeO: dict[str, np.ndarray]
    unusable: dict[str, str]

    def in_scene_frames(self, steps: Sequence[Step]) -> list[Step]:
        """Steps in the estimated frames Oe, in the scene's frames O: X_WO = X_WOe X_OeO, grasps into O."""
        return [replace(step, X_WO=step.X_WO @ self.X_OeO[step.object_name],
                        grasp=grasp_in_frame(np.linalg.inv(self.X_OeO[step.object_name]), step.grasp))
                for step in steps]

    def in_estimated_frames(self, steps: Sequence[Step]) -> list[Step]:
        """Steps in the scene's frames O, in the estimated frames Oe (the inverse of `in_scene_frames`)."""
        return [replace(step, X_WO=step.X_WO @ np.linalg.inv(self.X_OeO[step.object_name]),
                        grasp=grasp_in_frame(self.X_OeO[step.object_name], step.grasp)) for step in steps]


def perceive_scene(scene: Scene, clouds_W: Mapping[str, np.ndarray], X_WO: Mapping[str, np.ndarray],
                   config: EstimateConfig | None = None) -> PerceivedScene:
    """`scene` as seen in `clouds_W` (each object's fused cloud in W). `X_WO`: each object's scene
    frame in W when the clouds were taken (the held one's from the hand).

    Raises `PerceptionError` naming the object when the target or the held object cannot be
    estimated; any other object that cannot is left out (`unusable`).
    """
    held = scene.held_object
    held_names = () if held is None else (held.name,)
    touched_W = {}  # the fingers hide where they touch the held object: its grasp's contact points
    if held is not None:
        X = X_WO[held.name]
        touched_W[held.name] = np.stack([held.grasp.p_Op, held.grasp.p_Oq]) @ X[:3, :3].T + X[:3, 3]
    models, unusable = estimate_objects(clouds_W, held_names, float(scene.X_WT[2, 3]), config, touched_W)
    for name in dict.fromkeys((scene.target_object, *held_names)):
        if name in unusable:
            raise PerceptionError(f"cannot plan without a model of '{name}': {unusable[name]}")
    X_OeO = {name: np.linalg.inv(model.X_WO) @ X_WO[name] for name, model in models.items()}
    objects = []
    for obj in scene.objects:
        if obj.name not in models:
            continue
        model = models[obj.name]
        if obj.in_gripper:
            objects.append(replace(obj, asset=model.name, grasp=grasp_in_frame(X_OeO[obj.name], obj.grasp)))
        else:
            objects.append(replace(obj, asset=model.name, X_WO=model.X_WO.copy()))
    target_grasp = grasp_in_frame(X_OeO[scene.target_object], scene.target_grasp)
    view = replace(scene, objects=tuple(objects), target_grasp=target_grasp)
    return PerceivedScene(view, models, X_OeO, unusable)


__all__ = ["PerceivedScene", "perceive_scene"]
