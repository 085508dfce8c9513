"""A geometric check the classifier is poor at: does a placed object sink into the observed support?

The support's cloud, seen from above, is rasterised into a heightmap of its top surface (the highest
observed point per cell, dilated to the neighbouring cells). A placed object point lower than that
surface in its column is inside the support, or under an overhang (a mug's handle), where nothing
rests anyway. Columns the cameras did not see constrain nothing, so a partial view never rejects a
pose for what it does not show. Stray points far outside the bulk of the cloud are left out of the
heightmap, and its size is bounded (`MAX_CELLS`), so no input makes it allocate more than ~16 MB.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from regrasp_tamp.errors import CloudError

OUTLIER_MARGIN_M = 0.05  # points this far outside the 1-99 % box of the cloud's xy are stray
MAX_CELLS = 2048 * 2048


@dataclass(frozen=True)
class ClearanceConfig:
    """`max_depth_m`: the deepest an observed object point may lie below the support's observed top
    surface (None: no check, the paper's sampler); `cell_m`: the heightmap's cell size."""

    max_depth_m: float | None = 0.01
    cell_m: float = 0.0025


class SupportHeightmap:
    """The top surface of support points (M, 3), in the frame they are given in (z up)."""

    def __init__(self, support_points: torch.Tensor, cell_m: float):
        self.cell_m = cell_m
        xy = support_points[:, :2]
        core = torch.quantile(xy.double(), torch.tensor([0.01, 0.99], dtype=torch.float64), dim=0).to(xy.dtype)
        kept = ((xy >= core[0] - OUTLIER_MARGIN_M) & (xy <= core[1] + OUTLIER_MARGIN_M)).all(dim=1)
        support_points = support_points[kept]
        self.lo = support_points[:, :2].min(dim=0).values - cell_m
        ij = self._cells(support_points[:, :2])
        self.shape = (int(ij[:, 0].max()) + 2, int(ij[:, 1].max()) + 2)
        if self.shape[0] * self.shape[1] > MAX_CELLS:
            span = (support_points[:, :2].max(dim=0).values - support_points[:, :2].min(dim=0).values).tolist()
            raise CloudError(f"support cloud: spans {span[0]:.3g} x {span[1]:.3g} units, a heightmap of "
                             f"{cell_m} m cells would need {self.shape[0]} x {self.shape[1]} cells: are the "
                             f"points in metres?")
        flat = torch.full((self.shape[0] * self.shape[1],), -torch.inf, dtype=support_points.dtype)
        flat.scatter_reduce_(0, ij[:, 0] * self.shape[1] + ij[:, 1], support_points[:, 2], reduce="amax")
        grid = flat.reshape(1, 1, *self.shape)
        self.top = torch.nn.functional.max_pool2d(grid, 3, stride=1, padding=1)[0, 0]  # -inf where unseen

    def _cells(self, xy: torch.Tensor) -> torch.Tensor:
        return torch.floor((xy - self.lo) / self.cell_m).long()

    def depth(self, points: torch.Tensor) -> torch.Tensor:
        """The deepest of points (B, N, 3) below the top surface, per batch (B,); -inf where none is
        over a seen cell."""
        ij = self._cells(points[..., :2])
        inside = (ij >= 0).all(dim=-1) & (ij[..., 0] < self.shape[0]) & (ij[..., 1] < self.shape[1])
        top = self.top[ij[..., 0].clamp(0, self.shape[0] - 1), ij[..., 1].clamp(0, self.shape[1] - 1)]
        below = torch.where(inside, top - points[..., 2], torch.full_like(top, -torch.inf))
        return below.amax(dim=-1)
