"""`manip.support.seen_contacts`: a placement on estimated shapes must touch what the cameras saw."""

import numpy as np

from regrasp_tamp.assets.library import make_asset
from regrasp_tamp.assets.shapes import box
from regrasp_tamp.manip.support import seen_contacts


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


def test_a_placement_counts_only_the_contacts_the_cameras_saw():
    rim = _rim_cloud(0.08, 0.06)
    long_bar, short_bar = _bar("support_test_long_bar", 0.2), _bar("support_test_short_bar", 0.1)
    # across the rim: both ends rest on seen points
    assert seen_contacts(long_bar, _at(0.0, 0.0, 0.062), [rim], table_z=0.0) > 0
    # inside the rim at the rim's height: where a filled estimate of the bowl would hold it, nothing was seen
    assert seen_contacts(short_bar, _at(0.0, 0.0, 0.062), [rim], table_z=0.0) == 0
    # points above the bar's centre of mass do not hold it up (a rim beside it, not under it)
    assert seen_contacts(short_bar, _at(0.0, 0.0, 0.062), [_rim_cloud(0.05, 0.078)], table_z=0.0) == 0
    # on the table, which is known
    assert seen_contacts(short_bar, _at(0.3, 0.0, 0.002), [rim], table_z=0.0) > 0
    assert seen_contacts(short_bar, _at(0.3, 0.0, 0.002), [rim], table_z=None) == 0
    # turned about z: the same bar across the rim along y still rests on it
    X = _at(0.0, 0.0, 0.062)
    X[:3, :3] = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    assert seen_contacts(long_bar, X, [rim], table_z=0.0) > 0
