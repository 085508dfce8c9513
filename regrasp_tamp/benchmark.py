"""The regrasp benchmark (paper, Appendices C and G): held-out scenes, learned vs random sampler.

    regrasp bench regrasp --scenes 30 --json OUT [--time-limit 60]

The scenes are generated once by `scene_gen.generate_scene` (fixed seed) and kept as YAML in
`benchmarks/scenes/`, so every run plans the same problems.
"""

from __future__ import annotations

import dataclasses
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from tqdm import tqdm

from regrasp_tamp.paths import REPO_ROOT
from regrasp_tamp.scene import Scene
from regrasp_tamp.streams import STAGES

if TYPE_CHECKING:
    from regrasp_tamp.planner import PlannerConfig

BENCH_SCENES_DIR = REPO_ROOT / "benchmarks" / "scenes"
BENCH_SEED = 2021


def benchmark_scenes(num: int, directory: Path = BENCH_SCENES_DIR, seed: int = BENCH_SEED) -> list[Scene]:
    """The first `num` benchmark scenes, generated (and written) when missing."""
    from regrasp_tamp.scene_gen import generate_scene

    directory.mkdir(parents=True, exist_ok=True)
    scenes = []
    for i in tqdm(range(num), desc="benchmark scenes", unit="scene", leave=False):
        path = directory / f"bench_{i:02d}.yaml"
        if not path.exists():
            scene = generate_scene(i, seed)
            path.write_text(f"# regrasp benchmark scene {i} (scene_gen seed {seed}); generated, do not edit\n"
                            + scene.to_yaml())
        scenes.append(Scene.from_yaml(path))
    return scenes


def run_regrasp_benchmark(num_scenes: int, methods: tuple[str, ...] = ("learned", "random"),
                          time_limit: float = 60.0, seed: int = 0, execute: bool = False,
                          closed_loop: bool = False, planner: PlannerConfig | None = None,
                          models_dir: str | None = None, threads: int | None = None) -> dict:
    """One row per (scene, method) and a summary per method (`models_dir`: the learned sampler's
    weights, default models/; `threads`: its torch threads, default `PLANNER_THREADS`)."""
    from regrasp_tamp.placement import make_sampler
    from regrasp_tamp.planner import PlannerConfig, solve_regrasp

    planner = planner or PlannerConfig()
    scenes = benchmark_scenes(num_scenes)
    samplers = {m: make_sampler(m, models_dir, threads) for m in methods}
    rows = []
    for scene in tqdm(scenes, desc="regrasp benchmark", unit="scene"):
        for method, sampler in samplers.items():
            start = time.perf_counter()
            plan = solve_regrasp(scene, sampler=sampler, time_limit=time_limit, seed=seed,
                                 config=planner)
            row = {"scene": scene.name, "method": method, "success": plan.success, "steps": plan.num_steps,
                   "placements": plan.num_placements, "time_s": round(time.perf_counter() - start, 3),
                   "stage_times_s": {k: round(v, 3) for k, v in plan.timings_s.items()}, "graph": plan.graph,
                   "reason": plan.reason}
            if execute and plan.success:
                from regrasp_tamp.execution import execute as run_plan

                execution = run_plan(plan, scene, seed=seed)
                row["executed_success"] = execution.success
                row["execution_reason"] = execution.reason
                if closed_loop:
                    from regrasp_tamp.closed_loop import execute_closed_loop

                    looped = execute_closed_loop(plan, scene, sampler=sampler, time_limit=time_limit, seed=seed,
                                                 planner=planner)
                    row["executed_closed_loop_success"] = looped.success
                    row["closed_loop_replans"] = looped.replans
                    row["closed_loop_reaims"] = looped.reaims
                    row["closed_loop_reason"] = looped.reason
            elif execute:
                row["executed_success"] = False
                if closed_loop:
                    row["executed_closed_loop_success"] = False
            rows.append(row)
    summary = {}
    for method in methods:
        mine = [r for r in rows if r["method"] == method]
        ok = [r for r in mine if r["success"]]
        summary[method] = {
            "success_rate": round(len(ok) / len(mine), 4) if mine else 0.0,
            "median_time_s": round(float(np.median([r["time_s"] for r in mine])), 3) if mine else 0.0,
            "mean_steps": round(float(np.mean([r["steps"] for r in ok])), 2) if ok else 0.0,
            "mean_placements": round(float(np.mean([r["placements"] for r in ok])), 2) if ok else 0.0,
            "median_stage_times_s": {
                stage: round(float(np.median([r["stage_times_s"].get(stage, 0.0) for r in mine])), 3)
                for stage in STAGES},
        }
        for key in ("executed_success", "executed_closed_loop_success"):
            if mine and key in mine[0]:
                summary[method][f"{key}_rate"] = round(float(np.mean([r.get(key, False) for r in mine])), 4)
    return {"scenes": len(scenes), "time_limit_s": time_limit, "seed": seed, "planner": dataclasses.asdict(planner),
            "models": str(models_dir or "models"), "sampler_threads": getattr(samplers.get("learned"), "threads", None),
            "summary": summary, "rows": rows}
