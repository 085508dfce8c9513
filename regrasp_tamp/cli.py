"""The `regrasp` command. Each subcommand imports what it needs when it runs."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from regrasp_tamp.paths import SCENES_DIR

DEFAULT_SCENE = SCENES_DIR / "teaser.yaml"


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
    from regrasp_tamp.perception import observe_objects
    from regrasp_tamp.scene import Scene
    from regrasp_tamp.station import build_station
    from regrasp_tamp.visualization import export_html, show_point_clouds, start_meshcat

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
    """The main job on the default scene (until the planner lands: load, perceive, show)."""
    from regrasp_tamp.perception import observe_objects
    from regrasp_tamp.scene import Scene
    from regrasp_tamp.station import build_station
    from regrasp_tamp.visualization import export_html, show_point_clouds, start_meshcat

    scene = Scene.from_yaml(args.scene)
    print(f"[1/3] building the station for scene '{scene.name}' ({args.scene})")
    meshcat = start_meshcat(args.port)
    station = build_station(scene, meshcat=meshcat)
    context = station.diagram.CreateDefaultContext()
    print(f"[2/3] rendering {len(station.camera_specs)} RGB-D cameras and segmenting point clouds")
    clouds = observe_objects(station, context)
    for name, points in clouds.items():
        print(f"      {name}: {len(points)} points")
    station.diagram.ForcedPublish(context)
    show_point_clouds(meshcat, clouds)
    path = export_html(meshcat, args.html)
    print(f"[3/3] wrote the MeshCat replay to {path}")
    return 0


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

    p = sub.add_parser("demo", help="run the main job on the default scene and write an HTML replay")
    p.add_argument("scene", nargs="?", default=str(DEFAULT_SCENE), help="scene YAML (default: the teaser)")
    p.add_argument("--html", default="out/demo.html", help="where to write the replay (default out/demo.html)")
    p.add_argument("--port", type=int, default=7000, help="MeshCat port (default 7000)")
    p.set_defaults(func=cmd_demo)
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
