"""The placement sampler: the stream of stable placements that the planner pulls from.

    sampler = PlacementSampler.load()
    out = sampler.sample(object_points_W, support_points_W, num_samples=128, threshold=0.8, seed=0)
    out.poses   # (K, 4, 4) world-frame transforms: out.poses[k] @ p places an observed object point p
    out.scores  # (K,) classifier scores, best first

Every sampler (learned or a baseline) has this `sample` signature and returns `PlacementSamples`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from regrasp_tamp.errors import CloudError, InputError
from regrasp_tamp.placement.cem import CEMConfig, cem_refine
from regrasp_tamp.placement.clearance import ClearanceConfig, SupportHeightmap
from regrasp_tamp.placement.geometry import axis_angle_to_matrix, cloud_centre, resample, transform_points, translation
from regrasp_tamp.placement.networks import ProposalNet, StabilityClassifier, classifier_input
from regrasp_tamp.placement.pointnet2 import fold_batch_norms

MIN_OBJECT_POINTS = 32
MIN_SUPPORT_POINTS = 64
MAX_CLOUD_EXTENT_M = 2.0  # wider than any tabletop object or support (the table patch is 0.4 m)
MODELS_DIR = Path(__file__).resolve().parent / "models"  # the shipped weights and their model cards


@dataclass(frozen=True, eq=False)
class PlacementSamples:
    """Kept placements (score above the threshold, best first) and every candidate scored."""

    poses: np.ndarray  # (K, 4, 4) world frame
    scores: np.ndarray  # (K,)
    all_poses: np.ndarray = field(repr=False)  # (R, 4, 4)
    all_scores: np.ndarray = field(repr=False)  # (R,)
    timings_s: dict = field(default_factory=dict)


def check_cloud(points, what: str, min_points: int) -> np.ndarray:
    """An (N, 3) finite float array with at least `min_points` points, or a CloudError saying why."""
    points = np.asarray(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise CloudError(f"{what}: expected an (N, 3) array, got shape {points.shape}")
    if len(points) < min_points:
        raise CloudError(f"{what}: has {len(points)} points, needs at least {min_points}")
    bad = ~np.isfinite(points).all(axis=1)
    if bad.any():
        raise CloudError(f"{what}: {int(bad.sum())} of {len(points)} points are NaN or infinite")
    lo, hi = np.percentile(points, [1, 99], axis=0)  # a stray point does not make a cloud wide
    extent = float((hi - lo).max())
    if extent > MAX_CLOUD_EXTENT_M:
        raise CloudError(f"{what}: spans {extent:.3g} units across, implausible for a tabletop object in metres "
                         f"(at most {MAX_CLOUD_EXTENT_M} m): are the points in millimetres?")
    return points


def check_clouds(object_points, support_points) -> tuple[np.ndarray, np.ndarray]:
    """Both input clouds of a sampler, checked (see `check_cloud`)."""
    return (check_cloud(object_points, "object cloud", MIN_OBJECT_POINTS),
            check_cloud(support_points, "support cloud", MIN_SUPPORT_POINTS))


def check_poses(poses) -> np.ndarray:
    """A (K, 4, 4) finite float array of rigid transforms, or an InputError saying why."""
    poses = np.asarray(poses, dtype=np.float64)
    if poses.ndim != 3 or poses.shape[1:] != (4, 4) or len(poses) == 0:
        raise InputError(f"poses: expected a non-empty (K, 4, 4) array, got shape {poses.shape}")
    if not np.isfinite(poses).all():
        raise InputError("poses: some are NaN or infinite")
    R = poses[:, :3, :3]
    if not np.allclose(R @ R.transpose(0, 2, 1), np.eye(3), atol=1e-5) or not np.allclose(poses[:, 3], [0, 0, 0, 1]):
        raise InputError("poses: not all are rigid transforms")
    return poses


def keep(all_T: np.ndarray, all_s: np.ndarray, threshold: float, timings: dict) -> PlacementSamples:
    order = np.argsort(-all_s, kind="stable")
    kept = order[all_s[order] > threshold]
    return PlacementSamples(all_T[kept], all_s[kept], all_T, all_s, timings)


# Turns of the object cloud shown to the generator, about the cloud's principal axes (a1 longest):
# none, a1 by 90/180/270 degrees, a2 by 90/270: each of the six principal directions faces down
# once. The generator, trained on objects in their resting orientations, mostly keeps the
# orientation it is shown; showing the others lets it propose poses in them (scored as usual).
INPUT_TURNS = ((0, 0.0), (0, 0.5 * np.pi), (0, np.pi), (0, 1.5 * np.pi), (1, 0.5 * np.pi), (1, 1.5 * np.pi))


def input_turns(points: np.ndarray, num: int) -> np.ndarray:
    """The first `num` of `INPUT_TURNS` for a centred cloud, as (num, 4, 4) rotations."""
    _, _, Vt = np.linalg.svd(points - points.mean(axis=0), full_matrices=False)
    out = np.repeat(np.eye(4)[None], num, axis=0)
    for k, (axis, angle) in enumerate(INPUT_TURNS[:num]):
        a = Vt[axis] * angle
        out[k, :3, :3] = axis_angle_to_matrix(torch.from_numpy(a)).numpy()
    return out


class PlacementSampler:
    """Proposal generator + stability classifier + CEM (paper, Section 4.2), and a clearance check:
    a pose that sinks the observed object into the observed support scores 0 (`clearance.py`)."""

    def __init__(self, proposal: ProposalNet, classifier: StabilityClassifier, cem: CEMConfig | None = None,
                 threads: int = 1, input_turns: int = 1, clearance: ClearanceConfig | None = None):
        """`threads`: torch intra-op threads during `sample` (1 is fastest on a shared 2-core CPU).
        `input_turns`: how many of `INPUT_TURNS` the object cloud is shown to the generator in (1, the
        default: as observed only, the paper's sampler); the proposals are split evenly among them.
        `clearance`: the check's settings (`ClearanceConfig(max_depth_m=None)`: the classifier alone)."""
        self.proposal, self.classifier, self.cem = proposal.eval(), classifier.eval(), cem or CEMConfig()
        self.clearance = clearance or ClearanceConfig()
        self.threads = threads
        if not 1 <= input_turns <= len(INPUT_TURNS):
            raise InputError(f"input_turns must be in [1, {len(INPUT_TURNS)}], got {input_turns}")
        self.input_turns = input_turns

    @classmethod
    def load(cls, directory: str | Path = MODELS_DIR, cem: CEMConfig | None = None,
             threads: int = 1) -> PlacementSampler:
        """The weights `proposal.pt` and `classifier.pt` in `directory` (default: the shipped ones, `MODELS_DIR`)."""
        from regrasp_tamp.placement.train import load_model

        directory = Path(directory)
        for name in ("proposal.pt", "classifier.pt"):
            if not (directory / name).is_file():
                raise FileNotFoundError(f"{directory / name} is missing: train it with `regrasp train`")
        proposal, _ = load_model(directory / "proposal.pt")
        classifier, _ = load_model(directory / "classifier.pt")
        return cls(fold_batch_norms(proposal), fold_batch_norms(classifier), cem, threads)

    def _with(self, **changes) -> PlacementSampler:
        settings = {"cem": self.cem, "threads": self.threads, "input_turns": self.input_turns,
                    "clearance": self.clearance}
        return PlacementSampler(self.proposal, self.classifier, **{**settings, **changes})

    def with_cem(self, cem: CEMConfig) -> PlacementSampler:
        return self._with(cem=cem)

    def with_input_turns(self, input_turns: int) -> PlacementSampler:
        return self._with(input_turns=input_turns)

    def with_clearance(self, clearance: ClearanceConfig) -> PlacementSampler:
        return self._with(clearance=clearance)

    def sample(self, object_points, support_points, num_samples: int = 128, threshold: float = 0.8,
               seed: int = 0) -> PlacementSamples:
        """Placements of the observed object on the observed support (both clouds in W), best first."""
        previous = torch.get_num_threads()
        torch.set_num_threads(self.threads)
        try:
            return self._sample(object_points, support_points, num_samples, threshold, seed)
        finally:
            torch.set_num_threads(previous)

    @torch.no_grad()
    def _sample(self, object_points, support_points, num_samples: int, threshold: float,
                seed: int) -> PlacementSamples:
        obj, sup = check_clouds(object_points, support_points)
        if num_samples < 1:
            raise InputError(f"num_samples must be positive, got {num_samples}")
        rng = np.random.default_rng(seed)
        generator = torch.Generator().manual_seed(seed)
        timings = {}
        start = time.perf_counter()
        c_o, c_s = cloud_centre(obj), cloud_centre(sup)
        pc = self.proposal.config
        as_tensor = lambda a: torch.from_numpy(np.asarray(a, dtype=np.float32))
        obj_g = resample(obj, pc.num_points, rng) - c_o
        sup_g = as_tensor(resample(sup, pc.num_points, rng) - c_s).unsqueeze(0)
        turns = input_turns(obj_g, self.input_turns)  # (K, 4, 4) about the centred cloud's origin
        counts = np.full(len(turns), num_samples // len(turns))
        counts[: num_samples % len(turns)] += 1
        turns, counts = turns[counts > 0], counts[counts > 0]
        turned = [obj_g @ turn[:3, :3].T for turn in turns]
        c_t = [cloud_centre(points) for points in turned]
        # The support is encoded once and the turned object clouds together, then each turn decoded
        # with its own noise (drawn in turn order, as one call per turn would draw it).
        f_o = self.proposal.object_encoder(as_tensor(np.stack([p - c for p, c in zip(turned, c_t)])))
        f_s = self.proposal.support_encoder(sup_g)
        T_parts = []
        for k, (turn, count) in enumerate(zip(turns, counts)):
            noise = torch.randn(1, int(count), pc.noise_dim, generator=generator)
            noise[:, 0] = 0.0  # each turn's first proposal is the generator's mode (z = 0)
            T_net = self.proposal.decode(f_o[k:k + 1], f_s, noise)[0].double()
            T_parts.append(T_net @ torch.from_numpy(translation(-c_t[k]) @ turn))
        T = torch.cat(T_parts).float()
        timings["proposal"] = time.perf_counter() - start
        return self._judged(obj, sup, c_o, c_s, T, threshold, rng, generator, timings)

    def refine(self, object_points, support_points, poses, threshold: float = 0.8,
               seed: int = 0) -> PlacementSamples:
        """Candidate placements from elsewhere (`poses` (K, 4, 4) in W, as `sample` returns them:
        poses[k] @ p places an observed object point p) scored by the classifier and refined by CEM,
        best first."""
        previous = torch.get_num_threads()
        torch.set_num_threads(self.threads)
        try:
            obj, sup = check_clouds(object_points, support_points)
            poses = check_poses(poses)
            c_o, c_s = cloud_centre(obj), cloud_centre(sup)
            T = torch.from_numpy(translation(-c_s)[None] @ poses @ translation(c_o)[None]).float()
            return self._judged(obj, sup, c_o, c_s, T, threshold, np.random.default_rng(seed),
                                torch.Generator().manual_seed(seed), {})
        finally:
            torch.set_num_threads(previous)

    def score(self, object_points, support_points, poses, seed: int = 0) -> np.ndarray:
        """The classifier's score (with the clearance check) of each pose as it is (`poses` (K, 4, 4)
        in W, as `refine` takes them), not refined: for placements made elsewhere and moved since
        (settled into contact, turned), judged where they will be."""
        previous = torch.get_num_threads()
        torch.set_num_threads(self.threads)
        try:
            obj, sup = check_clouds(object_points, support_points)
            poses = check_poses(poses)
            c_o, c_s = cloud_centre(obj), cloud_centre(sup)
            T = torch.from_numpy(translation(-c_s)[None] @ poses @ translation(c_o)[None]).float()
            with torch.no_grad():
                score, _ = self._scorer(obj, sup, c_o, c_s, np.random.default_rng(seed))
                return score(T).double().numpy()
        finally:
            torch.set_num_threads(previous)

    def _scorer(self, obj, sup, c_o, c_s, rng):
        """The score of poses T (K, 4, 4) between the clouds centred at c_o and c_s (a torch function), and
        the object cloud it classifies (resampled, centred)."""
        cc = self.classifier.config
        obj_c = torch.from_numpy(np.asarray(resample(obj, cc.num_object_points, rng) - c_o, dtype=np.float32))
        sup_c = torch.from_numpy(np.asarray(resample(sup, cc.num_support_points, rng) - c_s, dtype=np.float32))

        max_depth = self.clearance.max_depth_m
        if max_depth is not None:
            obj_h = torch.from_numpy(np.asarray(obj - c_o, dtype=np.float32))
            heightmap = SupportHeightmap(torch.from_numpy(np.asarray(sup - c_s, dtype=np.float32)),
                                         self.clearance.cell_m)

        def score(poses: torch.Tensor) -> torch.Tensor:
            n = poses.shape[0]
            xyz, mask = classifier_input(obj_c.expand(n, -1, -1), sup_c.expand(n, -1, -1), poses)
            s = self.classifier.score(xyz, mask)
            if max_depth is None:
                return s
            clear = heightmap.depth(transform_points(poses, obj_h.expand(n, -1, -1))) <= max_depth
            return torch.where(clear, s, torch.zeros_like(s))

        return score, obj_c

    @torch.no_grad()
    def _judged(self, obj, sup, c_o, c_s, T: torch.Tensor, threshold: float, rng, generator,
                timings: dict) -> PlacementSamples:
        """Poses T (K, 4, 4) between the clouds centred at c_o and c_s, classified and refined by CEM."""
        start = time.perf_counter()
        score, obj_c = self._scorer(obj, sup, c_o, c_s, rng)
        scores = score(T)
        timings["classify"] = time.perf_counter() - start
        start = time.perf_counter()
        centres = transform_points(T, obj_c.unsqueeze(0).expand(len(T), -1, -1)).mean(dim=1)
        T, scores = cem_refine(score, T, scores, centres, self.cem, generator)
        timings["cem"] = time.perf_counter() - start
        all_T = translation(c_s)[None] @ T.double().numpy() @ translation(-c_o)[None]
        return keep(all_T, scores.double().numpy(), threshold, timings)
