"""Where the project's files live: the package's own data (`regrasp_tamp/resources/`: station SDFs,
example and benchmark scenes) and the folder of generated files (the cache).

The data are reached through `importlib.resources`, so they are found the same way in a source
checkout, an editable install and a wheel (`pip install .`). The cache is `.cache/` at the root of a
source checkout and the user's cache folder (`$XDG_CACHE_HOME/regrasp_tamp`, default
`~/.cache/regrasp_tamp`) for an installed package; `REGRASP_TAMP_CACHE` overrides both.
"""

from __future__ import annotations

import os
from importlib.resources import files
from pathlib import Path

RESOURCES_DIR = Path(str(files("regrasp_tamp") / "resources"))
SDF_DIR = RESOURCES_DIR / "sdf"
SCENES_DIR = RESOURCES_DIR / "scenes"
BENCH_SCENES_DIR = SCENES_DIR / "benchmark"

# The root of a source checkout (the package beside the project's pyproject.toml; the notebooks,
# examples/ and benchmarks/ live there), or None for an installed package.
_ROOT = Path(__file__).resolve().parents[1]
REPO_ROOT = _ROOT if (_ROOT / "pyproject.toml").is_file() else None

SDF_PACKAGE = "regrasp_tamp"
CACHE_PACKAGE = "regrasp_tamp_cache"


def cache_dir() -> Path:
    """Root of generated files (converted meshes, asset SDFs; module doc); `REGRASP_TAMP_CACHE` overrides."""
    if "REGRASP_TAMP_CACHE" in os.environ:
        path = Path(os.environ["REGRASP_TAMP_CACHE"])
    elif REPO_ROOT is not None:
        path = REPO_ROOT / ".cache"
    else:
        path = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "regrasp_tamp"
    path.mkdir(parents=True, exist_ok=True)
    return path
