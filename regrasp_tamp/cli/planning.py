"""The planning subcommands: scene, demo, solve, bench, grasps. Each imports what it needs when it runs."""

from __future__ import annotations

import sys
from pathlib import Path

from regrasp_tamp.cli.common import (
    SearchProgress,
    check_output,
    json_to_stdout,
    planner_config,
    print_json,
    scene_path,
    write_output,
)
from regrasp_tamp.errors import InputError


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
    from regrasp_tamp.sim.visualization import export_html, frame_workspace, show_point_clouds, start_meshcat

    check_output(args.json, "--json")
    check_output(args.html, "--html")
    scene = Scene.from_yaml(scene_path(args.scene))
    meshcat = start_meshcat(args.port) if args.html or args.port else None
    if meshcat is not None:
        frame_workspace(meshcat, scene)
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
        print_json(summary, args.json)
    if not json_to_stdout(args):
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
    from regrasp_tamp.sim.visualization import (
        export_html,
        frame_workspace,
        show_candidate_placements,
        show_point_clouds,
        start_meshcat,
    )

    scene = Scene.from_yaml(scene_path(args.scene))
    print(f"[1/5] scene '{scene.name}' ({args.scene}): target {scene.target_object}")
    meshcat = start_meshcat(args.port)
    frame_workspace(meshcat, scene)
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
        print(f"[3/5] planning with the {name} placement sampler, object models {args.knowledge} "
              f"(time limit {args.time_limit:.0f} s)")
        plan = solve_regrasp(scene, sampler=sampler if name == args.sampler else make_sampler(name),
                             time_limit=args.time_limit, seed=args.seed, clouds_W=clouds, knowledge=args.knowledge)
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
        looped = execute_closed_loop(plan, scene, sampler=sampler, time_limit=args.time_limit, seed=args.seed,
                                     knowledge=args.knowledge)
        for line in looped.summary_lines():
            print("      " + line)
    else:
        print("[4/5] execution skipped (--no-execute)")
    duration = record_plan(plan, scene, meshcat)
    print(f"[5/5] wrote the MeshCat replay ({duration:.1f} s) to {export_html(meshcat, args.html)}")
    return 0


def cmd_solve(args) -> int:
    from regrasp_tamp.placement import make_sampler
    from regrasp_tamp.planner import solve_regrasp
    from regrasp_tamp.scene import Scene

    check_output(args.json, "--json")
    check_output(args.html, "--html")
    scene = Scene.from_yaml(scene_path(args.scene))
    config = planner_config(args, f"search.algorithm={args.search}",
                            f"certification.drake_check_plans={str(args.drake_check).lower()}")
    sampler = make_sampler(args.sampler, threads=args.threads)
    # Progress on a terminal only, and not with the JSON on standard output or -q.
    with SearchProgress(enabled=None if not json_to_stdout(args) and args.verbose >= args.quiet else False) as shown:
        plan = solve_regrasp(scene, sampler=sampler, time_limit=args.time_limit, seed=args.seed, config=config,
                             knowledge=args.knowledge, progress=shown)
    for line in plan.summary_lines():
        print(line)
    if args.json:
        write_output(plan.to_json(), args.json)
    if not plan.success:
        return 1
    meshcat = None
    if args.html:
        from regrasp_tamp.sim.visualization import frame_workspace, start_meshcat

        meshcat = start_meshcat(args.port)
        frame_workspace(meshcat, scene)
    executed = True
    if args.closed_loop:
        from regrasp_tamp.execution.closed_loop import execute_closed_loop

        looped = execute_closed_loop(plan, scene, sampler=sampler, time_limit=args.time_limit, seed=args.seed,
                                     planner=config, knowledge=args.knowledge)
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
    from regrasp_tamp.distributed import RayConfig
    from regrasp_tamp.placement import SAMPLERS

    methods = tuple(m.strip() for m in args.methods.split(","))
    unknown = [m for m in methods if m not in SAMPLERS]
    if unknown:
        raise InputError(f"--methods: unknown sampler(s) {unknown}; choose from {list(SAMPLERS)}")
    check_output(args.json, "--json")
    ray = RayConfig.from_option(args.ray)
    if ray is not None:
        ray.check_reachable()  # before any work
    planner = planner_config(args, f"certification.drake_check_plans={str(args.drake_check).lower()}")
    result = run_regrasp_benchmark(args.scenes, methods, args.time_limit, args.seed, args.execute or args.closed_loop,
                                   closed_loop=args.closed_loop, planner=planner, models_dir=args.models,
                                   threads=args.threads, ray=ray, knowledge=args.knowledge,
                                   scene_seed=args.scene_seed)
    if args.json:
        print_json(result, args.json)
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


def cmd_grasps(args) -> int:
    """Grasps of one object: synthesised from its partial cloud, checked (IK, collisions) in the scene."""
    import dataclasses

    import numpy as np
    from pydrake.geometry import Rgba

    from regrasp_tamp.manip.collision import CollisionWorld
    from regrasp_tamp.manip.grasp_synthesis import GraspSynthesisConfig, synthesize_grasps
    from regrasp_tamp.manip.operations import OperationChecker
    from regrasp_tamp.scene import Scene
    from regrasp_tamp.sim.perception import PerceptionConfig, observe_objects
    from regrasp_tamp.sim.station import build_station
    from regrasp_tamp.sim.visualization import (
        export_html,
        frame_workspace,
        show_gripper,
        show_point_cloud,
        start_meshcat,
    )

    check_output(args.json, "--json")
    check_output(args.html, "--html")
    scene = Scene.from_yaml(scene_path(args.scene))
    names = [o.name for o in scene.objects]
    if args.object not in names:
        raise InputError(f"no object '{args.object}' in scene '{scene.name}' (objects: {', '.join(names)})")
    if scene.held_object is not None:
        raise InputError(f"the gripper holds '{scene.held_object.name}': grasps are listed for an empty hand")
    obj = scene.object(args.object)
    # Grasping wants denser clouds than placement: the cameras render at `camera_scale` x resolution.
    cameras = tuple(dataclasses.replace(c, width=c.width * args.camera_scale, height=c.height * args.camera_scale)
                    for c in scene.camera_specs())
    meshcat = start_meshcat(None) if args.html else None
    if meshcat is not None:
        frame_workspace(meshcat, scene)
    station = build_station(dataclasses.replace(scene, cameras=cameras), meshcat=meshcat)
    context = station.diagram.CreateDefaultContext()
    cloud = observe_objects(station, context, PerceptionConfig(num_points=args.points))[args.object]
    if len(cloud) < 20:
        raise InputError(f"the cameras see only {len(cloud)} points of '{args.object}'")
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
        print_json(summary, args.json)
    if not json_to_stdout(args):
        print(f"{args.object} ({obj.asset}): {len(cloud)} cloud points, {len(synthesis.candidates)} candidates in "
              f"{synthesis.time_s:.2f} s, {len(grasps)} valid of {search.num_checked} checked {search.failures}")
        for i, g in enumerate(grasps):
            print(f"  {i:2d} width {g['width_m'] * 1000:5.1f} mm  p {g['grasp']['p']}  d {g['grasp']['d']}")
    return 0 if grasps else 1
