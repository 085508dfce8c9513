"""The stability oracle's verdicts and the dataset's storage."""

import json

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from regrasp_tamp.assets import get_asset
from regrasp_tamp.cli import main
from regrasp_tamp.learning.datagen import GROUND, DatagenConfig, dataset_pairs, generate_dataset, generate_pair
from regrasp_tamp.physics.bullet import BulletOracle
from regrasp_tamp.physics.oracle import check_placement
from regrasp_tamp.physics.protocol import Dynamics
from regrasp_tamp.placement.data import PairData, PlacementDataset, pair_key


def pose(xyz, rpy_rad=(0.0, 0.0, 0.0)):
    X = np.eye(4)
    X[:3, :3] = Rotation.from_euler("xyz", rpy_rad).as_matrix()
    X[:3, 3] = xyz
    return X


@pytest.fixture(scope="module")
def oracle():
    return BulletOracle()


def test_spoon_resting_in_a_bowl_is_stable(oracle):
    spoon, bowl = get_asset("spoon_00"), get_asset("bowl_00")
    rest = oracle.drop(spoon, bowl, pose([0, 0, 0.1], [0, -0.5, 0]))
    result = oracle.check(spoon, bowl, rest)
    assert result.stable and result.reason == "stable"
    assert rest[2, 3] < bowl.extents_m[2]  # inside the bowl, below its rim
    assert len(result.contacts_S) > 0
    assert np.all(np.linalg.norm(result.contacts_S[:, :2], axis=1) < 0.5 * bowl.extents_m[0] + 1e-3)


def test_spoon_balanced_edge_on_on_a_mug_rim_is_unstable(oracle):
    mug = get_asset("mug_00")
    rim_y = 0.5 * mug.extents_m[1] - 0.003
    result = oracle.check(get_asset("spoon_00"), mug, pose([0, rim_y, mug.extents_m[2] + 0.018], [np.pi / 2, 0, 0]))
    assert not result.stable and result.reason in ("toppled", "fell_off", "slid")


def test_a_hammer_balanced_on_its_handle_does_not_recover_from_a_tilt(oracle):
    hammer = get_asset("hammer_00")  # steel head at +x_O
    flat = pose([0, 0, 0])
    assert oracle.check(hammer, None, flat).stable and oracle.recovers(hammer, None, flat)
    upright = pose([0, 0, -hammer.mesh.bounds[0, 0]], [0, -np.pi / 2, 0])  # x_O up: head up, on the handle's end
    assert not oracle.recovers(hammer, None, upright, tilt_deg=3.0)


def test_fork_floating_above_a_box_is_unstable(oracle):
    box = get_asset("box_01")  # a closed carton
    result = oracle.check(get_asset("fork_00"), box, pose([0, 0, box.extents_m[2] + 0.05]))
    assert not result.stable and result.reason == "floating"
    assert result.object_translation_m > 0.03


def test_fork_lying_on_a_box_is_stable(oracle):
    box = get_asset("box_01")
    result = oracle.check(get_asset("fork_00"), box, pose([0, 0, box.extents_m[2]]))
    assert result.stable


def test_pose_penetrating_the_box_fails(oracle):
    box = get_asset("box_01")
    result = oracle.check(get_asset("fork_00"), box, pose([0, 0, box.extents_m[2] - 0.02]))
    assert not result.stable and result.reason == "penetration"


def test_randomised_dynamics_stay_in_the_papers_ranges():
    rng = np.random.default_rng(0)
    for _ in range(50):
        d = Dynamics.randomised(rng)
        assert 0.9 <= d.mass_scale <= 1.1 and 0.3 <= d.friction <= 0.7
        assert abs(d.gravity[0]) <= 0.1 and abs(d.gravity[1]) <= 0.1 and abs(d.gravity[2] + 9.81) <= 0.1


def test_bad_pose_is_refused():
    with pytest.raises(ValueError, match="4x4"):
        check_placement("fork_00", "box_01", np.eye(3))


def test_check_placement_cli(capsys):
    assert main(["check-placement", "fork_00", "box_01", "--pose", "0 0 0.2 0 0 0", "--json", "-"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["stable"] is False and out["reason"] == "floating"


SMALL = DatagenConfig(drops_per_pair=4, max_stable_kept=4)


def test_pair_job_is_a_pure_function_of_pair_and_seed():
    a = generate_pair("spoon_00", "ground", 3, SMALL)
    b = generate_pair("spoon_00", "ground", 3, SMALL)
    np.testing.assert_array_equal(a.X_SO, b.X_SO)
    np.testing.assert_array_equal(a.stable, b.stable)
    assert a.stable.any() and (~a.stable).any()


def test_shard_round_trips_through_the_loader(tmp_path):
    data = generate_pair("fork_00", "box_01", 0, SMALL)
    data.save(tmp_path / "shard.npz")
    again = PairData.load(tmp_path / "shard.npz")
    np.testing.assert_allclose(again.X_SO, data.X_SO, atol=1e-6)
    np.testing.assert_array_equal(again.stable, data.stable)
    for i in range(len(data)):
        np.testing.assert_allclose(again.contacts_of(i), data.contacts_of(i), atol=1e-6)


def test_dataset_generation_resumes_and_reports_stats(tmp_path, capsys):
    out = tmp_path / "ds"
    dataset = generate_dataset("test", out, workers=1, limit=2, config=SMALL, progress=False)
    assert len(dataset.pairs) == 2
    shard = out / dataset.manifest["pairs"][dataset.pairs[0]]["file"]
    mtime = shard.stat().st_mtime_ns
    again = generate_dataset("test", out, workers=1, limit=3, config=SMALL, progress=False)
    assert len(again.pairs) == 3 and shard.stat().st_mtime_ns == mtime
    views = again.views(again.pair(again.pairs[0]).object_name)
    assert views.shape == (4, 1024, 3)
    assert main(["datagen", "--stats", str(out), "--json", "-"]) == 0
    stats = json.loads(capsys.readouterr().out)
    assert set(stats["pairs"]) == set(again.pairs)
    assert stats["total"]["stable"] == sum(PlacementDataset(out).pair(k).stable.sum() for k in again.pairs)


def test_a_strided_dataset_holds_every_sth_pair(tmp_path):
    dataset = generate_dataset("test", tmp_path / "ds", workers=1, limit=2, stride=7, config=SMALL, progress=False)
    assert set(dataset.pairs) == {pair_key(o, s) for o, s in dataset_pairs("test")[::7][:2]}


def test_resuming_a_strided_dataset_with_more_pairs_renders_their_clouds(tmp_path):
    out = tmp_path / "ds"
    generate_dataset("test", out, workers=1, limit=1, stride=7, config=SMALL, progress=False)
    pairs = dataset_pairs("test")[:3]
    names = {name for pair in pairs for name in pair if name != GROUND}
    assert names - set(np.load(out / "clouds.npz").files), "the test needs a pair with a new object"
    dataset = generate_dataset("test", out, workers=1, limit=3, config=SMALL, progress=False)
    assert all(dataset.views(name).shape == (4, 1024, 3) for name in names)


def test_the_second_physics_process_gives_this_processs_tilt_verdicts(oracle, physics_worker):
    """`tilt_verdicts` simulates every second tilt in the worker process, and `in_worker` any
    oracle call: its answers are the ones this process finds, bit for bit (tilts that a pose
    recovers from and ones that topple it; rest poses)."""
    from regrasp_tamp.physics import worker as stability_worker

    worker = physics_worker
    hammer, mug = get_asset("hammer_00"), get_asset("mug_00")
    upright = pose([0, 0, -hammer.mesh.bounds[0, 0]], [0, -np.pi / 2, 0])
    for obj, support, X_SO in ((hammer, None, pose([0, 0, 0])), (hammer, None, upright),
                               (mug, None, pose([0, 0, 0]))):
        sent = worker.sent
        verdicts = stability_worker.tilt_verdicts(obj, support, X_SO, [0, 1, 2, 3], 3.0)
        assert worker.sent == sent + 2  # the worker simulated two of the four
        assert verdicts == {axis: oracle.recovers_from_tilt(obj, support, X_SO, axis, tilt_deg=3.0)
                            for axis in range(4)}
    assert not all(stability_worker.tilt_verdicts(hammer, None, upright, [0, 1, 2, 3], 3.0).values())
    tilted_on_mug = pose([0, 0, mug.extents_m[2] + 0.01], [0.3, 0, 0])  # falls flat onto the rim: a second check
    for obj, support, X_SO in ((hammer, None, pose([0, 0, 0.003], [0.2, 0, 0])),
                               (get_asset("spoon_00"), mug, tilted_on_mug)):
        pending = stability_worker.in_worker("rest_pose", obj, support, X_SO, 0.05)
        here = oracle.rest_pose(obj, support, X_SO, 0.05)
        there = pending.result()
        assert (here is None and there is None) or np.array_equal(here, there)


def test_a_physics_worker_that_dies_is_reported_once_and_its_checks_run_here(oracle, monkeypatch, caplog):
    """Killed mid-work, the worker's pending and later checks are simulated in this process, with the
    answers this process finds; its loss is logged once."""
    import logging
    import time

    from regrasp_tamp.physics import worker as stability_worker

    own = stability_worker._Worker()  # not the session's: this one is killed
    monkeypatch.setattr(stability_worker, "_worker", lambda: own)
    deadline = time.monotonic() + 60.0
    while not own.available() and time.monotonic() < deadline:
        time.sleep(0.2)
    assert own.available(), "the physics worker did not start"
    hammer = get_asset("hammer_00")
    X_SO = pose([0, 0, 0.003], [0.2, 0, 0])
    pending = stability_worker.in_worker("rest_pose", hammer, None, X_SO, 0.05)
    own.process.kill()
    own.process.wait()
    with caplog.at_level(logging.WARNING, logger=stability_worker.__name__):
        there = pending.result()
        verdicts = stability_worker.tilt_verdicts(hammer, None, pose([0, 0, 0]), [0, 1, 2, 3], 3.0)
        assert stability_worker.in_worker("rest_pose", hammer, None, X_SO, 0.05) is None
    here = oracle.rest_pose(hammer, None, X_SO, 0.05)
    assert (here is None and there is None) or np.array_equal(here, there)
    assert verdicts == {axis: oracle.recovers_from_tilt(hammer, None, pose([0, 0, 0]), axis, tilt_deg=3.0)
                        for axis in range(4)}
    lost = [r for r in caplog.records if "physics worker" in r.getMessage()]
    assert len(lost) == 1 and "has stopped" in lost[0].getMessage()
