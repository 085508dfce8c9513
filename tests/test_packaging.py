"""`pip install .` (a wheel, not an editable install): the package finds its data through
importlib.resources, its cache outside the source tree, and its CLI plans from the shipped scenes."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    """The project built as a wheel from a copy of its sources and unpacked into a fresh folder
    (what `pip install --no-deps` puts in site-packages); dependencies come from this venv."""
    work = tmp_path_factory.mktemp("wheel")
    source = work / "source"
    source.mkdir()
    for name in ("pyproject.toml", "README.md", "LICENSE"):
        shutil.copy(ROOT / name, source / name)
    shutil.copytree(ROOT / "regrasp_tamp", source / "regrasp_tamp", ignore=shutil.ignore_patterns("__pycache__"))
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", str(source),
                    "-w", str(work / "dist")], check=True, capture_output=True, timeout=300)
    (wheel,) = (work / "dist").glob("regrasp_tamp-*.whl")
    site = work / "site"
    with zipfile.ZipFile(wheel) as archive:
        archive.extractall(site)
    return site


def _run(site: Path, cwd: Path, *args: str) -> subprocess.CompletedProcess:
    """`python *args` in `cwd` (outside the checkout) with the unpacked wheel first on the path and a
    fresh user cache folder."""
    env = {**os.environ, "PYTHONPATH": str(site), "XDG_CACHE_HOME": str(cwd / "xdg")}
    env.pop("REGRASP_TAMP_CACHE", None)
    return subprocess.run([sys.executable, *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=300)


def test_the_wheel_carries_its_data_and_keeps_its_cache_outside(installed, tmp_path):
    probe = _run(installed, tmp_path, "-c", """
import json, regrasp_tamp
from regrasp_tamp import paths
from regrasp_tamp.placement.sampler import MODELS_DIR
print(json.dumps({"package": regrasp_tamp.__file__, "repo": str(paths.REPO_ROOT), "cache": str(paths.cache_dir()),
                  "sdf": sorted(p.name for p in paths.SDF_DIR.iterdir()),
                  "scenes": sorted(p.name for p in paths.SCENES_DIR.glob("*.yaml")),
                  "bench": len(list(paths.BENCH_SCENES_DIR.glob("bench_*.yaml"))),
                  "weights": sorted(p.name for p in MODELS_DIR.glob("*.pt"))}))
""")
    assert probe.returncode == 0, probe.stderr
    found = json.loads(probe.stdout)
    assert Path(found["package"]).is_relative_to(installed)  # the wheel's copy, not this checkout
    assert found["repo"] == "None"
    assert found["cache"] == str(tmp_path / "xdg" / "regrasp_tamp")
    assert found["sdf"] == ["gripper.sdf", "package.xml", "table.sdf"]
    assert found["scenes"] == ["tabletop.yaml", "teaser.yaml"]
    assert found["bench"] == 30
    assert found["weights"] == ["classifier.pt", "classifier_base.pt", "proposal.pt"]


def test_the_installed_cli_loads_a_shipped_scene_by_name(installed, tmp_path):
    done = _run(installed, tmp_path, "-m", "regrasp_tamp.cli", "scene", "teaser", "--json", "-")
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    assert summary["scene"] == "teaser" and summary["target"] == "spoon"
    assert (tmp_path / "xdg" / "regrasp_tamp" / "assets-v1").is_dir()  # the generated library, outside the package
