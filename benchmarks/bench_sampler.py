"""Time one `PlacementSampler.sample()` call (128 proposals + classification + CEM) on test clouds.

    .venv/bin/python benchmarks/bench_sampler.py [--pairs 8] [--repeats 3] [--threads 1]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from regrasp_tamp.placement import CEMConfig, PlacementSampler  # noqa: E402
from regrasp_tamp.placement.data import GROUND, PlacementDataset  # noqa: E402
from regrasp_tamp.placement_eval import observe_pair  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="data/test")
    parser.add_argument("--pairs", type=int, default=8)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1, help="torch threads in sample()")
    args = parser.parse_args()
    dataset = PlacementDataset(args.data)
    pairs = [k for k in dataset.pairs if not k.endswith(GROUND)][:: max(1, len(dataset.pairs) // args.pairs)]
    pairs = pairs[: args.pairs]
    for name, cem in (("default CEM", CEMConfig()), ("no CEM", CEMConfig(iterations=0))):
        sampler = PlacementSampler.load(cem=cem, threads=args.threads)
        times, stages = [], []
        for key in pairs:
            obj, sup = key.split("__")
            obs = observe_pair(dataset, obj, sup)
            for r in range(args.repeats):
                start = time.perf_counter()
                out = sampler.sample(obs.object_points_W, obs.support_points_W, num_samples=128, seed=r)
                times.append(time.perf_counter() - start)
                stages.append(out.timings_s)
        mean_stage = {k: round(float(np.mean([s[k] for s in stages])), 3) for k in stages[0]}
        print(f"{name:12s} median {np.median(times):.3f} s, p90 {np.percentile(times, 90):.3f} s over "
              f"{len(times)} calls; mean per stage {mean_stage}")


if __name__ == "__main__":
    main()
