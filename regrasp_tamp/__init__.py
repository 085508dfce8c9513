"""regrasp_tamp: regrasp planning by learning to place, on Drake.

`Scene` (the scene format) is imported eagerly; `solve_regrasp` loads the planner on first use.
"""

from regrasp_tamp.scene import Grasp, Scene, SceneError

__all__ = ["Grasp", "Scene", "SceneError", "solve_regrasp"]


def __getattr__(name: str):
    if name == "solve_regrasp":
        from regrasp_tamp.planner import solve_regrasp

        return solve_regrasp
    raise AttributeError(f"module 'regrasp_tamp' has no attribute '{name}'")
