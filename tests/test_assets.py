"""The object and support library: size, categories, split by instance, determinism, CLI."""

import json
from collections import Counter

import numpy as np

from regrasp_tamp.assets import asset_library
from regrasp_tamp.assets.library import _generate
from regrasp_tamp.cli import main

PAPER_OBJECTS = {"spoon", "fork", "hammer", "wrench", "spatula", "corkscrew"}
PAPER_SUPPORTS = {"mug", "box", "bowl"}


def test_library_size_and_categories():
    library = asset_library().values()
    kinds = Counter(a.kind for a in library)
    assert kinds["object"] >= 50 and kinds["support"] >= 30
    assert PAPER_OBJECTS <= {a.category for a in library if a.kind == "object"}
    assert PAPER_SUPPORTS <= {a.category for a in library if a.kind == "support"}


def test_split_is_by_instance_and_every_category_has_both():
    library = asset_library().values()
    for category in {a.category for a in library}:
        splits = Counter(a.split for a in library if a.category == category)
        assert splits["train"] > 0 and splits["test"] > 0, category
    names = [a.name for a in library]
    assert len(names) == len(set(names))


def test_generation_is_deterministic_and_instances_differ():
    a = _generate("spoon", "object", 3, 7)
    b = _generate("spoon", "object", 3, 7)
    np.testing.assert_array_equal(a.mesh.vertices, b.mesh.vertices)
    c = _generate("spoon", "object", 4, 7)
    assert a.extents_m != c.extents_m


def test_realistic_masses_and_frame_convention():
    for asset in asset_library().values():
        assert 0.01 < asset.mass_kg < 1.5, asset.name
        lo, hi = asset.mesh.bounds
        assert abs(lo[2]) < 1e-9, asset.name  # resting on z = 0
        np.testing.assert_allclose((lo[:2] + hi[:2]) / 2, 0.0, atol=1e-9)
        assert np.all(np.linalg.eigvalsh(asset.I_SScm_O) > 0), asset.name


def test_assets_cli_json(capsys):
    assert main(["assets", "--json", "-"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert len(rows) == len(asset_library())
    assert set(rows[0]) == {"name", "category", "kind", "split", "mass_kg", "extents_m"}
    assert {r["kind"] for r in rows} == {"object", "support"}
    assert {r["split"] for r in rows} == {"train", "test"}
