"""The shipped placement sampler places more stably than Random (the paper's Table 1), on two
held-out pairs of the paper's category pairs: a fork on a mug and a wrench on a storage box.

Judged as `regrasp eval placement` judges (`placement_eval.evaluate_pair`): the object seen resting
on the table at a random yaw and the support elsewhere, each cloud views 0 and 1 fused; a sampler's
poses scored above 0.8 are kept (Random keeps all) and each kept pose is released in PyBullet
(the stability oracle); accuracy is the stable fraction of the kept poses. Two differences, for
speed and because the dataset (data/, git-ignored) is not in the repository: 32 samples instead
of 128, and the clouds are rendered as `datagen` renders them (`render_views`, seed 0) with the
object in its canonical resting pose (frame O on its base) instead of a dataset's stable pose.

Measured over seeds 0-9 when written (stable / kept of 32): the fork on mug_08, learned 0.83-1.0
(28-32 kept), Random 0.0-0.16; the wrench on box_09, learned 0.9-1.0 (6-15 kept), Random
0.0-0.06. The test's two seeds must show a lead of at least 0.5 (the smallest over those seeds: 0.67).
"""

from __future__ import annotations

import numpy as np
import pytest

from regrasp_tamp.assets.library import get_asset
from regrasp_tamp.learning.datagen import fresh_oracle, render_views
from regrasp_tamp.learning.placement_eval import category_pair, evaluate_pair, make_samplers

SEEDS = (0, 1)
NUM_SAMPLES = 32
MARGIN = 0.5  # learned accuracy minus Random's, every (pair, seed)
MIN_KEPT = 4  # the learned sampler's accuracy is a fraction of at least this many kept poses


class RenderedViews:
    """What `observe_pair` reads of a `PlacementDataset`: each asset's partial views, rendered; no
    (object, ground) pairs, so the object is observed in its canonical pose."""

    manifest: dict = {"pairs": {}}

    def __init__(self):
        self._views: dict[str, np.ndarray] = {}

    def views(self, name: str) -> np.ndarray:
        if name not in self._views:
            self._views[name] = render_views(get_asset(name), seed=0)
        return self._views[name]


@pytest.fixture(scope="module")
def judged():
    """The shipped sampler as the evaluation runs it (`PlacementSampler.load()`: the weights in
    `sampler.MODELS_DIR`, with their CEM and clearance check), and Random."""
    return make_samplers(["learned", "random"]), RenderedViews()


@pytest.mark.parametrize("object_name, support_name", [("fork_05", "mug_08"), ("wrench_06", "box_09")])
def test_the_shipped_sampler_places_more_stably_than_random(judged, object_name, support_name):
    samplers, views = judged
    assert category_pair(object_name, support_name) in ("mug-fork", "box-wrench")  # two of the paper's eight
    for seed in SEEDS:
        with fresh_oracle() as oracle:
            learned, random = (evaluate_pair(samplers[m], views, oracle, object_name, support_name,
                                             num_samples=NUM_SAMPLES, seed=seed) for m in ("learned", "random"))
        assert random["kept"] == NUM_SAMPLES and learned["kept"] >= MIN_KEPT, (learned, random)
        assert learned["accuracy"] >= random["accuracy"] + MARGIN, (seed, learned, random)
