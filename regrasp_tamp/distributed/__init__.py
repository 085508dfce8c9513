"""Running the embarrassingly parallel work (datagen, mining, evaluation, benchmarks) on this
machine's process pool or on a Ray cluster; see `jobs` and docs/scale.md."""

from regrasp_tamp.distributed.jobs import (
    JobReport,
    JobsFailed,
    RayConfig,
    per_process,
    ray_runtime,
    release_per_process,
    run_jobs,
)

__all__ = ["JobReport", "JobsFailed", "RayConfig", "per_process", "ray_runtime", "release_per_process", "run_jobs"]
