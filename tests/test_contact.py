"""Settling placements into contact (regrasp_tamp.manip.contact)."""

import numpy as np
import pytest
import trimesh

from regrasp_tamp.assets.library import asset_library, get_asset
from regrasp_tamp.manip.contact import Polytope, ray_hits, settle, vertical_clearance


def _first(prefix: str):
    return get_asset(next(name for name in sorted(asset_library()) if name.startswith(prefix)))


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
    lowest = spoon.mesh.vertices[:, 2].min()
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
    top = bowl.mesh.vertices[:, 2].max()
    X = settle(spoon, _at(top + 0.01), [(bowl, X_WB)], 0.0, gap_m=0.002, max_shift_m=0.2)
    assert X is not None
    gap, depth = vertical_clearance(spoon, X, [(bowl, X_WB)], 0.0)
    assert depth == 0.0 and gap == pytest.approx(0.002, abs=1e-6)
    lowest = (spoon.mesh.vertices + X[:3, 3])[:, 2].min()
    assert lowest > 0.002 + 1e-4  # held up by the bowl, not lying on the table under it


def test_settle_refuses_long_drops_and_empty_space():
    spoon = _first("spoon")
    assert settle(spoon, _at(0.3), [], 0.0, max_shift_m=0.03) is None
    assert settle(spoon, _at(0.3), [], None) is None  # nothing below at all


def test_clearance_over_all_parts_at_once_matches_casting_part_by_part():
    """`vertical_clearance` casts every (vertex, nearby part) pair in one pass; the same gap and depth
    come from `ray_hits` of every vertex through every part, one part at a time."""
    from regrasp_tamp.manip.contact import model_polytopes

    spoon, bowl = _first("spoon"), _first("bowl")
    X_WB = _at(0.0)
    rng = np.random.default_rng(3)
    for k in range(12):
        X = _at(rng.uniform(0.0, 0.06), x=0.4 + rng.uniform(-0.04, 0.04))
        X[:3, :3] = trimesh.transformations.euler_matrix(*rng.uniform(-0.4, 0.4, 3))[:3, :3]
        gap, depth = vertical_clearance(spoon, X, [(bowl, X_WB)], None)

        def posed(name, X_WO):
            R, p = X_WO[:3, :3], X_WO[:3, 3]
            return [Polytope(P.normals @ R.T, P.offsets + P.normals @ R.T @ p, P.vertices @ R.T + p)
                    for P in model_polytopes(name)]

        free, stuck = np.inf, 0.0
        for points, u, polys in ((np.concatenate([P.vertices for P in posed(spoon, X)]), np.array([0, 0, -1.0]),
                                  posed(bowl, X_WB)),
                                 (np.concatenate([P.vertices for P in posed(bowl, X_WB)]), np.array([0, 0, 1.0]),
                                  posed(spoon, X))):
            for poly in polys:
                t_in, t_out = ray_hits(points, u, poly)
                hit = t_in <= t_out
                if np.any(hit & (t_in >= 0)):
                    free = min(free, t_in[hit & (t_in >= 0)].min())
                if np.any(hit & (t_in < 0) & (t_out > 0)):
                    stuck = max(stuck, (-t_in[hit & (t_in < 0) & (t_out > 0)]).max())
        assert gap == pytest.approx(free, abs=1e-9) and depth == pytest.approx(stuck, abs=1e-9), k


def test_settling_many_poses_in_one_pass_gives_each_ones_own_settle():
    """`settle_all` casts the poses together (in chunks); each result is `settle` of that pose alone,
    bit for bit, the poses it cannot settle (None) included."""
    from regrasp_tamp.manip.contact import settle_all

    spoon, bowl = _first("spoon"), _first("bowl")
    others = [(bowl, _at(0.0))]
    rng = np.random.default_rng(5)
    poses = []
    for _ in range(40):
        X = _at(rng.uniform(0.0, 0.15), x=0.4 + rng.uniform(-0.08, 0.08))
        X[:3, :3] = trimesh.transformations.euler_matrix(*rng.uniform(-np.pi, np.pi, 3))[:3, :3]
        poses.append(X)
    together = settle_all(spoon, poses, others, 0.0, max_shift_m=0.1, max_points=1000)  # several chunks
    alone = [settle(spoon, X, others, 0.0, max_shift_m=0.1) for X in poses]
    assert sum(X is None for X in alone) not in (0, len(poses))  # both outcomes are tested
    for a, b in zip(together, alone):
        assert (a is None and b is None) or np.array_equal(a, b)
