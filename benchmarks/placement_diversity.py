"""Where the learned sampler's diversity is lost, per held-out pair (the evaluation's protocol).

    .venv/bin/python benchmarks/placement_diversity.py [--limit N] [--json OUT]

Per (object, support) pair of the test split, with the earlier strict criterion (stable poses
pairwise more than 3 cm *and* 30 deg apart, `placement_eval.diversity_strict`) and, in the
`*_released` columns, the released protocol's (`placement_eval.diversity`: a pose counts unless an
already counted one is within 3 cm and 30 deg; the object's clouds and views are this script's,
one view each, not the evaluation's fused ones):
- `dataset`: the diversity of the dataset's own physics-labelled stable poses of the pair (its rest
  and perturbed poses, about 40 per pair): what the training labels themselves span;
- `proposals`: of all 128 proposals (after CEM, before the 0.8 threshold), those the PyBullet
  oracle calls stable, and their diversity: what the generator covers;
- `kept`: the evaluation's number (stable poses among those scored above 0.8).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from tqdm import tqdm

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from regrasp_tamp.assets.library import get_asset  # noqa: E402
from regrasp_tamp.learning.placement_eval import category_pair, diversity, diversity_strict, observe_pair  # noqa: E402
from regrasp_tamp.physics.bullet import BulletOracle  # noqa: E402
from regrasp_tamp.placement import PlacementSampler  # noqa: E402
from regrasp_tamp.placement.data import GROUND, PlacementDataset  # noqa: E402


def pair_row(sampler, dataset, oracle, object_name: str, support_name: str, seed: int = 0) -> dict:
    obj, support = get_asset(object_name), get_asset(support_name)
    p_Oc = obj.mesh.bounds.mean(axis=0)
    labelled = dataset.pair(f"{object_name}__{support_name}")
    stable_X_SO = labelled.X_SO[labelled.stable]
    obs = observe_pair(dataset, object_name, support_name, seed=seed)
    out = sampler.sample(obs.object_points_W, obs.support_points_W, num_samples=128, threshold=0.8, seed=seed)
    order = np.argsort(-out.all_scores, kind="stable")
    X_SO = np.linalg.inv(obs.X_WS) @ out.all_poses[order] @ obs.X_WO
    stable = np.array([oracle.check(obj, support, X).stable for X in X_SO], dtype=bool)
    kept = out.all_scores[order] > 0.8
    return {"pair": f"{object_name}__{support_name}", "category_pair": category_pair(object_name, support_name),
            "dataset_stable": int(len(stable_X_SO)), "dataset_diversity": diversity_strict(stable_X_SO, p_Oc),
            "proposals_stable": int(stable.sum()), "proposals_diversity": diversity_strict(X_SO[stable], p_Oc),
            "proposals_diversity_any": diversity_strict(X_SO, p_Oc),
            "kept": int(kept.sum()), "kept_stable": int((kept & stable).sum()),
            "kept_diversity": diversity_strict(X_SO[kept & stable], p_Oc),
            # The released rule on the object frame's pose in the support frame (the same distances as X_WO).
            "dataset_diversity_released": diversity(stable_X_SO),
            "proposals_diversity_released": diversity(X_SO[stable]),
            "kept_diversity_released": diversity(X_SO[kept & stable])}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="data/test")
    parser.add_argument("--limit", type=int, default=None, help="the first N object-on-object pairs only")
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    dataset = PlacementDataset(args.data)
    pairs = [dataset.pair(k) for k in dataset.pairs]
    pairs = [(p.object_name, p.support_name) for p in pairs if p.support_name != GROUND][: args.limit]
    sampler, oracle = PlacementSampler.load(), BulletOracle()
    rows = [pair_row(sampler, dataset, oracle, o, s) for o, s in tqdm(pairs, desc="diversity", unit="pair")]
    keys = [k for k in rows[0] if k not in ("pair", "category_pair")]
    summary = {k: round(float(np.mean([r[k] for r in rows])), 2) for k in keys}
    by_support = {}
    for support in sorted({r["category_pair"].split("-")[0] for r in rows}):
        mine = [r for r in rows if r["category_pair"].startswith(support + "-")]
        by_support[support] = {k: round(float(np.mean([r[k] for r in mine])), 2) for k in keys}
    print(f"{len(rows)} pairs, mean: " + ", ".join(f"{k} {v}" for k, v in summary.items()))
    for support, values in by_support.items():
        print(f"  {support:5s}: " + ", ".join(f"{k} {v}" for k, v in values.items()))
    if args.json:
        Path(args.json).write_text(json.dumps({"pairs": len(rows), "summary": summary, "by_support": by_support,
                                               "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
