"""Which stability judge tells placements on estimates that stand from those that fall?

`record`: for each scene (the first N benchmark scenes, or a fresh set with `--scene-seed`), plan
from perception with the learned sampler and keep every placement the search certifies (up to 80 a
scene), with what a judge may see: the placed object's estimate and pose, the other objects' seen
clouds and poses at the node, and the sampler's score. Each placement is then
released on the *true* objects in the PyBullet oracle (the dataset's protocol, in the true frames
X_WO = X_WOe X_OeO): its label. Written to a pickle.

`evaluate`: the judges of `manip.support`, and the observed-face rule for the table, on the
recorded placements: per judge, kept and dropped against stable and fell, on the table and on
other objects.

    .venv/bin/python benchmarks/stability_judges.py record --scenes 20 --scene-seed S --out P.pkl
    .venv/bin/python benchmarks/stability_judges.py evaluate P.pkl [P2.pkl ...] [--json OUT]
"""

from __future__ import annotations

import argparse
import json
import pickle
from pathlib import Path

import numpy as np
from tqdm import tqdm

import regrasp_tamp.planner.solve as solve_module
from regrasp_tamp.assets.user import true_models
from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR, BENCH_SEED, benchmark_scenes
from regrasp_tamp.manip.support import stands_on_seen
from regrasp_tamp.physics.bullet import bullet_oracle
from regrasp_tamp.placement import make_sampler
from regrasp_tamp.planner import solve_regrasp
from regrasp_tamp.planner.search import RegraspSearch

MAX_PER_SCENE = 80  # the oracle takes about a second a placement


def recorded_placements(scene, sampler, time_limit: float) -> tuple[list[dict], dict]:
    """Plan `scene`, recording every certified placement (all let through) with what a judge sees;
    and the perceived scene's X_OeO."""
    records, seen = [], {}
    perceive, supported = solve_module.perceive_scene, RegraspSearch.supported

    def perceive_and_keep(*args, **kwargs):
        seen["view"] = perceive(*args, **kwargs)
        return seen["view"]

    def record(search, node, placement):
        if len(records) < MAX_PER_SCENE:
            support = placement.support
            mover = placement.object_name
            clouds = {name: search.placements.cloud_at(name, X) for name, X in node.poses.items() if name != mover}
            records.append({
                "object": mover, "support": support.name, "on_table": bool(support.is_table),
                "X_WO": np.asarray(placement.X_WO, float), "score": float(placement.score),
                "model": search.models[mover], "clouds_W": clouds, "table_z": float(search.scene.X_WT[2, 3]),
                "poses": dict(node.poses)})
        return True

    solve_module.perceive_scene, RegraspSearch.supported = perceive_and_keep, record
    try:
        solve_regrasp(scene, sampler=sampler, time_limit=time_limit, seed=0)
    finally:
        solve_module.perceive_scene, RegraspSearch.supported = perceive, supported
    return records, seen["view"].X_OeO


def scene_records(scene, sampler, time_limit: float) -> list[dict]:
    records, X_OeO = recorded_placements(scene, sampler, time_limit)
    models, oracle, out, keys = true_models(scene), bullet_oracle(), [], set()
    for r in records:
        mover, support = r["object"], r["support"]
        X_WO = r["X_WO"] @ X_OeO[mover]
        key = (mover, support, tuple(np.round(X_WO[:3, 3], 4)))
        if key in keys:  # the same placement met again from another node
            continue
        keys.add(key)
        if r["on_table"]:
            result = oracle.check(models[mover], None, X_WO)
        else:
            X_WS = r["poses"][support] @ X_OeO[support]
            result = oracle.check(models[mover], models[support], np.linalg.inv(X_WS) @ X_WO)
        r.update(scene=scene.name, stable=bool(result.stable), oracle=result.reason)
        out.append(r)
    return out


def record_main(args) -> None:
    fresh = args.scene_seed != BENCH_SEED
    directory = Path("out") / f"bench_scenes_seed{args.scene_seed}" if fresh else BENCH_SCENES_DIR
    scenes = benchmark_scenes(args.scenes, directory, args.scene_seed)
    sampler, state = make_sampler("learned"), {"scenes_done": [], "rows": []}
    if args.out.exists():  # resume after a kill
        state = pickle.loads(args.out.read_bytes())
    for scene in tqdm(scenes, desc="scenes", unit="scene"):
        if scene.name in state["scenes_done"]:
            continue
        state["rows"] += scene_records(scene, sampler, args.time_limit)
        state["scenes_done"].append(scene.name)
        args.out.write_bytes(pickle.dumps(state))


JUDGES = {  # name: (contact_m, table_contact_m, com_margin_m, tilt_deg) of `manip.support.stands_on_seen`
    "8 mm / 2 cm, margin 3 mm, tilt 5 deg (the world.seen_* defaults)": (0.008, 0.02, 0.003, 5.0),
    "8 mm / 2 cm, margin 3 mm, tilt 0": (0.008, 0.02, 0.003, 0.0),
    "8 mm / 2 cm, margin 3 mm, tilt 8 deg": (0.008, 0.02, 0.003, 8.0),
    "4 mm / 2 cm, margin 3 mm, tilt 5 deg": (0.004, 0.02, 0.003, 5.0),
    "12 mm / 2 cm, margin 3 mm, tilt 5 deg": (0.012, 0.02, 0.003, 5.0),
    "8 mm / 1 cm, margin 3 mm, tilt 5 deg": (0.008, 0.01, 0.003, 5.0),
    "8 mm / 2 cm, margin 0, tilt 5 deg": (0.008, 0.02, 0.0, 5.0),
}


OBSERVED_FACE = "observed face only (world.observed_face_only, 15 deg)"


def verdicts(r: dict) -> dict[str, bool]:
    """Each judge's verdict on the recorded placement `r`, as `RegraspSearch.supported` judges it."""
    clouds = list(r["clouds_W"].values())
    out = {name: stands_on_seen(r["model"], r["X_WO"], clouds, r["table_z"], contact_m=contact_m,
                                table_contact_m=table_contact_m, com_margin_m=margin, tilt_deg=tilt)
           for name, (contact_m, table_contact_m, margin, tilt) in JUDGES.items()}
    out[OBSERVED_FACE] = not r["on_table"] or r["X_WO"][2, 2] >= np.cos(np.radians(15.0))
    return out


def evaluate_main(args) -> None:
    rows = [r for path in args.records for r in pickle.loads(path.read_bytes())["rows"]]
    for r in tqdm(rows, desc="placements", unit="placement"):
        r["verdicts"] = verdicts(r)
    summary = {}
    for name in [*JUDGES, OBSERVED_FACE]:
        summary[name] = {}
        for where, on_table in (("on the table", True), ("on objects", False)):
            sel = [r for r in rows if r["on_table"] == on_table]
            summary[name][where] = {
                f"{verdict}, {fate}": sum(1 for r in sel if r["verdicts"][name] == keep and r["stable"] == stable)
                for verdict, keep in (("kept", True), ("dropped", False))
                for fate, stable in (("stable", True), ("fell", False))}
    print(json.dumps(summary, indent=1))
    if args.json:
        args.json.write_text(json.dumps({"records": [str(p) for p in args.records], "placements": len(rows),
                                         "summary": summary}, indent=1))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    rec = sub.add_parser("record")
    rec.add_argument("--scenes", type=int, default=30)
    rec.add_argument("--scene-seed", type=int, default=BENCH_SEED)
    rec.add_argument("--time-limit", type=float, default=30.0)
    rec.add_argument("--out", type=Path, required=True)
    ev = sub.add_parser("evaluate")
    ev.add_argument("records", type=Path, nargs="+")
    ev.add_argument("--json", type=Path)
    args = parser.parse_args()
    if args.command == "record":
        record_main(args)
    else:
        evaluate_main(args)


if __name__ == "__main__":
    main()
