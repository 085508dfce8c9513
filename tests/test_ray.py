"""The jobs on Ray (docs/scale.md): the same dataset as the local pool, pose for pose; a Ray run
killed mid-way resumes with nothing lost or made twice; a worker that dies is retried a bounded
number of times and then reported by key; the same evaluation rows wherever the jobs ran; bad
`--ray` input refused in one line; `--offset`/`--stride` parts that partition a split."""

import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from regrasp_tamp.cli import main
from regrasp_tamp.distributed import JobReport, RayConfig, run_jobs
from regrasp_tamp.learning.datagen import DatagenConfig, dataset_pairs, generate_dataset, select_pairs
from regrasp_tamp.placement.data import PlacementDataset

SMALL = DatagenConfig(drops_per_pair=4, max_stable_kept=3)
PAIRS = 4


def test_an_unreachable_cluster_is_refused_before_any_work_naming_the_address(tmp_path, capsys):
    """(First in the module: once the module's runtime is up, a process uses it whatever the address.)"""
    pytest.importorskip("ray")
    assert main(["datagen", "--split", "test", "--limit", "1", "--out", str(tmp_path / "ds"),
                 "--ray", "127.0.0.1:9"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert any("--ray 127.0.0.1:9: could not connect" in line for line in err)
    assert not (tmp_path / "ds" / "clouds.npz").exists()


@pytest.fixture(scope="module")
def ray_cluster():
    """A local Ray runtime of 2 CPUs, shared by the tests of this module (started once: ~3 s)."""
    ray = pytest.importorskip("ray", reason="ray is not installed (it is in pyproject.toml: make setup)")
    try:
        ray.init(num_cpus=2, include_dashboard=False, configure_logging=False, logging_level="WARNING")
    except Exception as err:  # noqa: BLE001 - any reason Ray cannot start here is a reason to skip
        pytest.skip(f"Ray cannot start on this machine: {type(err).__name__}: {err}")
    # The job functions of this module run in Ray's workers: send them by value, not by import path.
    ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])
    yield ray
    ray.shutdown()


@pytest.fixture(scope="module")
def local_dataset(tmp_path_factory):
    """The uninterrupted reference: the first PAIRS test pairs made by the local pool's serial path."""
    out = tmp_path_factory.mktemp("local") / "ds"
    return generate_dataset("test", out, workers=1, limit=PAIRS, config=SMALL, progress=False)


def assert_same_poses(a: PlacementDataset, b: PlacementDataset) -> None:
    assert a.pairs == b.pairs
    for key in a.pairs:
        x, y = a.pair(key), b.pair(key)
        np.testing.assert_array_equal(x.X_SO, y.X_SO)
        for field in ("stable", "reason", "source", "contacts", "contact_offsets"):
            np.testing.assert_array_equal(getattr(x, field), getattr(y, field), err_msg=f"{key} {field}")
        assert a.manifest["pairs"][key]["counts"] == b.manifest["pairs"][key]["counts"]


KILLED_RUN = textwrap.dedent("""
    import sys
    from regrasp_tamp.distributed import RayConfig
    from regrasp_tamp.learning.datagen import DatagenConfig, generate_dataset
    generate_dataset("test", sys.argv[1], workers=1, limit={pairs}, progress=False,
                     config=DatagenConfig(drops_per_pair=4, max_stable_kept=3), ray=RayConfig(address=sys.argv[2]))
""")


def test_a_ray_run_killed_mid_way_resumes_to_the_local_pools_dataset_pose_for_pose(ray_cluster, local_dataset,
                                                                                   tmp_path):
    out = tmp_path / "ray"
    shards = out / "shards"
    out.mkdir()
    shutil.copyfile(local_dataset.root / "clouds.npz", out / "clouds.npz")  # the same views; saves rendering them
    # A Ray run in a process of its own, on the module's runtime (its address), killed with SIGKILL
    # once it has written some but not all shards; Ray then ends the jobs it had left.
    address = ray_cluster.get_runtime_context().gcs_address
    run = subprocess.Popen([sys.executable, "-c", KILLED_RUN.format(pairs=PAIRS), str(out), address],
                           start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    written = []
    while time.monotonic() < deadline and run.poll() is None:
        written = [p for p in shards.glob("*.npz") if not p.name.endswith(".tmp.npz")] if shards.is_dir() else []
        if written:
            break
        time.sleep(0.02)
    os.killpg(run.pid, signal.SIGKILL)
    run.wait()
    written = [p for p in shards.glob("*.npz") if not p.name.endswith(".tmp.npz")]
    assert 1 <= len(written) < PAIRS, f"the run was to be killed mid-way, it had written {len(written)} shards"
    made_before = {p.name: p.stat().st_mtime_ns for p in written}

    report = JobReport()
    resumed = generate_dataset("test", out, workers=2, limit=PAIRS, config=SMALL, progress=False, ray=RayConfig(),
                               report=report)
    assert_same_poses(local_dataset, resumed)
    assert resumed.check_shards(full=True) == {}
    # The shards written before the kill were kept (recorded from disk), not made again.
    assert {p.name: p.stat().st_mtime_ns for p in shards.glob("*.npz") if p.name in made_before} == made_before
    assert sum(report.jobs_per_node.values()) <= PAIRS - len(made_before) and not report.failures


def _die_on(key: str, attempts_dir: str) -> str:
    """A job that kills its own worker process when its key is 'doomed' (after noting the attempt)."""
    with open(os.path.join(attempts_dir, key), "a") as f:
        f.write("x")
    if key == "doomed":
        os.kill(os.getpid(), signal.SIGKILL)
    return key.upper()


def test_a_worker_that_dies_is_retried_a_bounded_number_of_times_then_reported_by_key(ray_cluster, tmp_path):
    results = {}
    start = time.monotonic()
    jobs = [(k, (k, str(tmp_path))) for k in ("a", "doomed", "b")]
    report = run_jobs(_die_on, jobs, results.__setitem__, ray=RayConfig(max_retries=1))
    assert time.monotonic() - start < 60
    assert results == {"a": "A", "b": "B"}
    assert list(report.failures) == ["doomed"] and "worker died" in report.failures["doomed"]
    assert (tmp_path / "doomed").read_text() == "xx"  # the first try and one retry, no more
    assert (tmp_path / "a").read_text() == "x"


def _fails(key: str) -> int:
    if key == "bad":
        raise ValueError("no such pair")
    return len(key)


def test_a_job_that_raises_is_reported_at_once_and_the_others_finish(ray_cluster):
    results = {}
    report = run_jobs(_fails, [("bad", ("bad",)), ("good", ("good",))], results.__setitem__, ray=RayConfig())
    assert results == {"good": 4}
    assert report.failures == {"bad": "ValueError: no such pair"}


def test_evaluation_rows_are_the_same_on_ray_as_in_this_process(ray_cluster, local_dataset):
    from regrasp_tamp.learning.placement_eval import evaluate_placement

    kwargs = {"methods": ["random"], "limit": 2, "num_samples": 6}
    here = evaluate_placement(str(local_dataset.root), **kwargs)
    there = evaluate_placement(str(local_dataset.root), **kwargs, ray=RayConfig())
    timing = {"sample_time_s", "timings_s"}
    strip = lambda rows: [{k: v for k, v in r.items() if k not in timing} for r in rows]  # noqa: E731
    assert strip(here["rows"]) == strip(there["rows"]) and len(here["rows"]) == 2
    assert here["summary"]["random"]["accuracy_all_pairs"] == there["summary"]["random"]["accuracy_all_pairs"]


def test_offset_and_stride_cut_a_split_into_disjoint_parts_that_cover_it():
    every = dataset_pairs("test")
    parts = [select_pairs("test", offset=i, stride=3) for i in range(3)]
    assert sorted(p for part in parts for p in part) == sorted(every)
    assert sum(len(part) for part in parts) == len(every)
    assert select_pairs("test", offset=1, stride=3, limit=2) == [every[1], every[4]]


@pytest.mark.parametrize("argv, message", [
    (["--ray", "not an address"], "--ray 'not an address': expected auto, HOST:PORT or ray://HOST:PORT"),
    (["--offset", "500"], "--offset 500: the test split has 118 pairs"),
])
def test_bad_distribution_options_are_refused_in_one_line(argv, message, tmp_path, capsys):
    assert main(["datagen", "--split", "test", "--out", str(tmp_path / "ds"), *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]
