"""Time one `PlacementSampler.sample()` call (128 proposals + classification + CEM) on test clouds.

    .venv/bin/python benchmarks/bench_sampler.py [--pairs 8] [--repeats 3] [--threads 1]
    .venv/bin/python benchmarks/bench_sampler.py --scenes   # clouds perceived in benchmark scenes (no dataset)

With `--scenes`, the pairs are (object, support) clouds rendered by the cameras of every sixth
regrasp benchmark scene (two pairs each), so it runs where no dataset has been generated.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from regrasp_tamp.learning.placement_eval import observe_pair  # noqa: E402
from regrasp_tamp.placement import CEMConfig, PlacementSampler  # noqa: E402
from regrasp_tamp.placement.data import GROUND, PlacementDataset  # noqa: E402


def dataset_clouds(data: str, num_pairs: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """(object, support) clouds in W of `num_pairs` test pairs on supports, as `placement_eval` observes them."""
    dataset = PlacementDataset(data)
    keys = [k for k in dataset.pairs if not k.endswith(GROUND)][:: max(1, len(dataset.pairs) // num_pairs)]
    out = []
    for key in keys[:num_pairs]:
        obs = observe_pair(dataset, *key.split("__"))
        out.append((obs.object_points_W, obs.support_points_W))
    return out


def scene_clouds() -> list[tuple[np.ndarray, np.ndarray]]:
    """Two (object, support) cloud pairs from each sixth regrasp benchmark scene's cameras."""
    from regrasp_tamp.bench.benchmark import benchmark_scenes
    from regrasp_tamp.sim.perception import observe_scene

    out = []
    for scene in benchmark_scenes(30)[::6]:
        clouds = observe_scene(scene)[1]
        names = sorted(clouds)
        out += [(clouds[a], clouds[b]) for a in names for b in names if a != b][:2]
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="data/test")
    parser.add_argument("--pairs", type=int, default=8)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1, help="torch threads in sample()")
    parser.add_argument("--scenes", action="store_true", help="clouds perceived in benchmark scenes")
    args = parser.parse_args()
    clouds = scene_clouds() if args.scenes else dataset_clouds(args.data, args.pairs)
    for name, cem in (("default CEM", CEMConfig()), ("no CEM", CEMConfig(iterations=0))):
        sampler = PlacementSampler.load(cem=cem, threads=args.threads)
        sampler.sample(*clouds[0], num_samples=128, seed=0)  # warm-up
        times, stages = [], []
        for object_points_W, support_points_W in clouds:
            for r in range(args.repeats):
                start = time.perf_counter()
                out = sampler.sample(object_points_W, support_points_W, num_samples=128, seed=r)
                times.append(time.perf_counter() - start)
                stages.append(out.timings_s)
        mean_stage = {k: round(float(np.mean([s[k] for s in stages])), 3) for k in stages[0]}
        print(f"{name:12s} median {np.median(times):.3f} s, p90 {np.percentile(times, 90):.3f} s over "
              f"{len(times)} calls; mean per stage {mean_stage}")


if __name__ == "__main__":
    main()
