"""The placement evaluation's protocol (the paper's released `evaluate_poses.py`): diversity,
accuracy averaging, and the analytic baseline landing on its support."""

import numpy as np
import pytest
import trimesh

from regrasp_tamp.learning.placement_eval import (
    AnalyticSampler,
    TopSurface,
    diversity,
    diversity_strict,
    same_pose,
    summarise,
)
from regrasp_tamp.placement.geometry import translation, yaw_matrix


def pose(xyz=(0.0, 0.0, 0.0), yaw_deg=0.0):
    return translation(np.asarray(xyz)) @ yaw_matrix(np.radians(yaw_deg))


def test_two_poses_5cm_apart_in_the_same_orientation_count_twice():
    X = np.stack([pose((0.5, 0.1, 0.05)), pose((0.55, 0.1, 0.05))])
    assert not same_pose(X[0], X[1])
    assert diversity(X) == 2
    assert diversity_strict(X, np.zeros(3)) == 1  # the earlier rule needed both to differ


def test_poses_1cm_and_10deg_apart_count_once():
    X = np.stack([pose((0.5, 0.1, 0.05), 0.0), pose((0.51, 0.1, 0.05), 10.0)])
    assert same_pose(X[0], X[1])
    assert diversity(X) == 1


def test_diversity_is_greedy_in_order_and_either_difference_counts():
    X = np.stack([pose((0, 0, 0), 0), pose((0.02, 0, 0), 0),  # same as the first
                  pose((0.0, 0, 0), 45), pose((0.1, 0, 0), 0),  # rotation differs / translation differs
                  pose((0.1, 0.0, 0.0), 20)])  # same as the fourth
    assert diversity(X) == 3
    assert diversity(X[:0]) == 0


def rows(category, pair, values, kept=None):
    return [{"category_pair": category, "pair": f"{pair}{i}", "round": 0, "accuracy": v,
             "kept": 0 if v is None else 10, "diversity": 2, "diversity_strict": 1}
            for i, v in enumerate(values)]


def test_accuracy_is_a_nanmean_per_category_pair_then_a_mean_over_category_pairs():
    table = (rows("a-x", "p", [1.0, None, 0.5])  # nanmean 0.75; all pairs: 0.5
             + rows("b-x", "q", [None, None])  # all empty: left out of `accuracy`; all pairs: 0
             + rows("c-x", "r", [0.0, 0.2, 0.1, 0.1]))  # 0.1 (more pairs, same weight as a category)
    out = summarise(table)
    s, by = out["summary"], out["by_category_pair"]
    assert by["a-x"]["accuracy"] == pytest.approx(0.75)
    assert by["b-x"]["accuracy"] is None
    assert s["accuracy"] == pytest.approx((0.75 + 0.1) / 2)  # the released script's quirk would give 0.1
    assert s["accuracy_all_pairs"] == pytest.approx((0.5 + 0.0 + 0.1) / 3)
    assert s["pairs_with_kept"] == 6 and by["a-x"]["pairs_with_kept"] == 2
    assert s["kept"] == pytest.approx(60 / 9)
    assert s["diversity"] == 2 and s["diversity_strict"] == 1


def test_pairs_with_kept_is_a_mean_over_rounds():
    table = rows("a-x", "p", [1.0, None]) + [dict(r, round=1) for r in rows("a-x", "p", [None, None])]
    assert summarise(table)["summary"]["pairs_with_kept"] == 0.5
    assert summarise(table)["summary"]["accuracy"] == 1.0


def box_cloud(extent, n, rng):
    """Points on the faces of an axis-aligned box centred on the origin."""
    extent = np.asarray(extent)
    p = rng.uniform(-0.5, 0.5, (n, 3)) * extent
    face = rng.integers(3, size=n)
    p[np.arange(n), face] = np.sign(p[np.arange(n), face]) * extent[face] / 2
    return p


def placed_points(out, points):
    return np.einsum("kij,nj->kni", out.poses[:, :3, :3], points) + out.poses[:, None, :3, 3]


@pytest.mark.parametrize("support_top", [0.0, 0.07])
def test_analytic_baseline_rests_on_a_flat_support_away_from_the_world_origin(support_top):
    rng = np.random.default_rng(0)
    obj = box_cloud([0.08, 0.04, 0.02], 600, rng) @ yaw_matrix(0.7)[:3, :3].T + [0.3, 0.2, 0.01]
    centre = np.array([0.5, -0.1])
    sup = np.column_stack([rng.uniform(-0.1, 0.1, (3000, 2)) + centre, np.full(3000, support_top)])
    out = AnalyticSampler().sample(obj, sup, num_samples=32, seed=0)
    assert out.poses.shape == (32, 4, 4)
    placed = placed_points(out, obj)
    np.testing.assert_allclose(placed[:, :, 2].min(axis=1), support_top, atol=0.003)  # lowest point on the top
    assert np.all(np.abs(placed.mean(axis=1)[:, :2] - centre) <= 0.1)  # centre over the support
    # Resting on a face of the box: its thinnest side vertical (a 2 cm extent along z).
    assert np.all(np.ptp(placed[:, :, 2], axis=1) < 0.08 + 1e-6)


def test_analytic_baseline_lands_on_the_surface_under_it_in_a_tray():
    rng = np.random.default_rng(1)
    obj = box_cloud([0.06, 0.03, 0.02], 600, rng) + [0.3, 0.2, 0.01]
    xy = rng.uniform(-0.12, 0.12, (6000, 2))
    walls = np.abs(xy).max(axis=1) > 0.115  # 5 mm walls 10 cm high around a 23 x 23 cm floor at 2 cm
    sup = np.column_stack([xy, np.where(walls, 0.1, 0.02)]) + [0.5, -0.1, 0.0]
    out = AnalyticSampler().sample(obj, sup, num_samples=48, seed=0)
    placed = placed_points(out, obj)
    surface = TopSurface(sup)
    gaps = np.array([(p[:, 2] - surface.height(p[:, :2])).min() for p in placed])
    np.testing.assert_allclose(gaps, 0.0, atol=1e-9)  # touching the heightmap under it, never inside
    lowest = placed[:, :, 2].min(axis=1)
    on_floor = np.abs(lowest - 0.02) < 0.003
    assert on_floor.mean() > 0.7  # most on the floor: not dropped from the walls' height
    assert np.all(on_floor | (np.abs(lowest - 0.1) < 0.003))  # the others on a wall's top


def test_analytic_baseline_is_stable_on_a_flat_support_in_physics():
    from regrasp_tamp.assets.library import get_asset
    from regrasp_tamp.physics.bullet import BulletOracle

    oracle = BulletOracle()
    rng = np.random.default_rng(0)
    X_WO = translation(np.array([0.3, 0.2, 0.0])) @ yaw_matrix(1.0)
    ground = np.column_stack([rng.uniform(-0.15, 0.15, (3000, 2)) + [0.5, -0.1], np.zeros(3000)])
    stable = []
    for name in ("fork_01", "mug_01", "hammer_01"):  # training assets
        obj = get_asset(name)
        points_O = trimesh.sample.sample_surface(obj.mesh, 1000, seed=0)[0]
        points_W = points_O @ X_WO[:3, :3].T + X_WO[:3, 3]
        out = AnalyticSampler().sample(points_W, ground, num_samples=12, seed=0)
        X_placed = out.poses @ X_WO  # the table is the world frame
        assert np.all(np.abs(X_placed[:, :2, 3] - [0.5, -0.1]) < 0.15 + 0.05)
        stable += [oracle.check(obj, None, X).stable for X in X_placed]
    assert np.mean(stable) >= 0.9
