"""The two networks of the learned placement sampler (paper, Section 4.2), scaled for a CPU.

Coordinates: both clouds are centred by their own (x mean, y mean, z min); a pose maps centred
object points into the centred support frame (z up, gravity along -z).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import torch
from torch import nn

from regrasp_tamp.placement.geometry import pose_6d_to_matrix, transform_points
from regrasp_tamp.placement.pointnet2 import FeaturePropagation, PointNet2Encoder, SetAbstraction, SharedMLP


def _encoder_levels(centroids, radii, neighbours, widths) -> list[dict]:
    levels = [{"centroids": c, "radii": [r], "neighbours": [k], "mlps": [w]}
              for c, r, k, w in zip(centroids, radii, neighbours, widths[:-1])]
    return levels + [{"centroids": None, "mlps": [widths[-1]]}]


@dataclass(frozen=True)
class ProposalConfig:
    """Generator sizes. The paper's: SA 512/128 centroids, MSG radii up to 0.8 m, 16-128 neighbours,
    widths up to 512 (0.93 M parameters); scaled here to train on a 2-core CPU."""

    num_points: int = 512
    centroids: tuple[int, ...] = (128, 32)
    radii: tuple[float, ...] = (0.04, 0.10)
    neighbours: tuple[int, ...] = (16, 16)
    widths: tuple[tuple[int, ...], ...] = ((32, 32, 64), (64, 64, 128), (128, 256))
    feature: int = 128
    noise_dim: int = 3
    noise_feature: int = 64
    head: tuple[int, ...] = (128, 64, 32)


class ProposalNet(nn.Module):
    """Object cloud + support cloud + Gaussian noise z -> a 6-DoF placement pose per z."""

    def __init__(self, config: ProposalConfig = ProposalConfig()):
        super().__init__()
        self.config = config
        levels = _encoder_levels(config.centroids, config.radii, config.neighbours, config.widths)
        self.object_encoder = PointNet2Encoder(levels, out_channels=config.feature)
        self.support_encoder = PointNet2Encoder(levels, out_channels=config.feature)
        self.noise_mlp = nn.Sequential(nn.Linear(config.noise_dim, 32), nn.ReLU(inplace=True),
                                       nn.Linear(32, config.noise_feature), nn.ReLU(inplace=True))
        dims = [2 * config.feature + config.noise_feature, *config.head]
        layers: list[nn.Module] = []
        for a, b in zip(dims[:-1], dims[1:]):
            layers += [nn.Linear(a, b), nn.ReLU(inplace=True)]
        self.head = nn.Sequential(*layers, nn.Linear(dims[-1], 6))

    def forward(self, object_xyz: torch.Tensor, support_xyz: torch.Tensor, noise: torch.Tensor) -> torch.Tensor:
        """object (B, N, 3), support (B, M, 3), noise (B, R, noise_dim) -> poses (B, R, 4, 4)."""
        return self.decode(self.object_encoder(object_xyz), self.support_encoder(support_xyz), noise)

    def decode(self, object_feature: torch.Tensor, support_feature: torch.Tensor, noise: torch.Tensor) -> torch.Tensor:
        """Encoded clouds (B, feature) each and noise (B, R, noise_dim) -> poses (B, R, 4, 4)."""
        f = torch.cat([object_feature, support_feature], dim=-1)
        R = noise.shape[1]
        joint = torch.cat([f.unsqueeze(1).expand(-1, R, -1), self.noise_mlp(noise)], dim=-1)
        return pose_6d_to_matrix(self.head(joint))


def pose_set_distances(T_a: torch.Tensor, T_b: torch.Tensor, points: torch.Tensor) -> torch.Tensor:
    """(B, A, B') mean squared distance between the object points moved by each pair of poses."""
    pa = transform_points(T_a, points.unsqueeze(1))  # (B, A, P, 3)
    pb = transform_points(T_b, points.unsqueeze(1))  # (B, B', P, 3)
    return ((pa.unsqueeze(2) - pb.unsqueeze(1)) ** 2).sum(-1).mean(-1)


def matching_loss(T_pred: torch.Tensor, T_true: torch.Tensor, points: torch.Tensor) -> torch.Tensor:
    """The paper's Eq. 1: mean over predictions of the nearest ground truth plus mean over ground
    truths of the nearest prediction (equal weights), averaged over the batch."""
    D = pose_set_distances(T_pred, T_true, points)
    return (D.min(dim=2).values.mean(dim=1) + D.min(dim=1).values.mean(dim=1)).mean()


@dataclass(frozen=True)
class ClassifierConfig:
    """Joint classifier sizes. The paper's: 1024 + 1024 points, SA 512/128/64/16 centroids,
    4 FP levels (2.2 M parameters); scaled here so that scoring stays cheap on a CPU."""

    num_object_points: int = 256
    num_support_points: int = 256
    centroids: tuple[int, ...] = (64, 16)
    radii: tuple[float, ...] = (0.03, 0.08)
    neighbours: tuple[int, ...] = (16, 16)
    widths: tuple[tuple[int, ...], ...] = ((32, 32, 64), (64, 64, 128), (128, 256))
    fp_widths: tuple[tuple[int, ...], ...] = ((128,), (64,), (64,))
    loss_weights: dict = field(default_factory=lambda: {"stable": 1.0, "offset": 10.0, "contact": 1.0,
                                                        "variance": 2.0})


class StabilityClassifier(nn.Module):
    """(2N, 3 + 1) transformed object + support points with a mask channel -> stable logit,
    contact logit, and per-point offsets to the nearest object-support contact point."""

    def __init__(self, config: ClassifierConfig = ClassifierConfig()):
        super().__init__()
        self.config = config
        c = config
        self.sa = nn.ModuleList()
        channels, skip = 1, [1]
        for n, r, k, w in zip(c.centroids, c.radii, c.neighbours, c.widths[:-1]):
            self.sa.append(SetAbstraction(n, [r], [k], channels, [w]))
            channels = w[-1]
            skip.append(channels)
        self.sa.append(SetAbstraction(None, [0.0], [0], channels, [c.widths[-1]]))
        channels = c.widths[-1][-1]
        self.global_channels = channels
        self.fp = nn.ModuleList()
        for level, width in enumerate(c.fp_widths):
            self.fp.append(FeaturePropagation(channels + skip[-1 - level], width))
            channels = width[-1]
        self.stable_head = nn.Sequential(nn.Linear(self.global_channels, 64), nn.ReLU(inplace=True), nn.Linear(64, 1))
        self.contact_head = nn.Sequential(nn.Linear(self.global_channels, 64), nn.ReLU(inplace=True),
                                          nn.Linear(64, 1))
        self.offset_head = nn.Sequential(SharedMLP([channels, 64]), nn.Linear(64, 3))

    def forward(self, xyz: torch.Tensor, mask: torch.Tensor, offsets: bool = True) -> dict[str, torch.Tensor]:
        """`offsets=False` skips the feature-propagation decoder (scoring needs only the global heads)."""
        levels = [(xyz, mask)]
        for sa in self.sa:
            levels.append(sa(*levels[-1]))
        g = levels[-1][1]
        out = {"stable": self.stable_head(g.squeeze(1)).squeeze(-1),
               "contact": self.contact_head(g.squeeze(1)).squeeze(-1)}
        if offsets:
            features = g
            for i, fp in enumerate(self.fp):
                fine_xyz, fine_features = levels[-2 - i]
                features = fp(fine_xyz, levels[-1 - i][0], fine_features, features)
            out["offsets"] = self.offset_head(features)
        return out

    @torch.no_grad()
    def score(self, xyz: torch.Tensor, mask: torch.Tensor, batch: int = 32) -> torch.Tensor:
        """Stability probabilities (B,), in chunks; call in eval mode. Chunks of 32 keep the grouped
        features in cache: 128 is ~20 % slower on this CPU."""
        return torch.cat([torch.sigmoid(self(xyz[i:i + batch], mask[i:i + batch], offsets=False)["stable"])
                          for i in range(0, len(xyz), batch)])


def classifier_input(object_xyz: torch.Tensor, support_xyz: torch.Tensor, T: torch.Tensor):
    """Transformed object points (B, N, 3) by T (B, 4, 4) stacked with support points (B, M, 3),
    and the mask channel (object 1, support 0)."""
    moved = transform_points(T, object_xyz)
    xyz = torch.cat([moved, support_xyz], dim=1)
    mask = torch.cat([torch.ones_like(moved[..., :1]), torch.zeros_like(support_xyz[..., :1])], dim=1)
    return xyz, mask


def classifier_loss(out: dict[str, torch.Tensor], stable: torch.Tensor, contact: torch.Tensor, xyz: torch.Tensor,
                    target_points: torch.Tensor, group: torch.Tensor, weights: dict) -> dict[str, torch.Tensor]:
    """L_C = L_stable + l1 L_offset + l2 L_contact + l3 L_variance.

    target_points (B, N, 3): each point's nearest ground-truth contact; group (B, N): its index
    (-1 where the sample has no contacts, which masks the offset and variance terms)."""
    bce = nn.functional.binary_cross_entropy_with_logits
    l_stable = bce(out["stable"], stable.float())
    l_contact = bce(out["contact"], contact.float())
    valid = group >= 0
    predicted = xyz + out["offsets"]
    if valid.any():
        l_offset = nn.functional.smooth_l1_loss(predicted[valid], target_points[valid], beta=0.01)
        # Variance of the predicted points that share a ground-truth contact.
        B, N = group.shape
        flat_group = (group + torch.arange(B, device=group.device).unsqueeze(1) * (group.max() + 1))[valid]
        pts = predicted[valid]
        num = int(flat_group.max()) + 1
        ones = torch.ones_like(flat_group, dtype=pts.dtype)
        count = torch.zeros(num, device=pts.device).index_add_(0, flat_group, ones).clamp_min(1)
        mean = torch.zeros(num, 3, device=pts.device).index_add_(0, flat_group, pts) / count.unsqueeze(-1)
        l_variance = ((pts - mean[flat_group]) ** 2).sum(-1).mean()
    else:
        l_offset = l_variance = predicted.sum() * 0.0
    total = (weights["stable"] * l_stable + weights["offset"] * l_offset + weights["contact"] * l_contact
             + weights["variance"] * l_variance)
    return {"total": total, "stable": l_stable, "contact": l_contact, "offset": l_offset, "variance": l_variance}


def config_dict(config) -> dict:
    return asdict(config)
