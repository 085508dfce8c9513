"""Generate the physics-labelled stable-placement dataset (paper, Appendix B).

For every (object, support) pair of a split, and every object and support on the ground: drop
the object from random poses above the support, keep the resting poses the oracle confirms as
stable (with their contact points), and label negatives the classifier needs: the failed drops,
perturbations of stable poses (the hard cases), stable poses sunk into the support (penetration)
and lifted above it (floating). Each pair's job is a pure function of (pair, seed) and writes one
shard itself, atomically, wherever it runs (the local process pool, or Ray: docs/scale.md); the run
resumes by skipping written shards and recording those its manifest lacks.
"""

from __future__ import annotations

import logging
import time
import zlib
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import open3d as o3d
from scipy.spatial.transform import Rotation
from tqdm import tqdm

from regrasp_tamp.assets.library import Asset, asset_library, get_asset
from regrasp_tamp.distributed import JobReport, JobsFailed, RayConfig, run_jobs
from regrasp_tamp.errors import InputError, RegraspError
from regrasp_tamp.physics.bullet import BulletOracle
from regrasp_tamp.physics.protocol import Dynamics
from regrasp_tamp.placement.data import (
    FORMAT_VERSION,
    GROUND,
    REASONS,
    SOURCES,
    PairData,
    PlacementDataset,
    pair_key,
    read_manifest,
    shard_digest,
    write_manifest,
)

_log = logging.getLogger(__name__)
NUM_VIEWS = 4
NUM_POINTS = 1024


@dataclass(frozen=True)
class DatagenConfig:
    drops_per_pair: int = 48
    perturbations_per_stable: int = 1
    max_stable_kept: int = 64
    sink_m: tuple[float, float] = (0.012, 0.03)
    lift_m: tuple[float, float] = (0.035, 0.08)
    perturb_translation_m: float = 0.03
    perturb_rotation_deg: float = 40.0
    randomise_dynamics: bool = True


def dataset_pairs(split: str) -> list[tuple[str, str]]:
    """(object, support) pairs of a split: objects on supports, then objects and supports on the ground."""
    assets = [a for a in asset_library().values() if a.split == split]
    objects = [a.name for a in assets if a.kind == "object"]
    supports = [a.name for a in assets if a.kind == "support"]
    return [(o, s) for o in objects for s in supports] + [(a, GROUND) for a in objects + supports]


# ---- partial views ------------------------------------------------------------------------


def render_views(asset: Asset, num_views: int = NUM_VIEWS, num_points: int = NUM_POINTS,
                 seed: int = 0) -> np.ndarray:
    """(V, P, 3) partial clouds of the asset in frame O, each seen by one virtual depth camera
    (open3d raycasting) from above at 30-60 deg elevation around it, farthest-point downsampled."""
    rng = np.random.default_rng([seed, zlib.crc32(asset.name.encode())])
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor(asset.mesh.vertices.astype(np.float32)),
                        o3d.core.Tensor(asset.mesh.faces.astype(np.uint32)))
    centre = asset.mesh.bounds.mean(axis=0)
    views = []
    for k in range(num_views):
        azimuth = 2 * np.pi * k / num_views + rng.uniform(-0.3, 0.3)
        elevation = np.radians(rng.uniform(30.0, 60.0))
        eye = centre + 0.6 * np.array([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth),
                                       np.sin(elevation)])
        rays = o3d.t.geometry.RaycastingScene.create_rays_pinhole(
            fov_deg=40.0, center=o3d.core.Tensor(centre.astype(np.float32)),
            eye=o3d.core.Tensor(eye.astype(np.float32)), up=o3d.core.Tensor([0.0, 0.0, 1.0]),
            width_px=320, height_px=240)
        hits = scene.cast_rays(rays)
        t_hit = hits["t_hit"].numpy()
        r = rays.numpy()
        ok = np.isfinite(t_hit)
        points = r[ok][:, :3] + r[ok][:, 3:] * t_hit[ok][:, None]
        views.append(_resample(points, num_points, rng))
    return np.stack(views).astype(np.float32)


def ground_views(num_views: int = NUM_VIEWS, num_points: int = NUM_POINTS, seed: int = 0) -> np.ndarray:
    """The table seen as a 40 x 40 cm patch of points at z = 0 around the support frame's origin."""
    rng = np.random.default_rng([seed, 7])
    xy = rng.uniform(-0.2, 0.2, (num_views, num_points, 2))
    return np.concatenate([xy, np.zeros((num_views, num_points, 1))], axis=2).astype(np.float32)


def _resample(points: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    if len(points) >= n:
        cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
        return np.asarray(cloud.farthest_point_down_sample(n).points)
    return points[rng.choice(len(points), n, replace=True)]


# ---- one pair ------------------------------------------------------------------------------


def random_start_pose(obj: Asset, support: Asset | None, rng: np.random.Generator) -> np.ndarray:
    X = np.eye(4)
    X[:3, :3] = Rotation.random(random_state=rng).as_matrix()
    radius = 0.5 * float(np.linalg.norm(obj.extents_m))
    if support is None:
        X[:3, 3] = [0.0, 0.0, radius + 0.01]
    else:
        half = 0.5 * np.asarray(support.extents_m[:2])
        X[:3, 3] = [*rng.uniform(-0.8 * half, 0.8 * half), support.extents_m[2] + radius * rng.uniform(0.3, 1.0)]
    # Start above: lift so that the object's lowest point clears the support's top.
    lowest = (obj.mesh.vertices @ X[:3, :3].T)[:, 2].min() + X[2, 3]
    top = support.extents_m[2] if support is not None else 0.0
    X[2, 3] += max(0.0, top + 0.005 - lowest)
    return X


def perturb_pose(obj: Asset, X: np.ndarray, rng: np.random.Generator, config: DatagenConfig) -> np.ndarray:
    """A nearby pose: rotated about the object's centre and shifted, its lowest point kept at the
    same height so that most perturbations test balance rather than plain penetration."""
    Y = X.copy()
    axis = rng.normal(size=3)
    angle = np.radians(rng.uniform(0.0, config.perturb_rotation_deg))
    R = Rotation.from_rotvec(axis / np.linalg.norm(axis) * angle).as_matrix()
    p_Oc = obj.mesh.bounds.mean(axis=0)
    Y[:3, :3] = R @ X[:3, :3]
    Y[:3, 3] = X[:3, :3] @ p_Oc + X[:3, 3] - Y[:3, :3] @ p_Oc
    Y[:3, 3] += rng.uniform(-1.0, 1.0, 3) * config.perturb_translation_m * np.array([1.0, 1.0, 0.0])
    lowest = lambda T: (obj.mesh.vertices @ T[:3, :3].T)[:, 2].min() + T[2, 3]
    Y[2, 3] += lowest(X) - lowest(Y)
    return Y


def generate_pair(object_name: str, support_name: str, seed: int, config: DatagenConfig = DatagenConfig()) -> PairData:
    """Label poses of one pair; a pure function of (pair, seed, config): its own PyBullet world
    (`fresh_oracle`), so that neither the order of the pairs nor the process that runs them
    changes a number."""
    with fresh_oracle() as oracle:
        return _generate_pair(oracle, object_name, support_name, seed, config)


@contextmanager
def fresh_oracle() -> Iterator[BulletOracle]:
    """A PyBullet oracle of its own, disconnected on leaving. A process's shared one
    (`bullet_oracle`) carries its history (bodies made and removed, cached settled supports) from
    one job to the next, which moves poses by ~1e-6 m depending on the jobs run before."""
    oracle = BulletOracle()
    try:
        yield oracle
    finally:
        oracle.pb.disconnect(physicsClientId=oracle.client)


def _generate_pair(oracle: BulletOracle, object_name: str, support_name: str, seed: int,
                   config: DatagenConfig) -> PairData:
    rng = np.random.default_rng([seed, zlib.crc32(pair_key(object_name, support_name).encode())])
    obj = get_asset(object_name)
    support = None if support_name == GROUND else get_asset(support_name)
    poses, stable, reasons, sources, contacts = [], [], [], [], []

    def label(X_SO: np.ndarray, source: str) -> bool:
        dynamics = Dynamics.randomised(rng) if config.randomise_dynamics else Dynamics()
        result = oracle.check(obj, support, X_SO, dynamics)
        poses.append(X_SO)
        stable.append(result.stable)
        reasons.append(REASONS.index(result.reason))
        sources.append(SOURCES.index(source))
        contacts.append(result.contacts_S if result.stable else np.zeros((0, 3)))
        return result.stable

    stable_poses = []
    for _ in range(config.drops_per_pair):
        rest = oracle.drop(obj, support, random_start_pose(obj, support, rng))
        if len(stable_poses) < config.max_stable_kept and label(rest, "drop"):
            stable_poses.append(rest)
    for X in stable_poses:
        for _ in range(config.perturbations_per_stable):
            label(perturb_pose(obj, X, rng, config), "perturbed")
        sunk, lifted = X.copy(), X.copy()
        sunk[2, 3] -= rng.uniform(*config.sink_m)
        lifted[2, 3] += rng.uniform(*config.lift_m)
        label(sunk, "sunk")
        label(lifted, "lifted")
    offsets = np.concatenate([[0], np.cumsum([len(c) for c in contacts])]).astype(np.int32)
    return PairData(object_name, support_name, np.array(poses).reshape(-1, 4, 4), np.array(stable, dtype=bool),
                    np.array(reasons, dtype=np.int8), np.array(sources, dtype=np.int8),
                    np.concatenate(contacts).reshape(-1, 3) if contacts else np.zeros((0, 3)), offsets)


def _job(object_name: str, support_name: str, seed: int, config: DatagenConfig, shard: Path) -> tuple[dict, str]:
    """One pair's job, run wherever the pool or Ray puts it: label the pair, write its shard
    atomically (temp file, rename) and return its counts and the SHA-256 of what was written."""
    data = generate_pair(object_name, support_name, seed, config)
    data.save(shard)
    return data.counts(), shard_digest(shard)


# ---- the whole split -----------------------------------------------------------------------


def select_pairs(split: str, *, offset: int = 0, stride: int = 1, limit: int | None = None) -> list[tuple[str, str]]:
    """The pairs a run makes: of the split's pairs (`dataset_pairs`) every `stride`-th from index
    `offset`, the first `limit` of those. `offset` i and `stride` N pick the i-th of N disjoint
    parts that together are the split (one per host, each into its own folder or a shared one)."""
    if split not in ("train", "test"):
        raise InputError(f"unknown split '{split}' (use train or test)")
    pairs = dataset_pairs(split)
    if stride < 1:
        raise InputError(f"--stride must be >= 1, not {stride}")
    if not 0 <= offset < len(pairs):
        raise InputError(f"--offset {offset}: the {split} split has {len(pairs)} pairs (offsets 0 to {len(pairs) - 1})")
    if limit is not None and limit < 1:
        raise InputError(f"--limit must be >= 1, not {limit}")
    return pairs[offset::stride][:limit]


MANIFEST_EVERY_S = 5.0  # at most one manifest write per this many seconds while jobs finish (and one at the end)


def _adopt_shards(root: Path, manifest: dict, pairs: list[tuple[str, str]]) -> int:
    """Record in `manifest` the shards of `pairs` on disk that it lacks (written by a worker of a
    run killed before its manifest was written, or by another host into a shared folder), each
    read whole and checked to be that pair's; return how many. A shard at its final name is
    complete (written by rename); one that does not read is left to be made again."""
    adopted = 0
    for o, s in pairs:
        key = pair_key(o, s)
        shard = root / "shards" / f"{key}.npz"
        if key in manifest["pairs"] or not shard.is_file():
            continue
        try:
            data = PairData.load(shard)
        except ValueError as err:
            _log.warning("%s: making it again", err)
            continue
        if pair_key(data.object_name, data.support_name) != key:
            _log.warning("%s holds the pair %s: making it again", shard, pair_key(data.object_name, data.support_name))
            continue
        manifest["pairs"][key] = {"file": f"shards/{key}.npz", "sha256": shard_digest(shard), "counts": data.counts()}
        adopted += 1
    if adopted:
        _log.info("%s: %d shards on disk were missing from the manifest; recorded them", root, adopted)
    return adopted


def generate_dataset(split: str, out: str | Path, *, workers: int = 2, limit: int | None = None, seed: int = 0,
                     config: DatagenConfig = DatagenConfig(), progress: bool = True, stride: int = 1,
                     offset: int = 0, ray: RayConfig | None = None, report: JobReport | None = None
                     ) -> PlacementDataset:
    """Generate (or resume) the dataset of `split` into `out`: the pairs `select_pairs` picks
    (`offset`, `stride`, `limit`); return it loaded.

    Jobs run in a local pool of `workers` processes, or on Ray with `ray` (docs/scale.md); either
    way each worker writes its pair's shard itself and the manifest is kept here, from the
    shards' SHA-256 the workers report (checked against the file this process reads, so `out` must
    be a folder every node sees). A resumed run first records shards on disk the manifest lacks.
    Pairs whose jobs failed on Ray (after its retries) raise `JobsFailed` at the end, naming them,
    after everything else is written; `report`, if given, receives the run's `JobReport`."""
    pairs = select_pairs(split, offset=offset, stride=stride, limit=limit)
    root = Path(out)
    (root / "shards").mkdir(parents=True, exist_ok=True)
    manifest_path = root / "manifest.json"
    manifest = {"version": FORMAT_VERSION, "split": split, "seed": seed, "pairs": {}}
    if manifest_path.exists():
        previous = read_manifest(root)
        if previous.get("split") != split or previous.get("seed") != seed:
            raise InputError(f"{root} holds split {previous.get('split')} seed {previous.get('seed')}, "
                             f"not {split} seed {seed}")
        manifest["pairs"] = previous["pairs"]
    if _adopt_shards(root, manifest, pairs):
        write_manifest(root, manifest)
    clouds_path = root / "clouds.npz"
    clouds = dict(np.load(clouds_path)) if clouds_path.exists() else {}
    # A resumed run may cover more pairs (a smaller stride) than the one that rendered the clouds.
    missing = sorted({name for pair in pairs for name in pair if name != GROUND} - clouds.keys())
    if missing or GROUND not in clouds:
        clouds.update({name: render_views(get_asset(name), seed=seed) for name in missing})
        clouds.setdefault(GROUND, ground_views(seed=seed))
        tmp = root / "clouds.tmp.npz"
        np.savez_compressed(tmp, **clouds)
        tmp.replace(clouds_path)
    todo = []
    for o, s in pairs:
        key = pair_key(o, s)
        shard = root / "shards" / f"{key}.npz"
        entry = manifest["pairs"].get(key)
        if shard.exists() and entry is not None:
            if entry.get("sha256", shard_digest(shard)) == shard_digest(shard):
                continue
            _log.warning("%s differs from its recorded SHA-256 (truncated or changed): making it again", shard)
        todo.append((key, (o, s, seed, config, shard)))
    # Interleave categories, so that a partly generated split is already a fair sample of it.
    todo = [todo[i] for i in np.random.default_rng(seed).permutation(len(todo))]
    bar = tqdm(total=len(pairs), initial=len(pairs) - len(todo), desc=f"datagen {split}", unit="pair",
               disable=not progress)
    last_write = [time.monotonic()]

    def record(key: str, result: tuple[dict, str]) -> None:
        counts, digest = result
        file = f"shards/{key}.npz"
        if not (root / file).is_file() or shard_digest(root / file) != digest:
            raise RegraspError(f"{root / file}: the worker that made it wrote a shard this process does not see "
                               f"(or sees changed); with a Ray cluster, --out must be a folder every node shares")
        manifest["pairs"][key] = {"file": file, "sha256": digest, "counts": counts}
        if time.monotonic() - last_write[0] > MANIFEST_EVERY_S:
            write_manifest(root, manifest)
            last_write[0] = time.monotonic()
        bar.update()

    try:
        outcome = run_jobs(_job, todo, record, workers=workers, ray=ray)
    finally:
        bar.close()
        write_manifest(root, manifest)
    if report is not None:
        report.__dict__.update(outcome.__dict__)
    if outcome.failures:
        raise JobsFailed("pairs", outcome.failures, "; their shards are not written: run the same command again "
                                                     "to make them")
    return PlacementDataset(root)
