"""The `regrasp` command line: the parser and `main`. Each subcommand imports what it needs when it runs.

Exit codes (`main`): 0 success; 1 no plan, no placement, or a plan not executed to the target
grasp; 2 bad input (one line on standard error naming the file, field or option: a `RegraspError`,
an `OSError`, or argparse's own); 70 an internal error (a bug: its traceback, and a line asking
for a report); 130 interrupted.
"""

from __future__ import annotations

import argparse
import contextlib
import sys
import traceback

from regrasp_tamp.cli import common
from regrasp_tamp.cli.common import (
    CONFIG_HELP,
    DEFAULT_SCENE,
    JSON_HELP,
    KNOWLEDGE_HELP,
    MODELS_HELP,
    PLANNER_HELP,
    SCENE_HELP,
    THREADS_HELP,
    configure_logging,
    count,
    positive_seconds,
    remove_logging,
    unit_interval,
)
from regrasp_tamp.cli.execute import cmd_execute
from regrasp_tamp.cli.learning import (
    add_ray_option,
    cmd_assets,
    cmd_check_placement,
    cmd_datagen,
    cmd_eval,
    cmd_mine,
    cmd_train,
)
from regrasp_tamp.cli.place import cmd_place
from regrasp_tamp.cli.planning import cmd_bench, cmd_demo, cmd_grasps, cmd_scene, cmd_solve
from regrasp_tamp.errors import RegraspError
from regrasp_tamp.object_model import KNOWLEDGE

RESUMABLE = ("datagen", "mine")  # commands that keep their work on disk as they go
EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_BUG, EXIT_INTERRUPTED = 0, 1, 2, 70, 130


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("regrasp_tamp")
    except PackageNotFoundError:
        return "unknown (not installed)"


def _add_verbosity(parser: argparse.ArgumentParser, default) -> None:
    """`-v` / `-q` (each repeatable): the log level, INFO by default (see `configure_logging`)."""
    parser.add_argument("-v", "--verbose", action="count", default=default,
                        help="more log lines (-v: DEBUG)")
    parser.add_argument("-q", "--quiet", action="count", default=default,
                        help="fewer (-q: warnings and errors only, no progress; -qq: errors only)")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="regrasp", description="Regrasp planning by learning to place, on Drake.",
                                     epilog="exit codes: 0 success; 1 no plan, no placement or not executed; 2 bad "
                                            "input; 70 internal error (a bug); 130 interrupted")
    parser.add_argument("--version", action="version", version=f"regrasp {_version()}")
    _add_verbosity(parser, 0)
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("assets", help="list the object and support library")
    p.add_argument("--json", metavar="OUT", help=JSON_HELP + ": a list")
    p.add_argument("--kind", choices=("object", "support"))
    p.add_argument("--split", choices=("train", "test"))
    p.set_defaults(func=cmd_assets)

    p = sub.add_parser("scene", help="load a scene into the Drake station and summarise it")
    p.add_argument("scene", nargs="?", default=DEFAULT_SCENE, help=SCENE_HELP + " (default: teaser)")
    p.add_argument("--json", metavar="OUT", help=JSON_HELP + ": the summary")
    p.add_argument("--html", metavar="OUT", help="write the MeshCat scene (with point clouds) as HTML")
    p.add_argument("--clouds", action="store_true", help="also render the cameras and count cloud points")
    p.add_argument("--port", type=int, help="serve MeshCat live on this port")
    p.set_defaults(func=cmd_scene)

    p = sub.add_parser("datagen", help="generate the physics-labelled placement dataset, or summarise one")
    p.add_argument("--split", choices=("train", "test"), default="train")
    p.add_argument("--out", metavar="DIR", help="dataset folder (resumes if it exists)")
    p.add_argument("--workers", type=count(1), default=2, help="parallel worker processes (default 2)")
    p.add_argument("--limit", type=count(1), metavar="K", help="only the first K pairs (quick runs)")
    p.add_argument("--stride", type=count(1), default=1, metavar="S", help="every S-th pair only (a spread subset)")
    p.add_argument("--offset", type=count(0), default=0, metavar="I",
                   help="start at pair I (with --stride N: part I of N disjoint parts, one per host)")
    add_ray_option(p)
    p.add_argument("--seed", type=count(0), default=0)
    p.add_argument("--stats", metavar="DIR", help="print counts per pair and label of an existing dataset, and check "
                                                  "its shards against their recorded SHA-256")
    p.add_argument("--verify", action="store_true", help="with --stats: also read every shard whole")
    p.add_argument("--rebuild-manifest", metavar="DIR", help="write DIR/manifest.json anew from its shards")
    p.add_argument("--json", metavar="OUT", help="with --stats: " + JSON_HELP)
    p.set_defaults(func=cmd_datagen)

    p = sub.add_parser("check-placement", help="run the stability oracle on one pose")
    p.add_argument("object", help="object asset name, e.g. spoon_00")
    p.add_argument("support", help="support asset name, or 'ground'")
    p.add_argument("--pose", required=True, help="'x y z roll pitch yaw' of the object in the support frame (m, deg)")
    p.add_argument("--engine", choices=("bullet", "drake"), default="bullet")
    p.add_argument("--randomise", type=int, metavar="SEED", help="randomise the dynamics with this seed")
    p.add_argument("--json", metavar="OUT", help=JSON_HELP)
    p.set_defaults(func=cmd_check_placement)

    p = sub.add_parser("train", help="train the proposal generator or the stability classifier")
    p.add_argument("kind", choices=("proposal", "classifier"))
    p.add_argument("--data", required=True, metavar="DIR", help="training dataset (regrasp datagen --split train)")
    p.add_argument("--test-data", metavar="DIR", help="held-out dataset for the model card's metrics")
    p.add_argument("--out", help=("weights file (default models/KIND.pt under the current folder, never the shipped "
                                  "weights; checkpoint and card beside it)"))
    p.add_argument("--steps", type=int, default=20000)
    p.add_argument("--minutes", type=float, default=120.0, help="wall-time budget (default 120)")
    p.add_argument("--batch", type=int, help="batch size (default 8 proposal, 32 classifier)")
    p.add_argument("--threads", type=count(1), default=1)
    p.add_argument("--checkpoint-every", type=int, default=200)
    p.add_argument("--seed", type=count(0), default=0)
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
    p.add_argument("--models", metavar="DIR", help=MODELS_HELP)
    p.add_argument("--workers", type=count(1), default=2)
    p.add_argument("--limit", type=count(1), help="first N pairs only (quick checks)")
    p.add_argument("--rounds", type=count(1), default=2, help="sampler calls per pair (default 2)")
    p.add_argument("--input-turns", type=int, default=1, help="turns of the object shown to the sampler (planner: 6)")
    p.add_argument("--no-clearance", action="store_true",
                   help="the classifier alone keeps proposals, without the clearance check (the first round's setting)")
    p.add_argument("--seed", type=count(0), default=0)
    add_ray_option(p)
    p.set_defaults(func=cmd_mine)

    p = sub.add_parser("solve", help="plan a regrasp for a scene")
    p.add_argument("scene", help=SCENE_HELP)
    p.add_argument("--json", metavar="PLAN.json", help=JSON_HELP.replace("the result", "the plan")
                   + "; `regrasp execute` runs it")
    p.add_argument("--html", metavar="OUT.html", help="write a MeshCat replay of the plan (or of its execution)")
    p.add_argument("--execute", action="store_true",
                   help="also execute the plan in Drake's physics (exit code 1 if the execution fails)")
    p.add_argument("--closed-loop", action="store_true",
                   help="also execute closed loop: re-plan from the real state after a placement drifts")
    p.add_argument("--sampler", choices=("learned", "random", "heuristic"), default="learned",
                   help="placement sampler (default learned)")
    p.add_argument("--search", choices=("best_first", "dfs"), default="best_first")
    p.add_argument("--knowledge", choices=KNOWLEDGE, default="perceived", help=KNOWLEDGE_HELP)
    p.add_argument("--drake-check", action="store_true",
                   help="also judge a candidate plan's placements in Drake's physics (~1 s each) before accepting it")
    p.add_argument("--time-limit", type=positive_seconds, default=60.0,
                   help="planning time limit in seconds (default 60)")
    p.add_argument("--config", metavar="FILE", help=CONFIG_HELP)
    p.add_argument("--planner", action="append", metavar="SECTION.FIELD=VALUE", help=PLANNER_HELP)
    p.add_argument("--seed", type=count(0), default=0)
    p.add_argument("--port", type=int, default=None, help="MeshCat port for --html (default: any free)")
    p.add_argument("--threads", type=count(1), default=None, help=THREADS_HELP)
    p.set_defaults(func=cmd_solve)

    p = sub.add_parser("bench", help="benchmarks: `bench regrasp` plans the held-out benchmark scenes")
    p.add_argument("which", choices=("regrasp",))
    p.add_argument("--scenes", type=count(1), default=30, help="the first N benchmark scenes (default 30)")
    p.add_argument("--scene-seed", type=count(0), default=2021,
                   help="scene_gen seed: 2021 (default) is the benchmark's set; another draws a fresh set into out/")
    p.add_argument("--methods", default="learned,random", help="samplers, comma-separated (default learned,random)")
    p.add_argument("--time-limit", type=positive_seconds, default=60.0)
    p.add_argument("--execute", action="store_true", help="also execute every plan in simulation")
    p.add_argument("--knowledge", choices=KNOWLEDGE, default="perceived", help=KNOWLEDGE_HELP)
    p.add_argument("--drake-check", action="store_true", help="planner option: judge plans' placements in Drake")
    p.add_argument("--closed-loop", action="store_true",
                   help="also execute closed loop: re-plan from the real state after a placement drifts")
    p.add_argument("--config", metavar="FILE", help=CONFIG_HELP)
    p.add_argument("--planner", action="append", metavar="SECTION.FIELD=VALUE", help=PLANNER_HELP)
    p.add_argument("--models", metavar="DIR", help=MODELS_HELP)
    p.add_argument("--seed", type=count(0), default=0)
    p.add_argument("--json", metavar="OUT", help=JSON_HELP + ": rows and summary")
    p.add_argument("--threads", type=count(1), default=None, help=THREADS_HELP)
    add_ray_option(p)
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
    p.add_argument("--models", metavar="DIR", help=MODELS_HELP)
    p.add_argument("--seed", type=int, default=0, help="round r uses seed SEED + r")
    p.add_argument("--rounds", type=int, default=5,
                   help="rounds of sampling per pair (default 5, the released protocol; 1 for quick checks)")
    p.add_argument("--single-view", action="store_true",
                   help="the earlier protocol's clouds (object view 0, support view 1) instead of views 0 and 1 "
                        "fused for both (the release's)")
    p.add_argument("--json", metavar="OUT", help=JSON_HELP)
    p.add_argument("--workers", type=count(1), default=None,
                   help="parallel worker processes, or with --ray and no ADDRESS the local runtime's CPUs "
                        "(default: this process alone; with --ray, every core)")
    add_ray_option(p)
    p.set_defaults(func=cmd_eval)

    p = sub.add_parser("demo", help="run the main job on the default scene and write an HTML replay")
    p.add_argument("scene", nargs="?", default=DEFAULT_SCENE, help=SCENE_HELP + " (default: teaser)")
    p.add_argument("--html", default="out/demo.html", help="where to write the replay (default out/demo.html)")
    p.add_argument("--port", type=int, default=7000, help="MeshCat port (default 7000)")
    p.add_argument("--sampler", choices=("learned", "random", "heuristic"), default="learned")
    p.add_argument("--time-limit", type=positive_seconds, default=60.0, help="per planning attempt (default 60 s)")
    p.add_argument("--seed", type=count(0), default=0)
    p.add_argument("--no-execute", dest="execute", action="store_false", help="plan and replay only")
    p.add_argument("--open-loop", action="store_true", help="execute the plan as planned, without re-aims and re-plans")
    p.add_argument("--knowledge", choices=KNOWLEDGE, default="perceived", help=KNOWLEDGE_HELP)
    p.add_argument("--threads", type=count(1), default=None, help=THREADS_HELP)
    p.set_defaults(func=cmd_demo)
    p = sub.add_parser("grasps", help="list valid grasps of one object in a scene, with their IK solutions")
    p.add_argument("scene", help=SCENE_HELP)
    p.add_argument("--object", required=True, help="scene object name")
    p.add_argument("--json", metavar="OUT", help=JSON_HELP + ": the grasps")
    p.add_argument("--html", metavar="OUT", help="write a MeshCat view of the grasps as HTML")
    p.add_argument("--max", type=int, default=10, help="stop after this many valid grasps (default 10)")
    p.add_argument("--friction", type=float, default=0.5, help="friction coefficient (default 0.5)")
    p.add_argument("--points", type=int, default=4096, help="cloud size after downsampling (default 4096)")
    p.add_argument("--camera-scale", type=int, default=2, help="camera resolution factor (default 2)")
    p.add_argument("--all-approaches", action="store_true",
                   help="list every valid approach of a contact pair (default: the best one per pair)")
    p.set_defaults(func=cmd_grasps)

    p = sub.add_parser("place", help="the learned placement sampler on your own point clouds")
    p.add_argument("object_cloud", metavar="OBJECT_CLOUD",
                   help="the object's cloud: PLY, PCD, XYZ or NPY (N, 3); world frame, z up, metres")
    p.add_argument("support_cloud", metavar="SUPPORT_CLOUD", help="the support's cloud, in the same frame")
    p.add_argument("--num", type=count(1), default=128, help="placements proposed (default 128)")
    p.add_argument("--threshold", type=unit_interval, default=0.8,
                   help="keep placements scored above this, in [0, 1] (default 0.8)")
    p.add_argument("--seed", type=count(0), default=0)
    p.add_argument("--turns", type=count(1), default=1,
                   help="orientations of the object shown to the generator, 1 to 6 (default 1: as observed)")
    p.add_argument("--json", metavar="OUT", help=JSON_HELP + ": poses (4x4, applied to the object as observed) "
                                                             "and scores, best first")
    p.add_argument("--html", metavar="OUT", help="write a MeshCat view of the best placements as HTML")
    p.add_argument("--show", type=count(1), default=5, help="placements listed and drawn (default 5)")
    p.add_argument("--models", metavar="DIR", help=MODELS_HELP)
    p.add_argument("--threads", type=count(1), default=None, help=THREADS_HELP)
    p.set_defaults(func=cmd_place)

    p = sub.add_parser("execute", help="execute a saved plan (regrasp solve --json) in Drake's physics")
    p.add_argument("plan", metavar="PLAN.json", help="a plan written by `regrasp solve --json`")
    p.add_argument("scene", metavar="SCENE", help="the scene it was made for: " + SCENE_HELP)
    p.add_argument("--html", metavar="OUT.html", help="write a MeshCat replay of the execution")
    p.add_argument("--json", metavar="OUT", help=JSON_HELP + ": the execution's record")
    p.add_argument("--closed-loop", action="store_true",
                   help="re-aim the next pick or place, or re-plan, after a step that drifts")
    p.add_argument("--sampler", choices=("learned", "random", "heuristic"), default="learned",
                   help="with --closed-loop: the re-plans' placement sampler (default learned)")
    p.add_argument("--time-limit", type=positive_seconds, default=60.0,
                   help="with --closed-loop: each re-plan's time limit in seconds (default 60)")
    p.add_argument("--knowledge", choices=KNOWLEDGE, default="perceived",
                   help="with --closed-loop: " + KNOWLEDGE_HELP + "; perceived also looks again after every step")
    p.add_argument("--seed", type=count(0), default=0)
    p.add_argument("--port", type=int, default=None, help="MeshCat port for --html (default: any free)")
    p.add_argument("--threads", type=count(1), default=None, help=THREADS_HELP)
    p.set_defaults(func=cmd_execute)

    for subparser in sub.choices.values():  # -v / -q after the subcommand too
        _add_verbosity(subparser, argparse.SUPPRESS)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run one `regrasp` command; returns its exit code (see the module's docstring)."""
    args = build_parser().parse_args(argv)
    handler = configure_logging(args.verbose - args.quiet)
    common.json_stream = sys.stdout
    # With `--json -` standard output carries the JSON alone: the command's other lines go to stderr.
    redirect = contextlib.redirect_stdout(sys.stderr) if common.json_to_stdout(args) else contextlib.nullcontext()
    try:
        with redirect:
            return args.func(args)
    except KeyboardInterrupt:
        hint = " (it resumes where it stopped: run the same command again)" if args.command in RESUMABLE else ""
        print(f"regrasp {args.command}: interrupted{hint}", file=sys.stderr)
        return EXIT_INTERRUPTED
    except (RegraspError, OSError) as err:
        message = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        print(f"regrasp {args.command}: error: {message}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except Exception:  # noqa: BLE001 - anything else is a bug: say so, with its traceback
        traceback.print_exc(file=sys.stderr)
        print(f"regrasp {args.command}: internal error (a bug in regrasp_tamp {_version()}, not in your input); "
              "please report it to the project's issue tracker with the command and the traceback above",
              file=sys.stderr)
        return EXIT_BUG
    finally:
        common.json_stream = None
        remove_logging(handler)
