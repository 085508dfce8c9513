"""Hard examples for the stability classifier: the sampler's own kept proposals, labelled by physics.

    regrasp mine --data data/train --out data/train_mined [--models DIR] [--workers 2]

The classifier is accurate on the dataset's poses (drops, perturbations, sunk and lifted copies),
yet about half the poses it keeps after CEM are unstable: CEM and the threshold select exactly the
poses where it is wrong. This stage runs the learned sampler on every training pair (the object as
the batch maker shows it: a partial view in a resting orientation, yawed), labels a random dozen
of the proposals it keeps (score above 0.8) per call with the PyBullet oracle, and writes a
dataset folder in the usual format whose shards are the original poses plus these (source
"mined"). `regrasp train classifier --data OUT --mined-fraction F --init MODELS_DIR/classifier_base.pt`
then fine-tunes on both (docs/placement.md).
Resumable: a pair whose mined shard exists (and reads) is skipped. `--ray [ADDRESS]` runs the
pairs as Ray tasks (docs/scale.md); each worker writes its pair's mined shard itself.
"""

from __future__ import annotations

import logging
import shutil
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.distributed import JobReport, JobsFailed, RayConfig, per_process, release_per_process, run_jobs
from regrasp_tamp.errors import InputError, RegraspError
from regrasp_tamp.learning.datagen import fresh_oracle
from regrasp_tamp.placement.batches import Augmentation, BatchMaker
from regrasp_tamp.placement.data import (
    GROUND,
    REASONS,
    SOURCES,
    PairData,
    PlacementDataset,
    shard_digest,
    write_manifest,
)

MINED = SOURCES.index("mined")
_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class MiningConfig:
    num_samples: int = 64  # proposals per sampler call
    rounds: int = 2  # sampler calls per pair, each with a fresh view, orientation and yaw
    kept_per_round: int = 12  # labelled poses per call, drawn from those scoring above `threshold`
    threshold: float = 0.8  # the planner's and the evaluation's threshold
    point_noise_m: float = 0.002
    input_turns: int = 1  # the sampler's input turns (the planner shows the object in 6)
    clearance_check: bool = True  # False: the classifier alone judges (as for the shipped classifier's mined poses)
    seed: int = 0


def mine_pair(sampler, dataset: PlacementDataset, key: str, config: MiningConfig = MiningConfig()) -> PairData:
    """The labelled hard poses X_SO of one pair (all of source "mined"); a pure function of
    (sampler, dataset, pair, config): the oracle is the pair's own (`datagen.fresh_oracle`)."""
    with fresh_oracle() as oracle:
        return _mine_pair(sampler, dataset, key, config, oracle)


def _mine_pair(sampler, dataset: PlacementDataset, key: str, config: MiningConfig, oracle) -> PairData:
    pair = dataset.pair(key)
    rng = np.random.default_rng([config.seed, zlib.crc32(key.encode())])
    maker = BatchMaker(dataset, seed=int(rng.integers(2**31)),
                       augmentation=Augmentation(point_noise_m=config.point_noise_m))
    obj = get_asset(pair.object_name)
    support = None if pair.support_name == GROUND else get_asset(pair.support_name)
    poses, stable, reasons, contacts = [], [], [], []
    for _ in range(config.rounds):
        f = maker.frames(pair.object_name, pair.support_name, 1024, 1024)
        out = sampler.sample(f.object_xyz, f.support_xyz, num_samples=config.num_samples,
                             threshold=config.threshold, seed=int(rng.integers(2**31)))
        chosen = out.poses[rng.permutation(len(out.poses))[:config.kept_per_round]]
        for T in chosen:  # T maps the centred object cloud onto the centred support cloud
            X_SO = np.linalg.inv(f.left) @ T @ np.linalg.inv(f.right)
            result = oracle.check(obj, support, X_SO)
            poses.append(X_SO)
            stable.append(result.stable)
            reasons.append(REASONS.index(result.reason))
            contacts.append(result.contacts_S if result.stable else np.zeros((0, 3)))
    offsets = np.concatenate([[0], np.cumsum([len(c) for c in contacts])]).astype(np.int32)
    return PairData(pair.object_name, pair.support_name, np.array(poses).reshape(-1, 4, 4),
                    np.array(stable, dtype=bool), np.array(reasons, dtype=np.int8),
                    np.full(len(poses), MINED, dtype=np.int8),
                    np.concatenate(contacts).reshape(-1, 3) if contacts else np.zeros((0, 3)), offsets)


def merged(a: PairData, b: PairData) -> PairData:
    """The poses of `a` followed by those of `b` (same pair)."""
    offsets = np.concatenate([a.contact_offsets, b.contact_offsets[1:] + a.contact_offsets[-1]])
    return PairData(a.object_name, a.support_name, np.concatenate([a.X_SO, b.X_SO]),
                    np.concatenate([a.stable, b.stable]), np.concatenate([a.reason, b.reason]),
                    np.concatenate([a.source, b.source]), np.concatenate([a.contacts, b.contacts]), offsets)


def mining_sampler(models_dir: str | None, config: MiningConfig):
    """The learned sampler that mines: the weights in `models_dir` (default the shipped ones), shown
    the object in `config.input_turns`, with or without its clearance check."""
    from regrasp_tamp.placement.clearance import ClearanceConfig
    from regrasp_tamp.placement.sampler import PlacementSampler

    sampler = PlacementSampler.load(models_dir) if models_dir else PlacementSampler.load()
    if not config.clearance_check:
        sampler = sampler.with_clearance(ClearanceConfig(max_depth_m=None))
    return sampler.with_input_turns(config.input_turns)


def _worker_state(models_dir: str | None, data: str, config: MiningConfig) -> tuple:
    """The sampler (one torch thread while it samples) and the source dataset of a worker process."""
    return mining_sampler(models_dir, config), PlacementDataset(data)


def _job(key: str, config: MiningConfig, shard: Path, models_dir: str | None, data: str) -> tuple[int, int]:
    """One pair's job, wherever it runs: mine it and write its mined shard atomically."""
    sampler, dataset = per_process(_worker_state, models_dir, data, config)
    mined = mine_pair(sampler, dataset, key, config)
    mined.save(shard)
    return len(mined), int(mined.stable.sum())


def _done(shard: Path) -> bool:
    if not shard.is_file():
        return False
    try:
        PairData.load(shard)
    except ValueError as err:
        _log.warning("%s: mining it again", err)
        return False
    return True


def mine_dataset(data: str | Path, out: str | Path, *, models_dir: str | None = None, workers: int = 2,
                 limit: int | None = None, config: MiningConfig = MiningConfig(), ray: RayConfig | None = None,
                 report: JobReport | None = None) -> dict:
    """Mine every pair of the dataset at `data` (or the first `limit`) into the folder `out`, in a
    local pool of `workers` processes or on Ray (`ray`; `data` and `out` then folders every node
    sees). Pairs whose jobs failed on Ray raise `JobsFailed` naming them, after the others are
    written (the merged dataset is written only when every pair is mined)."""
    data, out = Path(data), Path(out)
    source = PlacementDataset(data)
    if out.resolve() == data.resolve():
        raise InputError(f"{out}: mine into a new folder, not into the source dataset")
    (out / "mined").mkdir(parents=True, exist_ok=True)
    (out / "shards").mkdir(exist_ok=True)
    keys = source.pairs[:limit] if limit else source.pairs
    todo = [(k, (k, config, out / "mined" / f"{k}.npz", models_dir, str(data)))
            for k in keys if not _done(out / "mined" / f"{k}.npz")]
    bar = tqdm(total=len(keys), initial=len(keys) - len(todo), desc="mine", unit="pair")

    def record(key: str, result: tuple[int, int]) -> None:
        n, n_stable = result
        if not (out / "mined" / f"{key}.npz").is_file():
            raise RegraspError(f"{out / 'mined' / key}.npz: the worker that mined it wrote a shard this process "
                               f"does not see; with a Ray cluster, --out must be a folder every node shares")
        bar.set_postfix(last=f"{key}: {n_stable}/{n} stable")
        bar.update()

    try:
        outcome = run_jobs(_job, todo, record, workers=workers, ray=ray)
    finally:
        bar.close()
        release_per_process()
    if report is not None:
        report.__dict__.update(outcome.__dict__)
    if outcome.failures:
        raise JobsFailed("pairs", outcome.failures, "; the others are mined: run the same command again for these")
    shutil.copyfile(data / "clouds.npz", out / "clouds.npz")
    manifest = {**source.manifest, "mined_from": str(data), "mining": config.__dict__, "pairs": {}}
    totals = {"mined": 0, "mined_stable": 0}
    for key in keys:
        mined = PairData.load(out / "mined" / f"{key}.npz")
        both = merged(source.pair(key), mined)
        both.save(out / "shards" / f"{key}.npz")
        manifest["pairs"][key] = {"file": f"shards/{key}.npz", "sha256": shard_digest(out / "shards" / f"{key}.npz"),
                                  "counts": {**both.counts(), "mined": len(mined),
                                             "mined_stable": int(mined.stable.sum())}}
        totals["mined"] += len(mined)
        totals["mined_stable"] += int(mined.stable.sum())
    write_manifest(out, manifest)
    return {"pairs": len(keys), **totals}
