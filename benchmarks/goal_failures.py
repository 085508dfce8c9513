"""Why the target grasp is refused at the nodes of a search: the failures of the goal test, counted.

Each scene is planned (learned sampler, `solve_regrasp`'s defaults, `--planner` overrides as for
`regrasp solve`), and every time the search asks whether the target grasp is a valid grasping
operation at a node (`RegraspSearch.goal_operation`) the answer is recorded: the screen's failure,
or the full check's failure and message, or valid. This says what keeps a search that runs out of
time from its goal (with estimated models: the fingers meeting the target's estimate, `FINGERS_BLOCKED`).

    .venv/bin/python benchmarks/goal_failures.py --scenes 20 --scene-seed 4545 [--only bench_03,bench_08]
        [--time-limit 30] [--planner world.grip_tolerance_m=0] [--json OUT]
"""

from __future__ import annotations

import argparse
import collections
import json
from pathlib import Path

from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR, BENCH_SEED, benchmark_scenes
from regrasp_tamp.placement import make_sampler
from regrasp_tamp.planner import PlannerConfig, solve_regrasp
from regrasp_tamp.planner.graph import hand
from regrasp_tamp.planner.search import RegraspSearch


def counted_goal_tests(scene, sampler, config: PlannerConfig, time_limit: float) -> tuple[dict, dict, object]:
    """Plan `scene`, counting the goal test's outcomes (and the full check's messages)."""
    outcomes, messages = collections.Counter(), collections.Counter()
    original = RegraspSearch.goal_operation

    def goal_operation(search, node):
        if node.held is not None or search.target not in node.poses:
            return None
        with search.world.at(node.poses, hand(node)):
            X_WO = node.poses[search.target]
            failure = search.checker.screen_grasp(search.target, search.scene.target_grasp, X_WO)
            if failure is not None:
                outcomes[f"screen: {failure.value}"] += 1
                return None
            op = search.checker.check_grasp(search.target, search.scene.target_grasp, X_WO=X_WO)
        outcomes["valid" if op.success else f"check: {op.failure.value}"] += 1
        if not op.success:
            messages[op.message] += 1
        return op if op.success else None

    RegraspSearch.goal_operation = goal_operation
    try:
        plan = solve_regrasp(scene, sampler=sampler, time_limit=time_limit, seed=0, config=config)
    finally:
        RegraspSearch.goal_operation = original
    return dict(outcomes), dict(messages.most_common(5)), plan


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=30)
    parser.add_argument("--scene-seed", type=int, default=BENCH_SEED)
    parser.add_argument("--only", help="comma-separated scene names")
    parser.add_argument("--time-limit", type=float, default=30.0)
    parser.add_argument("--planner", nargs="*", default=[], help="PlannerConfig overrides, section.field=value")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    fresh = args.scene_seed != BENCH_SEED
    directory = Path("out") / f"bench_scenes_seed{args.scene_seed}" if fresh else BENCH_SCENES_DIR
    scenes = benchmark_scenes(args.scenes, directory, args.scene_seed)
    if args.only:
        names = set(args.only.split(","))
        scenes = [s for s in scenes if s.name in names]
    config, sampler, rows = PlannerConfig().with_overrides(args.planner), make_sampler("learned"), []
    for scene in scenes:
        outcomes, messages, plan = counted_goal_tests(scene, sampler, config, args.time_limit)
        rows.append({"scene": scene.name, "planned": plan.success, "reason": plan.reason, "goal_tests": outcomes,
                     "messages": messages})
        print(f"{scene.name}: {'planned' if plan.success else plan.reason[:60]}; {outcomes}", flush=True)
    if args.json:
        args.json.write_text(json.dumps({"scene_seed": args.scene_seed, "time_limit_s": args.time_limit,
                                         "planner": args.planner, "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
