"""Training of the proposal generator and the stability classifier, with checkpoints and resume.

    regrasp train proposal|classifier --data data/train --test-data data/test --out models/NAME.pt

A run stops after `--steps` optimiser steps or `--minutes` of wall time, whichever comes first;
it checkpoints every `--checkpoint-every` steps beside the output (NAME.ckpt) and resumes from it.
The output holds the weights and the network config; NAME.md is its model card.
`torchrun --nproc-per-node N -m regrasp_tamp.cli train ...` trains data-parallel on N processes
(`torch.distributed`, DDP; see `train` and docs/scale.md); one process is the default.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from regrasp_tamp.errors import InputError
from regrasp_tamp.placement.batches import Augmentation, BatchMaker
from regrasp_tamp.placement.data import PlacementDataset
from regrasp_tamp.placement.networks import (
    ClassifierConfig,
    ProposalConfig,
    ProposalNet,
    StabilityClassifier,
    classifier_loss,
    matching_loss,
)


@dataclass(frozen=True)
class TrainConfig:
    steps: int = 20000
    minutes: float = 120.0
    batch: int = 8
    learning_rate: float = 1e-3
    lr_decay: float = 0.9
    lr_decay_every: int = 1000
    checkpoint_every: int = 200
    seed: int = 0
    threads: int = 1
    proposals: int = 32  # generator: predictions per sample in the matching loss
    mined_fraction: float = 0.0  # classifier: share of samples from mined poses (regrasp_tamp.learning.hard_examples)
    init: str | None = None  # weights to start from (fine-tuning), e.g. regrasp_tamp/placement/models/classifier.pt


def classifier_loss_weights(losses: str) -> dict:
    """The classifier's loss weights with only the named terms ("stable+contact", ...; "all") kept."""
    weights = dict(ClassifierConfig().loss_weights)
    if losses == "all":
        return weights
    keep = set(losses.split("+"))
    if not keep <= set(weights) or "stable" not in keep:
        raise InputError(f"unknown loss terms '{losses}': combine stable, contact, offset, variance with +")
    return {k: (w if k in keep else 0.0) for k, w in weights.items()}


def _paths(out: Path) -> tuple[Path, Path]:
    return out.with_suffix(".ckpt"), out.with_suffix(".md")


def build(kind: str, config: dict | None = None):
    if kind == "proposal":
        return ProposalNet(ProposalConfig(**_tuples(config or {})))
    if kind == "classifier":
        return StabilityClassifier(ClassifierConfig(**_tuples(config or {})))
    raise InputError(f"unknown model kind '{kind}' (use proposal or classifier)")


def _tuples(config: dict) -> dict:
    return {k: tuple(tuple(x) if isinstance(x, list) else x for x in v) if isinstance(v, list) else v
            for k, v in config.items()}


def save_model(model, kind: str, path: Path, extra: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    torch.save({"kind": kind, "config": asdict(model.config), "state_dict": model.state_dict(), **extra}, tmp)
    tmp.replace(path)


def load_model(path: str | Path):
    blob = torch.load(path, map_location="cpu", weights_only=False)
    model = build(blob["kind"], blob["config"])
    model.load_state_dict(blob["state_dict"])
    model.eval()
    return model, blob


def _step(kind: str, model, batches: BatchMaker, tc: TrainConfig, net=None) -> dict[str, float]:
    """One batch's losses; `net` (default `model`) is what runs the forward pass (DDP's wrapper)."""
    net = net or model
    if kind == "proposal":
        c = model.config
        obj, sup, truth, pts = batches.generator_batch(tc.batch, c.num_points)
        noise = torch.randn(tc.batch, tc.proposals, c.noise_dim)
        loss = matching_loss(net(obj, sup, noise), truth, pts)
        return {"total": loss}
    c = model.config
    xyz, mask, stable, contact, target, group = batches.classifier_batch(
        tc.batch, c.num_object_points, c.num_support_points, mined_fraction=tc.mined_fraction)
    return classifier_loss(net(xyz, mask), stable, contact, xyz, target, group, c.loss_weights)


@dataclass(frozen=True)
class Processes:
    """This training process among its data-parallel peers: torchrun's RANK and WORLD_SIZE (one
    process, rank 0 of 1, without them)."""

    rank: int = 0
    world_size: int = 1

    @staticmethod
    def from_environment() -> Processes:
        import os

        try:
            rank, world = int(os.environ.get("RANK", "0")), int(os.environ.get("WORLD_SIZE", "1"))
        except ValueError:
            raise InputError(f"RANK={os.environ.get('RANK')!r} WORLD_SIZE={os.environ.get('WORLD_SIZE')!r}: "
                             f"expected integers (as torchrun sets them)") from None
        if not (world >= 1 and 0 <= rank < world):
            raise InputError(f"RANK={rank} WORLD_SIZE={world}: need 0 <= RANK < WORLD_SIZE")
        return Processes(rank, world)

    @property
    def distributed(self) -> bool:
        return self.world_size > 1

    def batch_seed(self, seed: int, step: int) -> int:
        """The batch maker's seed from `step` on: `seed + step` for one process (as ever), else a
        seed of (seed, step, rank), so that every rank draws its own batches."""
        if not self.distributed:
            return seed + step
        return int(np.random.SeedSequence([seed, step, self.rank]).generate_state(1)[0])

    def all_mean(self, values: dict[str, float]) -> dict[str, float]:
        """`values` averaged over the ranks (as they are for one process)."""
        if not self.distributed:
            return values
        keys = sorted(values)
        t = torch.tensor([values[k] for k in keys], dtype=torch.float64)
        torch.distributed.all_reduce(t)
        return {k: float(v) / self.world_size for k, v in zip(keys, t.tolist())}

    def any(self, flag: bool) -> bool:
        """Whether `flag` is true on any rank (every rank stops at the same step)."""
        if not self.distributed:
            return flag
        t = torch.tensor([int(flag)])
        torch.distributed.all_reduce(t, op=torch.distributed.ReduceOp.MAX)
        return bool(t.item())


@torch.no_grad()
def evaluate(kind: str, model, dataset: PlacementDataset, batches: int = 20, batch: int = 16, seed: int = 1,
             mined_fraction: float = 0.0) -> dict:
    """Held-out metrics: generator matching loss (and its square root, an RMS point distance in m);
    classifier balanced accuracy at 0.5 (on mined poses only with `mined_fraction` 1)."""
    model.eval()
    maker = BatchMaker(dataset, seed=seed, augmentation=Augmentation(point_noise_m=0.0))
    if kind == "proposal":
        c = model.config
        losses = []
        for _ in range(batches):
            obj, sup, truth, pts = maker.generator_batch(batch, c.num_points)
            losses.append(float(matching_loss(model(obj, sup, torch.randn(batch, 32, c.noise_dim)), truth, pts)))
        return {"test_matching_loss": round(float(np.mean(losses)), 6),
                "test_rms_point_distance_m": round(float(np.sqrt(np.mean(losses) / 2)), 4)}
    c = model.config
    correct = {True: [], False: []}
    for _ in range(batches):
        xyz, mask, stable, *_ = maker.classifier_batch(batch, c.num_object_points, c.num_support_points,
                                                       mined_fraction=mined_fraction)
        predicted = model.score(xyz, mask) > 0.5
        for s, p in zip(stable.tolist(), predicted.tolist()):
            correct[s].append(s == p)
    return {"test_accuracy_stable": round(float(np.mean(correct[True])), 4),
            "test_accuracy_unstable": round(float(np.mean(correct[False])), 4),
            "test_balanced_accuracy": round(float((np.mean(correct[True]) + np.mean(correct[False])) / 2), 4)}


def train(kind: str, data: str | Path, out: str | Path, config: TrainConfig = TrainConfig(),
          model_config: dict | None = None, test_data: str | Path | None = None) -> dict:
    """Train (or resume) one network; write the weights, a checkpoint and the model card.

    Under `torchrun --nproc-per-node N` (RANK and WORLD_SIZE set) the N processes train one
    network data-parallel with `torch.distributed` (DistributedDataParallel, the gloo backend: the
    networks train on the CPU): each rank draws its own `config.batch` samples per step (so a
    step sees N x batch), the gradients are averaged, rank 0 writes the checkpoint, the weights
    and the card. The same seed and world size give the same weights; a checkpoint resumes only
    at the world size that wrote it."""
    procs = Processes.from_environment()
    owns_group = procs.distributed and not torch.distributed.is_initialized()
    if owns_group:
        torch.distributed.init_process_group("gloo", rank=procs.rank, world_size=procs.world_size)
    try:
        return _train(kind, data, out, config, model_config, test_data, procs)
    finally:
        if owns_group:
            torch.distributed.destroy_process_group()


def _train(kind: str, data: str | Path, out: str | Path, config: TrainConfig, model_config: dict | None,
           test_data: str | Path | None, procs: Processes) -> dict:
    out = Path(out)
    lead = procs.rank == 0
    if lead:
        out.parent.mkdir(parents=True, exist_ok=True)
    ckpt_path, card_path = _paths(out)
    torch.manual_seed(config.seed)  # the same initial weights on every rank
    torch.set_num_threads(config.threads)
    dataset = PlacementDataset(data)
    if config.init:
        model, blob = load_model(config.init)
        if blob["kind"] != kind:
            raise InputError(f"--init {config.init} holds a {blob['kind']} network, not a {kind} one")
        if model_config:
            raise InputError("--init takes the network config from its weights; do not change it")
        model.train()
    else:
        model = build(kind, model_config)
    net = model
    if procs.distributed:
        from torch.nn.parallel import DistributedDataParallel

        net = DistributedDataParallel(model)  # broadcasts rank 0's weights, averages gradients
        torch.manual_seed(int(np.random.SeedSequence([config.seed, procs.rank]).generate_state(1)[0]))
    optimiser = torch.optim.Adam(model.parameters(), lr=config.learning_rate)
    scheduler = torch.optim.lr_scheduler.StepLR(optimiser, config.lr_decay_every, gamma=config.lr_decay)
    state = {"step": 0, "wall_s": 0.0, "history": []}
    if ckpt_path.exists():
        blob = torch.load(ckpt_path, map_location="cpu", weights_only=False)
        if blob.get("world_size", 1) != procs.world_size:
            raise InputError(f"{ckpt_path} was written by {blob.get('world_size', 1)} training process(es), not "
                             f"{procs.world_size}: resume with that many, or train into another --out")
        model.load_state_dict(blob["state_dict"])
        optimiser.load_state_dict(blob["optimiser"])
        scheduler.load_state_dict(blob["scheduler"])
        state = blob["state"]
        torch.set_rng_state(blob.get("torch_rng_ranks", [blob["torch_rng"]])[procs.rank])
    batches = BatchMaker(dataset, seed=procs.batch_seed(config.seed, state["step"]))
    model.train()
    start, running = time.time(), []
    bar = tqdm(total=config.steps, initial=state["step"], desc=f"train {kind}", unit="step", disable=not lead)
    while state["step"] < config.steps and not procs.any(
            state["wall_s"] + time.time() - start >= config.minutes * 60):
        losses = _step(kind, model, batches, config, net)
        optimiser.zero_grad()
        losses["total"].backward()
        optimiser.step()
        scheduler.step()
        state["step"] += 1
        running.append({k: float(v.detach()) for k, v in losses.items()})
        bar.update()
        if state["step"] % config.checkpoint_every == 0 or state["step"] >= config.steps:
            mean = procs.all_mean({k: float(np.mean([r[k] for r in running])) for k in running[0]})
            mean = {k: round(v, 6) for k, v in mean.items()}
            state["history"].append({"step": state["step"], **mean})
            bar.set_postfix(loss=mean["total"])
            running = []
            batches.refresh(PlacementDataset(data))  # pairs written since by a datagen run beside us
            wall = state["wall_s"] + time.time() - start
            rng_states = [torch.get_rng_state()]
            if procs.distributed:
                rng_states = [None] * procs.world_size
                torch.distributed.all_gather_object(rng_states, torch.get_rng_state())
            if lead:
                torch.save({"state_dict": model.state_dict(), "optimiser": optimiser.state_dict(),
                            "scheduler": scheduler.state_dict(), "torch_rng": rng_states[0],
                            "torch_rng_ranks": rng_states, "world_size": procs.world_size,
                            "state": {**state, "wall_s": wall}}, ckpt_path.with_suffix(".ckpt.tmp"))
                ckpt_path.with_suffix(".ckpt.tmp").replace(ckpt_path)
    bar.close()
    state["wall_s"] += time.time() - start
    info = None
    if lead:
        metrics = {}
        if test_data:
            test = PlacementDataset(test_data)
            metrics = evaluate(kind, model, test)
            if kind == "classifier" and "mined_from" in test.manifest:  # a `regrasp mine` folder
                mined = evaluate(kind, model, test, mined_fraction=1.0)
                metrics.update({f"{k}_mined": v for k, v in mined.items()})
        info = {"kind": kind, "steps": state["step"], "wall_time_s": round(state["wall_s"], 1),
                "train_config": asdict(config), "train_data": str(data), "test_data": str(test_data),
                "train_pairs": len(batches.pairs), "mined_from": dataset.manifest.get("mined_from"),
                "world_size": procs.world_size, "train_samples_seen": state["step"] * config.batch * procs.world_size,
                "parameters": sum(p.numel() for p in model.parameters()), "metrics": metrics,
                "final_train_loss": state["history"][-1] if state["history"] else None}
        save_model(model, kind, out, {"info": info})
        card_path.write_text(_model_card(info, asdict(model.config)))
    if procs.distributed:
        shared = [info]
        torch.distributed.broadcast_object_list(shared, src=0)
        info = shared[0]
    return info


def _mined(info: dict) -> str:
    if not info.get("mined_from"):
        return ""
    return (f",\n  plus the sampler's own kept proposals on it, labelled by the oracle: `regrasp mine --data "
            f"{info['mined_from']} --out {info['train_data']}` (regrasp_tamp/learning/hard_examples.py)")


def _options(tc: dict) -> str:
    return (f" --learning-rate {tc['learning_rate']}" if tc['learning_rate'] != TrainConfig.learning_rate else "") + \
        (f" --init {tc['init']}" if tc['init'] else "") + \
        (f" --mined-fraction {tc['mined_fraction']}" if tc['mined_fraction'] else "")


def _ranks(info: dict) -> str:
    world = info.get("world_size", 1)
    return f" x {world} data-parallel processes" if world > 1 else ""


def _launcher(info: dict) -> str:
    world = info.get("world_size", 1)
    return f"torchrun --nproc-per-node {world} -m regrasp_tamp.cli" if world > 1 else "regrasp"


def _model_card(info: dict, model_config: dict) -> str:
    return f"""# Model card: {info['kind']} network of the learned placement sampler

- Architecture: {'PointNet++ proposal generator (two encoders + noise MLP + pose head)'
                 if info['kind'] == 'proposal' else
                 'joint PointNet++ stability classifier (stable, contact and per-point offset heads)'}
- Parameters: {info['parameters']:,}
- Training data: `{info['train_data']}` ({info['train_pairs']} pairs with stable poses at the end of training;
  the folder is re-read at every checkpoint, so a run beside `regrasp datagen` sees the pairs written
  so far), generated by `regrasp datagen --split train` (PyBullet-labelled; see docs/dataset.md){_mined(info)}
- Started from: {info['train_config']['init'] or 'random initialisation'}; share of mined hard poses per \
classifier batch: {info['train_config']['mined_fraction']}
- Optimiser steps: {info['steps']} x batch {info['train_config']['batch']}{_ranks(info)} = \
{info['train_samples_seen']} samples
- Wall time: {info['wall_time_s'] / 60:.1f} min on this 2-core CPU ({info['train_config']['threads']} thread\
{' per process' if info.get('world_size', 1) > 1 else ''})
- Held-out metrics on `{info['test_data']}` (test split instances never seen in training):
  `{json.dumps(info['metrics'])}`
- Final training loss: `{json.dumps(info['final_train_loss'])}`
- Reproduce: `{_launcher(info)} train {info['kind']} --data {info['train_data']} --test-data {info['test_data']} \
--steps {info['train_config']['steps']} --minutes {info['train_config']['minutes']}{_options(info['train_config'])}` \
(seed {info['train_config']['seed']})

Network config:
```json
{json.dumps(model_config, indent=1)}
```
"""
