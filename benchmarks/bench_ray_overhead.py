"""Ray's overhead per job against the local pool: empty jobs through `regrasp_tamp.distributed.run_jobs`.

    .venv/bin/python benchmarks/bench_ray_overhead.py [--jobs 400] [--workers 2] [--ray ADDRESS] [--idle-s 20]
        [--json OUT]

For each way of running (this process; a ProcessPoolExecutor of --workers processes; Ray with
--workers CPUs, a local runtime or the cluster at --ray) it runs --jobs empty jobs (a function
returning its argument) and reports the wall time per job, i.e. what a job costs beyond its own
work. Ray's figure is measured twice: the first pass includes starting its worker processes, the
second runs on warm workers. The runtime's start (`ray.init`) is timed apart, and, for a local
runtime, the CPU its own processes (GCS, raylet, agents, monitors: this process's descendants)
use while no job runs, over --idle-s seconds.
"""

from __future__ import annotations

import argparse
import json
import time

from regrasp_tamp.distributed import RayConfig, ray_runtime, run_jobs


def empty(i: int) -> int:
    return i


def per_job_ms(jobs: int, **how) -> float:
    results = {}
    start = time.perf_counter()
    run_jobs(empty, [(str(i), (i,)) for i in range(jobs)], results.__setitem__, **how)
    assert len(results) == jobs
    return round((time.perf_counter() - start) / jobs * 1000, 3)


def idle_cpu_percent(seconds: float) -> float:
    """CPU time of this process's descendants (a local Ray runtime) over `seconds` of idling, in
    per cent of one core."""
    import psutil

    def used() -> float:
        total = 0.0
        for child in psutil.Process().children(recursive=True):
            try:
                t = child.cpu_times()
                total += t.user + t.system
            except psutil.NoSuchProcess:
                pass
        return total

    before, start = used(), time.perf_counter()
    time.sleep(seconds)
    return round((used() - before) / (time.perf_counter() - start) * 100, 1)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=400)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--ray", default="", metavar="ADDRESS", help="a cluster's address (default: a local runtime)")
    parser.add_argument("--idle-s", type=float, default=20.0, help="seconds of idling to measure Ray's own CPU")
    parser.add_argument("--json", metavar="OUT")
    args = parser.parse_args()
    out = {"jobs": args.jobs, "workers": args.workers, "ray_address": args.ray or None,
           "this_process_ms_per_job": per_job_ms(args.jobs, workers=1),
           "process_pool_ms_per_job": per_job_ms(args.jobs, workers=args.workers)}
    config = RayConfig.from_option(args.ray)
    start = time.perf_counter()
    with ray_runtime(config, args.workers) as ray:
        out["ray_start_s"] = round(time.perf_counter() - start, 2)
        out["ray_cluster_cpus"] = ray.cluster_resources().get("CPU")
        out["ray_cold_ms_per_job"] = per_job_ms(args.jobs, workers=args.workers, ray=config)
        out["ray_warm_ms_per_job"] = per_job_ms(args.jobs, workers=args.workers, ray=config)
        if config.address is None and args.idle_s > 0:
            out["ray_idle_cpu_percent_of_a_core"] = idle_cpu_percent(args.idle_s)
    text = json.dumps(out, indent=1)
    print(text)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
