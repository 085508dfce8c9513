"""Procedural held-out regrasp scenes for the benchmark (paper, Appendix C).

Each scene: a target object and one or two supports (sometimes a second object), all test-split
instances, resting on the table in poses found by dropping them in physics; the target starts on
the table or, sometimes, in the gripper. The target grasp is one of the target's synthesised
grasps that is *not* directly achievable: its grasping operation fails at the target's initial
pose (or, for a held target, it differs from the held grasp), so at least one regrasp is needed.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from regrasp_tamp.assets.library import asset_library, get_asset
from regrasp_tamp.grasp_synthesis import synthesize_grasps
from regrasp_tamp.grasping import grasps_match
from regrasp_tamp.scene import Scene, SceneError, SceneObject, default_cameras

WORKSPACE_X = (0.28, 0.62)
WORKSPACE_Y = (-0.32, 0.32)


@dataclass(frozen=True)
class SceneGenConfig:
    held_fraction: float = 0.3
    second_support_fraction: float = 0.4
    distractor_fraction: float = 0.2
    min_gap_m: float = 0.04
    max_tries: int = 40


def _resting_pose(name: str, rng: np.random.Generator, upright: bool) -> np.ndarray:
    """A stable resting pose on the ground (frame at the origin), found by a physics drop."""
    from regrasp_tamp.stability import bullet_oracle

    asset = get_asset(name)
    X = np.eye(4)
    if not upright:
        X[:3, :3] = Rotation.random(random_state=rng).as_matrix()
    lowest = (asset.mesh.vertices @ X[:3, :3].T)[:, 2].min()
    X[2, 3] = 0.01 - lowest
    return bullet_oracle().drop(asset, None, X)


def _place(rest: np.ndarray, xy, yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    Y = np.eye(4)
    Y[:2, :2] = [[c, -s], [s, c]]
    Y[:2, 3] = xy
    return Y @ rest


def _radius(name: str) -> float:
    return 0.5 * float(np.linalg.norm(get_asset(name).extents_m[:2]))


def _mesh_cloud(name: str, X_WO: np.ndarray, rng: np.random.Generator, n: int = 1024) -> np.ndarray:
    points = get_asset(name).mesh.sample(n, seed=int(rng.integers(1 << 30)))
    return points @ X_WO[:3, :3].T + X_WO[:3, 3]


def generate_scene(index: int, seed: int = 0, config: SceneGenConfig = SceneGenConfig()) -> Scene:
    """The index-th benchmark scene (deterministic from (index, seed))."""
    from regrasp_tamp.collision import CollisionWorld
    from regrasp_tamp.operations import OperationChecker
    from regrasp_tamp.station import StationConfig, build_station

    rng = np.random.default_rng([seed, index, zlib.crc32(b"regrasp-bench")])
    test = [a for a in asset_library().values() if a.split == "test"]
    objects = sorted(a.name for a in test if a.kind == "object")
    supports = sorted(a.name for a in test if a.kind == "support")
    for _ in range(config.max_tries):
        target = objects[rng.integers(len(objects))]
        names = [target, supports[rng.integers(len(supports))]]
        if rng.uniform() < config.second_support_fraction:
            names.append(supports[rng.integers(len(supports))])
        elif rng.uniform() < config.distractor_fraction:
            names.append(objects[rng.integers(len(objects))])
        held = rng.uniform() < config.held_fraction
        placed: dict[str, np.ndarray] = {}
        entries = []
        for k, asset in enumerate(names):
            label = f"{asset.rsplit('_', 1)[0]}_{k}" if k else "target"
            if k == 0 and held:
                continue
            rest = _resting_pose(asset, rng, upright=get_asset(asset).kind == "support")
            for _ in range(50):
                xy = rng.uniform([WORKSPACE_X[0], WORKSPACE_Y[0]], [WORKSPACE_X[1], WORKSPACE_Y[1]])
                if all(np.linalg.norm(xy - X[:2, 3]) > _radius(asset) + _radius(a) + config.min_gap_m
                       for a, X in placed.values()):
                    break
            else:
                break
            X_WO = _place(rest, xy, rng.uniform(0, 2 * np.pi))
            placed[label] = (asset, X_WO)
            entries.append(SceneObject(label, asset, X_WO=X_WO))
        if len(entries) != len(names) - int(held):
            continue
        # Grasps of the target, synthesised from a dense sample of its surface.
        X_ref = placed["target"][1] if "target" in placed else _resting_pose(target, rng, upright=False)
        candidates = synthesize_grasps(_mesh_cloud(target, X_ref, rng), X_ref).candidates
        if len(candidates) < 4:
            continue
        order = rng.permutation(len(candidates))
        if held:
            entries.insert(0, SceneObject("target", target, grasp=candidates[order[0]].grasp))
            held_grasp = candidates[order[0]].grasp
        target_grasp = None
        try:
            draft = Scene(f"bench_{index:02d}", tuple(entries), "target", candidates[order[-1]].grasp,
                          cameras=default_cameras(), seed=seed, source=f"<bench scene {index}>")
            build_station(draft, StationConfig(cameras=False))
        except SceneError:
            continue
        world = CollisionWorld(draft)
        checker = OperationChecker(world)
        for i in order[1:]:
            grasp = candidates[i].grasp
            if held:
                if not grasps_match(grasp, held_grasp):
                    target_grasp = grasp
                    break
            elif not checker.check_grasp("target", grasp).success:  # the direct grasp fails
                target_grasp = grasp
                break
        if target_grasp is None:
            continue
        return Scene(draft.name, draft.objects, "target", target_grasp, cameras=draft.cameras, seed=seed,
                     source=draft.source)
    raise RuntimeError(f"could not generate benchmark scene {index} in {config.max_tries} tries")
