"""`manip.support`: a placement on estimated shapes must stand on what the cameras saw."""

import numpy as np

from regrasp_tamp.assets.library import make_asset
from regrasp_tamp.assets.shapes import box
from regrasp_tamp.manip.support import in_equilibrium, seen_contact_points, stands_on_seen


def _bar(name: str, length: float):
    """A 2 x 2 cm bar `length` long along x, O at the middle of its bottom face."""
    return make_asset(name, "bar", "object", "test", [box([length, 0.02, 0.02], [0.0, 0.0, 0.01], 500.0)])


def _rim_cloud(radius: float, z: float) -> np.ndarray:
    """What the cameras see of an empty bowl's rim: a circle of points at height z (the inside unseen)."""
    phi = np.linspace(0.0, 2 * np.pi, 400, endpoint=False)
    return np.stack([radius * np.cos(phi), radius * np.sin(phi), np.full_like(phi, z)], axis=1)


def _at(x: float, y: float, z: float) -> np.ndarray:
    X = np.eye(4)
    X[:3, 3] = [x, y, z]
    return X


def _equilibrium(model, X_WO, clouds, table_z, margin=0.0):
    p_WC, n_W = seen_contact_points(model, X_WO, clouds, table_z)
    p_WScm = X_WO[:3, :3] @ np.asarray(model.p_OScm, float) + X_WO[:3, 3]
    return in_equilibrium(p_WC, n_W, p_WScm, com_margin_m=margin)


def test_a_placement_stands_only_where_seen_contacts_carry_its_weight():
    rim = _rim_cloud(0.08, 0.06)
    long_bar, short_bar = _bar("support_test_long_bar", 0.2), _bar("support_test_short_bar", 0.1)
    assert _equilibrium(long_bar, _at(0.0, 0.0, 0.062), [rim], 0.0, margin=0.005)  # across the rim
    assert not _equilibrium(short_bar, _at(0.0, 0.0, 0.062), [rim], 0.0)  # on a lid nobody saw
    # one end on the rim, the centre of mass out over the bowl: it tips in
    assert not _equilibrium(long_bar, _at(0.15, 0.0, 0.062), [rim], 0.0)
    assert _equilibrium(short_bar, _at(0.3, 0.0, 0.002), [rim], 0.0, margin=0.005)  # flat on the table
    assert not _equilibrium(short_bar, _at(0.3, 0.0, 0.002), [rim], None)  # no table there
    # the centre of mass 5 mm inside its footprint's edge (1 cm from the axis): stands, but not with 1.5 cm to spare
    assert _equilibrium(short_bar, _at(0.3, 0.0, 0.002), [], 0.0, margin=0.005)
    assert not _equilibrium(short_bar, _at(0.3, 0.0, 0.002), [], 0.0, margin=0.015)


def test_the_contact_normals_push_into_the_object():
    bar = _bar("support_test_short_bar", 0.1)
    floor = np.stack(np.meshgrid(np.linspace(-0.04, 0.04, 9), np.linspace(-0.008, 0.008, 5), [0.0]), -1).reshape(-1, 3)
    p_WC, n_W = seen_contact_points(bar, _at(0.0, 0.0, 0.001), [floor], None)
    assert len(p_WC) > 4 and np.allclose(n_W, [0.0, 0.0, 1.0])
    assert not len(seen_contact_points(bar, _at(0.0, 0.0, 0.01), [floor], None)[0])  # 1 cm above: no contact


def test_a_tall_placement_needs_a_base_that_a_small_tilt_does_not_leave():
    post = make_asset("support_test_post", "post", "object", "test", [box([0.03, 0.03, 0.3], [0.0, 0.0, 0.15], 500.0)])
    upright = _at(0.3, 0.0, 0.002)  # a 3 x 3 cm post 30 cm tall: 5 deg moves its centre of mass 1.3 cm
    assert stands_on_seen(post, upright, [], 0.0, tilt_deg=0.0)
    assert not stands_on_seen(post, upright, [], 0.0, tilt_deg=5.0)
    assert stands_on_seen(_bar("support_test_short_bar", 0.1), upright, [], 0.0, tilt_deg=5.0)  # lying flat


def test_the_planner_keeps_table_placements_on_the_observed_face_only_when_asked():
    from types import SimpleNamespace

    from regrasp_tamp.plan import Placement, Support
    from regrasp_tamp.planner.config import WorldConfig
    from regrasp_tamp.planner.search import RegraspSearch

    on_side = _at(0.4, 0.0, 0.01)
    on_side[:3, :3] = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]  # turned 90 deg about x
    upright, table, mug = _at(0.4, 0.0, 0.0), Support.table(), Support("mug")

    def supported(config, X_WO, support):
        search = SimpleNamespace(estimates=config)
        return RegraspSearch.supported(search, None, Placement("spoon", support, X_WO, 1.0))

    only = WorldConfig(observed_face_only=True, seen_support=False)
    assert supported(only, upright, table) and supported(only, on_side, mug)
    assert not supported(only, on_side, table)
    assert supported(WorldConfig(seen_support=False), on_side, table)  # off: any face
    assert supported(None, on_side, table)  # the true models: no such restriction
