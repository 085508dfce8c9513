"""The library and placement-learning subcommands: assets, datagen, check-placement, train, mine, eval."""

from __future__ import annotations

import os
import sys

from regrasp_tamp.cli.common import check_output, json_to_stdout, print_json
from regrasp_tamp.errors import InputError

RAY_HELP = ("run the jobs on Ray: without ADDRESS a local Ray runtime on this machine (--workers CPUs where the "
            "command has --workers, else all cores); with one, an existing cluster: auto, HOST:PORT or "
            "ray://HOST:PORT (docs/scale.md)")


def add_ray_option(parser) -> None:
    """`--ray [ADDRESS]` (absent: the local process pool; no ADDRESS: a local Ray runtime)."""
    parser.add_argument("--ray", nargs="?", const="", default=None, metavar="ADDRESS", help=RAY_HELP)


def _ray_config(args):
    from regrasp_tamp.distributed import RayConfig

    config = RayConfig.from_option(getattr(args, "ray", None))
    if config is not None:
        config.check_reachable()  # before any work
    return config


def _print_nodes(report, config) -> None:
    if config is not None and report.jobs_per_node:
        print(f"ray: {report.nodes_line()}", file=sys.stderr)


def cmd_assets(args) -> int:
    from regrasp_tamp.assets import asset_library

    check_output(args.json, "--json")
    rows = [a.summary() for a in asset_library().values()
            if (args.kind is None or a.kind == args.kind) and (args.split is None or a.split == args.split)]
    if args.json:
        print_json(rows, args.json)
    if not json_to_stdout(args):
        for r in rows:
            print(f"{r['name']:16s} {r['kind']:8s} {r['split']:6s} {r['mass_kg'] * 1000:7.1f} g  "
                  f"{' x '.join(f'{e * 100:.1f}' for e in r['extents_m'])} cm")
    return 0


def cmd_datagen(args) -> int:
    from regrasp_tamp.placement.data import PlacementDataset, rebuild_manifest

    if args.rebuild_manifest:
        manifest = rebuild_manifest(args.rebuild_manifest, args.split, args.seed)
        print(f"{args.rebuild_manifest}/manifest.json: {len(manifest['pairs'])} pairs from the shards")
        return 0
    if args.stats:
        check_output(args.json, "--json")
        dataset = PlacementDataset(args.stats)
        stats = dataset.stats()
        bad = dataset.check_shards(full=args.verify)
        if args.json:
            print_json({**stats, "bad_shards": bad}, args.json)
        if not json_to_stdout(args):
            print(f"{stats['split']}: {stats['num_pairs']} pairs, {stats['total']['stable']} stable, "
                  f"{stats['total']['unstable']} unstable poses")
        for problem in bad.values():
            print(f"regrasp datagen: bad shard: {problem}", file=sys.stderr)
        if bad:
            print(f"regrasp datagen: {len(bad)} bad shards; `regrasp datagen --split {stats['split']} --out "
                  f"{args.stats}` makes them again", file=sys.stderr)
        return 1 if bad else 0
    if not args.out:
        raise InputError("--out DIR is required to generate (or --stats DIR to summarise)")
    import time

    from regrasp_tamp.distributed import JobReport
    from regrasp_tamp.learning.datagen import generate_dataset

    start = time.time()
    before = _poses_in(args.out)
    ray, report = _ray_config(args), JobReport()
    try:
        dataset = generate_dataset(args.split, args.out, workers=args.workers, limit=args.limit, seed=args.seed,
                                   stride=args.stride, offset=args.offset, ray=ray, report=report)
    finally:
        _print_nodes(report, ray)
    total = dataset.stats()["total"]
    wall = time.time() - start
    made = total["stable"] + total["unstable"] - before
    jobs = report.wall_s
    print(f"{args.split}: {len(dataset.pairs)} pairs, {total['stable']} stable and {total['unstable']} unstable "
          f"poses in {args.out} ({wall:.0f} s); this run labelled {made} poses of {sum(report.jobs_per_node.values())} "
          f"pairs in {jobs:.1f} s of jobs ({made / jobs if jobs > 0 else 0.0:.1f} per s)")
    return 0


def _poses_in(folder: str) -> int:
    """The labelled poses a dataset folder's manifest counts (0 where there is none yet)."""
    from regrasp_tamp.placement.data import read_manifest

    try:
        pairs = read_manifest(folder)["pairs"].values()
    except ValueError:
        return 0
    return sum(e["counts"]["stable"] + e["counts"]["unstable"] for e in pairs)


def _parse_pose_arg(text: str):
    import numpy as np
    from scipy.spatial.transform import Rotation

    try:
        values = [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise InputError(f"--pose: expected 6 numbers 'x y z roll pitch yaw' (m, deg), got '{text}'") from None
    if len(values) != 6 or not all(np.isfinite(values)):
        raise InputError(f"--pose: expected 6 finite numbers 'x y z roll pitch yaw' (m, deg), got '{text}'")
    X = np.eye(4)
    X[:3, :3] = Rotation.from_euler("xyz", values[3:], degrees=True).as_matrix()
    X[:3, 3] = values[:3]
    return X


def cmd_check_placement(args) -> int:
    import numpy as np

    from regrasp_tamp.physics.oracle import check_placement
    from regrasp_tamp.physics.protocol import Dynamics

    check_output(args.json, "--json")
    dynamics = Dynamics.randomised(np.random.default_rng(args.randomise)) if args.randomise is not None \
        else Dynamics()
    result = check_placement(args.object, args.support, _parse_pose_arg(args.pose), engine=args.engine,
                             dynamics=dynamics)
    if args.json:
        print_json({"object": args.object, "support": args.support, "engine": args.engine, **result.to_dict()},
                   args.json)
    if not json_to_stdout(args):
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
    if info["world_size"] > 1 and os.environ.get("RANK", "0") != "0":
        return 0  # under torchrun: rank 0 reports
    print(f"trained {args.kind}: {info['steps']} steps in {info['wall_time_s'] / 60:.1f} min -> {out}; "
          f"held-out {info['metrics']}")
    return 0


def cmd_mine(args) -> int:
    from regrasp_tamp.distributed import JobReport
    from regrasp_tamp.learning.hard_examples import MiningConfig, mine_dataset

    ray, report = _ray_config(args), JobReport()
    try:
        totals = mine_dataset(args.data, args.out, models_dir=args.models, workers=args.workers, limit=args.limit,
                              config=MiningConfig(rounds=args.rounds, input_turns=args.input_turns,
                                                  clearance_check=not args.no_clearance, seed=args.seed),
                              ray=ray, report=report)
    finally:
        _print_nodes(report, ray)
    print(f"mined {totals['mined']} poses on {totals['pairs']} pairs ({totals['mined_stable']} stable) -> {args.out}")
    return 0


def cmd_eval(args) -> int:
    from regrasp_tamp.learning.placement_eval import evaluate_placement

    check_output(args.json, "--json")
    ray = _ray_config(args)
    methods = [m.strip() for m in args.methods.split(",")]
    result = evaluate_placement(args.data or f"data/{args.split}", methods, limit=args.limit, seed=args.seed,
                                point_noise_m=args.point_noise_mm / 1000.0, mask_error_m=args.mask_error_mm / 1000.0,
                                models_dir=args.models, rounds=args.rounds,
                                views=None if args.single_view else (0, 1), ray=ray,
                                workers=args.workers or ((os.cpu_count() or 1) if ray is not None else 1))
    if args.json:
        print_json(result, args.json)
    print(f"{result['pairs']} pairs x {result['rounds']} rounds")
    print(f"{'method':20s} accuracy acc(all) pairs_kept  kept diversity div(strict) time/sample()")
    for method, s in result["summary"].items():
        accuracy = "     n/a" if s["accuracy"] is None else f"{s['accuracy']:8.3f}"
        print(f"{method:20s} {accuracy} {s['accuracy_all_pairs']:8.3f} {s['pairs_with_kept']:10.1f} "
              f"{s['kept']:5.1f} {s['diversity']:9.2f} {s['diversity_strict']:11.2f} "
              f"{s['median_sample_time_s']:8.3f} s")
    return 0
