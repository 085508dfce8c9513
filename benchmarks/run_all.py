"""`make bench`: every benchmark in turn, at quick sizes (about 30 min) or, with --full, at the sizes
the docs report (several hours; the loss ablation alone takes 71 min).

    .venv/bin/python benchmarks/run_all.py [--full] [--out out/bench]

Each benchmark prints its own table; JSON results go to --out (the docs' figures are in
docs/results/, written by the commands quoted in docs/).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REGRASP = [sys.executable, "-m", "regrasp_tamp.cli"]


def jobs(full: bool, out: Path) -> list[tuple[str, list[str]]]:
    py = [sys.executable]
    return [
        ("stability oracle: PyBullet vs Drake", py + [str(HERE / "bench_oracle.py"), "--poses", "300" if full else "60",
                                                      "--json", str(out / "oracle.json")]),
        ("one sample() call", py + [str(HERE / "bench_sampler.py")]),
        ("grasps, IK and motions", py + [str(HERE / "bench_grasp_motion.py")]),
        ("placement accuracy and diversity", REGRASP + ["eval", "placement", "--split", "test", "--json",
                                                        str(out / "placement_eval.json")]
         + ([] if full else ["--limit", "16"])),
        ("regrasp benchmark", REGRASP + ["bench", "regrasp", "--scenes", "30" if full else "6", "--time-limit", "30",
                                         "--closed-loop", "--json", str(out / "regrasp_bench.json")]),
    ] + ([("classifier loss ablation", py + [str(HERE / "bench_loss_ablation.py"), "--out", str(out / "ablation"),
                                             "--json", str(out / "loss_ablation.json")])] if full else [])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--full", action="store_true", help="the sizes the docs report (hours)")
    parser.add_argument("--out", default="out/bench")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    failed = []
    for title, command in jobs(args.full, out):
        print(f"\n=== {title}: {' '.join(command[1:])}", flush=True)
        if subprocess.run(command).returncode != 0:
            failed.append(title)
    if failed:
        print(f"\nfailed: {', '.join(failed)}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
