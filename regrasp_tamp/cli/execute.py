"""`regrasp execute`: a saved plan (`regrasp solve --json PLAN.json`) run in Drake's physics.

The plan is refused (exit 2, one line) unless it is of this code's schema version and was made for
the scene given: the same name and content hash (`regrasp_tamp.plan.scene_hash`).
"""

from __future__ import annotations

import logging

from regrasp_tamp.cli.common import check_output, json_to_stdout, print_json, scene_path

_log = logging.getLogger("regrasp_tamp.cli")


def cmd_execute(args) -> int:
    """Execute PLAN.json in SCENE.yaml, open loop (default) or closed loop; exit 1 if it does not
    end with the target held in the target grasp."""
    from regrasp_tamp.plan import Plan
    from regrasp_tamp.scene import Scene

    check_output(args.json, "--json")
    check_output(args.html, "--html")
    scene = Scene.from_yaml(scene_path(args.scene))
    plan = Plan.from_json(args.plan)
    plan.check_made_for(scene, args.plan)
    say = (lambda line: None) if json_to_stdout(args) else print  # noqa: E731
    if not plan.success:
        say(f"{args.plan}: holds no plan for '{scene.name}' ({plan.reason}): nothing to execute")
        if args.json:
            print_json({"plan": args.plan, "scene": scene.name, "success": False,
                        "reason": f"nothing to execute: the plan failed ({plan.reason})"}, args.json)
        return 1
    meshcat = None
    if args.html:
        from regrasp_tamp.sim.visualization import frame_workspace, start_meshcat

        meshcat = start_meshcat(args.port)
        frame_workspace(meshcat, scene)
    result = {"plan": args.plan, "scene": scene.name, "closed_loop": args.closed_loop}
    if args.closed_loop:
        from regrasp_tamp.execution.closed_loop import execute_closed_loop
        from regrasp_tamp.placement import make_sampler

        looped = execute_closed_loop(plan, scene, sampler=make_sampler(args.sampler, threads=args.threads),
                                     time_limit=args.time_limit, seed=args.seed, knowledge=args.knowledge)
        for line in looped.summary_lines():
            say(line)
        success = looped.success
        result.update(success=looped.success, reason=looped.reason, reaims=looped.reaims, replans=looped.replans,
                      segments=[{"origin": origin, "steps": len(p.steps), "execution": run.to_dict()}
                                for (p, run), origin in zip(looped.segments, looped.origins)])
        if meshcat is not None:  # the closed loop's runs are not recorded: the replay is the plan's
            from regrasp_tamp.sim.playback import record_plan

            record_plan(plan, scene, meshcat)
    else:
        from regrasp_tamp.execution.open_loop import execute

        execution = execute(plan, scene, meshcat=meshcat, seed=args.seed)
        for line in execution.summary_lines():
            say(line)
        success = execution.success
        result.update(execution.to_dict())
    if args.json:
        print_json(result, args.json)
    if meshcat is not None:
        from regrasp_tamp.sim.visualization import export_html

        what = "the plan (closed-loop runs are not recorded)" if args.closed_loop else "the simulated execution"
        _log.info("wrote %s (replay of %s)", export_html(meshcat, args.html), what)
    return 0 if success else 1
