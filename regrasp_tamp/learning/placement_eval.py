"""Placement evaluation on held-out pairs (paper, Tables 1 and A1): accuracy and diversity.

For every test (object, support) pair: the object is observed (its view 0) resting on the table in
one of its stable orientations, the support (its view 1) stands yawed elsewhere; a sampler draws
128 placements, keeps those scored above 0.8, and the stability oracle judges every kept pose.
Accuracy: stable fraction of the kept poses (0 when none is kept). Diversity: the size of a set of
stable kept poses that pairwise differ by more than 3 cm in translation and 30 deg in rotation.
"""

from __future__ import annotations

import time
import zlib
from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.spatial import ConvexHull
from tqdm import tqdm

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.physics.bullet import BulletOracle
from regrasp_tamp.physics.protocol import pose_change
from regrasp_tamp.placement.baselines import HeuristicSampler, RandomSampler
from regrasp_tamp.placement.data import GROUND, PlacementDataset
from regrasp_tamp.placement.geometry import translation, yaw_matrix
from regrasp_tamp.placement.sampler import PlacementSamples, check_clouds, keep


class AnalyticSampler:
    """trimesh `compute_stable_poses` on the hull of the object's cloud, each resting pose set on
    the support's top surface (the highest point of its cloud) at a random yaw and xy offset."""

    def sample(self, object_points, support_points, num_samples: int = 128, threshold: float = 0.8,
               seed: int = 0) -> PlacementSamples:
        obj, sup = check_clouds(object_points, support_points)
        rng = np.random.default_rng(seed)
        start = time.perf_counter()
        hull = trimesh.convex.convex_hull(obj)
        transforms, probabilities = trimesh.poses.compute_stable_poses(hull, n_samples=1, threshold=0.0)
        if len(transforms) == 0:
            transforms, probabilities = np.eye(4)[None], np.ones(1)
        top = sup[:, 2].max()
        centre = sup[:, :2].mean(axis=0)
        radius = np.linalg.norm(sup[:, :2] - centre, axis=1).max()
        poses = []
        for k in rng.choice(len(transforms), num_samples, p=probabilities / probabilities.sum()):
            T = yaw_matrix(rng.uniform(0, 2 * np.pi)) @ transforms[k]  # rests on z = 0
            r, phi = 0.5 * radius * np.sqrt(rng.uniform()), rng.uniform(0, 2 * np.pi)
            T = translation([centre[0] + r * np.cos(phi), centre[1] + r * np.sin(phi), top]) @ T
            poses.append(T)
        return keep(np.array(poses), np.ones(num_samples), threshold, {"proposal": time.perf_counter() - start})


@dataclass(frozen=True)
class Observation:
    object_points_W: np.ndarray
    support_points_W: np.ndarray
    X_WO: np.ndarray  # where the observed object is
    X_WS: np.ndarray  # where the support is


def mask_error(points_W: np.ndarray, error_m: float, rng: np.random.Generator, ground_z: float = 0.0) -> np.ndarray:
    """A segmentation error on a cloud of something resting on the ground, as a top-down camera's
    mask grown (error_m > 0) or shrunk (< 0) by |error_m| would make it: growing adds ground points
    in a ring that wide around the footprint (the cloud's xy hull), at the cloud's point density;
    shrinking drops the points within |error_m| of the footprint's edge."""
    if error_m == 0.0:
        return points_W
    hull = ConvexHull(points_W[:, :2])
    normals, offsets = hull.equations[:, :2], hull.equations[:, 2]  # n . xy + c <= 0 inside, |n| = 1
    def edge_distance(xy):  # > 0 outside the footprint, < 0 inside
        return (xy @ normals.T + offsets).max(axis=1)
    if error_m < 0:
        kept = points_W[edge_distance(points_W[:, :2]) < error_m]
        return kept if len(kept) else points_W[:1]
    lo, hi = points_W[:, :2].min(axis=0) - error_m, points_W[:, :2].max(axis=0) + error_m
    density = len(points_W) / max(hull.volume, 1e-6)  # points per m^2 of footprint (2-D hull: volume = area)
    box = rng.uniform(lo, hi, (int(density * np.prod(hi - lo)), 2))
    d = edge_distance(box)
    ring = box[(d > 0) & (d <= error_m)]
    return np.concatenate([points_W, np.column_stack([ring, np.full(len(ring), ground_z)])])


def observe_pair(dataset: PlacementDataset, object_name: str, support_name: str, point_noise_m: float = 0.0,
                 seed: int = 0, mask_error_m: float = 0.0) -> Observation:
    """The test scene of one pair, deterministic from (pair, seed); optional point noise and
    segmentation error (`mask_error`) on both clouds."""
    rng = np.random.default_rng([seed, zlib.crc32(f"{object_name}|{support_name}".encode())])
    resting_key = f"{object_name}__{GROUND}"
    X_WO = np.eye(4)
    if resting_key in dataset.manifest["pairs"]:
        resting = dataset.pair(resting_key)
        stable = resting.X_SO[resting.stable]
        if len(stable):
            X_WO = stable[rng.integers(len(stable))].copy()
    X_WO = translation([0.35, 0.25, 0.0]) @ yaw_matrix(rng.uniform(0, 2 * np.pi)) @ X_WO
    X_WS = translation([0.5, -0.1, 0.0]) @ yaw_matrix(rng.uniform(0, 2 * np.pi))
    p_O, p_S = dataset.views(object_name)[0], dataset.views(support_name)[1 % len(dataset.views(support_name))]
    obj = p_O @ X_WO[:3, :3].T + X_WO[:3, 3]
    sup = p_S @ X_WS[:3, :3].T + X_WS[:3, 3]
    obj, sup = mask_error(obj, mask_error_m, rng), mask_error(sup, mask_error_m, rng)
    if point_noise_m > 0:
        obj = obj + rng.normal(0, point_noise_m, obj.shape)
        sup = sup + rng.normal(0, point_noise_m, sup.shape)
    return Observation(obj, sup, X_WO, X_WS)


def diversity(X_SO: np.ndarray, p_Oc: np.ndarray, min_translation_m: float = 0.03,
              min_rotation_deg: float = 30.0) -> int:
    """Greedy count of poses that pairwise differ by > min_translation (of the object's centre) and
    > min_rotation."""
    chosen: list[np.ndarray] = []
    for X in X_SO:
        moved = X.copy()
        moved[:3, 3] = X[:3, :3] @ p_Oc + X[:3, 3]
        if all(_differ(moved, Y, min_translation_m, min_rotation_deg) for Y in chosen):
            chosen.append(moved)
    return len(chosen)


def _differ(a: np.ndarray, b: np.ndarray, dt: float, dr: float) -> bool:
    t, r = pose_change(a, b)
    return t > dt and r > dr


def evaluate_pair(sampler, dataset: PlacementDataset, oracle: BulletOracle, object_name: str, support_name: str,
                  num_samples: int = 128, threshold: float = 0.8, seed: int = 0, point_noise_m: float = 0.0,
                  mask_error_m: float = 0.0) -> dict:
    obs = observe_pair(dataset, object_name, support_name, point_noise_m, seed, mask_error_m)
    start = time.perf_counter()
    out = sampler.sample(obs.object_points_W, obs.support_points_W, num_samples=num_samples, threshold=threshold,
                         seed=seed)
    sample_time = time.perf_counter() - start
    obj = get_asset(object_name)
    support = None if support_name == GROUND else get_asset(support_name)
    X_SO = np.linalg.inv(obs.X_WS) @ out.poses @ obs.X_WO
    stable = np.array([oracle.check(obj, support, X).stable for X in X_SO], dtype=bool)
    return {
        "kept": int(len(X_SO)),
        "stable": int(stable.sum()),
        "accuracy": float(stable.mean()) if len(stable) else 0.0,
        "diversity": diversity(X_SO[stable], obj.mesh.bounds.mean(axis=0)),
        "sample_time_s": round(sample_time, 4),
        "timings_s": {k: round(v, 4) for k, v in out.timings_s.items()},
    }


def category_pair(object_name: str, support_name: str) -> str:
    return f"{support_name.rsplit('_', 1)[0]}-{object_name.rsplit('_', 1)[0]}"


LEARNED_VARIANTS = {  # the shipped sampler with CEM, input turns or clearance changed (defaults where absent)
    "learned": {},
    "learned-no-clearance": {"clearance": {"max_depth_m": None}},  # the classifier alone judges (the paper's)
    "learned-no-cem": {"cem": {"iterations": 0}},
    "learned-paper-cem": {"cem": {"population": 4, "elites": 2, "iterations": 1, "std_translation_m": 0.01,
                                  "std_rotation_rad": 0.01, "refine_top_k": None}},  # the released code's CEM
    "learned-turns": {"input_turns": 6},  # the object shown to the generator in 6 turns (the planner's)
}
BASELINES = {"random": RandomSampler, "heuristic": HeuristicSampler, "analytic": AnalyticSampler}


def make_samplers(methods: list[str], models_dir: str | None = None) -> dict:
    from regrasp_tamp.placement.cem import CEMConfig
    from regrasp_tamp.placement.clearance import ClearanceConfig
    from regrasp_tamp.placement.sampler import PlacementSampler

    unknown = [m for m in methods if m not in LEARNED_VARIANTS and m not in BASELINES]
    if unknown:
        raise ValueError(f"unknown method(s) {unknown}; choose from {[*LEARNED_VARIANTS, *BASELINES]}")
    learned = None
    if any(m in LEARNED_VARIANTS for m in methods):
        learned = PlacementSampler.load(models_dir) if models_dir else PlacementSampler.load()
    out = {}
    for m in methods:
        if m in BASELINES:
            out[m] = BASELINES[m]()
            continue
        variant = LEARNED_VARIANTS[m]
        out[m] = learned.with_cem(CEMConfig(**variant.get("cem", {}))).with_input_turns(
            variant.get("input_turns", learned.input_turns)).with_clearance(
            ClearanceConfig(**variant.get("clearance", {})))
    return out


def evaluate_placement(dataset_dir: str, methods: list[str], limit: int | None = None, seed: int = 0,
                       point_noise_m: float = 0.0, include_ground: bool = False, mask_error_m: float = 0.0,
                       models_dir: str | None = None) -> dict:
    """Rows per (pair, method) and a summary per method and per category pair (`models_dir`: the
    learned sampler's weights, default models/)."""
    dataset = PlacementDataset(dataset_dir)
    pairs = [dataset.pair(k) for k in dataset.pairs]
    pairs = [(p.object_name, p.support_name) for p in pairs if include_ground or p.support_name != GROUND]
    if limit:
        pairs = pairs[:limit]
    samplers = make_samplers(methods, models_dir)
    oracle = BulletOracle()
    rows = []
    for object_name, support_name in tqdm(pairs, desc="eval placement", unit="pair"):
        for method, sampler in samplers.items():
            row = evaluate_pair(sampler, dataset, oracle, object_name, support_name, seed=seed,
                                point_noise_m=point_noise_m, mask_error_m=mask_error_m)
            rows.append({"pair": f"{object_name}__{support_name}", "category_pair": category_pair(object_name,
                                                                                             support_name),
                         "method": method, **row})
    summary, by_category = {}, {}
    for method in samplers:
        mine = [r for r in rows if r["method"] == method]
        summary[method] = {"accuracy": round(float(np.mean([r["accuracy"] for r in mine])), 4),
                           "diversity": round(float(np.mean([r["diversity"] for r in mine])), 2),
                           "kept": round(float(np.mean([r["kept"] for r in mine])), 2),
                           "median_sample_time_s": round(float(np.median([r["sample_time_s"] for r in mine])), 4)}
        for cat in sorted({r["category_pair"] for r in mine}):
            cat_rows = [r for r in mine if r["category_pair"] == cat]
            by_category.setdefault(cat, {})[method] = {
                "accuracy": round(float(np.mean([r["accuracy"] for r in cat_rows])), 3),
                "diversity": round(float(np.mean([r["diversity"] for r in cat_rows])), 1),
                "pairs": len(cat_rows)}
    return {"split": dataset.split, "pairs": len(pairs), "point_noise_m": point_noise_m, "seed": seed,
            "summary": summary, "by_category_pair": by_category, "rows": rows}
