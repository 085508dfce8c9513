"""Do a plan's placements hold in Drake, the engine plans are executed in?

The planner certifies every placement with the dataset's PyBullet protocol (`certification`).
For each benchmark scene (the first N), this plans with the learned sampler, checks every
placement of the plan with the same protocol in Drake (`DrakeOracle`: released 1 cm above the
planned pose), compares Drake's rest pose with the planned one (`CertificationConfig.drake_agreement`),
then executes the plan open loop and records how far each placement really went off plan. So it
says how often the two engines disagree on the placements that matter, and whether Drake's
verdict foretells the executed drift.

    .venv/bin/python benchmarks/plan_physics.py [--scenes 30] [--time-limit 60] [--json OUT]
"""

from __future__ import annotations

import argparse
import json

import numpy as np
from tqdm import tqdm

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.bench.benchmark import benchmark_scenes
from regrasp_tamp.execution.open_loop import ExecutionConfig, execute
from regrasp_tamp.physics.drake import drake_oracle
from regrasp_tamp.physics.protocol import pose_change
from regrasp_tamp.placement import make_sampler
from regrasp_tamp.planner import PlannerConfig, solve_regrasp


def placement_rows(scene, plan) -> list[dict]:
    """One row per place step of `plan`: Drake's verdict on its placement and the rest pose's shift."""
    assets = {o.name: o.asset for o in scene.objects}
    poses = {o.name: o.X_WO for o in scene.objects}
    tol_m, tol_deg = PlannerConfig().certification.drake_agreement
    rows = []
    for index, step in enumerate(plan.steps, start=1):
        if step.kind != "place":
            continue
        on_object = step.support in assets
        X_WS = poses[step.support] if on_object else np.diag([1.0, 1.0, 1.0, 1.0])
        if not on_object:
            X_WS[2, 3] = float(scene.X_WT[2, 3])
        X_SO = np.linalg.inv(X_WS) @ step.X_WO
        result = drake_oracle().check(get_asset(assets[step.object_name]),
                                      get_asset(assets[step.support]) if on_object else None, X_SO)
        shift_m, turn_deg = pose_change(X_SO, result.X_SO_rest)
        rows.append({"scene": scene.name, "step": index, "object": step.object_name, "support": step.support,
                     "on_object": on_object, "drake": result.reason, "drake_shift_mm": round(1000 * shift_m, 2),
                     "drake_turn_deg": round(turn_deg, 2),
                     "drake_agrees": bool(result.stable and shift_m <= tol_m and turn_deg <= tol_deg)})
        poses[step.object_name] = step.X_WO
    return rows


def _describe(row: dict) -> str:
    executed = (f"{row['executed_off_mm']:.1f} mm / {row['executed_off_deg']:.1f} deg" if row["executed"]
                else "not reached")
    return (f"{row['object']} on {row['support']}: Drake {row['drake']} {row['drake_shift_mm']:.1f} mm / "
            f"{row['drake_turn_deg']:.1f} deg, executed {executed}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=30)
    parser.add_argument("--time-limit", type=float, default=60.0)
    parser.add_argument("--json", help="write the rows and the summary here")
    args = parser.parse_args()

    sampler = make_sampler("learned")
    config = ExecutionConfig()
    rows, plans = [], 0
    for scene in tqdm(benchmark_scenes(args.scenes), desc="plan, check in Drake, execute", unit="scene"):
        plan = solve_regrasp(scene, sampler=sampler, time_limit=args.time_limit, seed=0)
        if not plan.success:
            continue
        plans += 1
        checked = placement_rows(scene, plan)
        run = execute(plan, scene, seed=0, config=config)
        records = {r.index: r for r in run.steps}
        for row in checked:
            record = records.get(row["step"])
            row["executed"] = record is not None
            if record is not None:
                row["executed_off_mm"] = round(1000 * record.position_error_m, 2)
                row["executed_off_deg"] = round(record.rotation_error_deg, 2)
                row["executed_on_plan"] = bool(record.position_error_m <= config.placement_tol_m
                                               and record.rotation_error_deg <= config.placement_tol_deg)
        rows += checked
        tqdm.write(f"{scene.name}: " + "; ".join(_describe(r) for r in checked))
    ran = [r for r in rows if r["executed"]]
    summary = {
        "plans": plans,
        "placements": len(rows),
        "drake_agrees": sum(r["drake_agrees"] for r in rows),
        "on_objects": sum(r["on_object"] for r in rows),
        "on_objects_drake_agrees": sum(r["drake_agrees"] for r in rows if r["on_object"]),
        "executed": len(ran),
        "executed_off_plan": sum(not r["executed_on_plan"] for r in ran),
        "off_plan_that_drake_flagged": sum(not r["executed_on_plan"] and not r["drake_agrees"] for r in ran),
        "on_plan_that_drake_flagged": sum(r["executed_on_plan"] and not r["drake_agrees"] for r in ran),
    }
    print(json.dumps(summary, indent=1))
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"summary": summary, "rows": rows, "time_limit_s": args.time_limit}, f, indent=1)


if __name__ == "__main__":
    main()
