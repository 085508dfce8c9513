"""Where the project's files live: the committed sdf/ folder and the generated cache."""

from __future__ import annotations

import os
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]
SDF_DIR = REPO_ROOT / "sdf"
SCENES_DIR = REPO_ROOT / "scenes"
MODELS_DIR = REPO_ROOT / "models"

SDF_PACKAGE = "regrasp_tamp"
CACHE_PACKAGE = "regrasp_tamp_cache"


def cache_dir() -> Path:
    """Root of generated files (converted meshes, asset SDFs); `REGRASP_TAMP_CACHE` overrides."""
    path = Path(os.environ.get("REGRASP_TAMP_CACHE", REPO_ROOT / ".cache"))
    path.mkdir(parents=True, exist_ok=True)
    return path
