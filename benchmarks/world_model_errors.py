"""Errors of the perceived world model's estimates against the true models, per object and shape method.

Each scene is rendered once (`observe_scene`: 4 cameras, 1024 points per object); each object's model
is estimated from its cloud alone (`regrasp_tamp.world`, support height from the other clouds, held
objects not completed) and compared with its true asset at its true pose (the asset library is used
here, to measure, never by the estimate):

- com: distance in mm from the estimated centre of mass to the true one (the asset's, whose parts may be
  of several materials) and to the true shape's centroid at uniform density (`geom`, what the estimate
  can see);
- vol: estimated volume / the true material volume; `in`: fraction of the true volume inside the estimate;
- dxy: the largest error in mm of the xy extents (axis-aligned in W); ms: the estimate's time.

    .venv/bin/python benchmarks/world_model_errors.py                      # teaser, tabletop, bench_00..29
    .venv/bin/python benchmarks/world_model_errors.py --bench 6 --json docs/results/world_model_errors.json
    .venv/bin/python benchmarks/world_model_errors.py --depth-noise-mm 3 --mask-px 2   # robustness (paper, App. E)
    .venv/bin/python benchmarks/world_model_errors.py --icp    # re-perception after a move instead (bench_00)
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy.spatial import ConvexHull
from scipy.spatial.transform import Rotation

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.bench.benchmark import BENCH_SCENES_DIR
from regrasp_tamp.paths import SCENES_DIR
from regrasp_tamp.scene import Scene
from regrasp_tamp.sim.perception import PerceptionConfig, observe_objects, observe_scene
from regrasp_tamp.sim.station import build_station
from regrasp_tamp.world import (
    SHAPES,
    EstimateConfig,
    PerceptionError,
    estimate_model,
    reestimate_pose,
    relocalize_pose,
    support_height,
)


def _inside_any(points: np.ndarray, meshes) -> np.ndarray:
    inside = np.zeros(len(points), dtype=bool)
    for mesh in meshes:
        equations = ConvexHull(np.asarray(mesh.vertices)).equations
        inside |= np.all(points @ equations[:, :3].T + equations[:, 3] <= 1e-6, axis=1)
    return inside


def sample_volume(meshes, count: int, rng: np.random.Generator) -> np.ndarray:
    """About `count` points uniform in the union of convex `meshes` (rejection sampling per mesh)."""
    volumes = np.array([m.volume for m in meshes])
    samples = []
    for mesh, volume in zip(meshes, volumes):
        n = max(1, int(round(count * volume / volumes.sum())))
        lo, hi = mesh.bounds
        candidates = rng.uniform(lo, hi, size=(int(8 * n * np.prod(hi - lo) / max(volume, 1e-12)) + 8, 3))
        samples.append(candidates[_inside_any(candidates, [mesh])][:n])
    return np.concatenate(samples)


def compare(model, asset, X_WO_true: np.ndarray, rng: np.random.Generator) -> dict:
    """Errors of one estimated model against the true asset at X_WO_true (see the module doc)."""
    R, p = X_WO_true[:3, :3], X_WO_true[:3, 3]
    volumes = np.array([part.mesh.volume for part in asset.parts])
    centroid_O = (volumes[:, None] * [part.mesh.center_mass for part in asset.parts]).sum(0) / volumes.sum()
    p_WScm = model.X_WO[:3, :3] @ model.p_OScm + model.X_WO[:3, 3]
    true_vertices_W = asset.mesh.vertices @ R.T + p
    extents_xy = np.ptp(true_vertices_W[:, :2], axis=0)
    samples_W = sample_volume([part.mesh for part in asset.parts], 4000, rng) @ R.T + p
    samples_O = samples_W - model.X_WO[:3, 3]  # O's axes are W's
    return {
        "com_mm": 1000 * float(np.linalg.norm(p_WScm - (R @ asset.p_OScm + p))),
        "geom_com_mm": 1000 * float(np.linalg.norm(p_WScm - (R @ centroid_O + p))),
        "volume_ratio": model.volume_m3 / float(volumes.sum()),
        "contained": float(_inside_any(samples_O, [part.mesh for part in model.parts]).mean()),
        "extent_xy_mm": 1000 * float(np.abs(np.array(model.extents_m[:2]) - extents_xy).max()),
    }


def measure(scene: Scene, shapes=SHAPES, seed: int = 0, perception: PerceptionConfig | None = None,
            options: dict | None = None) -> list[dict]:
    """One row per (object, shape method) of the scene; `perception` adds sensor noise or mask errors,
    `options` are `EstimateConfig` fields."""
    clouds_W = None
    if perception is not None:
        station = build_station(scene)
        clouds_W = observe_objects(station, station.diagram.CreateDefaultContext(), perception,
                                   np.random.default_rng(seed))
    X_WO_true, clouds_W = observe_scene(scene, clouds_W)
    held = {o.name for o in scene.objects if o.in_gripper}
    rows = []
    for obj in scene.objects:
        others = {n: c for n, c in clouds_W.items() if n != obj.name and n not in held}
        support_z = None if obj.name in held else support_height(clouds_W[obj.name], others)
        for shape in shapes:
            row = {"scene": scene.name, "object": obj.name, "asset": obj.asset, "held": obj.name in held,
                   "shape": shape, "points": len(clouds_W[obj.name]), "support_z": support_z}
            start = time.perf_counter()
            try:
                config = EstimateConfig(**{**(options or {}), "shape": shape})
                model = estimate_model(obj.name, clouds_W[obj.name], support_z, config)
            except PerceptionError as err:
                rows.append({**row, "error": str(err)})
                continue
            row.update(parts=len(model.parts), ms=1000 * (time.perf_counter() - start))
            row.update(compare(model, get_asset(obj.asset), X_WO_true[obj.name], np.random.default_rng(seed)))
            rows.append(row)
    return rows


def _turned(X: np.ndarray, dp, yaw_deg: float) -> np.ndarray:
    out = X.copy()
    out[:3, :3] = Rotation.from_euler("z", yaw_deg, degrees=True).as_matrix() @ X[:3, :3]
    out[:3, 3] = X[:3, 3] + dp
    return out


MOVE_DP = 0.05 * np.array([np.cos(0.5), np.sin(0.5), 0.0])  # 5 cm, as in tests/test_world_model.py


def track_moves(scene: Scene, dp=MOVE_DP, yaw_deg: float = 20.0) -> None:
    """Each object moved by dp (5 cm) and turned yaw_deg about its vertical, rendered again and found by
    `reestimate_pose` from its old pose and from a plan 1 cm and 5 deg off; then every pair of objects'
    previous and new clouds swapped (each must be refused)."""
    X_WO_true, clouds_W = observe_scene(scene)
    models = {name: estimate_model(name, cloud, 0.0) for name, cloud in clouds_W.items()}
    for obj in scene.objects:
        moved = tuple(dataclasses.replace(o, X_WO=_turned(o.X_WO, dp, yaw_deg)) if o is obj else o
                      for o in scene.objects)
        X_WO_new, clouds_new = observe_scene(dataclasses.replace(scene, objects=moved))
        expected = X_WO_new[obj.name] @ np.linalg.inv(X_WO_true[obj.name]) @ models[obj.name].X_WO
        for label, guess in (("old pose", models[obj.name].X_WO), ("plan 1 cm, 5 deg off",
                                                                   _turned(expected, [0.01, -0.005, 0.0], 5.0))):
            start = time.perf_counter()
            tracked = reestimate_pose(clouds_W[obj.name], models[obj.name].X_WO, clouds_new[obj.name], guess,
                                      name=obj.name)
            E = np.linalg.inv(expected) @ tracked.X_WO
            print(f"{obj.name:8s} guess {label:22s} {1000 * np.linalg.norm(E[:3, 3]):5.2f} mm "
                  f"{np.degrees(Rotation.from_matrix(E[:3, :3]).magnitude()):5.2f} deg  fitness {tracked.fitness:.2f} "
                  f"RMSE {1000 * tracked.inlier_rmse_m:.1f} mm  {1000 * (time.perf_counter() - start):.0f} ms")
    for a in clouds_W:
        for b in clouds_W:
            if a != b:
                try:
                    reestimate_pose(clouds_W[a], models[a].X_WO, clouds_W[b], models[b].X_WO, name=a)
                    print(f"{a} against {b}'s view: NOT refused")
                except PerceptionError as err:
                    print(f"{a} against {b}'s view: refused: {err}")
                try:
                    relocalize_pose(clouds_W[a], models[a].X_WO, clouds_W[b], name=a)
                    print(f"{a} searched for in {b}'s view: NOT refused")
                except PerceptionError as err:
                    print(f"{a} searched for in {b}'s view: refused: {err}")


FAR_MOVES = {"target": ([0.12, -0.08, 0.0], 150.0), "box_2": ([0.05, 0.10, 0.0], -100.0),
             "mug_1": ([-0.10, 0.05, 0.0], 60.0)}  # bench_00's objects, moved as no plan would move them


def find_far_moves(scene: Scene) -> None:
    """Each object moved far (`FAR_MOVES`, as after a fall or a roll), rendered again, tracked from its
    old pose (`reestimate_pose`) and searched for without a guess (`relocalize_pose`)."""
    X_WO_true, clouds_W = observe_scene(scene)
    for name, (dp, yaw_deg) in FAR_MOVES.items():
        model = estimate_model(name, clouds_W[name], 0.0)
        moved = tuple(dataclasses.replace(o, X_WO=_turned(o.X_WO, dp, yaw_deg)) if o.name == name else o
                      for o in scene.objects)
        X_WO_new, clouds_new = observe_scene(dataclasses.replace(scene, objects=moved), check_scene=False)
        expected = X_WO_new[name] @ np.linalg.inv(X_WO_true[name]) @ model.X_WO
        for label in ("ICP from the old pose", "search, no guess"):
            start = time.perf_counter()
            try:
                if label == "search, no guess":
                    found = relocalize_pose(clouds_W[name], model.X_WO, clouds_new[name], name=name)
                else:
                    found = reestimate_pose(clouds_W[name], model.X_WO, clouds_new[name], model.X_WO, name=name)
            except PerceptionError as err:
                print(f"{name:8s} {label:22s} refused ({str(err)[:90]}...)")
                continue
            E = np.linalg.inv(expected) @ found.X_WO
            print(f"{name:8s} {label:22s} {1000 * np.linalg.norm(E[:3, 3]):6.2f} mm "
                  f"{np.degrees(Rotation.from_matrix(E[:3, :3]).magnitude()):6.2f} deg  fitness {found.fitness:.2f}  "
                  f"{time.perf_counter() - start:.2f} s")


def summary(rows: list[dict]) -> dict:
    """Per shape method, over resting and held objects apart: medians and worst cases."""
    out = {}
    for shape in sorted({r["shape"] for r in rows}):
        for held in (False, True):
            mine = [r for r in rows if r["shape"] == shape and r["held"] == held and "error" not in r]
            failed = sum(1 for r in rows if r["shape"] == shape and r["held"] == held and "error" in r)
            if not mine:
                continue
            column = {k: np.array([r[k] for r in mine]) for k in ("com_mm", "geom_com_mm", "volume_ratio",
                                                                  "contained", "extent_xy_mm", "ms")}
            out[f"{shape}/{'held' if held else 'resting'}"] = {
                "objects": len(mine), "refused": failed,
                **{f"median_{k}": float(np.median(v)) for k, v in column.items()},
                "max_com_mm": float(column["com_mm"].max()), "max_geom_com_mm": float(column["geom_com_mm"].max()),
                "min_volume_ratio": float(column["volume_ratio"].min()),
                "min_contained": float(column["contained"].min()),
                "max_extent_xy_mm": float(column["extent_xy_mm"].max()),
            }
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", type=int, default=30, help="how many benchmark scenes (bench_00 ...)")
    parser.add_argument("--json", type=Path, help="also write the rows and the summary here")
    parser.add_argument("--depth-noise-mm", type=float, default=0.0, help="Gaussian depth noise of the cameras")
    parser.add_argument("--mask-px", type=int, default=0, help="grow (> 0) or shrink (< 0) each object's mask")
    parser.add_argument("--estimate", action="append", default=[], metavar="FIELD=VALUE",
                        help="an EstimateConfig field, e.g. support_band_m=0.003 (repeatable)")
    parser.add_argument("--icp", action="store_true", help="measure re-perception after moves instead")
    args = parser.parse_args()
    if args.icp:
        track_moves(Scene.from_yaml(BENCH_SCENES_DIR / "bench_00.yaml"))
        find_far_moves(Scene.from_yaml(BENCH_SCENES_DIR / "bench_00.yaml"))
        return
    options = {}
    for item in args.estimate:
        key, value = item.split("=", 1)
        options[key] = type(getattr(EstimateConfig(), key))(value)
    perception = None
    if args.depth_noise_mm or args.mask_px:
        perception = PerceptionConfig(depth_noise_std_m=args.depth_noise_mm / 1000, mask_error_px=args.mask_px)
    paths = [SCENES_DIR / "teaser.yaml", SCENES_DIR / "tabletop.yaml"]
    paths += [BENCH_SCENES_DIR / f"bench_{i:02d}.yaml" for i in range(args.bench)]
    rows = [row for path in paths for row in measure(Scene.from_yaml(path), perception=perception,
                                                             options=options)]
    print(f"{'scene':9s} {'object':11s} {'asset':15s} {'shape':8s} {'pts':>4s} {'com':>6s} {'geom':>6s} "
          f"{'vol':>5s} {'in':>5s} {'dxy':>5s} {'ms':>5s}")
    for r in rows:
        if "error" in r:
            print(f"{r['scene']:9s} {r['object'] + ('*' if r['held'] else ''):11s} {r['asset']:15s} {r['shape']:8s} "
                  f"{r['points']:4d} refused: {r['error']}")
            continue
        print(f"{r['scene']:9s} {r['object'] + ('*' if r['held'] else ''):11s} {r['asset']:15s} {r['shape']:8s} "
              f"{r['points']:4d} {r['com_mm']:6.1f} {r['geom_com_mm']:6.1f} {r['volume_ratio']:5.2f} "
              f"{r['contained']:5.2f} {r['extent_xy_mm']:5.1f} {r['ms']:5.1f}")
    print("(* held in the gripper: not completed down to a support)")
    result = summary(rows)
    for key, s in result.items():
        print(f"{key:18s} n={s['objects']:2d} (refused {s['refused']}) com median {s['median_com_mm']:.1f} "
              f"max {s['max_com_mm']:.1f} mm | "
              f"geom median {s['median_geom_com_mm']:.1f} max {s['max_geom_com_mm']:.1f} mm | vol median "
              f"{s['median_volume_ratio']:.2f} min {s['min_volume_ratio']:.2f} | in min {s['min_contained']:.2f} | "
              f"dxy max {s['max_extent_xy_mm']:.1f} mm | {s['median_ms']:.0f} ms")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        command = "benchmarks/world_model_errors.py " + " ".join(sys.argv[1:])
        payload = {"command": command.strip(), "estimate_config": {**vars(EstimateConfig()), **options},
                   "summary": result, "rows": rows}
        args.json.write_text(json.dumps(payload, indent=1) + "\n")


if __name__ == "__main__":
    main()
