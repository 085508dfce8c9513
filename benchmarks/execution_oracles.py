"""Which link of planning from perception keeps plans from executing? Replace one link by an oracle.

Plans from perception (the default planner, learned sampler), executed open loop and closed loop
(re-perceiving after every step) in Drake's physics on the true objects, as `regrasp bench regrasp
--knowledge perceived --execute --closed-loop` does, with one link made perfect:

- `--judge oracle`: every placement the search certifies must stand in the PyBullet oracle on the
  *true* objects (the dataset's protocol, at the planned pose carried into the true frames,
  X_WO = X_WOe X_OeO), in place of `RegraspSearch.supported`: a perfect stability judge.
- `--tracking oracle`: after every step of the closed loop, the poses and the held grasp it
  believes are replaced by the simulator's (the clouds stay the cameras'): perfect tracking.

Both are diagnostics: they read the true models, which the planner never may. One row per scene
(planned, executed open and closed loop, the reasons), to a JSON that a rerun resumes.

    .venv/bin/python benchmarks/execution_oracles.py --judge oracle --scenes 20 --scene-seed S --out J.json
    .venv/bin/python benchmarks/execution_oracles.py --tracking oracle --scenes 20 --scene-seed S --out T.json
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

import numpy as np

import regrasp_tamp.execution.closed_loop as closed_loop
import regrasp_tamp.planner.solve as solve_module
from regrasp_tamp.assets.user import true_models
from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR, BENCH_SEED, benchmark_scenes
from regrasp_tamp.execution.open_loop import execute
from regrasp_tamp.execution.reperception import Look
from regrasp_tamp.gripper import X_OG_from_grasp
from regrasp_tamp.physics.bullet import bullet_oracle
from regrasp_tamp.placement import make_sampler
from regrasp_tamp.planner import solve_regrasp
from regrasp_tamp.planner.search import RegraspSearch


class OracleJudge:
    """`RegraspSearch.supported` replaced by the PyBullet oracle on the true objects of `scene`."""

    def __init__(self):
        self.oracle, self.models, self.X_OeO = bullet_oracle(), {}, {}
        self.judged = self.stable = 0

    def install(self) -> None:
        perceive = solve_module.perceive_scene

        def perceive_and_keep(*args, **kwargs):
            view = perceive(*args, **kwargs)
            self.X_OeO = view.X_OeO
            return view

        solve_module.perceive_scene = perceive_and_keep
        RegraspSearch.supported = lambda search, node, placement: self(node, placement)

    def __call__(self, node, placement) -> bool:
        mover = placement.object_name
        X_WO = placement.X_WO @ self.X_OeO[mover]
        if placement.support.is_table:
            result = self.oracle.check(self.models[mover], None, X_WO)
        else:
            support = placement.support.name
            X_WS = node.poses[support] @ self.X_OeO[support]
            result = self.oracle.check(self.models[mover], self.models[support], np.linalg.inv(X_WS) @ X_WO)
        self.judged += 1
        self.stable += bool(result.stable)
        return bool(result.stable)


def install_oracle_tracking() -> None:
    """Each closed-loop look's poses and held grasp replaced by the simulator's (`world`)."""
    look_again = closed_loop.look_again

    def perfect(world, previous, steps, held_width_m):
        seen = look_again(world, previous, steps, held_width_m)
        objects = tuple(dataclasses.replace(o, X_WO=world.object(o.name).X_WO, grasp=world.object(o.name).grasp)
                        for o in seen.scene.objects)
        X_WO = {}
        for obj in world.objects:
            if obj.X_WO is not None:
                X_WO[obj.name] = obj.X_WO
            else:  # in the hand: the hand's pose (the robot knows it) and the true grasp
                X_WG = seen.X_WO[obj.name] @ X_OG_from_grasp(seen.scene.object(obj.name).grasp)
                X_WO[obj.name] = X_WG @ np.linalg.inv(X_OG_from_grasp(obj.grasp))
        return Look(dataclasses.replace(seen.scene, objects=objects), seen.clouds_W, X_WO, seen.lost)

    closed_loop.look_again = perfect


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--judge", choices=("planner", "oracle"), default="planner")
    parser.add_argument("--tracking", choices=("cameras", "oracle"), default="cameras")
    parser.add_argument("--scenes", type=int, default=20)
    parser.add_argument("--scene-seed", type=int, default=BENCH_SEED)
    parser.add_argument("--only", default="", help="comma-separated scene names (default: all)")
    parser.add_argument("--time-limit", type=float, default=60.0)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    fresh = args.scene_seed != BENCH_SEED
    directory = Path("out") / f"bench_scenes_seed{args.scene_seed}" if fresh else BENCH_SCENES_DIR
    scenes = benchmark_scenes(args.scenes, directory, args.scene_seed)
    only = set(filter(None, args.only.split(",")))
    judge = OracleJudge() if args.judge == "oracle" else None
    if judge is not None:
        judge.install()
    if args.tracking == "oracle":
        install_oracle_tracking()
    sampler = make_sampler("learned")
    state = json.loads(args.out.read_text()) if args.out.exists() else {
        "judge": args.judge, "tracking": args.tracking, "scene_seed": args.scene_seed, "rows": []}
    done = {row["scene"] for row in state["rows"]}
    for scene in scenes:
        if scene.name in done or (only and scene.name not in only):
            continue
        if judge is not None:
            judge.models, judge.judged, judge.stable = true_models(scene), 0, 0
        plan = solve_regrasp(scene, sampler=sampler, time_limit=args.time_limit, seed=0)
        row = {"scene": scene.name, "planned": plan.success, "time_s": round(plan.timings_s.get("total", 0.0), 2),
               "reason": plan.reason}
        if judge is not None:
            row.update(judged=judge.judged, judged_stable=judge.stable)
        if plan.success:
            run = execute(plan, scene, seed=0)
            loop = closed_loop.execute_closed_loop(plan, scene, sampler=sampler, time_limit=args.time_limit, seed=0)
            row.update(open_loop=run.success, open_loop_reason=run.reason, closed_loop=loop.success,
                       closed_loop_reason=loop.reason, reaims=loop.reaims, replans=loop.replans)
        state["rows"].append(row)
        args.out.write_text(json.dumps(state, indent=1))
        print(json.dumps(row), flush=True)
    rows = state["rows"]
    print(f"{len(rows)} scenes: {sum(r['planned'] for r in rows)} planned, "
          f"{sum(r.get('open_loop', False) for r in rows)} executed open loop, "
          f"{sum(r.get('closed_loop', False) for r in rows)} closed loop")


if __name__ == "__main__":
    main()
