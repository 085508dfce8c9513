"""`solve_regrasp(scene)`: perceive, search the regrasp graph, return a `Plan`.

Knowledge: with `knowledge="perceived"` (the default) the planner's object models are estimated from
the cameras' clouds alone (`world.perceive_scene`): collision geometry, settling, grasps, centres of
mass, turn-over faces, seeds and any physics check all come from the estimates, and the search runs
in the estimated object frames (the plan is handed back in the scene's); the planner's physics
checks run only with `world.physics_checks` (off: the sampler's classifier judges stability alone;
with `placements.judge_final` every candidate placement where it will be). With `knowledge="models"`
they are the library assets the scene names (the true models). The two differ only in where the
`ObjectModel`s come from.

Search: `best_first` (default) pops nodes by the number of pick-and-place steps so far, the
target's moves first at each depth, so the first plan found has the fewest steps the streams
allow; where the target must be turned onto another resting face first, the key adds the
placements the faces of its model say are still needed (`TurnOverSteering`); where its goals are
on supports only, the placements still needed to reach one (`GoalSteering`). `dfs` is the
paper's depth-first search. Where the streams run dry, the search is repeated with looser grasp
settings (`_attempts`).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace

import numpy as np

from regrasp_tamp.assets.user import true_models
from regrasp_tamp.gripper import grasps_match
from regrasp_tamp.manip.operations import target_grasp_infeasibility
from regrasp_tamp.object_model import KNOWLEDGE
from regrasp_tamp.physics.worker import start_worker
from regrasp_tamp.plan import Node, Plan, scene_hash
from regrasp_tamp.planner.config import PlannerConfig
from regrasp_tamp.planner.graph_search import SearchProblem, best_first, dfs
from regrasp_tamp.planner.models import Sampler
from regrasp_tamp.planner.search import RegraspSearch, unusable_objects
from regrasp_tamp.planner.streams import StageTimer
from regrasp_tamp.scene import Scene
from regrasp_tamp.sim.perception import observe_scene
from regrasp_tamp.sim.resting import settled_scene
from regrasp_tamp.world import PerceptionError, perceive_scene


def solve_regrasp(scene: Scene, *, sampler: Sampler | None = None, time_limit: float = 60.0, seed: int = 0,
                  config: PlannerConfig | None = None, clouds_W: dict[str, np.ndarray] | None = None,
                  progress: Callable[[dict], None] | None = None, knowledge: str = "perceived",
                  X_WO: dict[str, np.ndarray] | None = None) -> Plan:
    """Plan pick-and-place steps that end with the scene's target held in the target grasp.

    `sampler`: any placement sampler with `sample(object_points, support_points, ...)` (default:
    the learned one, `make_sampler("learned")`). `clouds_W`: the objects' observed partial clouds in
    W at their scene poses (default: rendered from the scene's cameras); `X_WO`, with `clouds_W`: the
    objects' frames in W when they were taken (default: the scene's poses, the held object's from the
    hand; a closed loop passes the poses it tracked). `knowledge`: where the
    object models come from, "perceived" (the clouds alone) or "models" (the library's; module doc);
    the plan's poses and grasps are in the scene's object frames either way. `progress`, if given, is
    called before each node the search pops with {"nodes", "edges", "elapsed_s", "search"} (the
    graph so far, seconds since the start, which of the `_attempts` searches runs, from 1).
    Planning failures are returned as a `Plan` with `success=False` and a reason.
    """
    if knowledge not in KNOWLEDGE:
        raise ValueError(f"knowledge: '{knowledge}' is not one of {', '.join(KNOWLEDGE)}")
    config = config or PlannerConfig()
    if knowledge == "perceived" and not config.world.physics_checks:
        config = replace(config, certification=replace(config.certification, enabled=False))
    given, scene = scene, settled_scene(scene)  # `settle: true` objects where they come to rest
    start = time.perf_counter()
    deadline = start + time_limit
    timer = StageTimer()
    sampler_name = type(sampler).__name__ if sampler is not None else "PlacementSampler"

    def result(success: bool, steps=(), reason: str = "", graph: dict | None = None) -> Plan:
        timer.seconds["total"] = time.perf_counter() - start
        return Plan(scene.name, success, tuple(steps), reason, dict(timer.seconds), graph or {},
                    config.search.algorithm, sampler_name, scene_hash(given))

    held = scene.held_object
    if held is not None and held.name == scene.target_object and grasps_match(held.grasp, scene.target_grasp):
        return result(True, reason="the target is already held in the target grasp")
    reason = target_grasp_infeasibility(scene)  # the gripper's limits need no model: before perceiving
    if reason:
        return result(False, reason=reason)
    if sampler is None:
        from regrasp_tamp.placement import make_sampler

        sampler = make_sampler("learned")
    if config.certification.enabled and config.certification.recovery_tilt_deg > 0.0:
        start_worker()  # the second physics process starts while the cameras render
    with timer.time("perception"):
        if X_WO is not None and clouds_W is not None:
            observed = dict(X_WO)
        else:
            observed, clouds_W = observe_scene(scene, clouds_W)
        unusable = unusable_objects(clouds_W)
        for name in (scene.target_object, held.name if held is not None else None):
            if name in unusable.get("moved", {}):
                return result(False, reason=f"'{name}' cannot be planned with: {unusable['moved'][name]}")
        view, perceived = scene, None  # the scene as the planner knows it
        if knowledge == "perceived":
            try:
                perceived = perceive_scene(scene, clouds_W, observed, config.world.estimate_config())
            except PerceptionError as err:
                return result(False, reason=str(err))
            view, models = perceived.scene, perceived.models
            observed = {name: model.X_WO for name, model in models.items()}
            clouds_W = {name: clouds_W[name] for name in models}
            for role in ("support", "moved"):
                unusable[role].update(perceived.unusable)
        else:
            models = true_models(scene)
    reason = target_grasp_infeasibility(view, models[scene.target_object], covering=perceived is not None)
    if reason:
        return result(False, reason=reason)
    graphs, failures = [], 0
    for k, attempt in enumerate(_attempts(config), start=1):
        search = RegraspSearch(view, sampler, models, attempt, seed, deadline, timer, clouds_W, observed,
                               perceived=perceived is not None)
        report = None if progress is None else (lambda s=search, k=k: progress(
            {"nodes": len(s.graph.nodes), "edges": len(s.graph.edges), "elapsed_s": time.perf_counter() - start,
             "search": k}))
        found = _run(search, report)
        graphs.append(_graph(search, found.expanded))
        failures += found.failures
        if found.plan is not None:
            steps = found.plan if perceived is None else perceived.in_scene_frames(found.plan)
            return result(True, steps, graph=_sum_graphs(graphs, unusable))
        if time.perf_counter() >= deadline:
            break
    graph = _sum_graphs(graphs, unusable)
    if time.perf_counter() >= deadline:
        why = f"no plan found within the time limit of {time_limit:.0f} s"
    else:
        why = (f"the streams ran dry: no reachable sequence of up to {config.search.max_depth} placements "
               "reaches the target grasp")
    if failures:
        why += f" ({failures} candidate plans failed: a placement unstable in Drake, or no arm motion)"
    return result(False, reason=f"{why}; {graph['nodes']} nodes, {graph['edges']} edges", graph=graph)


def _run(search: RegraspSearch, report: Callable[[], None] | None = None):
    """The search loop its config names, over the search's graph; `report()` before each pop."""

    def on_pop():
        if report is not None:
            report()
        return search.timer.time("search")

    def reach(node: Node):
        goal_op = search.goal_operation(node)
        if goal_op is None:
            return None, False
        steps = search.realiser.realise(node, goal_op)
        return steps, steps is None

    problem = SearchProblem(
        root=search.root,
        streams=lambda node: [(target_only, search.children(node, target_only)) for target_only in (True, False)],
        reach=reach, node_id=lambda node: node.id, alive=search.graph.is_alive, deadline=search.deadline,
        on_pop=on_pop)
    if search.config.search.algorithm == "dfs":
        return dfs(problem, depth=lambda node: node.depth)
    return best_first(problem, search.priority)


def _attempts(config: PlannerConfig) -> list[PlannerConfig]:
    """The configurations searched in turn while the streams run dry: `config`, then with the arm
    as close to the table at grasps and placements as `GraspConfig.fallback_table_clearance_m`, then also with
    picks as far as `fallback_com_offset_m` from the centre of mass."""
    def looser(base: PlannerConfig, **grasps) -> PlannerConfig:
        return replace(base, grasps=replace(base.grasps, **grasps))

    grasps = config.grasps
    out = [config]
    if grasps.fallback_table_clearance_m is not None and grasps.table_clearance_m is None:
        out.append(looser(out[-1], table_clearance_m=grasps.fallback_table_clearance_m))
    wider = grasps.fallback_com_offset_m
    if wider is not None and wider > grasps.max_com_offset_m:
        out.append(looser(out[-1], max_com_offset_m=wider))
    return out


def _graph(search: RegraspSearch, expanded: int) -> dict:
    return {"nodes": len(search.graph.nodes), "edges": len(search.graph.edges), "expanded": expanded,
            "placement_queries": search.placements.calls, "dropped_edges": len(search.graph.dead)}


def _sum_graphs(graphs: list[dict], unusable: dict[str, dict[str, str]]) -> dict:
    """The sizes of the graphs searched, added up, how many were searched, and (where any) the
    objects the planner could not use as a support or move, with why."""
    out = {**{k: sum(g[k] for g in graphs) for k in graphs[0]}, "searches": len(graphs)}
    if any(unusable.values()):
        out["unusable"] = unusable
    return out


__all__ = ["solve_regrasp"]
