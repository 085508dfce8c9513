"""Data-parallel training under torchrun (torch.distributed, DDP, gloo on the CPU): the same seed
and world size give the same weights; the run is not the one-process run; its checkpoint resumes
only at the world size that wrote it."""

import os
import subprocess
import sys

import pytest
import torch

from regrasp_tamp.learning.datagen import DatagenConfig, generate_dataset
from regrasp_tamp.placement.train import TrainConfig, train

ARGS = ["train", "classifier", "--steps", "3", "--batch", "2", "--checkpoint-every", "2", "--seed", "3"]


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    out = tmp_path_factory.mktemp("ddp") / "data"
    generate_dataset("test", out, workers=1, limit=3, config=DatagenConfig(drops_per_pair=6, max_stable_kept=3),
                     progress=False)
    return out


def torchrun(world_size: int, data, out) -> subprocess.CompletedProcess:
    # Loopback only (gloo would otherwise pick the host's interface); a faulthandler dump if a rank aborts.
    env = {**os.environ, "OMP_NUM_THREADS": "1", "GLOO_SOCKET_IFNAME": "lo", "PYTHONFAULTHANDLER": "1"}
    command = [sys.executable, "-m", "torch.distributed.run", "--standalone", f"--nproc-per-node={world_size}",
               "-m", "regrasp_tamp.cli", *ARGS, "--data", str(data), "--out", str(out)]
    return subprocess.run(command, env=env, capture_output=True, text=True, timeout=300)


def failure(run: subprocess.CompletedProcess) -> str:
    """The lines of a failed run's stderr that say why (a rank's abort is far above the launcher's summary)."""
    lines = run.stderr.splitlines()
    why = [line for line in lines if any(k in line for k in ("Error", "error", "Fatal", "abort", "File \""))]
    return "\n".join(why[:60] + ["..."] + lines[-15:])


def weights(path):
    return torch.load(path, map_location="cpu", weights_only=False)["state_dict"]


def test_two_processes_give_the_same_weights_twice_and_not_the_one_process_ones(data, tmp_path):
    runs = [torchrun(2, data, tmp_path / f"run{i}" / "c.pt") for i in range(2)]
    for run in runs:
        assert run.returncode == 0, failure(run)
    assert run.stdout.count("trained classifier: 3 steps") == 1  # rank 0 reports
    a, b = weights(tmp_path / "run0" / "c.pt"), weights(tmp_path / "run1" / "c.pt")
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    train("classifier", data, tmp_path / "one" / "c.pt", TrainConfig(steps=3, batch=2, checkpoint_every=2, seed=3))
    one = weights(tmp_path / "one" / "c.pt")
    assert not all(torch.equal(a[k], one[k]) for k in a)
    ckpt = torch.load(tmp_path / "run0" / "c.ckpt", map_location="cpu", weights_only=False)
    assert ckpt["world_size"] == 2 and len(ckpt["torch_rng_ranks"]) == 2
    card = (tmp_path / "run0" / "c.md").read_text()
    assert "x 2 data-parallel processes = 12 samples" in card and "torchrun --nproc-per-node 2" in card
    # One process does not resume the two processes' checkpoint.
    with pytest.raises(ValueError, match=r"c\.ckpt was written by 2 training process\(es\), not 1"):
        train("classifier", data, tmp_path / "run0" / "c.pt", TrainConfig(steps=5, batch=2, seed=3))
