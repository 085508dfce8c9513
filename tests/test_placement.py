"""The learned placement sampler: networks, loss, CEM, API and the shipped weights."""

import numpy as np
import pytest
import torch

from regrasp_tamp.placement import HeuristicSampler, PlacementSampler, RandomSampler
from regrasp_tamp.placement.cem import CEMConfig, cem_refine
from regrasp_tamp.placement.clearance import ClearanceConfig, SupportHeightmap
from regrasp_tamp.placement.geometry import axis_angle_to_matrix, pose_6d_to_matrix
from regrasp_tamp.placement.networks import (
    ClassifierConfig,
    ProposalConfig,
    ProposalNet,
    StabilityClassifier,
    classifier_input,
    matching_loss,
)
from regrasp_tamp.placement.pointnet2 import ball_query, farthest_point_sample, fold_batch_norms
from regrasp_tamp.placement.sampler import MODELS_DIR, input_turns

SMALL_PROPOSAL = ProposalConfig(num_points=128, centroids=(32, 8))
SMALL_CLASSIFIER = ClassifierConfig(num_object_points=64, num_support_points=64, centroids=(16, 8))


def clouds(seed=0):
    rng = np.random.default_rng(seed)
    obj = rng.normal(0, 0.02, (300, 3)) + [0.3, 0.2, 0.05]
    sup = np.concatenate([rng.uniform(-0.1, 0.1, (500, 2)), np.zeros((500, 1))], axis=1) + [0.5, 0, 0]
    return obj, sup


@pytest.fixture(scope="module")
def small_sampler():
    torch.manual_seed(0)
    return PlacementSampler(ProposalNet(SMALL_PROPOSAL), StabilityClassifier(SMALL_CLASSIFIER),
                            CEMConfig(population=4, elites=2, iterations=2, refine_top_k=4))


def test_farthest_point_sampling_spreads_and_ball_query_stays_in_radius():
    xyz = torch.rand(2, 200, 3)
    idx = farthest_point_sample(xyz, 16)
    assert idx.shape == (2, 16) and all(len(set(row.tolist())) == 16 for row in idx)
    centres = torch.gather(xyz, 1, idx.unsqueeze(-1).expand(-1, -1, 3))
    nbr = ball_query(xyz, centres, 0.2, 8)
    grouped = torch.gather(xyz, 1, nbr.reshape(2, -1, 1).expand(-1, -1, 3)).reshape(2, 16, 8, 3)
    assert torch.all((grouped - centres.unsqueeze(2)).norm(dim=-1) <= 0.2 + 1e-6)
    # The numpy loop used on CPU tensors picks exactly the points of the torch loop (used with grad or on a GPU).
    assert torch.equal(idx, farthest_point_sample(xyz.clone().requires_grad_(True), 16))


def test_ball_query_groups_the_nearest_points_inside_the_radius_in_sparse_and_crowded_rows():
    torch.manual_seed(1)
    xyz = torch.rand(3, 300, 3) * torch.tensor([0.3, 0.3, 0.05])
    centres = xyz[:, :40]
    radius, k = 0.03, 8
    d2 = torch.cdist(centres, xyz) ** 2
    count = (d2 <= radius * radius).sum(-1)
    assert (count > k).any() and (count < k).any()  # both kinds of rows are exercised
    nearest_d2, nearest = d2.topk(k, dim=-1, largest=False)  # the plain definition
    idx = ball_query(xyz, centres, radius, k)
    assert idx.shape == (3, 40, k)
    for b in range(3):
        for s in range(40):
            expected = set(nearest[b, s][nearest_d2[b, s] <= radius * radius].tolist())
            assert set(idx[b, s].tolist()) == expected

def test_network_shapes():
    gen = ProposalNet(SMALL_PROPOSAL).eval()
    T = gen(torch.randn(3, 128, 3) * 0.05, torch.randn(3, 128, 3) * 0.1, torch.randn(3, 5, 3))
    assert T.shape == (3, 5, 4, 4)
    R = T[..., :3, :3]
    assert torch.allclose(R @ R.transpose(-1, -2), torch.eye(3).expand_as(R), atol=1e-5)
    clf = StabilityClassifier(SMALL_CLASSIFIER)
    xyz, mask = classifier_input(torch.randn(3, 64, 3) * 0.05, torch.randn(3, 64, 3) * 0.1, T[:, 0])
    assert xyz.shape == (3, 128, 3) and mask.shape == (3, 128, 1) and mask[:, :64].all() and not mask[:, 64:].any()
    out = clf(xyz, mask)
    assert out["stable"].shape == (3,) and out["contact"].shape == (3,) and out["offsets"].shape == (3, 128, 3)


def test_folding_batch_norms_keeps_both_networks_outputs():
    """Batch norms folded into their linear layers (the sampler's inference networks) give the
    same outputs in eval mode, with running statistics that are not the identity."""
    torch.manual_seed(0)
    gen, clf = ProposalNet(SMALL_PROPOSAL), StabilityClassifier(SMALL_CLASSIFIER)
    for net in (gen, clf):
        for norm in (m for m in net.modules() if isinstance(m, torch.nn.BatchNorm1d)):
            norm.running_mean.uniform_(-0.5, 0.5)
            norm.running_var.uniform_(0.5, 2.0)
            norm.weight.data.uniform_(0.5, 1.5)
            norm.bias.data.uniform_(-0.2, 0.2)
        net.eval()
    obj, sup, noise = torch.randn(2, 128, 3) * 0.05, torch.randn(2, 128, 3) * 0.1, torch.randn(2, 4, 3)
    xyz, mask = classifier_input(torch.randn(2, 64, 3) * 0.05, torch.randn(2, 64, 3) * 0.1,
                                 torch.eye(4).expand(2, 4, 4))
    with torch.no_grad():
        before = gen(obj, sup, noise), clf(xyz, mask)
        fold_batch_norms(gen), fold_batch_norms(clf)
        after = gen(obj, sup, noise), clf(xyz, mask)
    assert not any(isinstance(m, torch.nn.BatchNorm1d) for net in (gen, clf) for m in net.modules())
    assert torch.allclose(before[0], after[0], atol=1e-5)
    for key in ("stable", "contact", "offsets"):
        assert torch.allclose(before[1][key], after[1][key], atol=1e-4)


def test_matching_loss_is_zero_for_identical_sets_and_positive_otherwise():
    torch.manual_seed(0)
    T = pose_6d_to_matrix(torch.randn(2, 6, 6) * 0.3)
    points = torch.randn(2, 50, 3) * 0.05
    assert matching_loss(T, T, points).item() == pytest.approx(0.0, abs=1e-10)
    assert matching_loss(T, T[:, torch.randperm(6)], points).item() == pytest.approx(0.0, abs=1e-10)
    shifted = T.clone()
    shifted[..., :3, 3] += 0.01
    assert matching_loss(T, shifted, points).item() == pytest.approx(2 * 0.01 ** 2 * 3, rel=1e-4)


def test_axis_angle_matches_scipy():
    from scipy.spatial.transform import Rotation

    v = np.random.default_rng(0).normal(size=(10, 3))
    R = axis_angle_to_matrix(torch.tensor(v)).numpy()
    np.testing.assert_allclose(R, Rotation.from_rotvec(v).as_matrix(), atol=1e-9)


def test_cem_never_lowers_a_score():
    torch.manual_seed(0)
    T = pose_6d_to_matrix(torch.randn(10, 6) * 0.1)
    target = torch.tensor([0.0, 0.0, 0.05])
    score = lambda poses: torch.exp(-((poses[:, :3, 3] - target) ** 2).sum(-1) / 0.001)
    initial = score(T)
    refined_T, refined = cem_refine(score, T, initial, T[:, :3, 3], CEMConfig(refine_top_k=None),
                                    torch.Generator().manual_seed(0))
    assert torch.all(refined >= initial)
    assert torch.allclose(refined, score(refined_T))
    assert refined.mean() > initial.mean()


def test_sampler_is_deterministic_under_a_seed(small_sampler):
    obj, sup = clouds()
    a = small_sampler.sample(obj, sup, num_samples=16, threshold=0.0, seed=3)
    b = small_sampler.sample(obj, sup, num_samples=16, threshold=0.0, seed=3)
    np.testing.assert_array_equal(a.poses, b.poses)
    np.testing.assert_array_equal(a.scores, b.scores)
    assert a.poses.shape == (16, 4, 4) and np.all(np.diff(a.scores) <= 0)
    c = small_sampler.sample(obj, sup, num_samples=16, threshold=0.0, seed=4)
    assert not np.allclose(a.all_poses, c.all_poses)


def test_sampler_threshold_keeps_only_high_scores(small_sampler):
    obj, sup = clouds()
    out = small_sampler.sample(obj, sup, num_samples=16, threshold=0.5, seed=0)
    assert np.all(out.scores > 0.5) and len(out.all_scores) == 16
    assert len(out.poses) == int((out.all_scores > 0.5).sum())


def test_refine_scores_given_poses_and_cem_never_lowers_them(small_sampler):
    obj, sup = clouds()
    poses = RandomSampler().sample(obj, sup, num_samples=12, seed=1).poses
    plain = small_sampler.with_cem(CEMConfig(iterations=0)).refine(obj, sup, poses, threshold=-1.0, seed=2)
    refined = small_sampler.refine(obj, sup, poses, threshold=-1.0, seed=2)
    # Without CEM: the classifier's scores of the very poses given, best first.
    order = np.argsort(-plain.all_scores, kind="stable")
    np.testing.assert_allclose(plain.poses, poses[order], atol=1e-5)
    assert np.all(np.diff(refined.scores) <= 0) and len(refined.all_scores) == len(poses)
    assert np.all(refined.all_scores >= plain.all_scores - 1e-6)  # same seed: same clouds, CEM keeps the best
    unjudged = RandomSampler().refine(obj, sup, poses)
    np.testing.assert_array_equal(unjudged.poses, poses)
    assert np.all(unjudged.scores == 1.0)


def test_score_judges_poses_where_they_are(small_sampler):
    """`score` is the classifier (and clearance) on the very poses given, in their order: what
    `refine` without CEM gives for them, with the same seed; a baseline's is 1."""
    obj, sup = clouds()
    poses = RandomSampler().sample(obj, sup, num_samples=12, seed=1).poses
    scores = small_sampler.score(obj, sup, poses, seed=2)
    plain = small_sampler.with_cem(CEMConfig(iterations=0)).refine(obj, sup, poses, threshold=-1.0, seed=2)
    np.testing.assert_allclose(scores, plain.all_scores, atol=1e-6)
    sunk = poses[:1].copy()
    sunk[0, 2, 3] -= 0.05
    assert small_sampler.score(obj, sup, sunk)[0] == 0.0
    assert np.all(RandomSampler().score(obj, sup, poses) == 1.0)


def test_heightmap_measures_depth_below_the_seen_top_surface_only():
    rng = np.random.default_rng(0)
    xy = rng.uniform(-0.1, 0.1, (2000, 2))
    top = np.where(np.abs(xy[:, 0]) > 0.08, 0.1, 0.02)  # a tray: 2 cm floor, 10 cm walls at |x| > 8 cm
    heightmap = SupportHeightmap(torch.tensor(np.column_stack([xy, top]), dtype=torch.float32), cell_m=0.005)
    points = torch.tensor([[[0.0, 0.0, 0.05]],  # above the floor
                           [[0.0, 0.0, 0.005]],  # 1.5 cm into the floor
                           [[0.095, 0.0, 0.05]],  # 5 cm into a wall
                           [[0.5, 0.5, -1.0]]])  # over nothing seen
    depth = heightmap.depth(points).numpy()
    np.testing.assert_allclose(depth[:3], [-0.03, 0.015, 0.05], atol=1e-6)
    assert depth[3] == -np.inf


def test_a_pose_sinking_the_object_into_the_support_scores_zero(small_sampler):
    obj, sup = clouds()  # the support: a flat patch at z = 0 around (0.5, 0, 0)
    above, sunk = np.eye(4), np.eye(4)
    above[:3, 3] = [0.2, -0.2, 0.01 - obj[:, 2].min()]  # the object's lowest point 1 cm over the patch
    sunk[:3, 3] = above[:3, 3] - [0.0, 0.0, 0.05]  # 4 cm into it
    no_cem = small_sampler.with_cem(CEMConfig(iterations=0))
    judged = no_cem.refine(obj, sup, np.stack([above, sunk]), threshold=-1.0)
    unchecked = no_cem.with_clearance(ClearanceConfig(max_depth_m=None)).refine(
        obj, sup, np.stack([above, sunk]), threshold=-1.0)
    def by_height(out):
        return [out.scores[np.argmin(np.abs(out.poses[:, 2, 3] - X[2, 3]))] for X in (above, sunk)]
    (above_score, sunk_score), (above_classifier, sunk_classifier) = by_height(judged), by_height(unchecked)
    assert sunk_score == 0.0 and sunk_classifier > 0.0
    assert above_score == pytest.approx(above_classifier) and above_score > 0.0


@pytest.mark.parametrize("poses, message", [
    (np.zeros((0, 4, 4)), "non-empty \\(K, 4, 4\\)"),
    (np.full((2, 4, 4), np.nan), "NaN"),
    (np.repeat(np.diag([2.0, 1.0, 1.0, 1.0])[None], 2, axis=0), "not all are rigid"),
])
def test_refine_refuses_bad_poses(poses, message, small_sampler):
    obj, sup = clouds()
    for s in (small_sampler, RandomSampler()):
        with pytest.raises(ValueError, match=message):
            s.refine(obj, sup, poses)


@pytest.mark.parametrize("sampler", [RandomSampler(), HeuristicSampler()])
@pytest.mark.parametrize("bad, message", [
    (lambda o, s: (np.zeros((0, 3)), s), "object cloud: has 0 points"),
    (lambda o, s: (np.where(np.arange(len(o))[:, None] == 0, np.nan, o), s), "NaN"),
    (lambda o, s: (o[:, :2], s), "expected an \\(N, 3\\) array"),
    (lambda o, s: (o, s[:10]), "support cloud: has 10 points"),
])
def test_bad_clouds_are_refused(sampler, bad, message, small_sampler):
    obj, sup = bad(*clouds())
    for s in (sampler, small_sampler):
        with pytest.raises(ValueError, match=message):
            s.sample(obj, sup)


def test_baselines_place_in_the_world_frame():
    obj, sup = clouds()
    out = RandomSampler().sample(obj, sup, num_samples=32, seed=0)
    placed = np.einsum("kij,nj->kni", out.poses[:, :3, :3], obj) + out.poses[:, None, :3, 3]
    centres = placed.mean(axis=1)
    assert np.all(np.abs(centres[:, :2] - sup[:, :2].mean(axis=0)) <= 0.05 + 1e-9)
    assert np.all(centres[:, 2] >= sup[:, 2].max() - 1e-9)


@pytest.mark.skipif(not (MODELS_DIR / "proposal.pt").exists(), reason="no shipped weights in models/")
def test_shipped_weights_load_and_sample():
    sampler = PlacementSampler.load()
    obj, sup = clouds()
    out = sampler.sample(obj, sup, num_samples=8, threshold=0.0, seed=0)
    assert out.all_poses.shape == (8, 4, 4) and np.all((out.all_scores >= 0) & (out.all_scores <= 1))
    assert (MODELS_DIR / "proposal.md").exists() and (MODELS_DIR / "classifier.md").exists()


def test_input_turns_are_the_principal_flips():
    rng = np.random.default_rng(0)
    points = rng.normal(0, 1, (500, 3)) * [0.1, 0.02, 0.005]  # longest axis x, then y
    turns = input_turns(points - points.mean(axis=0), 6)
    assert np.allclose(turns[0], np.eye(4))
    for R in turns[:, :3, :3]:
        assert np.allclose(R.T @ R, np.eye(3), atol=1e-9) and np.linalg.det(R) == pytest.approx(1.0)
    flip = turns[2, :3, :3]  # 180 deg about the longest axis: x kept, y and z reversed
    assert np.allclose(np.abs(np.diag(flip)), 1.0, atol=1e-2) and flip[0, 0] > 0 and flip[2, 2] < 0
    assert {round(abs(R[2, 0]), 2) for R in turns[4:, :3, :3]} == {1.0}  # a2 turns bring x to vertical


def test_turned_sampler_splits_proposals_and_stays_deterministic(small_sampler):
    obj, sup = clouds()
    turned = small_sampler.with_input_turns(6)
    a = turned.sample(obj, sup, num_samples=14, threshold=0.0, seed=1)
    b = turned.sample(obj, sup, num_samples=14, threshold=0.0, seed=1)
    np.testing.assert_array_equal(a.all_poses, b.all_poses)
    assert a.all_poses.shape == (14, 4, 4)
    R = a.all_poses[:, :3, :3]
    assert np.allclose(np.einsum("kji,kjl->kil", R, R), np.eye(3), atol=1e-4)
    with pytest.raises(ValueError, match="input_turns"):
        small_sampler.with_input_turns(7)


def test_mask_errors_grow_a_ground_ring_and_shrink_the_edge():
    from regrasp_tamp.learning.placement_eval import mask_error

    rng = np.random.default_rng(0)
    points = np.column_stack([rng.uniform(0, 0.1, (2000, 2)), rng.uniform(0.0, 0.05, 2000)])
    grown = mask_error(points, 0.01, rng)
    ring = grown[len(points):]
    assert len(ring) > 0.3 * len(points) and np.all(ring[:, 2] == 0.0)
    outside = np.maximum(np.maximum(-ring[:, :2], ring[:, :2] - 0.1), 0).max(axis=1)
    assert np.all(outside <= 0.01 + 1e-3)
    assert np.all(np.minimum(ring[:, :2], 0.1 - ring[:, :2]).min(axis=1) < 0.002)  # none well inside the footprint
    shrunk = mask_error(points, -0.01, rng)
    assert 0.5 * len(points) < len(shrunk) < 0.75 * len(points)
    assert np.all((shrunk[:, :2] > 0.01 - 1e-3) & (shrunk[:, :2] < 0.09 + 1e-3))
    assert mask_error(points, 0.0, rng) is points
