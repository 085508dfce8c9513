"""Closed-loop execution: when a placement drifts in physics, re-perceive and re-plan from the real state.

    run = execute_closed_loop(plan, scene, sampler=sampler)

The plan is executed (`execution.execute`) until a placement goes off plan (the object settled
elsewhere by more than the target grasp's own tolerance, 5 mm / 5 deg: the plan's later grasps
of it would miss by that much; or a support was pushed); the simulation's state there (every object's pose and the
arm's joint angles, the hand empty and open) becomes a new scene with the same target and target
grasp, the planner perceives it through the scene's cameras and plans again, and the new plan
runs from that state. At most `max_replans` times; the run succeeds when the last segment ends
with the target grasp. The poses come from the simulator: a perfect pose tracker is assumed.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from regrasp_tamp.execution import Execution, ExecutionConfig, execute
from regrasp_tamp.plan import Plan
from regrasp_tamp.planner import PlannerConfig, solve_regrasp
from regrasp_tamp.scene import Scene, SceneError, SceneObject


@dataclass(frozen=True)
class ClosedLoopExecution:
    """Every (plan, execution) segment run, and the outcome of the last."""

    success: bool
    reason: str
    segments: tuple[tuple[Plan, Execution], ...]

    @property
    def replans(self) -> int:
        return len(self.segments) - 1

    def summary_lines(self) -> list[str]:
        head = "executed" if self.success else f"execution failed: {self.reason}"
        lines = [f"{head} ({self.replans} re-plans)"]
        for k, (plan, run) in enumerate(self.segments):
            lines.append(f" segment {k + 1}: {len(plan.steps)} planned steps, {len(run.steps)} run"
                         + (f", drifted: {run.reason}" if run.drifted else ""))
        return lines


def scene_at_state(scene: Scene, run: Execution, index: int) -> Scene:
    """`scene` with every object where `run` left it (all resting: the hand is empty after a place)
    and the robot starting at the arm configuration it ended in."""
    objects = tuple(SceneObject(o.name, o.asset, X_WO=run.final_X_WO[o.name]) for o in scene.objects)
    return dataclasses.replace(scene, objects=objects, q0=tuple(float(q) for q in run.final_q),
                               source=f"{scene.source} (state after segment {index})")


def execute_closed_loop(plan: Plan, scene: Scene, *, sampler=None, max_replans: int = 2,
                        time_limit: float = 30.0, seed: int = 0, planner: PlannerConfig | None = None,
                        config: ExecutionConfig | None = None) -> ClosedLoopExecution:
    """Run `plan`, re-planning (with `sampler`, `time_limit` per re-plan) after each drifted placement."""
    config = config or ExecutionConfig()
    watchful = dataclasses.replace(config, placement_tol_m=min(config.placement_tol_m, config.grasp_tol_m),
                                   placement_tol_deg=min(config.placement_tol_deg, config.grasp_tol_deg))
    segments: list[tuple[Plan, Execution]] = []
    for k in range(max_replans + 1):
        run = execute(plan, scene, seed=seed, config=dataclasses.replace(watchful, stop_on_drift=k < max_replans))
        segments.append((plan, run))
        if not run.drifted:
            return ClosedLoopExecution(run.success, run.reason, tuple(segments))
        try:
            scene = scene_at_state(scene, run, k + 1)
            plan = solve_regrasp(scene, sampler=sampler, time_limit=time_limit, seed=seed, config=planner)
        except (SceneError, ValueError) as err:
            return ClosedLoopExecution(False, f"after '{run.reason}', the state could not be re-planned from: {err}",
                                       tuple(segments))
        if not plan.success:
            return ClosedLoopExecution(False, f"after '{run.reason}', re-planning failed: {plan.reason}",
                                       tuple(segments))
    raise AssertionError("unreachable: the last segment runs without stop_on_drift")


__all__ = ["ClosedLoopExecution", "execute_closed_loop", "scene_at_state"]
