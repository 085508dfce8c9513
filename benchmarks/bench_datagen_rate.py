"""The per-core rate of `regrasp datagen`: labelled poses per CPU second of one pair's job.

    .venv/bin/python benchmarks/bench_datagen_rate.py [--split test] [--stride 7] [--limit 16] [--json OUT]

Runs `generate_pair` (the job every worker runs, default config, seed 0) for the pairs
`select_pairs` picks, one after another in this process, and measures each with the process's CPU
time (`time.process_time`), which other programs on a shared machine do not inflate as they do
wall time. The rate times the cores a cluster gives the jobs is its throughput, less Ray's
overhead per job (`benchmarks/bench_ray_overhead.py`) and the cores' contention.
"""

from __future__ import annotations

import argparse
import json
import time

from regrasp_tamp.learning.datagen import DatagenConfig, generate_pair, select_pairs


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--split", default="test", choices=("train", "test"))
    parser.add_argument("--stride", type=int, default=7)
    parser.add_argument("--limit", type=int, default=16)
    parser.add_argument("--json", metavar="OUT")
    args = parser.parse_args()
    rows = []
    wall = time.perf_counter()
    for o, s in select_pairs(args.split, stride=args.stride, limit=args.limit):
        start = time.process_time()
        data = generate_pair(o, s, 0, DatagenConfig())
        rows.append({"pair": f"{o}__{s}", "poses": len(data), "cpu_s": round(time.process_time() - start, 3)})
    wall = time.perf_counter() - wall
    poses, cpu = sum(r["poses"] for r in rows), sum(r["cpu_s"] for r in rows)
    out = {"split": args.split, "stride": args.stride, "limit": args.limit, "pairs": len(rows), "poses": poses,
           "cpu_s": round(cpu, 2), "wall_s": round(wall, 2), "poses_per_cpu_s": round(poses / cpu, 2),
           "poses_per_pair": round(poses / len(rows), 1), "cpu_s_per_pair": round(cpu / len(rows), 2), "rows": rows}
    text = json.dumps(out, indent=1)
    print(text)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
