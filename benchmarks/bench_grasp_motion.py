"""Benchmark: grasp synthesis, IK and motion planning on the UR5 in Drake.

    .venv/bin/python benchmarks/bench_grasp_motion.py [--targets 99] [--pairs 10] [--seed 0] [--out FILE]
        [--sections synthesis ik motion]

Prints (and writes as JSON with --out):
1. grasp synthesis per object (the objects of regrasp_tamp/resources/scenes/tabletop.yaml, then one instance of every
   object category lying on the table, seen by the four default cameras at 640x480): time, cloud
   size, contact pairs, candidates, the share of distinct contact pairs in force closure by the
   true mesh normals, and how many of the ranked candidates pass the full grasping-operation check
   in the scene (first 5 valid);
2. IK over reachable targets (G's pose at random collision-free configurations) in three scenes,
   with the closed-form seeds and, for comparison, from random seeds only;
3. motion planning between random collision-free configurations with the gripper among the objects,
   in the scenes of scenes/ and in generated cluttered arrangements (transfer with the held spoon in
   the teaser scene), and how often a returned trajectory fails an independent dense re-check
   (every configuration checked, no robot point moving more than 0.5 mm between two).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import time
from pathlib import Path

import numpy as np
import trimesh

from regrasp_tamp.assets import asset_library, get_asset
from regrasp_tamp.manip.collision import CollisionWorld, HeldObject
from regrasp_tamp.manip.grasp_synthesis import is_force_closure, synthesize_grasps
from regrasp_tamp.manip.kinematics import PLANNING_Q_LOWER, PLANNING_Q_UPPER, ArmIK, pose_error
from regrasp_tamp.manip.motion import MotionConfig, plan_motion
from regrasp_tamp.manip.operations import OperationChecker
from regrasp_tamp.paths import SCENES_DIR
from regrasp_tamp.scene import Grasp, Scene, SceneObject, default_cameras
from regrasp_tamp.sim.perception import PerceptionConfig, observe_objects
from regrasp_tamp.sim.station import build_station

CATEGORIES = ("spoon", "fork", "knife", "hammer", "wrench", "spatula", "corkscrew", "screwdriver")


def yaw_pose(x: float, y: float, yaw: float) -> np.ndarray:
    X = np.eye(4)
    X[:2, :2] = [[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]]
    X[:2, 3] = [x, y]
    return X


def random_arrangement(assets: list[str], rng: np.random.Generator, name: str) -> Scene:
    """Assets standing in their resting pose at random, non-overlapping places in the workspace."""
    library = asset_library()
    radii = [0.5 * float(np.hypot(*library[a].extents_m[:2])) for a in assets]
    for _ in range(200):
        centres: list[np.ndarray] = []
        for radius in radii:
            for _ in range(200):
                xy = np.array([rng.uniform(0.22, 0.68), rng.uniform(-0.38, 0.38)])
                if all(np.linalg.norm(xy - c) > radius + r + 0.01 for c, r in zip(centres, radii)):
                    centres.append(xy)
                    break
            else:
                break
        if len(centres) == len(assets):
            break
    else:
        raise RuntimeError(f"no room for {assets}")
    objects = tuple(SceneObject(f"{a.split('_')[0]}_{i}", a, yaw_pose(*xy, rng.uniform(-np.pi, np.pi)))
                    for i, (a, xy) in enumerate(zip(assets, centres)))
    dummy = Grasp(np.array([0.0, -0.005, 0.01]), np.array([0.0, 0.005, 0.01]), np.array([0.0, 0.0, -1.0]))
    return Scene(name, objects, objects[0].name, dummy)


def pick(category: str, rng: np.random.Generator) -> str:
    names = sorted(n for n, a in asset_library().items() if a.category == category)
    return names[int(rng.integers(len(names)))]


def bench_synthesis(rng: np.random.Generator) -> list[dict]:
    rows = []
    cameras = tuple(dataclasses.replace(c, width=640, height=480) for c in default_cameras())
    scenes = [Scene.from_yaml(SCENES_DIR / "tabletop.yaml")]
    scenes += [random_arrangement([pick(c, rng) for c in group], rng, f"tools_{i}")
               for i, group in enumerate((CATEGORIES[:4], CATEGORIES[4:]))]
    for scene in scenes:
        station = build_station(dataclasses.replace(scene, cameras=cameras))
        clouds = observe_objects(station, station.diagram.CreateDefaultContext(), PerceptionConfig(num_points=4096))
        checker = OperationChecker(CollisionWorld(scene))
        for obj in scene.objects:
            synthesis = synthesize_grasps(clouds[obj.name], obj.X_WO)
            search = checker.valid_grasps(obj.name, synthesis.candidates, max_valid=5)
            rows.append({"scene": scene.name, "object": obj.asset, "cloud_points": int(len(clouds[obj.name])),
                         "true_force_closure": true_force_closure(obj.asset, synthesis.candidates),
                         "synthesis_s": synthesis.time_s, "pairs": synthesis.num_pairs,
                         "candidates": len(synthesis.candidates), "checked": search.num_checked,
                         "valid": len(search.operations), "check_s": search.time_s, "failures": search.failures,
                         "check_s_per_candidate": search.time_s / max(search.num_checked, 1)})
    return rows


def true_force_closure(asset: str, candidates) -> float:
    """Share of the distinct contact pairs in force closure with the mesh's normals (closest faces)."""
    mesh, pairs = get_asset(asset).mesh, {}
    for c in candidates:
        pairs.setdefault(c.pair_index, c.grasp)
    if not pairs:
        return float("nan")
    ok = 0
    for g in pairs.values():
        _, _, tri = trimesh.proximity.closest_point(mesh, np.array([g.p_Op, g.p_Oq]))
        ok += is_force_closure(g.p_Op, mesh.face_normals[tri[0]], g.p_Oq, mesh.face_normals[tri[1]], 0.5)
    return ok / len(pairs)


def free_configurations(world: CollisionWorld, n: int, rng: np.random.Generator, near_table: bool) -> np.ndarray:
    """Random collision-free arm configurations; with `near_table`, G low over the workspace."""
    ik = ArmIK(world)
    out = []
    while len(out) < n:
        if near_table:
            X = np.diag([1.0, -1.0, -1.0, 1.0])
            tilt, yaw = rng.uniform(-0.5, 0.5), rng.uniform(-np.pi, np.pi)
            c, s = np.cos(yaw), np.sin(yaw)
            R_tilt = np.array([[1, 0, 0], [0, np.cos(tilt), -np.sin(tilt)], [0, np.sin(tilt), np.cos(tilt)]])
            X[:3, :3] = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ R_tilt @ X[:3, :3]
            X[:3, 3] = [rng.uniform(0.25, 0.65), rng.uniform(-0.35, 0.35), rng.uniform(0.03, 0.2)]
            result = ik.solve(X, q_ref=PLANNING_Q_LOWER + rng.uniform(0, 1, 6) * (PLANNING_Q_UPPER - PLANNING_Q_LOWER))
            if result.success:
                out.append(result.q)
        else:
            q = rng.uniform(PLANNING_Q_LOWER, PLANNING_Q_UPPER)
            if world.X_WG(q)[2, 3] > 0.02 and world.is_collision_free(q) and world.clearance_m(q) > 0.002:
                out.append(q)
    return np.array(out)


class RandomSeedsIK(ArmIK):
    """The same Drake IK program and checks, seeded only by random configurations (no closed form)."""

    def analytic_solutions(self, X_WG, q_ref=None):
        return np.zeros((0, 6))

    def solve(self, X_WG, **kwargs):
        seeds = self._rng.uniform(PLANNING_Q_LOWER, PLANNING_Q_UPPER, (self.config.max_restarts, 6))
        return super().solve(X_WG, seeds=seeds, **kwargs)


def bench_ik(worlds: dict[str, CollisionWorld], targets: int, rng: np.random.Generator,
             solver: type[ArmIK] = ArmIK) -> dict:
    times, errors, success, attempts = [], [], 0, []
    for world in worlds.values():
        ik = solver(world)
        for q in free_configurations(world, targets // len(worlds), rng, near_table=False):
            X_WG = world.X_WG(q)
            result = ik.solve(X_WG, q_ref=rng.uniform(PLANNING_Q_LOWER, PLANNING_Q_UPPER))
            times.append(result.solve_time_s)
            attempts.append(result.attempts)
            if result.success:
                success += 1
                errors.append(pose_error(world.X_WG(result.q), X_WG))
    errors = np.array(errors)
    return {"targets": len(times), "success": success, "success_rate": success / len(times),
            "median_s": float(np.median(times)), "p90_s": float(np.percentile(times, 90)),
            "max_s": float(np.max(times)), "mean_attempts": float(np.mean(attempts)),
            "max_position_error_m": float(errors[:, 0].max()), "max_angle_error_rad": float(errors[:, 1].max())}


def independent_recheck(world: CollisionWorld, trajectory, step_m: float = 0.0005) -> bool:
    """Every configuration checked, at most step_m of motion between two (no clearance shortcuts)."""
    times = np.linspace(trajectory.start_time(), trajectory.end_time(), 400)
    for _ in range(8):
        qs = trajectory.vector_values(times).T
        steps = np.abs(np.diff(qs, axis=0)) @ world.sweep_radii()
        if steps.max() <= step_m:
            break
        pieces = np.ceil(steps / step_m).astype(int) + 1
        times = np.concatenate([np.linspace(a, b, n, endpoint=False) for a, b, n in
                                zip(times[:-1], times[1:], pieces)] + [times[-1:]])
    return bool(steps.max() <= step_m and world.are_collision_free(qs).all())


def bench_motion(worlds: dict[str, CollisionWorld], held: dict[str, HeldObject], pairs: int,
                 rng: np.random.Generator) -> dict:
    rows = []
    config = MotionConfig()
    for name, world in worlds.items():
        with world.scoped():
            world.set_held(held.get(name))
            qs = free_configurations(world, 2 * pairs, rng, near_table=True)
            for a, b in zip(qs[:pairs], qs[pairs:]):
                start = time.perf_counter()
                plan = plan_motion(world, a, b, config)
                total = time.perf_counter() - start
                row = {"scene": name, "transfer": name in held, "success": plan.success,
                       "q_start": a.tolist(), "q_goal": b.tolist(),
                       "failure": plan.failure.value if plan.failure else None, "total_s": total,
                       "planning_s": plan.planning_time_s, "timing_s": plan.timing_time_s,
                       "recheck_s": plan.recheck_time_s, "attempts": plan.attempts, "smooth": plan.smooth,
                       "straight_line_free": world.first_collision(world.segment_samples(a, b)) is None}
                if plan.success:
                    row.update(duration_s=plan.duration_s, recheck_samples=plan.recheck.num_samples,
                               independent_recheck_ok=independent_recheck(world, plan.trajectory))
                rows.append(row)
    ok = [r for r in rows if r["success"]]
    hard = [r for r in rows if not r["straight_line_free"]]
    return {"motions": len(rows), "success": len(ok), "success_rate": len(ok) / len(rows),
            "hard_motions": len(hard), "hard_success": sum(r["success"] for r in hard),
            "recheck_failures_of_returned": sum(not r["independent_recheck_ok"] for r in ok),
            "smooth": sum(r["smooth"] for r in ok), "replans": sum(r["attempts"] > 1 for r in rows),
            **{f"{key}_median": float(np.median([r[key] for r in rows])) for key in
               ("total_s", "planning_s", "timing_s", "recheck_s")},
            **{f"{key}_p90": float(np.percentile([r[key] for r in rows], 90)) for key in ("total_s", "planning_s")},
            "hard_planning_s_median": float(np.median([r["planning_s"] for r in hard])) if hard else None,
            "duration_s_median": float(np.median([r["duration_s"] for r in ok])) if ok else None,
            "failures": {f: sum(r["failure"] == f for r in rows) for f in {r["failure"] for r in rows} if f},
            "rows": rows}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=99, help="IK targets over the three IK scenes")
    parser.add_argument("--pairs", type=int, default=10, help="start/goal pairs per motion scene")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--sections", nargs="+", default=["synthesis", "ik", "motion"],
                        choices=["synthesis", "ik", "motion"])
    parser.add_argument("--out", help="also write the results as JSON")
    args = parser.parse_args()
    rng = {k: np.random.default_rng([args.seed, i]) for i, k in enumerate(("synthesis", "ik", "motion", "scenes"))}
    started = time.perf_counter()
    results: dict = {}
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, "
          f"load average {os.getloadavg()[0]:.1f} at start")

    if "synthesis" in args.sections:
        synthesis = results["synthesis"] = bench_synthesis(rng["synthesis"])
        print("\n1. grasp synthesis from partial clouds (640x480 x 4 cameras), per object")
        print(f"   {'scene':9s} {'asset':16s} {'points':>6s} {'synth s':>8s} {'pairs':>5s} {'cands':>5s} "
              f"{'true fc':>7s} {'checked':>7s} {'valid':>5s} {'check s':>7s}  failures")
        for r in synthesis:
            print(f"   {r['scene']:9s} {r['object']:16s} {r['cloud_points']:6d} {r['synthesis_s']:8.3f} "
                  f"{r['pairs']:5d} {r['candidates']:5d} {r['true_force_closure']:7.2f} {r['checked']:7d} "
                  f"{r['valid']:5d} {r['check_s']:7.2f}  {r['failures']}")
        print(f"   median synthesis time {np.median([r['synthesis_s'] for r in synthesis]):.3f} s")

    tabletop, teaser = Scene.from_yaml(SCENES_DIR / "tabletop.yaml"), Scene.from_yaml(SCENES_DIR / "teaser.yaml")
    clutter = [random_arrangement([pick(c, rng["scenes"]) for c in cats], rng["scenes"], f"clutter_{i}")
               for i, cats in enumerate((("mug", "bowl", "box", "spoon", "fork"),
                                         ("box", "mug", "mug", "knife", "wrench")))]
    worlds = {s.name: CollisionWorld(s) for s in (tabletop, teaser, *clutter)}
    teaser_hand = HeldObject("spoon", teaser.object("spoon").grasp)
    worlds["teaser"].set_held(None)

    if "ik" in args.sections:
        ik_worlds = {k: worlds[k] for k in ("tabletop", "clutter_0", "clutter_1")}
        ik = results["ik"] = bench_ik(ik_worlds, args.targets, rng["ik"])
        snopt = results["ik_random_seeds"] = bench_ik(ik_worlds, args.targets, np.random.default_rng([args.seed, 9]),
                                                      RandomSeedsIK)
        print(f"\n2. IK (Drake InverseKinematics + min-distance constraint, SNOPT) over {ik['targets']} reachable "
              "targets")
        for label, r in (("closed-form seeds", ik), ("random seeds only", snopt)):
            print(f"   {label:18s} success {r['success']}/{r['targets']} ({100 * r['success_rate']:.0f} %), time "
                  f"median {1000 * r['median_s']:.1f} ms, p90 {1000 * r['p90_s']:.1f} ms, max {1000 * r['max_s']:.1f} "
                  f"ms, {r['mean_attempts']:.2f} solves per target; max error "
                  f"{1000 * r['max_position_error_m']:.4f} mm, {r['max_angle_error_rad']:.1e} rad")

    if "motion" in args.sections:
        motion = results["motion"] = bench_motion(worlds, {"teaser": teaser_hand}, args.pairs, rng["motion"])
        print(f"\n3. motion planning (RRT-Connect + PathSimplifier + Toppra + dense re-check), {motion['motions']} "
              "random start/goal pairs with G 3-20 cm over the table (teaser: transfer holding the spoon)")
        print(f"   success {motion['success']}/{motion['motions']} ({100 * motion['success_rate']:.0f} %); "
              f"{motion['hard_motions']} hard (straight line collides): {motion['hard_success']} solved")
        print(f"   median time: total {motion['total_s_median']:.3f} s (p90 {motion['total_s_p90']:.3f}), "
              f"RRT-Connect+simplify {motion['planning_s_median']:.3f} s (p90 {motion['planning_s_p90']:.3f}, "
              f"hard {motion['hard_planning_s_median']:.3f}), Toppra {motion['timing_s_median']:.3f} s, "
              f"re-check {motion['recheck_s_median']:.3f} s")
        print(f"   trajectory duration median {motion['duration_s_median']:.2f} s; smooth {motion['smooth']}/"
              f"{motion['success']} (others rest-to-rest); re-planned {motion['replans']}; "
              f"failures {motion['failures']}")
        print(f"   returned trajectories failing the independent 0.5 mm re-check: "
              f"{motion['recheck_failures_of_returned']}/{motion['success']}")
    print(f"\ntotal {time.perf_counter() - started:.0f} s, load average {os.getloadavg()[0]:.1f} at the end")
    if args.out:
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps(results, indent=1, default=float) + "\n")


if __name__ == "__main__":
    main()
