"""Settling placements into contact (regrasp_tamp.contact)."""

import numpy as np
import pytest
import trimesh

from regrasp_tamp.assets.library import asset_library, get_asset
from regrasp_tamp.contact import Polytope, ray_hits, settle, vertical_clearance


def _first(prefix: str) -> str:
    return next(name for name in sorted(asset_library()) if name.startswith(prefix))


def _at(z: float, x: float = 0.4) -> np.ndarray:
    X = np.eye(4)
    X[:3, 3] = [x, 0.0, z]
    return X


def test_ray_hits_a_unit_box_exactly():
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    normals = np.asarray(box.face_normals)
    poly = Polytope(normals, np.einsum("ij,ij->i", normals, box.vertices[box.faces[:, 0]]), box.vertices)
    points = np.array([[0.0, 0.0, 2.0], [0.0, 0.0, 0.0], [3.0, 0.0, 2.0]])
    t_in, t_out = ray_hits(points, np.array([0.0, 0.0, -1.0]), poly)
    assert t_in[0] == pytest.approx(1.5) and t_out[0] == pytest.approx(2.5)
    assert t_in[1] == pytest.approx(-0.5) and t_out[1] == pytest.approx(0.5)  # inside
    assert t_in[2] > t_out[2]  # misses


def test_settle_drops_a_floating_object_onto_the_table_and_lifts_a_sunk_one():
    spoon = _first("spoon")
    lowest = get_asset(spoon).mesh.vertices[:, 2].min()
    for z in (0.02 - lowest, -0.01 - lowest):
        X = settle(spoon, _at(z), [], 0.0, gap_m=0.002)
        assert X is not None
        assert X[2, 3] + lowest == pytest.approx(0.002, abs=1e-6)
        assert np.allclose(X[:3, :3], np.eye(3))
        gap, depth = vertical_clearance(spoon, X, [], 0.0)
        assert gap == pytest.approx(0.002, abs=1e-6) and depth == 0.0


def test_settle_rests_on_the_support_not_through_it():
    spoon, bowl = _first("spoon"), _first("bowl")
    X_WB = _at(0.0)
    top = get_asset(bowl).mesh.vertices[:, 2].max()
    X = settle(spoon, _at(top + 0.01), [(bowl, X_WB)], 0.0, gap_m=0.002, max_shift_m=0.2)
    assert X is not None
    gap, depth = vertical_clearance(spoon, X, [(bowl, X_WB)], 0.0)
    assert depth == 0.0 and gap == pytest.approx(0.002, abs=1e-6)
    lowest = (get_asset(spoon).mesh.vertices + X[:3, 3])[:, 2].min()
    assert lowest > 0.002 + 1e-4  # held up by the bowl, not lying on the table under it


def test_settle_refuses_long_drops_and_empty_space():
    spoon = _first("spoon")
    assert settle(spoon, _at(0.3), [], 0.0, max_shift_m=0.03) is None
    assert settle(spoon, _at(0.3), [], None) is None  # nothing below at all
