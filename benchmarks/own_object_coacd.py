"""coacd on a user's meshes: `assets.user.COACD` against coacd's defaults, and the cached second load.

    .venv/bin/python benchmarks/own_object_coacd.py

Meshes: examples/mallet.stl, and watertight unions of three library assets' parts and a torus (the
shapes a user is likely to bring: a mug, a bowl, a ring). Prints one row per mesh and setting.
"""

import dataclasses
import sys
import tempfile
import time
from pathlib import Path

import coacd
import trimesh

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from regrasp_tamp.assets.library import get_asset  # noqa: E402
from regrasp_tamp.assets.user import COACD  # noqa: E402
from regrasp_tamp.paths import REPO_ROOT  # noqa: E402

coacd.set_log_level("error")
meshes = {"mallet.stl": trimesh.load(REPO_ROOT / "examples" / "mallet.stl", force="mesh"),
          "torus": trimesh.creation.torus(0.04, 0.012)}
for name in ("mug_08", "bowl_00"):
    meshes[name] = trimesh.boolean.union([p.mesh for p in get_asset(name).parts])
print("| mesh | faces | settings | parts | seconds | parts' volume / mesh volume |")
print("|---|---|---|---|---|---|")
for name, mesh in meshes.items():
    for label, kwargs in (("COACD", dataclasses.asdict(COACD)), ("coacd defaults", {"seed": 0})):
        start = time.perf_counter()
        parts = coacd.run_coacd(coacd.Mesh(mesh.vertices, mesh.faces), **kwargs)
        seconds = time.perf_counter() - start
        volume = sum(trimesh.convex.convex_hull(v).volume for v, _ in parts)
        print(f"| {name} | {len(mesh.faces)} | {label} | {len(parts)} | {seconds:.2f} | {volume / mesh.volume:.2f} |")

with tempfile.TemporaryDirectory() as cache:
    import os

    os.environ["REGRASP_TAMP_CACHE"] = cache
    from regrasp_tamp.assets import library
    from regrasp_tamp.assets.user import scene_asset
    from regrasp_tamp.scene import Scene

    obj = Scene.from_yaml(REPO_ROOT / "examples" / "mallet.yaml").object("mallet")
    for attempt in ("first load (decompose, write)", "second load (cache)"):
        library._REGISTERED.clear()
        start = time.perf_counter()
        scene_asset(obj)
        print(f"mallet, {attempt}: {time.perf_counter() - start:.3f} s")
