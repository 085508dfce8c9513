"""Hard examples for the classifier: mining the sampler's kept proposals, and fine-tuning on them."""

import numpy as np
import pytest
import torch

from regrasp_tamp.assets import get_asset
from regrasp_tamp.learning.datagen import DatagenConfig, generate_dataset
from regrasp_tamp.learning.hard_examples import MINED, MiningConfig, mine_dataset, mining_sampler
from regrasp_tamp.physics.bullet import BulletOracle
from regrasp_tamp.placement.batches import BatchMaker
from regrasp_tamp.placement.data import GROUND, PlacementDataset
from regrasp_tamp.placement.sampler import MODELS_DIR
from regrasp_tamp.placement.train import TrainConfig, load_model, train

SMALL = DatagenConfig(drops_per_pair=6, max_stable_kept=3)
QUICK = MiningConfig(num_samples=16, rounds=1, kept_per_round=3, threshold=0.5)


@pytest.fixture(scope="module")
def mined(tmp_path_factory):
    root = tmp_path_factory.mktemp("hard")
    source = generate_dataset("test", root / "source", workers=1, limit=2, config=SMALL, progress=False)
    totals = mine_dataset(root / "source", root / "mined", workers=1, config=QUICK)
    return source, PlacementDataset(root / "mined"), totals


def test_mined_shards_hold_the_source_poses_then_the_labelled_proposals(mined):
    source, out, totals = mined
    assert out.pairs == source.pairs and totals["pairs"] == 2
    assert 0 < totals["mined"] <= 2 * QUICK.kept_per_round
    oracle = BulletOracle()
    for key in source.pairs:
        a, both = source.pair(key), out.pair(key)
        n = len(a)
        np.testing.assert_allclose(both.X_SO[:n], a.X_SO, atol=1e-6)
        np.testing.assert_array_equal(both.stable[:n], a.stable)
        assert (both.source[:n] != MINED).all() and (both.source[n:] == MINED).all()
        assert out.manifest["pairs"][key]["counts"]["mined"] == len(both) - n
        for i in range(n, len(both)):  # the labels are the oracle's verdicts, contacts only when stable
            support = None if both.support_name == GROUND else get_asset(both.support_name)
            assert oracle.check(get_asset(both.object_name), support, both.X_SO[i]).stable == both.stable[i]
            assert (len(both.contacts_of(i)) > 0) == both.stable[i]


def test_mining_can_leave_out_the_clearance_check():
    """The first round was mined with the classifier alone, the second through the clearance check."""
    assert mining_sampler(None, MiningConfig()).clearance.max_depth_m == 0.01
    alone = mining_sampler(None, MiningConfig(clearance_check=False, input_turns=6))
    assert alone.clearance.max_depth_m is None and alone.input_turns == 6


def test_mining_resumes_and_never_writes_into_its_source(mined, tmp_path):
    source, out, _ = mined
    shard = out.root / "mined" / f"{out.pairs[0]}.npz"
    mtime = shard.stat().st_mtime_ns
    mine_dataset(source.root, out.root, workers=1, config=QUICK)
    assert shard.stat().st_mtime_ns == mtime
    with pytest.raises(ValueError, match="new folder"):
        mine_dataset(source.root, source.root, workers=1, config=QUICK)


def test_batches_draw_mined_poses_when_asked(mined):
    _, out, _ = mined
    maker = BatchMaker(out, seed=0)
    for want_stable in (True, False):
        if not any((out.pair(k).stable[out.pair(k).source == MINED] == want_stable).any() for k in out.pairs):
            continue
        for _ in range(30):
            pair, i = maker.draw(want_stable, from_mined=True)
            assert pair.source[i] == MINED and pair.stable[i] == want_stable
    drawn = [maker.draw(True, from_mined=False) for _ in range(60)]
    assert all(p.source[i] != MINED and p.stable[i] for p, i in drawn)


def test_fine_tuning_starts_from_the_given_weights(mined, tmp_path):
    _, out, _ = mined
    init = MODELS_DIR / "classifier.pt"
    config = TrainConfig(steps=1, batch=4, learning_rate=0.0, init=str(init), mined_fraction=0.5)
    train("classifier", out.root, tmp_path / "tuned.pt", config)
    tuned, _ = load_model(tmp_path / "tuned.pt")
    shipped, _ = load_model(init)
    for a, b in zip(tuned.parameters(), shipped.parameters()):  # lr 0: the weights are the init's
        torch.testing.assert_close(a, b)
    assert f"--init {init}" in (tmp_path / "tuned.md").read_text()
    with pytest.raises(ValueError, match="not a proposal"):
        train("proposal", out.root, tmp_path / "p.pt", TrainConfig(steps=1, init=str(init)))
