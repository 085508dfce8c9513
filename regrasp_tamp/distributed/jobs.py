"""Independent jobs run on this machine's process pool or on a Ray cluster (docs/scale.md).

A job is a key (a pair "OBJ__SUP", a scene name) and the arguments of a module-level function;
the function is pure in those arguments, so a job re-run after a crash, on another node or in
another order gives the same result. `run_jobs` runs them

- without a `RayConfig`: in this process (`workers` 1) or a `ProcessPoolExecutor` of `workers`
  processes (the default of every command);
- with one: as Ray tasks of one CPU each, on a local Ray runtime started here with `workers` CPUs
  (`RayConfig.address` None) or on an existing cluster (`"auto"`, `"HOST:PORT"` or
  `"ray://HOST:PORT"`). A task whose worker process dies (killed, out of memory, its node lost)
  is re-run by Ray up to `RayConfig.max_retries` times, then reported failed by key; an
  exception raised by the job itself is reported by key at once (it would raise again). The
  run never waits on a dead worker: every job ends as a result or a failure.

Results reach the caller's `on_result(key, result)` in the order they finish, in this process;
where results are files (dataset shards), the job writes them itself, atomically, and returns
what the caller records. State a job needs but should build once per process (a loaded network,
a physics world) comes from `per_process`.
"""

from __future__ import annotations

import logging
import os
import re
import socket
import time
from collections import Counter
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

from regrasp_tamp.errors import InputError, RegraspError

_log = logging.getLogger(__name__)

LOCAL_NODE = "local"  # the node name of jobs run without Ray
_ADDRESS = re.compile(r"^(auto|(ray://)?[A-Za-z0-9_.\-\[\]:]+:\d{1,5})$")


class JobsFailed(RegraspError, RuntimeError):
    """Jobs that failed (after Ray's retries), by key; the others' results were delivered."""

    def __init__(self, what: str, failures: dict[str, str], hint: str = ""):
        self.failures = dict(sorted(failures.items()))
        listed = "; ".join(f"{key}: {why}" for key, why in self.failures.items())
        super().__init__(f"{what} failed ({len(self.failures)}): {listed}{hint}")


@dataclass(frozen=True)
class RayConfig:
    """Where and how jobs run on Ray.

    address: None starts a local Ray runtime on this machine (with the `workers` CPUs the caller
    asks for, at most this machine's cores) and stops it afterwards; "auto" joins the cluster this
    machine is a node of (`ray start`); "HOST:PORT" a cluster's head (its GCS port); "ray://HOST:PORT"
    a cluster through Ray Client.
    max_retries: re-runs of a job whose worker process died, before it is reported failed.
    cpus_per_job: the CPUs Ray reserves for each job (1: one job per core, like the local pool).
    """

    address: str | None = None
    max_retries: int = 2
    cpus_per_job: float = 1.0

    def __post_init__(self):
        if self.address is not None and not _ADDRESS.match(self.address):
            raise InputError(f"--ray {self.address!r}: expected auto, HOST:PORT or ray://HOST:PORT")
        if self.max_retries < 0:
            raise InputError(f"max_retries must be >= 0, not {self.max_retries}")
        if not self.cpus_per_job > 0:
            raise InputError(f"cpus_per_job must be > 0, not {self.cpus_per_job}")

    @staticmethod
    def from_option(value: str | None) -> RayConfig | None:
        """The config of a `--ray [ADDRESS]` option: None when absent, a local runtime when given
        without an address (argparse's const "")."""
        if value is None:
            return None
        return RayConfig(address=value.strip() or None)

    def check_reachable(self, timeout_s: float = 10.0) -> None:
        """Refuse, at once, a HOST:PORT (or ray://HOST:PORT) address that nothing listens on (Ray's
        own connection attempt would retry for minutes); a local runtime or "auto" passes."""
        if self.address in (None, "auto"):
            return
        host, _, port = self.address.removeprefix("ray://").rpartition(":")
        try:
            socket.create_connection((host.strip("[]"), int(port)), timeout=timeout_s).close()
        except OSError as err:
            raise RegraspError(f"--ray {self.address}: could not connect to a Ray cluster there "
                               f"({err.strerror or err}); start one with `ray start --head --port PORT` or omit "
                               f"the address") from None


@dataclass
class JobReport:
    """How a run of jobs went: the failures by key, how many jobs each node ran, the wall time of
    the jobs (from the first submitted to the last result) and, on Ray, of connecting to it."""

    failures: dict[str, str] = field(default_factory=dict)
    jobs_per_node: Counter = field(default_factory=Counter)
    wall_s: float = 0.0
    runtime_start_s: float = 0.0

    def nodes_line(self) -> str:
        """'N jobs on K nodes (node: n, ...)', node ids shortened to 8 characters."""
        parts = ", ".join(f"{node[:8]}: {n}" for node, n in sorted(self.jobs_per_node.items()))
        total = sum(self.jobs_per_node.values())
        return (f"{total} jobs on {len(self.jobs_per_node)} node(s) ({parts}) in {self.wall_s:.1f} s, after "
                f"{self.runtime_start_s:.1f} s connecting to Ray")


_state: dict[tuple, Any] = {}


def per_process(factory: Callable[..., Any], *args) -> Any:
    """`factory(*args)`, built once per process and kept while the same (factory, args) are asked
    for (a worker running many jobs of one run loads its network once); a new key drops the old."""
    key = (getattr(factory, "__module__", ""), getattr(factory, "__qualname__", repr(factory)), *args)
    if key not in _state:
        _state.clear()
        _state[key] = factory(*args)
    return _state[key]


def release_per_process() -> None:
    """Drop what `per_process` keeps in this process (after a run of jobs in it)."""
    _state.clear()


def _import_ray():
    try:
        import ray
    except ImportError:
        raise RegraspError("--ray needs the ray package (pip install ray; it is in pyproject.toml)") from None
    return ray


@contextmanager
def ray_runtime(config: RayConfig, workers: int) -> Iterator[Any]:
    """The `ray` module, connected as `config` says: to a local runtime started here with
    `workers` CPUs (shut down on leaving), or to an existing cluster. A runtime this process is
    already connected to (a test's, a notebook's) is used as it is and left running."""
    ray = _import_ray()
    if ray.is_initialized():
        yield ray
        return
    options = {"include_dashboard": False, "logging_level": logging.WARNING, "configure_logging": False}
    if config.address is None:
        cpus = max(1, min(workers, os.cpu_count() or 1))
        # Ray runs its workers 15 steps nicer than itself by default; here they run at this
        # process's priority, like the local pool's workers.
        options.update(num_cpus=cpus, _system_config={"worker_niceness": 0})
        where = f"a local Ray runtime with {cpus} CPU(s)"
    else:
        options.update(address=config.address)
        where = f"the Ray cluster at {config.address}"
        config.check_reachable()
    try:
        ray.init(**options)
    except (ConnectionError, TimeoutError, RuntimeError) as err:
        first = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        raise RegraspError(f"--ray {config.address or ''}: could not connect to {where} ({first}); "
                           f"start one with `ray start --head` or omit the address") from None
    _log.info("connected to %s: %s", where, ray.cluster_resources())
    try:
        yield ray
    finally:
        ray.shutdown()


def _on_node(fn: Callable, args: tuple) -> tuple[Any, str]:
    """Run one job in a Ray worker; return its result and the id of the node that ran it."""
    import ray

    return fn(*args), ray.get_runtime_context().get_node_id()


def _why(err: BaseException) -> str:
    """One line saying why a Ray task failed."""
    ray = _import_ray()
    if isinstance(err, ray.exceptions.OutOfMemoryError):
        return "worker killed out of memory (retries spent)"
    if isinstance(err, ray.exceptions.WorkerCrashedError | ray.exceptions.NodeDiedError):
        return f"worker died ({type(err).__name__}; retries spent)"
    if isinstance(err, ray.exceptions.RayTaskError):
        cause = err.cause if getattr(err, "cause", None) is not None else err
        text = str(cause).strip().splitlines()
        return f"{type(cause).__name__}: {text[-1] if text else ''}".strip()
    text = str(err).strip().splitlines()
    return f"{type(err).__name__}: {text[0] if text else ''}".strip()


def run_jobs(fn: Callable, jobs: Sequence[tuple[str, tuple]], on_result: Callable[[str, Any], None], *,
             workers: int = 1, ray: RayConfig | None = None) -> JobReport:
    """Run `fn(*args)` for every (key, args) of `jobs` (see the module doc) and hand each result to
    `on_result(key, result)` as it arrives. Without `ray` a job's exception propagates (as it
    always has); with `ray` failures are collected in the report, by key, after Ray's retries."""
    report = JobReport()
    start = time.perf_counter()
    if ray is None:
        if workers <= 1 or len(jobs) <= 1:
            for key, args in jobs:
                on_result(key, fn(*args))
                report.jobs_per_node[LOCAL_NODE] += 1
        else:
            with ProcessPoolExecutor(max_workers=workers) as pool:
                futures = {pool.submit(fn, *args): key for key, args in jobs}
                for future in as_completed(futures):
                    on_result(futures[future], future.result())
                    report.jobs_per_node[LOCAL_NODE] += 1
        report.wall_s = time.perf_counter() - start
        return report
    if not jobs:
        return report
    with ray_runtime(ray, workers) as rt:
        report.runtime_start_s = time.perf_counter() - start
        start = time.perf_counter()
        task = rt.remote(_on_node).options(num_cpus=ray.cpus_per_job, max_retries=ray.max_retries,
                                           retry_exceptions=False)
        fn_ref = rt.put(fn)
        pending = {task.remote(fn_ref, args): key for key, args in jobs}
        while pending:
            refs = list(pending)
            rt.wait(refs, num_returns=1)  # block until one is done, then take every one that is
            done, _ = rt.wait(refs, num_returns=len(refs), timeout=0)
            for ref in done:
                key = pending.pop(ref)
                try:
                    result, node = rt.get(ref)
                except rt.exceptions.RayError as err:
                    report.failures[key] = _why(err)
                    _log.warning("job %s failed: %s", key, report.failures[key])
                    continue
                report.jobs_per_node[node] += 1
                on_result(key, result)
    report.wall_s = time.perf_counter() - start
    return report
