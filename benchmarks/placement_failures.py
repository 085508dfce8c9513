"""Why the learned sampler's kept poses fail, per held-out pair (the evaluation's protocol).

    .venv/bin/python benchmarks/placement_failures.py [--limit N] [--lifts 0,3,6,10] [--json OUT]

Per (object, support) pair of the test split: the shipped sampler's kept poses (128 samples,
scores above 0.8), the PyBullet oracle's verdict on each (`stable`, or its failure: `penetration`
when the pose, raised 1 cm, still sinks more than 2 mm into something, `toppled`, `slid`, ...), and
the accuracy the same kept poses would have if each were raised by a few millimetres along z_W
before the check (`--lifts`, in mm): how much of the failure is a pose set a little too deep.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

import numpy as np
from tqdm import tqdm

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from regrasp_tamp.assets.library import get_asset  # noqa: E402
from regrasp_tamp.learning.placement_eval import category_pair, observe_pair  # noqa: E402
from regrasp_tamp.physics.bullet import BulletOracle  # noqa: E402
from regrasp_tamp.placement import PlacementSampler  # noqa: E402
from regrasp_tamp.placement.data import GROUND, PlacementDataset  # noqa: E402


def pair_row(sampler, dataset, oracle, object_name: str, support_name: str, lifts_mm: list[float],
             seed: int = 0) -> dict:
    obj, support = get_asset(object_name), get_asset(support_name)
    obs = observe_pair(dataset, object_name, support_name, seed=seed)
    out = sampler.sample(obs.object_points_W, obs.support_points_W, num_samples=128, threshold=0.8, seed=seed)
    X_SO = np.linalg.inv(obs.X_WS) @ out.poses @ obs.X_WO  # the support frame's z is z_W (the support is upright)
    verdicts = [oracle.check(obj, support, X) for X in X_SO]
    accuracy = {}
    for lift in lifts_mm:
        raised = X_SO.copy()
        raised[:, 2, 3] += lift / 1000.0
        stable = [v.stable for v in verdicts] if lift == 0 else [oracle.check(obj, support, X).stable for X in raised]
        accuracy[f"{lift:g}"] = float(np.mean(stable)) if len(stable) else 0.0
    return {"pair": f"{object_name}__{support_name}", "category_pair": category_pair(object_name, support_name),
            "kept": len(verdicts), "verdicts": dict(Counter("stable" if v.stable else v.reason for v in verdicts)),
            "accuracy_raised_mm": accuracy}


def _mean_accuracy(rows: list[dict]) -> dict[str, float]:
    lifts = rows[0]["accuracy_raised_mm"]
    return {k: round(float(np.mean([r["accuracy_raised_mm"][k] for r in rows])), 3) for k in lifts}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="data/test")
    parser.add_argument("--limit", type=int, default=None, help="the first N object-on-object pairs only")
    parser.add_argument("--lifts", default="0,3,6,10", help="raises in mm, comma-separated (0: as sampled)")
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    lifts = [float(x) for x in args.lifts.split(",")]
    dataset = PlacementDataset(args.data)
    pairs = [dataset.pair(k) for k in dataset.pairs]
    pairs = [(p.object_name, p.support_name) for p in pairs if p.support_name != GROUND][: args.limit]
    sampler, oracle = PlacementSampler.load(), BulletOracle()
    rows = [pair_row(sampler, dataset, oracle, o, s, lifts) for o, s in tqdm(pairs, desc="failures", unit="pair")]
    verdicts = sum((Counter(r["verdicts"]) for r in rows), Counter())
    accuracy = _mean_accuracy(rows)
    by_support = {support: _mean_accuracy([r for r in rows if r["category_pair"].startswith(support + "-")])
                  for support in sorted({r["category_pair"].split("-")[0] for r in rows})}
    print(f"{len(rows)} pairs; verdicts of the kept poses: {dict(verdicts.most_common())}")
    print("mean accuracy with the kept poses raised by (mm): " + ", ".join(f"{k}: {v}" for k, v in accuracy.items()))
    for support, values in by_support.items():
        print(f"  {support:5s}: " + ", ".join(f"{k}: {v}" for k, v in values.items()))
    if args.json:
        Path(args.json).write_text(json.dumps({"pairs": len(rows), "verdicts": dict(verdicts), "accuracy_raised_mm":
                                               accuracy, "by_support": by_support, "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
