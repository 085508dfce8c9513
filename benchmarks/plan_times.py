"""Planning time of named benchmark scenes, after a warm-up plan (the physics worker, Drake's diagrams).

To compare two versions of the code in one sitting, interleave them scene by scene, each from its
own checkout on PYTHONPATH (the machine's speed drifts by tens of per cent between sittings):

    git worktree add /tmp/old <commit>
    for s in bench_00 bench_04; do for v in /tmp/old $PWD; do
      REGRASP_TAMP_CACHE=$PWD/.cache PYTHONPATH=$v .venv/bin/python benchmarks/plan_times.py $s
    done; done

Each line: the checkout, the scene, success, steps, seconds, and the plan's stage times.
"""

from __future__ import annotations

import argparse
import json
import time

import regrasp_tamp
from regrasp_tamp.bench.benchmark import benchmark_scenes
from regrasp_tamp.placement import make_sampler
from regrasp_tamp.planner import solve_regrasp


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="+", help="benchmark scene names, e.g. bench_00")
    parser.add_argument("--time-limit", type=float, default=60.0)
    parser.add_argument("--warm-up", default="bench_06", help="scene planned first, untimed")
    args = parser.parse_args()
    scenes = {s.name: s for s in benchmark_scenes(30)}
    sampler = make_sampler("learned")
    solve_regrasp(scenes[args.warm_up], sampler=sampler, time_limit=args.time_limit, seed=0)
    checkout = regrasp_tamp.__file__.rsplit("/regrasp_tamp/", 1)[0]
    for name in args.scenes:
        start = time.perf_counter()
        plan = solve_regrasp(scenes[name], sampler=sampler, time_limit=args.time_limit, seed=0)
        print("TIME", checkout, name, plan.success, plan.num_steps, round(time.perf_counter() - start, 2),
              json.dumps({k: round(v, 2) for k, v in plan.timings_s.items()}), flush=True)


if __name__ == "__main__":
    main()
