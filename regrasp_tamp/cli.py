"""The `regrasp` command. Each subcommand imports what it needs when it runs."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from regrasp_tamp.paths import SCENES_DIR

DEFAULT_SCENE = SCENES_DIR / "teaser.yaml"


PLANNER_HELP = ("set a PlannerConfig field, SECTION.FIELD=VALUE (repeatable), e.g. --planner "
                "certification.recovery_tilt_deg=5")
THREADS_HELP = "torch threads of the learned sampler (default 1; 2: faster on an idle 2-core machine, plans may differ)"


def _print_json(data, out: str | None = None) -> None:
    text = json.dumps(data, indent=2)
    if out:
        Path(out).parent.mkdir(parents=True, exist_ok=True)
        Path(out).write_text(text + "\n")
    else:
        print(text)


def cmd_assets(args) -> int:
    from regrasp_tamp.assets import asset_library

    rows = [a.summary() for a in asset_library().values()
            if (args.kind is None or a.kind == args.kind) and (args.split is None or a.split == args.split)]
    if args.json:
        _print_json(rows)
    else:
        for r in rows:
            print(f"{r['name']:16s} {r['kind']:8s} {r['split']:6s} {r['mass_kg'] * 1000:7.1f} g  "
                  f"{' x '.join(f'{e * 100:.1f}' for e in r['extents_m'])} cm")
    return 0


def scene_summary(station) -> dict:
    plant = station.plant
    context = plant.CreateDefaultContext()
    objects = {}
    for name in station.objects:
        X_WO = plant.EvalBodyPoseInWorld(context, station.object_body(name))
        objects[name] = {
            "asset": station.scene.object(name).asset,
            "translation": [round(float(v), 6) for v in X_WO.translation()],
            "quaternion_wxyz": [round(float(v), 6) for v in X_WO.rotation().ToQuaternion().wxyz()],
            "in_gripper": station.scene.object(name).in_gripper,
        }
    strip = lambda names: [n.removesuffix("_q").removesuffix("_x") for n in names]  # noqa: E731
    return {
        "scene": station.scene.name,
        "robot_joints": strip(plant.GetPositionNames(station.arm, add_model_instance_prefix=False)),
        "gripper_joints": strip(plant.GetPositionNames(station.gripper, add_model_instance_prefix=False)),
        "objects": objects,
        "target": station.scene.target_object,
        "cameras": [c.name for c in station.camera_specs],
    }


def cmd_scene(args) -> int:
    from regrasp_tamp.scene import Scene
    from regrasp_tamp.sim.perception import observe_objects
    from regrasp_tamp.sim.station import build_station
    from regrasp_tamp.sim.visualization import export_html, show_point_clouds, start_meshcat

    scene = Scene.from_yaml(args.scene)
    meshcat = start_meshcat(args.port) if args.html or args.port else None
    station = build_station(scene, meshcat=meshcat)
    summary = scene_summary(station)
    if args.html or args.clouds:
        context = station.diagram.CreateDefaultContext()
        clouds = observe_objects(station, context)
        summary["point_cloud_sizes"] = {name: len(p) for name, p in clouds.items()}
        if meshcat is not None:
            station.diagram.ForcedPublish(context)
            show_point_clouds(meshcat, clouds)
    if args.html:
        path = export_html(meshcat, args.html)
        print(f"wrote {path}", file=sys.stderr)
    if args.json:
        _print_json(summary)
    else:
        print(f"scene {summary['scene']}: {len(summary['objects'])} objects, target {summary['target']}")
        for name, o in summary["objects"].items():
            where = "in the gripper" if o["in_gripper"] else f"at {o['translation']}"
            print(f"  {name:10s} {o['asset']:14s} {where}")
    return 0


def cmd_demo(args) -> int:
    """The main job on the default scene: perceive, sample placements, plan, execute, replay.

    When the chosen sampler finds no plan in time, the heuristic baseline is tried, and the output says so.
    """
    from regrasp_tamp.placement import make_sampler
    from regrasp_tamp.planner import PlannerConfig, solve_regrasp
    from regrasp_tamp.scene import Scene
    from regrasp_tamp.sim.perception import observe_objects
    from regrasp_tamp.sim.playback import record_plan
    from regrasp_tamp.sim.station import build_station
    from regrasp_tamp.sim.visualization import export_html, show_candidate_placements, show_point_clouds, start_meshcat

    scene = Scene.from_yaml(args.scene)
    print(f"[1/5] scene '{scene.name}' ({args.scene}): target {scene.target_object}")
    meshcat = start_meshcat(args.port)
    station = build_station(scene, meshcat=meshcat)
    context = station.diagram.CreateDefaultContext()
    clouds = observe_objects(station, context)
    print(f"[2/5] {len(station.camera_specs)} RGB-D cameras: "
          + ", ".join(f"{name} {len(points)} points" for name, points in clouds.items()))
    station.diagram.ForcedPublish(context)
    show_point_clouds(meshcat, clouds)
    sampler = make_sampler(args.sampler, threads=args.threads)
    target_cloud = clouds[scene.target_object]
    threshold = PlannerConfig().placements.threshold
    for support, cloud in clouds.items():
        if support != scene.target_object and len(cloud) >= 64 and len(target_cloud) >= 32:
            out = sampler.sample(target_cloud, cloud, num_samples=32, threshold=0.0, seed=args.seed)
            show_candidate_placements(meshcat, f"candidates/{support}", target_cloud, out.all_poses, out.all_scores)
            print(f"      candidate placements of {scene.target_object} on {support}: best score "
                  f"{out.all_scores.max():.2f}, {int((out.all_scores > threshold).sum())} of 32 above {threshold} "
                  "(MeshCat: candidates/, red 0 to green 1)")
    samplers = [args.sampler] + (["heuristic"] if args.sampler != "heuristic" else [])
    for name in samplers:
        print(f"[3/5] planning with the {name} placement sampler (time limit {args.time_limit:.0f} s)")
        plan = solve_regrasp(scene, sampler=sampler if name == args.sampler else make_sampler(name),
                             time_limit=args.time_limit, seed=args.seed, clouds_W=clouds)
        for line in plan.summary_lines():
            print("      " + line)
        if plan.success:
            break
        if name != samplers[-1]:
            print(f"      falling back to the {samplers[-1]} baseline sampler")
    if not plan.success:
        return 1
    plan.to_json(Path(args.html).with_suffix(".plan.json"))
    if args.execute and args.open_loop:
        from regrasp_tamp.execution.open_loop import execute

        print("[4/5] executing the plan in Drake's physics simulation (open loop)")
        execution = execute(plan, scene, seed=args.seed)
        print(f"      {'success' if execution.success else 'failure'}: {execution.reason}")
    elif args.execute:
        from regrasp_tamp.execution.closed_loop import execute_closed_loop

        print("[4/5] executing the plan in Drake's physics simulation, closed loop (the next pick or place re-aimed, "
              "or a re-plan, after a step that drifts)")
        looped = execute_closed_loop(plan, scene, sampler=sampler, time_limit=args.time_limit, seed=args.seed)
        for line in looped.summary_lines():
            print("      " + line)
    else:
        print("[4/5] execution skipped (--no-execute)")
    duration = record_plan(plan, scene, meshcat)
    print(f"[5/5] wrote the MeshCat replay ({duration:.1f} s) to {export_html(meshcat, args.html)}")
    return 0


def cmd_datagen(args) -> int:
    from regrasp_tamp.placement.data import PlacementDataset

    if args.stats:
        stats = PlacementDataset(args.stats).stats()
        if args.json:
            _print_json(stats)
        else:
            print(f"{stats['split']}: {stats['num_pairs']} pairs, {stats['total']['stable']} stable, "
                  f"{stats['total']['unstable']} unstable poses")
        return 0
    if not args.out:
        raise ValueError("--out DIR is required to generate (or --stats DIR to summarise)")
    import time

    from regrasp_tamp.learning.datagen import generate_dataset

    start = time.time()
    dataset = generate_dataset(args.split, args.out, workers=args.workers, limit=args.limit, seed=args.seed,
                               stride=args.stride)
    total = dataset.stats()["total"]
    print(f"{args.split}: {len(dataset.pairs)} pairs, {total['stable']} stable and {total['unstable']} unstable "
          f"poses in {args.out} ({time.time() - start:.0f} s)")
    return 0


def _parse_pose_arg(text: str):
    import numpy as np
    from scipy.spatial.transform import Rotation

    try:
        values = [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise ValueError(f"--pose: expected 6 numbers 'x y z roll pitch yaw' (m, deg), got '{text}'") from None
    if len(values) != 6 or not all(np.isfinite(values)):
        raise ValueError(f"--pose: expected 6 finite numbers 'x y z roll pitch yaw' (m, deg), got '{text}'")
    X = np.eye(4)
    X[:3, :3] = Rotation.from_euler("xyz", values[3:], degrees=True).as_matrix()
    X[:3, 3] = values[:3]
    return X


def cmd_check_placement(args) -> int:
    import numpy as np

    from regrasp_tamp.physics.oracle import check_placement
    from regrasp_tamp.physics.protocol import Dynamics

    dynamics = Dynamics.randomised(np.random.default_rng(args.randomise)) if args.randomise is not None \
        else Dynamics()
    result = check_placement(args.object, args.support, _parse_pose_arg(args.pose), engine=args.engine,
                             dynamics=dynamics)
    if args.json:
        _print_json({"object": args.object, "support": args.support, "engine": args.engine, **result.to_dict()})
    else:
        print(f"{args.object} on {args.support}: {'stable' if result.stable else 'unstable'} ({result.reason}); "
              f"moved {result.object_translation_m * 100:.1f} cm / {result.object_rotation_deg:.1f} deg")
    return 0


def cmd_train(args) -> int:
    from regrasp_tamp.placement.train import TrainConfig, classifier_loss_weights, train

    defaults = {"proposal": 8, "classifier": 32}
    config = TrainConfig(steps=args.steps, minutes=args.minutes, batch=args.batch or defaults[args.kind],
                         seed=args.seed, threads=args.threads, checkpoint_every=args.checkpoint_every,
                         learning_rate=args.learning_rate, mined_fraction=args.mined_fraction, init=args.init)
    out = args.out or f"models/{args.kind}.pt"
    model_config = None
    if args.losses != "all":
        if args.kind != "classifier":
            print("error: --losses applies to the classifier only", file=sys.stderr)
            return 2
        model_config = {"loss_weights": classifier_loss_weights(args.losses)}
    info = train(args.kind, args.data, out, config, model_config=model_config, test_data=args.test_data)
    print(f"trained {args.kind}: {info['steps']} steps in {info['wall_time_s'] / 60:.1f} min -> {out}; "
          f"held-out {info['metrics']}")
    return 0


def cmd_mine(args) -> int:
    from regrasp_tamp.learning.hard_examples import MiningConfig, mine_dataset

    totals = mine_dataset(args.data, args.out, models_dir=args.models, workers=args.workers, limit=args.limit,
                          config=MiningConfig(rounds=args.rounds, input_turns=args.input_turns,
                                             clearance_check=not args.no_clearance, seed=args.seed))
    print(f"mined {totals['mined']} poses on {totals['pairs']} pairs ({totals['mined_stable']} stable) -> {args.out}")
    return 0


def _planner_config(args, *overrides: str):
    """PlannerConfig from the flags' `overrides` ("SECTION.FIELD=VALUE") and then `--planner`'s."""
    from regrasp_tamp.planner import PlannerConfig

    return PlannerConfig().with_overrides([*overrides, *(args.planner or [])])


def cmd_solve(args) -> int:
    from regrasp_tamp.placement import make_sampler
    from regrasp_tamp.planner import solve_regrasp
    from regrasp_tamp.scene import Scene

    scene = Scene.from_yaml(args.scene)
    sampler = make_sampler(args.sampler, threads=args.threads)
    config = _planner_config(args, f"search.algorithm={args.search}",
                             f"certification.drake_check_plans={str(args.drake_check).lower()}")
    plan = solve_regrasp(scene, sampler=sampler, time_limit=args.time_limit, seed=args.seed, config=config)
    for line in plan.summary_lines():
        print(line)
    if args.json:
        plan.to_json(args.json)
        print(f"wrote {args.json}", file=sys.stderr)
    if not plan.success:
        return 1
    meshcat = None
    if args.html:
        from regrasp_tamp.sim.visualization import start_meshcat

        meshcat = start_meshcat(args.port)
    executed = True
    if args.closed_loop:
        from regrasp_tamp.execution.closed_loop import execute_closed_loop

        looped = execute_closed_loop(plan, scene, sampler=sampler, time_limit=args.time_limit, seed=args.seed,
                                     planner=config)
        for line in looped.summary_lines():
            print(line)
        executed = looped.success
    if args.execute:
        from regrasp_tamp.execution.open_loop import execute

        execution = execute(plan, scene, meshcat=meshcat, seed=args.seed)
        for line in execution.summary_lines():
            print(line)
        executed = executed and execution.success
    elif meshcat is not None:
        from regrasp_tamp.sim.playback import record_plan

        record_plan(plan, scene, meshcat)
    if meshcat is not None:
        from regrasp_tamp.sim.visualization import export_html

        what = "the simulated execution" if args.execute else "the plan"
        print(f"wrote {export_html(meshcat, args.html)} (replay of {what})", file=sys.stderr)
    return 0 if executed else 1


def cmd_bench(args) -> int:
    from regrasp_tamp.bench.benchmark import run_regrasp_benchmark
    from regrasp_tamp.placement import SAMPLERS

    methods = tuple(m.strip() for m in args.methods.split(","))
    unknown = [m for m in methods if m not in SAMPLERS]
    if unknown:
        raise ValueError(f"--methods: unknown sampler(s) {unknown}; choose from {list(SAMPLERS)}")
    planner = _planner_config(args, f"certification.drake_check_plans={str(args.drake_check).lower()}")
    result = run_regrasp_benchmark(args.scenes, methods, args.time_limit, args.seed, args.execute or args.closed_loop,
                                   closed_loop=args.closed_loop, planner=planner, models_dir=args.models,
                                   threads=args.threads)
    if args.json:
        _print_json(result, args.json)
    for method, s in result["summary"].items():
        executed = f", executed {s['executed_success_rate']:.0%}" if "executed_success_rate" in s else ""
        if "executed_closed_loop_success_rate" in s:
            executed += f" ({s['executed_closed_loop_success_rate']:.0%} closed loop)"
        print(f"{method:10s} success {s['success_rate']:.0%}{executed}, median {s['median_time_s']:.1f} s, "
              f"mean {s['mean_steps']:.1f} steps ({result['scenes']} scenes)")
    machine = result["machine_reference_s"]
    print(f"machine reference workload: {machine['before']['total']:.2f} s before the run, "
          f"{machine['after']['total']:.2f} s after (times compare across runs in proportion to it)")
    return 0


def cmd_eval(args) -> int:
    from regrasp_tamp.learning.placement_eval import evaluate_placement

    methods = [m.strip() for m in args.methods.split(",")]
    result = evaluate_placement(args.data or f"data/{args.split}", methods, limit=args.limit, seed=args.seed,
                                point_noise_m=args.point_noise_mm / 1000.0, mask_error_m=args.mask_error_mm / 1000.0,
                                models_dir=args.models)
    if args.json:
        _print_json(result, args.json)
    print(f"{'method':20s} accuracy diversity kept  time/sample()")
    for method, s in result["summary"].items():
        print(f"{method:20s} {s['accuracy']:8.3f} {s['diversity']:9.1f} {s['kept']:5.1f} "
              f"{s['median_sample_time_s']:8.3f} s")
    return 0


def cmd_grasps(args) -> int:
    """Grasps of one object: synthesised from its partial cloud, checked (IK, collisions) in the scene."""
    import dataclasses

    import numpy as np
    from pydrake.geometry import Rgba

    from regrasp_tamp.manip.collision import CollisionWorld
    from regrasp_tamp.manip.grasp_synthesis import GraspSynthesisConfig, synthesize_grasps
    from regrasp_tamp.manip.operations import OperationChecker
    from regrasp_tamp.scene import Scene, default_cameras
    from regrasp_tamp.sim.perception import PerceptionConfig, observe_objects
    from regrasp_tamp.sim.station import build_station
    from regrasp_tamp.sim.visualization import export_html, show_gripper, show_point_cloud, start_meshcat

    scene = Scene.from_yaml(args.scene)
    names = [o.name for o in scene.objects]
    if args.object not in names:
        raise ValueError(f"no object '{args.object}' in scene '{scene.name}' (objects: {', '.join(names)})")
    if scene.held_object is not None:
        raise ValueError(f"the gripper holds '{scene.held_object.name}': grasps are listed for an empty hand")
    obj = scene.object(args.object)
    # Grasping wants denser clouds than placement: the cameras render at `camera_scale` x resolution.
    cameras = tuple(dataclasses.replace(c, width=c.width * args.camera_scale, height=c.height * args.camera_scale)
                    for c in (scene.cameras or default_cameras()))
    meshcat = start_meshcat(None) if args.html else None
    station = build_station(dataclasses.replace(scene, cameras=cameras), meshcat=meshcat)
    context = station.diagram.CreateDefaultContext()
    cloud = observe_objects(station, context, PerceptionConfig(num_points=args.points))[args.object]
    if len(cloud) < 20:
        raise ValueError(f"the cameras see only {len(cloud)} points of '{args.object}'")
    synthesis = synthesize_grasps(cloud, obj.X_WO, viewpoints_W=[c.X_WC[:3, 3] for c in cameras],
                                  config=GraspSynthesisConfig(friction_coefficient=args.friction))
    checker = OperationChecker(CollisionWorld(scene))
    search = checker.valid_grasps(args.object, synthesis.candidates, max_valid=args.max,
                                  one_per_pair=not args.all_approaches)
    rounded = lambda v: [round(float(x), 6) for x in np.ravel(v)]  # noqa: E731
    grasps = [{"grasp": {"p": rounded(op.grasp.p_Op), "q": rounded(op.grasp.p_Oq), "d": rounded(op.grasp.d_O)},
               "width_m": round(op.grasp.width, 6), "X_WG": [rounded(row) for row in op.X_WG],
               "q_pregrasp": rounded(op.q_pregrasp), "q_grasp": rounded(op.q_grasp), "q_lift": rounded(op.q_lift)}
              for op in search.operations]
    summary = {"scene": scene.name, "object": args.object, "asset": obj.asset, "cloud_points": len(cloud),
               "friction_coefficient": args.friction,
               "synthesis": {"time_s": round(synthesis.time_s, 4), "contact_pairs": synthesis.num_pairs,
                             "candidates": len(synthesis.candidates),
                             "rejected_by_cloud": synthesis.num_rejected_by_cloud},
               "check": {"checked": search.num_checked, "valid": len(grasps), "time_s": round(search.time_s, 3),
                         "failures": search.failures},
               "grasps": grasps}
    if meshcat is not None:
        show_point_cloud(meshcat, "grasps/cloud", cloud, Rgba(0.1, 0.4, 1.0, 1.0), point_size=0.002)
        for i, op in enumerate(search.operations):
            show_gripper(meshcat, f"grasps/{i:02d}", op.X_WG, op.approach_opening_m,
                         Rgba(0.1, 0.8, 0.2, 1.0) if i == 0 else Rgba(0.9, 0.6, 0.1, 0.35))
        if search.operations:  # the arm at the best grasp
            plant = station.plant
            plant.SetPositions(plant.GetMyMutableContextFromRoot(context), station.arm, search.operations[0].q_grasp)
        station.diagram.ForcedPublish(context)
        print(f"wrote {export_html(meshcat, args.html)}", file=sys.stderr)
    if args.json:
        _print_json(summary)
    else:
        print(f"{args.object} ({obj.asset}): {len(cloud)} cloud points, {len(synthesis.candidates)} candidates in "
              f"{synthesis.time_s:.2f} s, {len(grasps)} valid of {search.num_checked} checked {search.failures}")
        for i, g in enumerate(grasps):
            print(f"  {i:2d} width {g['width_m'] * 1000:5.1f} mm  p {g['grasp']['p']}  d {g['grasp']['d']}")
    return 0 if grasps else 1


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="regrasp", description="Regrasp planning by learning to place, on Drake.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("assets", help="list the object and support library")
    p.add_argument("--json", action="store_true", help="print a JSON list")
    p.add_argument("--kind", choices=("object", "support"))
    p.add_argument("--split", choices=("train", "test"))
    p.set_defaults(func=cmd_assets)

    p = sub.add_parser("scene", help="load a scene into the Drake station and summarise it")
    p.add_argument("scene", nargs="?", default=str(DEFAULT_SCENE), help="scene YAML (default: the teaser)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--html", metavar="OUT", help="write the MeshCat scene (with point clouds) as HTML")
    p.add_argument("--clouds", action="store_true", help="also render the cameras and count cloud points")
    p.add_argument("--port", type=int, help="serve MeshCat live on this port")
    p.set_defaults(func=cmd_scene)

    p = sub.add_parser("datagen", help="generate the physics-labelled placement dataset, or summarise one")
    p.add_argument("--split", choices=("train", "test"), default="train")
    p.add_argument("--out", metavar="DIR", help="dataset folder (resumes if it exists)")
    p.add_argument("--workers", type=int, default=2, help="parallel worker processes (default 2)")
    p.add_argument("--limit", type=int, metavar="K", help="only the first K pairs (quick runs)")
    p.add_argument("--stride", type=int, default=1, metavar="S", help="every S-th pair only (a spread subset)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--stats", metavar="DIR", help="print counts per pair and label of an existing dataset")
    p.add_argument("--json", action="store_true", help="with --stats: print JSON")
    p.set_defaults(func=cmd_datagen)

    p = sub.add_parser("check-placement", help="run the stability oracle on one pose")
    p.add_argument("object", help="object asset name, e.g. spoon_00")
    p.add_argument("support", help="support asset name, or 'ground'")
    p.add_argument("--pose", required=True, help="'x y z roll pitch yaw' of the object in the support frame (m, deg)")
    p.add_argument("--engine", choices=("bullet", "drake"), default="bullet")
    p.add_argument("--randomise", type=int, metavar="SEED", help="randomise the dynamics with this seed")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_check_placement)

    p = sub.add_parser("train", help="train the proposal generator or the stability classifier")
    p.add_argument("kind", choices=("proposal", "classifier"))
    p.add_argument("--data", required=True, metavar="DIR", help="training dataset (regrasp datagen --split train)")
    p.add_argument("--test-data", metavar="DIR", help="held-out dataset for the model card's metrics")
    p.add_argument("--out", help="weights file (default models/KIND.pt; checkpoint and card beside it)")
    p.add_argument("--steps", type=int, default=20000)
    p.add_argument("--minutes", type=float, default=120.0, help="wall-time budget (default 120)")
    p.add_argument("--batch", type=int, help="batch size (default 8 proposal, 32 classifier)")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--checkpoint-every", type=int, default=200)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--losses", choices=("stable", "stable+contact", "stable+contact+offset", "all"), default="all",
                   help="classifier loss terms (the paper's Table A1 ablation; default all, with the variance term)")
    p.add_argument("--learning-rate", type=float, default=1e-3)
    p.add_argument("--init", metavar="WEIGHTS.pt", help="start from these weights (fine-tuning)")
    p.add_argument("--mined-fraction", type=float, default=0.0,
                   help="classifier: share of each batch drawn from mined hard poses (data from `regrasp mine`)")
    p.set_defaults(func=cmd_train)

    p = sub.add_parser("mine", help="label the sampler's own kept proposals on a dataset (hard examples)")
    p.add_argument("--data", required=True, metavar="DIR", help="source dataset (regrasp datagen --split train)")
    p.add_argument("--out", required=True, metavar="DIR", help="new dataset folder: source poses + mined ones")
    p.add_argument("--models", metavar="DIR", help="sampler weights (default models/)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--limit", type=int, help="first N pairs only (quick checks)")
    p.add_argument("--rounds", type=int, default=2, help="sampler calls per pair (default 2)")
    p.add_argument("--input-turns", type=int, default=1, help="turns of the object shown to the sampler (planner: 6)")
    p.add_argument("--no-clearance", action="store_true",
                   help="the classifier alone keeps proposals, without the clearance check (the first round's setting)")
    p.add_argument("--seed", type=int, default=0)
    p.set_defaults(func=cmd_mine)

    p = sub.add_parser("solve", help="plan a regrasp for a scene")
    p.add_argument("scene", help="scene YAML")
    p.add_argument("--json", metavar="PLAN.json", help="write the plan as JSON")
    p.add_argument("--html", metavar="OUT.html", help="write a MeshCat replay of the plan (or of its execution)")
    p.add_argument("--execute", action="store_true",
                   help="also execute the plan in Drake's physics (exit code 1 if the execution fails)")
    p.add_argument("--closed-loop", action="store_true",
                   help="also execute closed loop: re-plan from the real state after a placement drifts")
    p.add_argument("--sampler", choices=("learned", "random", "heuristic"), default="learned",
                   help="placement sampler (default learned)")
    p.add_argument("--search", choices=("best_first", "dfs"), default="best_first")
    p.add_argument("--drake-check", action="store_true",
                   help="also judge a candidate plan's placements in Drake's physics (~1 s each) before accepting it")
    p.add_argument("--time-limit", type=float, default=60.0, help="planning time limit in seconds (default 60)")
    p.add_argument("--planner", action="append", metavar="KEY=VALUE", help=PLANNER_HELP)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--port", type=int, default=None, help="MeshCat port for --html (default: any free)")
    p.add_argument("--threads", type=int, default=None, help=THREADS_HELP)
    p.set_defaults(func=cmd_solve)

    p = sub.add_parser("bench", help="benchmarks: `bench regrasp` plans the held-out benchmark scenes")
    p.add_argument("which", choices=("regrasp",))
    p.add_argument("--scenes", type=int, default=30, help="the first N benchmark scenes (default 30)")
    p.add_argument("--methods", default="learned,random", help="samplers, comma-separated (default learned,random)")
    p.add_argument("--time-limit", type=float, default=60.0)
    p.add_argument("--execute", action="store_true", help="also execute every plan in simulation")
    p.add_argument("--drake-check", action="store_true", help="planner option: judge plans' placements in Drake")
    p.add_argument("--closed-loop", action="store_true",
                   help="also execute closed loop: re-plan from the real state after a placement drifts")
    p.add_argument("--planner", action="append", metavar="KEY=VALUE", help=PLANNER_HELP)
    p.add_argument("--models", metavar="DIR", help="the learned sampler's weights (default models/)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", metavar="OUT", help="write rows and summary as JSON")
    p.add_argument("--threads", type=int, default=None, help=THREADS_HELP)
    p.set_defaults(func=cmd_bench)

    p = sub.add_parser("eval", help="evaluations: `eval placement` scores samplers on held-out pairs")
    p.add_argument("which", choices=("placement",))
    p.add_argument("--split", choices=("train", "test"), default="test")
    p.add_argument("--data", metavar="DIR", help="dataset folder (default data/SPLIT)")
    p.add_argument("--methods", default="learned,random,heuristic,analytic",
                   help="comma-separated: learned, learned-no-clearance, learned-no-cem, learned-paper-cem, "
                        "learned-turns, random, heuristic, analytic")
    p.add_argument("--limit", type=int, metavar="N", help="only the first N pairs")
    p.add_argument("--point-noise-mm", type=float, default=0.0, help="Gaussian noise on both clouds (mm)")
    p.add_argument("--mask-error-mm", type=float, default=0.0,
                   help="segmentation error on both clouds: > 0 grows the masks, < 0 shrinks them (mm)")
    p.add_argument("--models", metavar="DIR", help="the learned sampler's weights (default models/)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", metavar="OUT")
    p.set_defaults(func=cmd_eval)

    p = sub.add_parser("demo", help="run the main job on the default scene and write an HTML replay")
    p.add_argument("scene", nargs="?", default=str(DEFAULT_SCENE), help="scene YAML (default: the teaser)")
    p.add_argument("--html", default="out/demo.html", help="where to write the replay (default out/demo.html)")
    p.add_argument("--port", type=int, default=7000, help="MeshCat port (default 7000)")
    p.add_argument("--sampler", choices=("learned", "random", "heuristic"), default="learned")
    p.add_argument("--time-limit", type=float, default=60.0, help="per planning attempt (default 60 s)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--no-execute", dest="execute", action="store_false", help="plan and replay only")
    p.add_argument("--open-loop", action="store_true", help="execute the plan as planned, without re-aims and re-plans")
    p.add_argument("--threads", type=int, default=None, help=THREADS_HELP)
    p.set_defaults(func=cmd_demo)
    p = sub.add_parser("grasps", help="list valid grasps of one object in a scene, with their IK solutions")
    p.add_argument("scene", help="scene YAML")
    p.add_argument("--object", required=True, help="scene object name")
    p.add_argument("--json", action="store_true", help="print the grasps as JSON")
    p.add_argument("--html", metavar="OUT", help="write a MeshCat view of the grasps as HTML")
    p.add_argument("--max", type=int, default=10, help="stop after this many valid grasps (default 10)")
    p.add_argument("--friction", type=float, default=0.5, help="friction coefficient (default 0.5)")
    p.add_argument("--points", type=int, default=4096, help="cloud size after downsampling (default 4096)")
    p.add_argument("--camera-scale", type=int, default=2, help="camera resolution factor (default 2)")
    p.add_argument("--all-approaches", action="store_true",
                   help="list every valid approach of a contact pair (default: the best one per pair)")
    p.set_defaults(func=cmd_grasps)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, KeyError, FileNotFoundError, RuntimeError) as err:
        message = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        print(f"regrasp {args.command}: error: {message}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
