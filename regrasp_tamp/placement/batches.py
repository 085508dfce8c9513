"""Training batches for the placement networks, drawn from a `PlacementDataset`.

A sample sees the object as it would be observed resting somewhere: its partial view rotated by
one of its stable orientations on the ground (from the dataset's (object, ground) pair) and a
random yaw; the support view gets a random yaw. Both clouds are centred (x mean, y mean, z min),
and every ground-truth pose X_SO becomes the transform between the two centred clouds:
    T = T(-c_S) Yaw_S X_SO R_in^-1 T(c_O).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from regrasp_tamp.placement.data import GROUND, SOURCES, DatasetError, PlacementDataset
from regrasp_tamp.placement.geometry import cloud_centre, resample, translation, yaw_matrix


@dataclass(frozen=True)
class Augmentation:
    point_noise_m: float = 0.003
    yaw: bool = True
    resting_orientations: bool = True
    num_views_used: int = 4  # training: any of the 4 views; the paper tests on views 0 and 1


@dataclass(frozen=True)
class Frames:
    """One sample's centred clouds and the map from a dataset pose X_SO to a centred pose."""

    object_xyz: np.ndarray
    support_xyz: np.ndarray
    left: np.ndarray  # T(-c_S) Yaw_S
    right: np.ndarray  # R_in^-1 T(c_O)

    def centred(self, X_SO: np.ndarray) -> np.ndarray:
        return self.left @ X_SO @ self.right


class BatchMaker:
    def __init__(self, dataset: PlacementDataset, seed: int = 0, augmentation: Augmentation = Augmentation()):
        self.rng = np.random.default_rng(seed)
        self.aug = augmentation
        self.refresh(dataset)

    def refresh(self, dataset: PlacementDataset) -> None:
        """Use `dataset` (e.g. the same folder re-read while its generation goes on)."""
        self.dataset = dataset
        self.pairs = [k for k in dataset.pairs if dataset.manifest["pairs"][k]["counts"]["stable"] > 0]
        if not self.pairs:
            raise DatasetError(f"{dataset.root}: no pair has a stable pose")
        self._resting: dict[str, np.ndarray] = {}

    def resting_rotations(self, name: str) -> np.ndarray:
        """(K, 4, 4) orientations (no translation) in which `name` rests stably on the ground."""
        if name not in self._resting:
            key = f"{name}__{GROUND}"
            rotations = np.eye(4)[None]
            if key in self.dataset.manifest["pairs"]:
                pair = self.dataset.pair(key)
                X = pair.X_SO[pair.stable]
                if len(X):
                    rotations = np.repeat(np.eye(4)[None], len(X), axis=0)
                    rotations[:, :3, :3] = X[:, :3, :3]
            self._resting[name] = rotations
        return self._resting[name]

    def frames(self, object_name: str, support_name: str, num_object_points: int, num_support_points: int,
               view: tuple[int, int] | None = None) -> Frames:
        rng, aug = self.rng, self.aug
        views_o, views_s = self.dataset.views(object_name), self.dataset.views(support_name)
        vo, vs = view if view is not None else rng.integers(aug.num_views_used, size=2)
        R_in = np.eye(4)
        if aug.resting_orientations and object_name != GROUND:
            rotations = self.resting_rotations(object_name)
            R_in = rotations[rng.integers(len(rotations))]
        if aug.yaw:
            R_in = yaw_matrix(rng.uniform(0, 2 * np.pi)) @ R_in
        Yaw_S = yaw_matrix(rng.uniform(0, 2 * np.pi)) if aug.yaw else np.eye(4)
        p_o = resample(views_o[vo], num_object_points, rng) @ R_in[:3, :3].T
        p_s = resample(views_s[vs], num_support_points, rng) @ Yaw_S[:3, :3].T
        if aug.point_noise_m > 0:
            p_o = p_o + rng.normal(0, aug.point_noise_m, p_o.shape)
            p_s = p_s + rng.normal(0, aug.point_noise_m, p_s.shape)
        c_o, c_s = cloud_centre(p_o), cloud_centre(p_s)
        return Frames((p_o - c_o).astype(np.float32), (p_s - c_s).astype(np.float32),
                      translation(-c_s) @ Yaw_S, np.linalg.inv(R_in) @ translation(c_o))

    def generator_batch(self, batch: int, num_points: int, num_truth: int = 64, loss_points: int = 128):
        """Object and support clouds (B, N, 3), ground-truth centred stable poses (B, G, 4, 4) drawn
        with replacement, and object points (B, P, 3) for the matching loss."""
        objs, sups, truths, pts = [], [], [], []
        for key in self.rng.choice(self.pairs, batch):
            pair = self.dataset.pair(key)
            f = self.frames(pair.object_name, pair.support_name, num_points, num_points)
            stable = pair.X_SO[pair.stable]
            chosen = stable[self.rng.integers(len(stable), size=num_truth)]
            truths.append(np.array([f.centred(X) for X in chosen]))
            objs.append(f.object_xyz)
            sups.append(f.support_xyz)
            pts.append(f.object_xyz[self.rng.choice(num_points, loss_points, replace=False)])
        as_tensor = lambda a: torch.from_numpy(np.asarray(a, dtype=np.float32))
        return as_tensor(objs), as_tensor(sups), as_tensor(truths), as_tensor(pts)

    def draw(self, want_stable: bool, from_mined: bool):
        """A random (pair, pose index) with the wanted label, among the mined poses or among the
        others (any pose of the label when 20 pairs drawn have none of it)."""
        mined = SOURCES.index("mined")
        for _ in range(20):
            pair = self.dataset.pair(self.rng.choice(self.pairs))
            wanted = pair.stable == want_stable
            candidates = np.flatnonzero(wanted & ((pair.source == mined) == from_mined))
            if len(candidates):
                break
        else:
            candidates = np.flatnonzero(wanted)
        return pair, int(candidates[self.rng.integers(len(candidates))])

    def classifier_batch(self, batch: int, num_object_points: int, num_support_points: int,
                         touch_m: float = 0.005, max_contacts: int = 200, mined_fraction: float = 0.0):
        """Inputs of the joint classifier and its targets for a batch half stable, half not; about
        `mined_fraction` of the samples are mined poses (source "mined"), the rest the others."""
        from regrasp_tamp.placement.networks import classifier_input

        objs, sups, poses, stable, targets = [], [], [], [], []
        for b in range(batch):
            pair, i = self.draw(b % 2 == 0, mined_fraction > 0 and self.rng.random() < mined_fraction)
            f = self.frames(pair.object_name, pair.support_name, num_object_points, num_support_points)
            objs.append(f.object_xyz)
            sups.append(f.support_xyz)
            poses.append(f.centred(pair.X_SO[i]))
            stable.append(bool(pair.stable[i]))
            contacts = pair.contacts_of(i)[:max_contacts]
            targets.append(contacts @ f.left[:3, :3].T + f.left[:3, 3] if len(contacts) else np.zeros((0, 3)))
        as_tensor = lambda a: torch.from_numpy(np.asarray(a, dtype=np.float32))
        xyz, mask = classifier_input(as_tensor(objs), as_tensor(sups), as_tensor(poses))
        N = xyz.shape[1]
        target_points = torch.zeros_like(xyz)
        group = torch.full((batch, N), -1, dtype=torch.long)
        for b, c in enumerate(targets):
            if len(c):
                d = torch.cdist(xyz[b], as_tensor(c))
                group[b] = d.argmin(dim=1)
                target_points[b] = as_tensor(c)[group[b]]
        moved, support = xyz[:, :num_object_points], xyz[:, num_object_points:]
        contact = torch.cdist(moved, support).amin(dim=(1, 2)) < touch_m
        return xyz, mask, torch.tensor(stable), contact, target_points, group
