"""One placement check on either engine, by asset name (`regrasp check-placement`)."""

from __future__ import annotations

import numpy as np

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.errors import InputError
from regrasp_tamp.physics.bullet import bullet_oracle
from regrasp_tamp.physics.protocol import GROUND, NOMINAL, Dynamics, StabilityResult

__all__ = ["check_placement"]


def check_placement(object_name: str, support_name: str, X_SO: np.ndarray, *, engine: str = "bullet",
                    dynamics: Dynamics = NOMINAL) -> StabilityResult:
    """Run the oracle on one pose of `object_name` in the frame of `support_name` (or "ground")."""
    X_SO = np.asarray(X_SO, dtype=float)
    if X_SO.shape != (4, 4) or not np.all(np.isfinite(X_SO)):
        raise InputError(f"pose must be a finite 4x4 transform, got shape {X_SO.shape}")
    obj = get_asset(object_name)
    support = None if support_name == GROUND else get_asset(support_name)
    if engine == "bullet":
        return bullet_oracle().check(obj, support, X_SO, dynamics)
    if engine == "drake":
        from regrasp_tamp.physics.drake import drake_oracle  # Drake loads only when asked for

        return drake_oracle().check(obj, support, X_SO, dynamics)
    raise InputError(f"unknown engine '{engine}' (use bullet or drake)")
