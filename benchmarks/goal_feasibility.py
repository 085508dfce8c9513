"""Which regrasp benchmark scenes have a goal at all: a stable pose of the target, on one of the
scene's supports (where it stands) or on the table, from which the target grasp is a valid grasping
operation (IK, collision-free approach and grasp).

The stable poses are the test dataset's physics-labelled ones for the (target, support) pair
(`data/test`, from `regrasp datagen --split test`), so this is an oracle's view, independent of
the placement sampler and of the search: an upper bound on what any planner can solve with one
target placement on one support (bridging two supports or leaning on two objects is not tried).

    .venv/bin/python benchmarks/goal_feasibility.py [--scenes 30] [--data data/test] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from regrasp_tamp.benchmark import benchmark_scenes
from regrasp_tamp.collision import PARKED_P_WO, CollisionWorld
from regrasp_tamp.operations import OperationChecker
from regrasp_tamp.placement.data import GROUND, PlacementDataset, pair_key
from regrasp_tamp.placement.geometry import translation, yaw_matrix

TABLE_SPOTS_XY = ((0.45, 0.22), (0.45, -0.22), (0.32, 0.0), (0.58, 0.05))


def goal_poses(scene, dataset: PlacementDataset, support: str | None, yaws: int = 8) -> list[np.ndarray]:
    """X_WO of the target in the dataset's stable poses on `support` (None: the table) as it stands."""
    target_asset = scene.object(scene.target_object).asset
    asset = GROUND if support is None else scene.object(support).asset
    key = pair_key(target_asset, asset)
    if key not in dataset.manifest["pairs"]:
        return []
    pair = dataset.pair(key)
    X_SO = pair.X_SO[pair.stable]
    if support is not None:
        X_WS = scene.object(support).X_WO
        return [X_WS @ X for X in X_SO]
    table_z = float(scene.X_WT[2, 3])
    frames = [translation([x, y, table_z]) @ yaw_matrix(2 * np.pi * k / yaws) for x, y in TABLE_SPOTS_XY
              for k in range(yaws)]
    return [X_WS @ X for X_WS in frames for X in X_SO]


def scene_feasibility(scene, dataset: PlacementDataset) -> dict:
    world = CollisionWorld(scene)
    checker = OperationChecker(world)
    target = scene.target_object
    parked = translation(PARKED_P_WO)
    others = [o.name for o in scene.objects if o.name != target]
    out = {}
    for support in [*others, None]:
        arrangement = {n: (scene.object(n).X_WO if n == support else parked) for n in others}
        world.set_held(None)
        world.set_arrangement(arrangement)
        poses = goal_poses(scene, dataset, support)
        screened = [X for X in poses if checker.screen_grasp(target, scene.target_grasp, X) is None]
        valid = 0
        for X in screened[:40]:
            world.set_arrangement({target: X})
            valid += checker.check_grasp(target, scene.target_grasp, X_WO=X).success
        out[support or "table"] = {"stable_poses": len(poses), "screen_ok": len(screened),
                                   "valid_of_first_40": valid}
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenes", type=int, default=30)
    parser.add_argument("--data", default="data/test")
    parser.add_argument("--json", metavar="OUT")
    args = parser.parse_args(argv)
    dataset = PlacementDataset(args.data)
    rows, start = [], time.perf_counter()
    for scene in tqdm(benchmark_scenes(args.scenes), desc="goal feasibility", unit="scene"):
        supports = scene_feasibility(scene, dataset)
        rows.append({"scene": scene.name, "target": scene.object(scene.target_object).asset,
                     "feasible": any(s["valid_of_first_40"] > 0 for s in supports.values()), "supports": supports})
    for r in rows:
        where = [f"{k} {v['valid_of_first_40']}/{v['screen_ok']}/{v['stable_poses']}" for k, v in r["supports"].items()]
        print(f"{r['scene']} {r['target']:15s} {'goal exists' if r['feasible'] else 'NO GOAL    '}  "
              f"(valid/screened/stable per support: {', '.join(where)})")
    feasible = sum(r["feasible"] for r in rows)
    print(f"{feasible} of {len(rows)} scenes have a goal pose on one support ({time.perf_counter() - start:.0f} s)")
    if args.json:
        Path(args.json).write_text(json.dumps({"feasible": feasible, "scenes": len(rows), "rows": rows}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
