"""Stability oracle benchmark: PyBullet throughput, and how often its verdicts agree with Drake's.

    .venv/bin/python benchmarks/bench_oracle.py [--poses 300] [--seed 0] [--json OUT]

The sample: random (object, support) pairs across every category pair of both splits, plus the
ground; for each, one dropped resting pose (mostly stable) or a perturbation of it (mixed), as
the dataset generator makes them. Both engines judge the same poses with nominal dynamics.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from regrasp_tamp.assets import asset_library, get_asset  # noqa: E402
from regrasp_tamp.learning.datagen import DatagenConfig, perturb_pose, random_start_pose  # noqa: E402
from regrasp_tamp.physics.bullet import BulletOracle  # noqa: E402
from regrasp_tamp.physics.drake import DrakeOracle  # noqa: E402


def sample_poses(n: int, seed: int, bullet: BulletOracle) -> list[tuple[str, str, np.ndarray]]:
    rng = np.random.default_rng(seed)
    library = list(asset_library().values())
    objects = [a for a in library if a.kind == "object"]
    supports = [a for a in library if a.kind == "support"]
    samples = []
    config = DatagenConfig()
    while len(samples) < n:
        obj = objects[rng.integers(len(objects))]
        support = None if rng.uniform() < 0.15 else supports[rng.integers(len(supports))]
        rest = bullet.drop(obj, support, random_start_pose(obj, support, rng))
        X = rest if rng.uniform() < 0.5 else perturb_pose(obj, rest, rng, config)
        samples.append((obj.name, support.name if support else "ground", X))
    return samples


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--poses", type=int, default=300)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args()

    bullet, drake = BulletOracle(), DrakeOracle()
    samples = sample_poses(args.poses, args.seed, bullet)
    rows = []
    bullet_time = drake_time = 0.0
    for obj_name, support_name, X in tqdm(samples, desc="bullet vs drake", unit="pose"):
        obj = get_asset(obj_name)
        support = None if support_name == "ground" else get_asset(support_name)
        t = time.perf_counter()
        b = bullet.check(obj, support, X)
        bullet_time += time.perf_counter() - t
        t = time.perf_counter()
        d = drake.check(obj, support, X)
        drake_time += time.perf_counter() - t
        rows.append({"object": obj_name, "support": support_name, "bullet": b.reason, "drake": d.reason,
                     "agree": b.stable == d.stable})
    agree = np.mean([r["agree"] for r in rows])
    both = {(bs, ds): sum(1 for r in rows if (r["bullet"] == "stable") == bs and (r["drake"] == "stable") == ds)
            for bs in (True, False) for ds in (True, False)}
    by_category: dict[str, list[bool]] = {}
    for r in rows:
        key = f"{r['object'].rsplit('_', 1)[0]}-{r['support'].rsplit('_', 1)[0]}"
        by_category.setdefault(key, []).append(r["agree"])
    summary = {
        "poses": len(rows),
        "agreement": round(float(agree), 4),
        "bullet_stable_drake_stable": both[(True, True)],
        "bullet_stable_drake_unstable": both[(True, False)],
        "bullet_unstable_drake_stable": both[(False, True)],
        "bullet_unstable_drake_unstable": both[(False, False)],
        "bullet_checks_per_s": round(len(rows) / bullet_time, 1),
        "drake_checks_per_s": round(len(rows) / drake_time, 2),
        "agreement_by_category_pair": {k: round(float(np.mean(v)), 3) for k, v in sorted(by_category.items())},
    }
    print(json.dumps(summary, indent=2))
    if args.json:
        Path(args.json).write_text(json.dumps({"summary": summary, "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
