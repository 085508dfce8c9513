"""The protocol in Drake (the engine plans run in): verdicts, and trials that reuse one diagram."""

import numpy as np

from regrasp_tamp.assets import get_asset
from regrasp_tamp.physics.drake import DrakeOracle
from regrasp_tamp.physics.protocol import pose_change


def test_drake_trials_on_one_diagram_give_the_verdicts_of_fresh_oracles():
    spoon, bowl = get_asset("spoon_00"), get_asset("bowl_00")
    shared = DrakeOracle()
    X_SO = np.eye(4)
    X_SO[2, 3] = bowl.extents_m[2] + 0.05  # released 5 cm above the rim: falls into the bowl, but too far
    inside = np.eye(4)
    inside[2, 3] = 0.02
    for pose in (X_SO, inside, X_SO):
        fresh = DrakeOracle().check(spoon, bowl, pose)
        reused = shared.check(spoon, bowl, pose)
        assert (reused.stable, reused.reason) == (fresh.stable, fresh.reason)
        assert max(pose_change(fresh.X_SO_rest, reused.X_SO_rest)) < 1e-6
    assert not shared.check(spoon, bowl, X_SO).stable
    assert len(shared._diagrams) == 2  # the pair's and the bowl's alone (to settle it once)


def test_a_fork_lying_on_the_table_is_stable_in_drake():
    fork = get_asset("fork_00")
    result = DrakeOracle().check(fork, None, np.eye(4))
    assert result.stable and result.reason == "stable" and result.object_translation_m < 0.005


def test_a_fork_let_go_tilted_comes_to_rest_lying_flat_and_one_beside_a_bowl_falls_off():
    """`DrakeOracle.rest_pose` (where a plan's aimed picks find what it placed): a fork let go on its
    edge, 40 deg about its long axis, topples (the protocol fails it) and rests flat, where it stays;
    a spoon let go at a bowl's rim height beside the bowl falls to the table: no rest on the bowl."""
    from scipy.spatial.transform import Rotation

    from regrasp_tamp.physics.protocol import NOMINAL

    oracle = DrakeOracle()
    fork, spoon, bowl = get_asset("fork_00"), get_asset("spoon_00"), get_asset("bowl_00")
    tilted = np.eye(4)
    tilted[:3, :3] = Rotation.from_euler("x", 40, degrees=True).as_matrix()
    tilted[2, 3] = 0.5 * fork.extents_m[1] * np.sin(np.radians(40)) + 0.5 * fork.extents_m[2]
    assert oracle.check(fork, None, tilted, NOMINAL, 0.0).reason == "toppled"
    X_rest = oracle.rest_pose(fork, None, tilted, 0.05)
    assert X_rest is not None and pose_change(tilted, X_rest)[1] > 30.0
    again = oracle.check(fork, None, X_rest, NOMINAL, 0.0)
    assert again.stable and again.object_translation_m < 0.002 and again.object_rotation_deg < 1.0
    assert oracle.rest_pose(fork, None, tilted, 0.0) is None  # 0: only where it stays
    beside = np.eye(4)
    beside[0, 3], beside[2, 3] = 0.3, bowl.extents_m[2]
    assert oracle.rest_pose(spoon, bowl, beside, 0.05) is None


def test_a_drake_trial_in_the_physics_worker_is_this_processs(physics_worker):
    """`in_worker("drake_check" | "drake_rest_pose", ...)` (a candidate plan's aimed picks): the
    verdicts and rest poses this process finds, for a spoon let go in a bowl and 5 cm above its rim."""
    from regrasp_tamp.physics.drake import drake_oracle
    from regrasp_tamp.physics.protocol import NOMINAL
    from regrasp_tamp.physics.worker import in_worker

    spoon, bowl = get_asset("spoon_00"), get_asset("bowl_00")
    inside, above = np.eye(4), np.eye(4)
    inside[2, 3], above[2, 3] = 0.02, bowl.extents_m[2] + 0.05
    for X_SO in (inside, above):
        there = in_worker("drake_check", spoon, bowl, X_SO, NOMINAL, 0.0).result()
        here = drake_oracle().check(spoon, bowl, X_SO, NOMINAL, 0.0)
        assert (there.stable, there.reason) == (here.stable, here.reason)
        assert max(pose_change(here.X_SO_rest, there.X_SO_rest)) < 1e-6
        there = in_worker("drake_rest_pose", spoon, bowl, X_SO, 0.05).result()
        here = drake_oracle().rest_pose(spoon, bowl, X_SO, 0.05)
        assert (there is None) == (here is None) and (here is None or max(pose_change(here, there)) < 1e-6)


def test_a_simulation_drake_cannot_run_is_judged_unstable_for_the_support_and_the_object(monkeypatch, caplog):
    """Drake raises on some estimated shapes (a sliver face gives no contact surface): settling the
    support alone or dropping the object on it, the verdict is "simulation_failed", logged, not an error."""
    spoon, bowl = get_asset("spoon_00"), get_asset("bowl_00")
    above = np.eye(4)
    above[2, 3] = bowl.extents_m[2] + 0.05

    def fails(*args):
        raise RuntimeError("Cannot instantiate plane from normal n_F = [0 0 -1.5e-11]; its magnitude is too small")

    oracle = DrakeOracle()
    monkeypatch.setattr(oracle, "_run", fails)
    result = oracle.check(spoon, bowl, above)  # the bowl is settled first: that simulation fails
    assert not result.stable and result.reason == "simulation_failed"
    monkeypatch.undo()
    oracle.settled_support_pose(bowl)
    monkeypatch.setattr(oracle, "_run", fails)
    result = oracle.check(spoon, bowl, above)  # the bowl settled before: the drop fails
    assert not result.stable and result.reason == "simulation_failed"
    assert sum("Drake could not simulate 'spoon_00' on 'bowl_00'" in r.getMessage() for r in caplog.records) == 2
