"""Placement evaluation on held-out pairs (paper, Tables 1 and A1): accuracy and diversity, with
the protocol of the paper's released evaluation code (`evaluate_poses.py`).

For every test (object, support) pair and every round (seeds 0 .. rounds - 1): the object is
observed resting on the table in one of its stable orientations, the support stands yawed
elsewhere, each seen as its views 0 and 1 fused (the release's test clouds); a sampler draws 128
placements, keeps those scored above 0.8, and the PyBullet stability oracle judges every kept pose.

- accuracy of one (pair, round): the stable fraction of its kept poses, NaN when none is kept.
  `accuracy` (the release's averaging): per category pair (support category, object category) the
  mean over its pairs and rounds ignoring NaN (`nanmean`), then the mean over the category pairs
  (one whose every (pair, round) kept nothing is left out; unlike the released script, a category
  pair holding some NaN keeps its other values). `accuracy_all_pairs`: the same averaging with a
  (pair, round) that kept nothing counted as 0. `pairs_with_kept`: pairs with at least one kept
  pose, mean over rounds.
- `diversity` (the release's `count_diff_pose`): the stable kept poses are taken in order (best
  score first) and one is counted unless an already counted pose is the *same*, i.e. within 30 deg
  of rotation **and** 3 cm of translation; two poses differ when either differs. The translation
  compared is that of the predicted world-frame transform X_WO of the placed object, i.e. where
  the origin of the object's asset frame O goes (the centre of the base of its bounding box, see
  `assets.library`). `diversity_strict`: a stricter rule (the single-view protocol's), poses pairwise
  more than 3 cm apart (the object's bounding-box centre) **and** more than 30 deg apart.
  Both are averaged like `accuracy_all_pairs` (per category pair, then over category pairs).
"""

from __future__ import annotations

import time
import zlib
from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.spatial import ConvexHull, QhullError
from tqdm import tqdm

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.distributed import JobsFailed, RayConfig, per_process, release_per_process, run_jobs
from regrasp_tamp.errors import InputError
from regrasp_tamp.physics.bullet import BulletOracle
from regrasp_tamp.physics.protocol import pose_change
from regrasp_tamp.placement.baselines import HeuristicSampler, RandomSampler
from regrasp_tamp.placement.data import GROUND, PlacementDataset
from regrasp_tamp.placement.geometry import translation, yaw_matrix
from regrasp_tamp.placement.sampler import PlacementSamples, check_clouds, keep

EVAL_VIEWS = (0, 1)  # the views fused into each cloud (the release's test clouds)


class TopSurface:
    """The observed top surface of a support cloud (world frame, z up) as a heightmap: the highest
    point per `cell_m` cell, dilated to the 3 x 3 neighbouring cells; cells nobody saw are -inf."""

    def __init__(self, points_W: np.ndarray, cell_m: float = 0.005):
        self.cell_m = cell_m
        self.lo = points_W[:, :2].min(axis=0) - cell_m
        ij = self._cells(points_W[:, :2])
        shape = tuple(ij.max(axis=0) + 2)
        top = np.full(shape, -np.inf)
        np.maximum.at(top, (ij[:, 0], ij[:, 1]), points_W[:, 2])
        self.seen_cells = np.argwhere(np.isfinite(top))  # the cells a point fell in (before dilation)
        padded = np.pad(top, 1, constant_values=-np.inf)
        self.top = np.max([padded[1 + di:1 + di + shape[0], 1 + dj:1 + dj + shape[1]]
                           for di in (-1, 0, 1) for dj in (-1, 0, 1)], axis=0)

    def _cells(self, xy: np.ndarray) -> np.ndarray:
        return np.floor((xy - self.lo) / self.cell_m).astype(int)

    def height(self, xy: np.ndarray) -> np.ndarray:
        """The top surface's height over each xy (N, 2); -inf over cells nobody saw."""
        ij = self._cells(xy)
        inside = (ij >= 0).all(axis=1) & (ij[:, 0] < self.top.shape[0]) & (ij[:, 1] < self.top.shape[1])
        h = np.full(len(xy), -np.inf)
        h[inside] = self.top[ij[inside, 0], ij[inside, 1]]
        return h

    def random_spot(self, rng: np.random.Generator) -> np.ndarray:
        """An xy uniform over the surface seen from above."""
        i, j = self.seen_cells[rng.integers(len(self.seen_cells))]
        return self.lo + (np.array([i, j]) + rng.uniform(0, 1, 2)) * self.cell_m


def support_margin(contacts_xy: np.ndarray, com_xy: np.ndarray) -> float:
    """How far inside the convex hull of the contact points (xy) the centre of mass lies (m; < 0
    outside, -inf for fewer than 3 points or collinear ones)."""
    if len(contacts_xy) < 3:
        return -np.inf
    try:
        hull = ConvexHull(contacts_xy)
    except QhullError:
        return -np.inf
    return float(-(hull.equations[:, :2] @ com_xy + hull.equations[:, 2]).max())


class AnalyticSampler:
    """Resting poses of the object's cloud hull set on the support's observed top surface.

    The object cloud is centred on its centroid and trimesh's `compute_stable_poses` gives the
    resting orientations of its convex hull (with their probabilities). Each sample turns one of
    them by a random yaw, puts its lowest point at z = 0 and its centre of mass (the hull's) at a
    random spot of the support's top surface seen from above (`TopSurface`), and lowers it onto
    the surface under it: the object rests at the height where its first point touches that
    heightmap (cells nobody saw constrain nothing). A pose is accepted when the centre of mass lies
    at least `min_margin_m` inside the convex hull of the points touching the surface (within
    `contact_tol_m`); otherwise another (orientation, yaw, spot) is drawn, up to `tries` times, and
    the best-supported one seen is kept. Every pose gets score 1 (no judge). The defaults (1 cm,
    32 tries) were chosen on training pairs (docs/placement.md)."""

    def __init__(self, tries: int = 32, contact_tol_m: float = 0.003, cell_m: float = 0.005,
                 min_margin_m: float = 0.01):
        self.tries, self.contact_tol_m, self.cell_m = tries, contact_tol_m, cell_m
        self.min_margin_m = min_margin_m

    def sample(self, object_points, support_points, num_samples: int = 128, threshold: float = 0.8,
               seed: int = 0) -> PlacementSamples:
        obj, sup = check_clouds(object_points, support_points)
        rng = np.random.default_rng(seed)
        start = time.perf_counter()
        c_O = obj.mean(axis=0)
        local = obj - c_O
        hull = trimesh.convex.convex_hull(local)
        with np.errstate(invalid="ignore"):  # trimesh's face probabilities can come out NaN
            transforms, probabilities = trimesh.poses.compute_stable_poses(hull, n_samples=1, threshold=0.0)
        if len(transforms) == 0:
            transforms, probabilities = np.eye(4)[None], np.ones(1)
        probabilities = np.nan_to_num(np.asarray(probabilities, dtype=float), nan=0.0).clip(min=0.0)
        if probabilities.sum() <= 0:
            probabilities = np.ones(len(transforms))
        p_com = hull.center_mass if hull.is_volume else local.mean(axis=0)
        surface = TopSurface(sup, self.cell_m)
        poses = []
        for _ in range(num_samples):
            best, best_margin = None, -np.inf
            for _ in range(self.tries):
                k = rng.choice(len(transforms), p=probabilities / probabilities.sum())
                R = yaw_matrix(rng.uniform(0, 2 * np.pi))[:3, :3] @ transforms[k][:3, :3]
                q, com = local @ R.T, R @ p_com
                offset = np.array([com[0], com[1], q[:, 2].min()])  # com over the origin, lowest point at 0
                xy = surface.random_spot(rng)
                placed = q - offset + [xy[0], xy[1], 0.0]
                under = surface.height(placed[:, :2])
                if not np.isfinite(under).any():
                    continue
                z = float((under - placed[:, 2]).max())  # first touch of the surface under it
                touching = placed[under >= placed[:, 2] + z - self.contact_tol_m, :2]
                margin = support_margin(touching, xy)
                if best is None or margin > best_margin:
                    T = np.eye(4)
                    T[:3, :3], T[:3, 3] = R, [xy[0], xy[1], z] - offset - R @ c_O
                    best, best_margin = T, margin
                if margin > self.min_margin_m:
                    break
            if best is None:  # no spot under the object seen at all: rest on the highest point seen
                T = np.eye(4)
                T[:3, 3] = [*sup[:, :2].mean(axis=0), sup[:, 2].max() - local[:, 2].min()] - c_O
                best = T
            poses.append(best)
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


def fused_views(views: np.ndarray, which: tuple[int, ...]) -> np.ndarray:
    """The asset's partial views `which` (those the dataset has) concatenated into one cloud."""
    chosen = sorted({v % len(views) for v in which})
    return np.concatenate([views[v] for v in chosen])


def observe_pair(dataset: PlacementDataset, object_name: str, support_name: str, point_noise_m: float = 0.0,
                 seed: int = 0, mask_error_m: float = 0.0, object_views: tuple[int, ...] = (0,),
                 support_views: tuple[int, ...] = (1,)) -> Observation:
    """The test scene of one pair, deterministic from (pair, seed); each cloud fuses the asset's
    views listed (the defaults, one view each, are the benchmarks'; the evaluation fuses
    `EVAL_VIEWS`); optional point noise and segmentation error (`mask_error`) on both clouds."""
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
    p_O = fused_views(dataset.views(object_name), object_views)
    p_S = fused_views(dataset.views(support_name), support_views)
    obj = p_O @ X_WO[:3, :3].T + X_WO[:3, 3]
    sup = p_S @ X_WS[:3, :3].T + X_WS[:3, 3]
    obj, sup = mask_error(obj, mask_error_m, rng), mask_error(sup, mask_error_m, rng)
    if point_noise_m > 0:
        obj = obj + rng.normal(0, point_noise_m, obj.shape)
        sup = sup + rng.normal(0, point_noise_m, sup.shape)
    return Observation(obj, sup, X_WO, X_WS)


def same_pose(X_a: np.ndarray, X_b: np.ndarray, max_translation_m: float = 0.03,
              max_rotation_deg: float = 30.0) -> bool:
    """The release's `same_pose`: within `max_translation_m` (of the transforms' translations) and
    within `max_rotation_deg`."""
    t, r = pose_change(X_a, X_b)
    return t <= max_translation_m and r <= max_rotation_deg


def diversity(X: np.ndarray, max_translation_m: float = 0.03, max_rotation_deg: float = 30.0) -> int:
    """The release's `count_diff_pose`: go through the poses X (K, 4, 4) in order and count one
    unless an already counted pose is the same (`same_pose`: rotation <= 30 deg and translation of
    the transforms <= 3 cm), so two poses differ when either differs. The evaluation passes the
    placed object's world-frame transforms X_WO (any fixed frame gives the same count)."""
    counted: list[np.ndarray] = []
    for Y in X:
        if not any(same_pose(Y, C, max_translation_m, max_rotation_deg) for C in counted):
            counted.append(Y)
    return len(counted)


def diversity_strict(X_SO: np.ndarray, p_Oc: np.ndarray, min_translation_m: float = 0.03,
                     min_rotation_deg: float = 30.0) -> int:
    """The strict rule: greedy count of poses that pairwise differ by more than
    min_translation (of the object point p_Oc, its bounding-box centre) **and** more than
    min_rotation (two poses 5 cm apart in the same orientation count once)."""
    chosen: list[np.ndarray] = []
    for X in X_SO:
        moved = X.copy()
        moved[:3, 3] = X[:3, :3] @ p_Oc + X[:3, 3]
        if all(_differ_strictly(moved, Y, min_translation_m, min_rotation_deg) for Y in chosen):
            chosen.append(moved)
    return len(chosen)


def _differ_strictly(a: np.ndarray, b: np.ndarray, dt: float, dr: float) -> bool:
    t, r = pose_change(a, b)
    return t > dt and r > dr


def evaluate_pair(sampler, dataset: PlacementDataset, oracle: BulletOracle, object_name: str, support_name: str,
                  num_samples: int = 128, threshold: float = 0.8, seed: int = 0, point_noise_m: float = 0.0,
                  mask_error_m: float = 0.0, views: tuple[int, ...] | None = EVAL_VIEWS) -> dict:
    """One (pair, round): `accuracy` None when nothing is kept. `views`: fused into both clouds
    (None: the single-view protocol, the object's view 0 and the support's view 1)."""
    object_views, support_views = (views, views) if views is not None else ((0,), (1,))
    obs = observe_pair(dataset, object_name, support_name, point_noise_m, seed, mask_error_m,
                       object_views=object_views, support_views=support_views)
    start = time.perf_counter()
    out = sampler.sample(obs.object_points_W, obs.support_points_W, num_samples=num_samples, threshold=threshold,
                         seed=seed)
    sample_time = time.perf_counter() - start
    obj = get_asset(object_name)
    support = None if support_name == GROUND else get_asset(support_name)
    X_WO = out.poses @ obs.X_WO  # the placed object, world frame
    X_SO = np.linalg.inv(obs.X_WS) @ X_WO
    stable = np.array([oracle.check(obj, support, X).stable for X in X_SO], dtype=bool)
    return {
        "kept": int(len(X_SO)),
        "stable": int(stable.sum()),
        "accuracy": float(stable.mean()) if len(stable) else None,
        "diversity": diversity(X_WO[stable]),
        "diversity_strict": diversity_strict(X_SO[stable], obj.mesh.bounds.mean(axis=0)),
        "sample_time_s": round(sample_time, 4),
        "timings_s": {k: round(v, 4) for k, v in out.timings_s.items()},
    }


def category_pair(object_name: str, support_name: str) -> str:
    return f"{support_name.rsplit('_', 1)[0]}-{object_name.rsplit('_', 1)[0]}"


def _mean(values) -> float | None:
    values = [v for v in values if v is not None and np.isfinite(v)]
    return float(np.mean(values)) if values else None


def summarise(rows: list[dict]) -> dict:
    """The released averaging of one method's rows (one per (pair, round); `accuracy` None or NaN
    when nothing was kept), with the category pair of each row in `category_pair`: per category
    pair the mean over its rows (accuracy: ignoring the empty ones), then the mean over category
    pairs. Returns the summary and the per-category values."""
    by_category = {}
    for cat in sorted({r["category_pair"] for r in rows}):
        mine = [r for r in rows if r["category_pair"] == cat]
        accuracy = [np.nan if r["accuracy"] is None else r["accuracy"] for r in mine]
        rounds = {r.get("round", 0) for r in mine}
        with_kept = {(r["pair"], r.get("round", 0)) for r in mine if r["kept"] > 0}
        by_category[cat] = {
            "accuracy": _mean(accuracy),  # nanmean; None when every row kept nothing
            "accuracy_all_pairs": float(np.mean(np.nan_to_num(accuracy, nan=0.0))),
            "diversity": float(np.mean([r["diversity"] for r in mine])),
            "diversity_strict": float(np.mean([r["diversity_strict"] for r in mine])),
            "kept": float(np.mean([r["kept"] for r in mine])),
            "pairs": len({r["pair"] for r in mine}),
            "pairs_with_kept": len(with_kept) / len(rounds),
        }
    cats = list(by_category.values())
    summary = {
        "accuracy": _mean([c["accuracy"] for c in cats]),
        "accuracy_all_pairs": float(np.mean([c["accuracy_all_pairs"] for c in cats])),
        "pairs_with_kept": float(sum(c["pairs_with_kept"] for c in cats)),
        "kept": float(np.mean([r["kept"] for r in rows])),
        "diversity": float(np.mean([c["diversity"] for c in cats])),
        "diversity_strict": float(np.mean([c["diversity_strict"] for c in cats])),
    }
    return {"summary": summary, "by_category_pair": by_category}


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
        raise InputError(f"unknown method(s) {unknown}; choose from {[*LEARNED_VARIANTS, *BASELINES]}")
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


def _rounded(values: dict, digits: int = 4) -> dict:
    return {k: (round(v, digits) if isinstance(v, float) else v) for k, v in values.items()}


def _eval_state(dataset_dir: str, methods: tuple[str, ...], models_dir: str | None) -> tuple:
    """A worker's samplers and dataset, made once per process."""
    return make_samplers(list(methods), models_dir), PlacementDataset(dataset_dir)


def _eval_job(dataset_dir: str, methods: tuple[str, ...], models_dir: str | None, object_name: str,
              support_name: str, seed: int, options: dict) -> list[dict]:
    """One (pair, round), wherever it runs: `evaluate_pair` for every method, in order, with an
    oracle of its own (`datagen.fresh_oracle`: the verdicts do not depend on the jobs run before)."""
    from regrasp_tamp.learning.datagen import fresh_oracle

    samplers, dataset = per_process(_eval_state, dataset_dir, methods, models_dir)
    with fresh_oracle() as oracle:
        return [evaluate_pair(samplers[m], dataset, oracle, object_name, support_name, seed=seed, **options)
                for m in methods]


def evaluate_placement(dataset_dir: str, methods: list[str], limit: int | None = None, seed: int = 0,
                       point_noise_m: float = 0.0, include_ground: bool = False, mask_error_m: float = 0.0,
                       models_dir: str | None = None, rounds: int = 1,
                       views: tuple[int, ...] | None = EVAL_VIEWS, workers: int = 1,
                       ray: RayConfig | None = None, num_samples: int = 128) -> dict:
    """Rows per (pair, round, method) and, per method, the summary and the values per category
    pair (see the module doc); round r uses seed `seed + r`. `models_dir`: the learned sampler's
    weights (default: the shipped ones); `views`: see `evaluate_pair`; `num_samples`: placements drawn per
    (pair, round, method), 128 in the protocol. Each (pair, round) is one job, run in
    this process (`workers` 1), a pool of `workers` processes, or on Ray (`ray`; the dataset then
    a folder every node sees); the rows are the same, in the same order, wherever they ran.
    (pair, round)s that failed on Ray raise `JobsFailed` naming them."""
    if rounds < 1:
        raise InputError(f"rounds must be at least 1, got {rounds}")
    dataset = PlacementDataset(dataset_dir)
    pairs = [dataset.pair(k) for k in dataset.pairs]
    pairs = [(p.object_name, p.support_name) for p in pairs if include_ground or p.support_name != GROUND]
    if limit:
        pairs = pairs[:limit]
    samplers = make_samplers(methods, models_dir)  # refuses unknown methods before any job starts
    options = {"point_noise_m": point_noise_m, "mask_error_m": mask_error_m, "views": views,
               "num_samples": num_samples}
    jobs = [(f"{o}__{s}#round{r}", (str(dataset_dir), tuple(samplers), models_dir, o, s, seed + r, options))
            for r in range(rounds) for o, s in pairs]
    results: dict[str, list[dict]] = {}
    bar = tqdm(total=len(jobs), desc="eval placement", unit="pair")

    def record(key: str, rows_of_job: list[dict]) -> None:
        results[key] = rows_of_job
        bar.update()

    try:
        outcome = run_jobs(_eval_job, jobs, record, workers=workers, ray=ray)
    finally:
        bar.close()
        release_per_process()
    if outcome.failures:
        raise JobsFailed("(pair, round) jobs", outcome.failures)
    rows = []
    for key, (_, _, _, object_name, support_name, job_seed, _) in jobs:
        for method, row in zip(samplers, results[key]):
            rows.append({"pair": f"{object_name}__{support_name}", "category_pair": category_pair(object_name,
                                                                                             support_name),
                         "method": method, "round": job_seed - seed, "seed": job_seed, **row})
    summary, by_category = {}, {}
    for method in samplers:
        mine = [r for r in rows if r["method"] == method]
        result = summarise(mine)
        summary[method] = {**_rounded(result["summary"]),
                           "median_sample_time_s": round(float(np.median([r["sample_time_s"] for r in mine])), 4)}
        for cat, values in result["by_category_pair"].items():
            by_category.setdefault(cat, {})[method] = _rounded(values, 3)
    return {"split": dataset.split, "pairs": len(pairs), "rounds": rounds, "seeds": [seed + r for r in range(rounds)],
            "views": list(views) if views is not None else {"object": [0], "support": [1]},
            "point_noise_m": point_noise_m, "mask_error_m": mask_error_m, "seed": seed,
            "summary": summary, "by_category_pair": by_category, "rows": rows}
