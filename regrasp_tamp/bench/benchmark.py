"""The regrasp benchmark (paper, Appendices C and G): held-out scenes, learned vs random sampler.

    regrasp bench regrasp --scenes 30 --json OUT [--time-limit 60]

The scenes are generated once by `scene_gen.generate_scene` (fixed seed) and kept as YAML in
`regrasp_tamp/resources/scenes/benchmark/`, so every run plans the same problems.
"""

from __future__ import annotations

import dataclasses
import os
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from tqdm import tqdm

from regrasp_tamp.paths import BENCH_SCENES_DIR
from regrasp_tamp.planner.streams import STAGES
from regrasp_tamp.scene import Scene

if TYPE_CHECKING:
    from regrasp_tamp.distributed import RayConfig
    from regrasp_tamp.planner import PlannerConfig

BENCH_SEED = 2021


def benchmark_scenes(num: int, directory: Path = BENCH_SCENES_DIR, seed: int = BENCH_SEED) -> list[Scene]:
    """The first `num` benchmark scenes, generated (and written) when missing."""
    from regrasp_tamp.bench.scene_gen import generate_scene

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


def machine_reference_s(repeats: int = 3) -> dict[str, float]:
    """Seconds a fixed workload takes (the median of `repeats`): pure Python, numpy and one-thread
    torch kernels like the planner's, none of this package's code. This machine's speed drifts by
    tens of per cent between sittings; benchmark medians from two runs compare only in proportion
    to their references."""
    import torch

    rng = np.random.default_rng(0)
    planes = rng.random((3, 64, 2048), dtype=np.float32)
    generator = torch.Generator().manual_seed(0)
    x = torch.randn(4096, 64, generator=generator)
    weights = [torch.randn(64, 128, generator=generator) / 8, torch.randn(128, 128, generator=generator) / 11]

    def python() -> None:
        table: dict[int, list[int]] = {}
        for i in range(2_000_000):
            table.setdefault(i % 997, []).append(i * 3 % 7)

    def numpy() -> None:
        best = np.full(planes.shape[1:], np.inf, np.float32)
        for i in range(1536):
            d2 = ((planes - planes[:, :, i % 2048, None]) ** 2).sum(0)
            np.minimum(best, d2, out=best)

    def torch_kernels() -> None:
        h = x
        for _ in range(80):
            h = torch.relu(x @ weights[0]) @ weights[1]
        torch.cdist(h[:256, :3], h[:, :3]).topk(16, dim=-1, largest=False)

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        times: dict[str, list[float]] = {"python": [], "numpy": [], "torch": []}
        for _ in range(repeats):
            for name, work in (("python", python), ("numpy", numpy), ("torch", torch_kernels)):
                start = time.perf_counter()
                work()
                times[name].append(time.perf_counter() - start)
    finally:
        torch.set_num_threads(threads)
    out = {name: round(float(np.median(t)), 4) for name, t in times.items()}
    out["total"] = round(sum(out.values()), 4)
    return out


def machine_description() -> dict:
    """The CPU (model, cores, widest vector instructions) and the versions of the libraries the plans
    depend on: two sittings on different CPUs or library releases can round the networks' and the
    geometry's floats differently, and a search whose candidates tie can then take another way."""
    import platform
    from importlib.metadata import PackageNotFoundError, version

    model, flags = platform.processor(), set()
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.exists():
        for line in cpuinfo.read_text().splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "model name":
                model = value.strip()
            elif key.strip() == "flags":
                flags = set(value.split())
    versions = {}
    for package in ("numpy", "scipy", "torch", "drake", "pybullet", "trimesh", "ompl", "open3d"):
        try:
            versions[package] = version(package)
        except PackageNotFoundError:
            versions[package] = None
    vector = [f for f in ("avx2", "avx512f") if f in flags]
    return {"cpu": model, "cores": os.cpu_count(), "vector_instructions": vector,
            "python": platform.python_version(), "packages": versions}


def plan_row(scene: Scene, method: str, sampler, time_limit: float, seed: int, execute: bool, closed_loop: bool,
             planner: PlannerConfig, knowledge: str = "perceived", **solve_kwargs) -> dict:
    """The row of one (scene, method): plan (`solve_kwargs` go to `solve_regrasp` as they are),
    and with `execute` run the plan in simulation (open loop, and with `closed_loop` closed loop)."""
    from regrasp_tamp.planner import solve_regrasp

    start = time.perf_counter()
    plan = solve_regrasp(scene, sampler=sampler, time_limit=time_limit, seed=seed,
                         config=planner, knowledge=knowledge, **solve_kwargs)
    row = {"scene": scene.name, "method": method, "success": plan.success, "steps": plan.num_steps,
           "placements": plan.num_placements, "time_s": round(time.perf_counter() - start, 3),
           "stage_times_s": {k: round(v, 3) for k, v in plan.timings_s.items()}, "graph": plan.graph,
           "reason": plan.reason}
    if execute and plan.success:
        from regrasp_tamp.execution.open_loop import execute as run_plan

        execution = run_plan(plan, scene, seed=seed)
        row["executed_success"] = execution.success
        row["execution_reason"] = execution.reason
        if closed_loop:
            from regrasp_tamp.execution.closed_loop import execute_closed_loop

            looped = execute_closed_loop(plan, scene, sampler=sampler, time_limit=time_limit, seed=seed,
                                         planner=planner, knowledge=knowledge)
            row["executed_closed_loop_success"] = looped.success
            row["closed_loop_replans"] = looped.replans
            row["closed_loop_reaims"] = looped.reaims
            row["closed_loop_reason"] = looped.reason
    elif execute:
        row["executed_success"] = False
        if closed_loop:
            row["executed_closed_loop_success"] = False
    return row


def _scene_rows(scene: Scene, methods: tuple[str, ...], models_dir: str | None, threads: int | None,
                options: dict) -> list[dict]:
    """One scene's rows, one per method: a Ray task, its samplers made once per worker process."""
    from regrasp_tamp.distributed import per_process

    samplers = per_process(_samplers, methods, models_dir, threads)
    return [plan_row(scene, method, samplers[method], **options) for method in methods]


def _samplers(methods: tuple[str, ...], models_dir: str | None, threads: int | None) -> dict:
    from regrasp_tamp.placement import make_sampler

    return {m: make_sampler(m, models_dir, threads) for m in methods}


def run_regrasp_benchmark(num_scenes: int, methods: tuple[str, ...] = ("learned", "random"),
                          time_limit: float = 60.0, seed: int = 0, execute: bool = False,
                          closed_loop: bool = False, planner: PlannerConfig | None = None,
                          models_dir: str | None = None, threads: int | None = None,
                          ray: RayConfig | None = None, knowledge: str = "perceived",
                          scene_seed: int = BENCH_SEED) -> dict:
    """One row per (scene, method) and a summary per method (`models_dir`: the learned sampler's
    weights, default the shipped weights; `threads`: its torch threads, default `PLANNER_THREADS`). With `ray`
    every scene is a Ray task on one CPU (docs/scale.md); the rows come in scene order either way.
    `knowledge`: where the planner's object models come from (`solve_regrasp`), recorded at the top.
    `scene_seed`: another seed draws a fresh set of scenes (`scene_gen`, written to
    out/bench_scenes_seed<seed>/), to check a change on scenes it was not developed on."""
    from regrasp_tamp.planner import PlannerConfig

    planner = planner or PlannerConfig()
    directory = BENCH_SCENES_DIR if scene_seed == BENCH_SEED else Path("out") / f"bench_scenes_seed{scene_seed}"
    scenes = benchmark_scenes(num_scenes, directory, scene_seed)
    samplers = _samplers(tuple(methods), models_dir, threads)
    options = {"time_limit": time_limit, "seed": seed, "execute": execute, "closed_loop": closed_loop,
               "planner": planner, "knowledge": knowledge}  # `plan_row`'s per-scene keyword arguments
    reference_before = machine_reference_s()
    rows = []
    if ray is None:
        for scene in tqdm(scenes, desc="regrasp benchmark", unit="scene"):
            for method, sampler in samplers.items():
                rows.append(plan_row(scene, method, sampler, **options))
    else:
        from regrasp_tamp.distributed import JobsFailed, run_jobs

        by_scene: dict[str, list[dict]] = {}
        jobs = [(scene.name, (scene, tuple(methods), models_dir, threads, options)) for scene in scenes]
        report = run_jobs(_scene_rows, jobs, by_scene.__setitem__, workers=os.cpu_count() or 1, ray=ray)
        if report.failures:
            raise JobsFailed("scenes", report.failures)
        rows = [row for scene in scenes for row in by_scene[scene.name]]
    machine = {"before": reference_before, "after": machine_reference_s()}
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
    return {"scenes": len(scenes), "scene_seed": scene_seed, "knowledge": knowledge, "time_limit_s": time_limit,
            "seed": seed, "planner": dataclasses.asdict(planner),
            "models": str(models_dir or "models"), "sampler_threads": getattr(samplers.get("learned"), "threads", None),
            "machine": machine_description(), "machine_reference_s": machine, "summary": summary, "rows": rows}
