"""Which regrasp benchmark scenes have a goal at all: a stable pose of the target, on one of the
scene's supports (where it stands) or on the table, from which the target grasp is a valid grasping
operation (IK, collision-free approach and grasp).

The stable poses are the test dataset's physics-labelled rest poses for the (target, support) pair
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

from regrasp_tamp.bench.benchmark import benchmark_scenes
from regrasp_tamp.manip.collision import PARKED_P_WO, CollisionWorld
from regrasp_tamp.manip.operations import OperationChecker
from regrasp_tamp.placement.data import GROUND, SOURCES, PlacementDataset, pair_key
from regrasp_tamp.placement.geometry import translation, yaw_matrix

TABLE_SPOTS_XY = ((0.45, 0.22), (0.45, -0.22), (0.32, 0.0), (0.58, 0.05))
SAME_FACE_DEG = 25.0
Z_W = np.array([0.0, 0.0, 1.0])


def goal_poses(scene, dataset: PlacementDataset, support: str | None, yaws: int = 8) -> list[np.ndarray]:
    """X_WO of the target in the dataset's rest poses on `support` (None: the table) as it stands:
    the stable poses found by dropping the object (source "drop"); the perturbed, sunk and lifted
    ones are labelled stable because physics brings them back within 3 cm / 30 deg of a rest pose,
    not because the object can stay there."""
    target_asset = scene.object(scene.target_object).asset
    asset = GROUND if support is None else scene.object(support).asset
    key = pair_key(target_asset, asset)
    if key not in dataset.manifest["pairs"]:
        return []
    pair = dataset.pair(key)
    X_SO = pair.X_SO[pair.stable & (pair.source == SOURCES.index("drop"))]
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
    held_target = scene.held_object is not None and scene.held_object.name == target
    out = {}
    for support in [*others, None]:
        arrangement = {n: (scene.object(n).X_WO if n == support else parked) for n in others}
        world.set_held(None)
        world.set_arrangement(arrangement)
        poses = goal_poses(scene, dataset, support)
        screened = [X for X in poses if checker.screen_grasp(target, scene.target_grasp, X) is None]
        valid = []
        for X in screened[:40]:
            world.set_arrangement({target: X})
            if checker.check_grasp(target, scene.target_grasp, X_WO=X).success:
                valid.append(X)
        out[support or "table"] = {"stable_poses": len(poses), "screen_ok": len(screened),
                                   "valid_of_first_40": len(valid)}
        if support is None and not held_target:
            # Same resting face as at the start: z_W seen in O within SAME_FACE_DEG of the start's.
            up_now = scene.object(target).X_WO[:3, :3].T @ Z_W
            same = [np.degrees(np.arccos(np.clip(up_now @ (X[:3, :3].T @ Z_W), -1, 1))) < SAME_FACE_DEG for X in valid]
            out["table"]["valid_on_start_face"] = int(sum(same))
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
    resting = [r["supports"]["table"] for r in rows if "valid_on_start_face" in r["supports"]["table"]]
    turn_only = sum(t["valid_of_first_40"] > 0 and t["valid_on_start_face"] == 0 for t in resting)
    support_only = sum(t["valid_of_first_40"] == 0 for t in resting)
    print(f"of the {len(resting)} scenes whose target starts on the table, {turn_only} have table goals only on "
          f"another resting face (a turn-over), {support_only} goals only on a support")
    if args.json:
        summary = {"feasible": feasible, "scenes": len(rows), "table_goals_only_on_another_face": turn_only,
                   "goals_only_on_a_support": support_only}
        Path(args.json).write_text(json.dumps({**summary, "rows": rows}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
