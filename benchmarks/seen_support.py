"""Do placements that touch no seen surface fall? The seen-support check against the true models.

For each scene (the first N benchmark scenes, or a fresh set with `--scene-seed`), this plans from
perception with the learned sampler and records every placement the search certifies together
with its verdict from `RegraspSearch.supported` (`manip.support.seen_contacts`), but lets every
placement through, so the search explores as with `world.seen_support=false`. Each recorded
placement is then checked on the *true* objects in the PyBullet oracle (the dataset's protocol: the
object released at the planned pose on its support, in the true frames X_WO = X_WOe X_OeO). The
summary counts, for placements on the table and on other objects, the kept and the dropped ones
that the oracle calls stable or not.

    .venv/bin/python benchmarks/seen_support.py [--scenes 30] [--scene-seed 2021] [--time-limit 30] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from tqdm import tqdm

import regrasp_tamp.planner.solve as solve_module
from regrasp_tamp.assets.user import true_models
from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR, BENCH_SEED, benchmark_scenes
from regrasp_tamp.physics.bullet import bullet_oracle
from regrasp_tamp.placement import make_sampler
from regrasp_tamp.planner import solve_regrasp
from regrasp_tamp.planner.search import RegraspSearch

MAX_PER_SCENE = 80  # the oracle takes about a second a placement


def recorded_placements(scene, sampler, time_limit: float) -> tuple[list[tuple[dict, object, bool]], dict]:
    """Plan `scene`, recording (node poses, placement, seen-support verdict) for every certified
    placement, all let through; and the perceived scene's X_OeO."""
    records, seen = [], {}
    perceive, supported = solve_module.perceive_scene, RegraspSearch.supported

    def perceive_and_keep(*args, **kwargs):
        seen["view"] = perceive(*args, **kwargs)
        return seen["view"]

    def record(search, node, placement):
        if len(records) < MAX_PER_SCENE:
            records.append((dict(node.poses), placement, supported(search, node, placement)))
        return True

    solve_module.perceive_scene, RegraspSearch.supported = perceive_and_keep, record
    try:
        solve_regrasp(scene, sampler=sampler, time_limit=time_limit, seed=0)
    finally:
        solve_module.perceive_scene, RegraspSearch.supported = perceive, supported
    return records, seen["view"].X_OeO


def scene_rows(scene, sampler, time_limit: float) -> list[dict]:
    records, X_OeO = recorded_placements(scene, sampler, time_limit)
    models, oracle, rows, keys = true_models(scene), bullet_oracle(), [], set()
    for poses, placement, kept in records:
        mover, support = placement.object_name, placement.support
        X_WO = placement.X_WO @ X_OeO[mover]
        key = (mover, support.name, tuple(np.round(X_WO[:3, 3], 4)))
        if key in keys:  # the same placement met again from another node
            continue
        keys.add(key)
        if support.is_table:
            result = oracle.check(models[mover], None, X_WO)
        else:
            X_WS = poses[support.name] @ X_OeO[support.name]
            result = oracle.check(models[mover], models[support.name], np.linalg.inv(X_WS) @ X_WO)
        rows.append({"scene": scene.name, "object": mover, "support": support.name, "on_table": support.is_table,
                     "seen_support": bool(kept), "stable": bool(result.stable), "oracle": result.reason,
                     "moved_m": round(float(result.object_translation_m), 4),
                     "moved_deg": round(float(result.object_rotation_deg), 2)})
    return rows


def summary(rows: list[dict]) -> dict:
    out = {}
    for where, on_table in (("on the table", True), ("on objects", False)):
        sel = [r for r in rows if r["on_table"] == on_table]
        out[where] = {f"{verdict}, {fate}": sum(1 for r in sel if r["seen_support"] == keep and r["stable"] == stable)
                      for verdict, keep in (("kept", True), ("dropped", False))
                      for fate, stable in (("stable", True), ("fell", False))}
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=30)
    parser.add_argument("--scene-seed", type=int, default=BENCH_SEED)
    parser.add_argument("--time-limit", type=float, default=30.0)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    fresh = args.scene_seed != BENCH_SEED
    directory = Path("out") / f"bench_scenes_seed{args.scene_seed}" if fresh else BENCH_SCENES_DIR
    scenes = benchmark_scenes(args.scenes, directory, args.scene_seed)
    sampler, rows = make_sampler("learned"), []
    for scene in tqdm(scenes, desc="scenes", unit="scene"):
        rows += scene_rows(scene, sampler, args.time_limit)
    result = {"scenes": len(scenes), "scene_seed": args.scene_seed, "time_limit_s": args.time_limit,
              "summary": summary(rows), "rows": rows}
    print(json.dumps(result["summary"], indent=1))
    if args.json:
        args.json.write_text(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
