"""Procedural held-out regrasp scenes for the benchmark (paper, Appendix C).

Each scene: a target object and one or two supports (sometimes a second object), all test-split
instances, resting on the table in poses found by dropping them in physics; the target starts on
the table or, sometimes, in the gripper. The target grasp is one of the target's synthesised
grasps that is *not* directly achievable: its grasping operation fails at the target's initial
pose (or, for a held target, it differs from the held grasp), so at least one regrasp is needed,
and the problem is solvable in principle (see `_choose_grasps`).

`scene_drafts` replays a scene's tries up to the grasp choice (their layouts and candidate grasps,
with the grasp choice's own random draws but none of its drops and checks): a fraction of the
time of `generate_scene`, with the same draws (tests/test_scene_gen.py).
"""

from __future__ import annotations

import zlib
from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial.transform import Rotation

from regrasp_tamp.assets.library import asset_library, get_asset
from regrasp_tamp.errors import RegraspError
from regrasp_tamp.gripper import axis_distance, grasps_match
from regrasp_tamp.manip.grasp_synthesis import synthesize_grasps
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
    max_grasps_checked: int = 24  # candidate grasps tried as held / target grasps
    witness_drops: int = 12  # resting poses tried as evidence that the target grasp is achievable
    max_com_offset_m: float = 0.03  # held and target grasps: centre of mass this close to the finger axis


def _resting_pose(name: str, rng: np.random.Generator, upright: bool) -> np.ndarray:
    """A stable resting pose on the ground (frame at the origin), found by a physics drop."""
    from regrasp_tamp.physics.bullet import bullet_oracle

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


@dataclass(frozen=True, eq=False)
class Draft:
    """One try of `generate_scene` before its grasps are chosen: what the try's random draws and
    physics drops fixed (the target asset, whether it starts in the gripper, the resting objects
    and where they lie, by label) and the target's synthesised grasps in the order they are tried."""

    target: str
    held: bool
    entries: tuple[SceneObject, ...]  # the resting objects (the target first, unless held)
    placed: dict[str, tuple[str, np.ndarray]]  # label -> (asset, X_WO) of each resting object
    candidates: tuple  # the target's grasps (synthesised at its pose, or at a resting pose if held), shuffled
    rng_state: dict = field(repr=False)  # the random generator's state when the try's grasps are chosen

    def rng(self) -> np.random.Generator:
        """A random generator in the state from which `generate_scene` chooses this try's grasps."""
        rng = np.random.default_rng()
        rng.bit_generator.state = self.rng_state
        return rng


def _scene_rng(index: int, seed: int) -> np.random.Generator:
    return np.random.default_rng([seed, index, zlib.crc32(b"regrasp-bench")])


def generate_scene(index: int, seed: int = 0, config: SceneGenConfig = SceneGenConfig()) -> Scene:
    """The index-th benchmark scene (deterministic from (index, seed))."""
    rng = _scene_rng(index, seed)
    for draft in _drafts(rng, config):
        scene = _choose_grasps(f"bench_{index:02d}", list(draft.entries), draft.placed, draft.target, draft.held,
                               list(draft.candidates), rng, seed, config)
        if scene is not None:
            return scene
    raise RegraspError(f"could not generate benchmark scene {index} with scene_gen seed {seed}: none of its "
                       f"{config.max_tries} tries had a target grasp that needs a regrasp and is achievable "
                       "(draw the set with another seed)")


def scene_drafts(index: int, seed: int = 0, config: SceneGenConfig = SceneGenConfig()) -> Iterator[Draft]:
    """The drafts of `generate_scene(index, seed, config)`'s tries in order (tries that place too few
    objects or find too few grasps have none), without choosing grasps: between drafts only the
    grasp choice's random draws are made (`_witness_draws`), none of its drops and checks, so the
    draws stay those of `generate_scene` at a fraction of its time. The scene it returns is made
    from one of these drafts; the tries after it are drafted too, as if it had failed."""
    rng = _scene_rng(index, seed)
    for draft in _drafts(rng, config):
        yield draft
        if _grasps_checked(draft.target, list(draft.candidates), config):
            _witness_draws(draft.target, draft.placed, rng, config.witness_drops)


def _drafts(rng: np.random.Generator, config: SceneGenConfig) -> Iterator[Draft]:
    """Up to `config.max_tries` tries' drafts; the caller's draws between them come from `rng` too."""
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
        placed: dict[str, tuple[str, np.ndarray]] = {}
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
        candidates = [c.grasp for c in synthesize_grasps(_mesh_cloud(target, X_ref, rng), X_ref).candidates]
        if len(candidates) < 4:
            continue
        candidates = [candidates[i] for i in rng.permutation(len(candidates))]
        yield Draft(target, held, tuple(entries), placed, tuple(candidates), rng.bit_generator.state)


def _grasps_checked(target: str, candidates: list, config: SceneGenConfig) -> list:
    """The candidate grasps tried as held and target grasps: the first `config.max_grasps_checked`
    with the centre of mass within `config.max_com_offset_m` of the finger axis."""
    p_OScm = get_asset(target).p_OScm
    return [g for g in candidates if axis_distance(g, p_OScm) <= config.max_com_offset_m][: config.max_grasps_checked]


def _choose_grasps(name: str, entries: list[SceneObject], placed: dict, target: str, held: bool,
                   candidates: list, rng: np.random.Generator, seed: int, config: SceneGenConfig) -> Scene | None:
    """The scene with a held grasp (held targets) and a target grasp such that the problem needs a
    regrasp and is solvable in principle, or None:

    - held and target grasps are ones the fingers can hold against gravity: the centre of mass lies
      within `config.max_com_offset_m` of the finger axis;
    - the target can leave its start: a held grasp is a valid grasping operation (the fingers close
      on the object without sinking into it) with the target resting on the table; for a target on
      the table, one of the grasps the planner synthesises from its camera view is valid there;
    - the target grasp is not directly achievable (it fails where the target lies, or differs from
      the held grasp);
    - the target grasp is a valid grasping operation in some pose the target can rest in: a physics
      drop of the target onto the table or onto one of the scene's supports (`config.witness_drops`).
    """
    from regrasp_tamp.manip.collision import CollisionWorld
    from regrasp_tamp.manip.operations import OperationChecker
    from regrasp_tamp.sim.station import StationConfig, build_station

    def scene_with(objects: list[SceneObject], target_grasp) -> Scene | None:
        scene = Scene(name, tuple(objects), "target", target_grasp, cameras=default_cameras(), seed=seed,
                      source=f"<bench scene {name}>")
        try:
            build_station(scene, StationConfig(cameras=False))
        except SceneError:
            return None
        return scene

    checks = _grasps_checked(target, candidates, config)
    if not checks:
        return None
    witnesses = _witness_poses(target, placed, rng, config.witness_drops)
    if held:
        draft = scene_with([SceneObject("target", target, grasp=checks[0])] + entries, checks[-1])
    else:
        draft = scene_with(entries, checks[-1])
    if draft is None or not witnesses:
        return None
    checker = OperationChecker(CollisionWorld(draft))
    if held:
        on_table = [X for support, X in witnesses if support is None]
        held_grasp = next((g for g in checks if on_table and _valid_at(checker, g, on_table[0])), None)
        if held_grasp is None:
            return None
        entries = [SceneObject("target", target, grasp=held_grasp)] + entries
        unreachable = [g for g in checks if not grasps_match(g, held_grasp)]
    else:
        if not _pickable_as_perceived(draft, checker):
            return None
        unreachable = [g for g in checks if not checker.check_grasp("target", g).success]
    for grasp in unreachable:
        if any(_valid_at(checker, grasp, X_WO) for _, X_WO in witnesses):
            return scene_with(entries, grasp)
    return None


def _pickable_as_perceived(scene: Scene, checker) -> bool:
    """Would the planner find a valid pick of the target where it lies? Among the grasps it
    synthesises from the target's partial cloud (the scene's cameras) and screens (`PlannerConfig`:
    the first `grasps.per_edge`, centre of mass near the finger axis), is one a valid grasping operation?"""
    from regrasp_tamp.planner import PlannerConfig
    from regrasp_tamp.sim.perception import observe_objects
    from regrasp_tamp.sim.station import build_station

    planner = PlannerConfig()
    station = build_station(scene)
    context = station.diagram.CreateDefaultContext()
    cloud = observe_objects(station, context)["target"]
    if len(cloud) < 32:
        return False
    X_WO = scene.object("target").X_WO
    p_OScm = get_asset(scene.object("target").asset).p_OScm
    for candidate in synthesize_grasps(cloud, X_WO).candidates[: planner.grasps.per_edge]:
        if axis_distance(candidate.grasp, p_OScm) > planner.grasps.max_com_offset_m:
            continue
        if checker.screen_grasp("target", candidate.grasp, X_WO) is None and checker.check_grasp(
                "target", candidate.grasp, X_WO=X_WO).success:
            return True
    return False


def _valid_at(checker, grasp, X_WO: np.ndarray) -> bool:
    """A valid grasping operation, the hand empty, with the target at X_WO among the other objects."""
    world = checker.world
    with world.scoped():
        world.set_held(None)
        world.set_arrangement({"target": X_WO})
        return checker.check_grasp("target", grasp, X_WO=X_WO).success


def _witness_poses(target: str, placed: dict, rng: np.random.Generator,
                   num: int) -> list[tuple[str | None, np.ndarray]]:
    """(support label or None for the table, X_WO): resting poses of the target dropped (physics) in
    random orientations on the scene's supports and on the table at free spots."""
    return _witness_drops(target, _witness_draws(target, placed, rng, num))


def _witness_draws(target: str, placed: dict, rng: np.random.Generator, num: int) -> list[tuple]:
    """The random draws of `_witness_poses`, in its order, one (support label, support asset, X_WS,
    release pose, table spot) per witness: on a support, the release pose X_SO and no spot; on the
    table, (None, None, None, the release pose on the ground, the (xy, yaw) of a free table spot or
    None when none was found)."""
    obj = get_asset(target)
    supports = [(label, a, X) for label, (a, X) in placed.items()
                if label != "target" and get_asset(a).kind == "support"]
    out = []
    for k in range(num):
        R = Rotation.random(random_state=rng).as_matrix()
        lowest = (obj.mesh.vertices @ R.T)[:, 2].min()
        X = np.eye(4)
        X[:3, :3] = R
        if supports and k % 2 == 0:
            label, asset, X_WS = supports[(k // 2) % len(supports)]
            support = get_asset(asset)
            X[:2, 3] = rng.uniform(-0.3, 0.3, 2) * _radius(asset)
            X[2, 3] = support.mesh.vertices[:, 2].max() + 0.01 - lowest
            out.append((label, asset, X_WS, X, None))
        else:
            X[2, 3] = 0.01 - lowest
            spot = None
            for _ in range(50):
                xy = rng.uniform([WORKSPACE_X[0], WORKSPACE_Y[0]], [WORKSPACE_X[1], WORKSPACE_Y[1]])
                if all(np.linalg.norm(xy - X_WO[:2, 3]) > _radius(target) + _radius(a) + 0.02
                       for label, (a, X_WO) in placed.items() if label != "target"):
                    spot = (xy, rng.uniform(0, 2 * np.pi))
                    break
            out.append((None, None, None, X, spot))
    return out


def _witness_drops(target: str, draws: list[tuple]) -> list[tuple[str | None, np.ndarray]]:
    """The drops of `_witness_draws`' release poses, in order (one on the ground is dropped even
    when no free spot was found for it: its drop is part of the generator's physics state)."""
    from regrasp_tamp.physics.bullet import bullet_oracle

    obj = get_asset(target)
    out = []
    for label, asset, X_WS, X, spot in draws:
        if label is not None:
            out.append((label, X_WS @ bullet_oracle().drop(obj, get_asset(asset), X)))
        else:
            rest = bullet_oracle().drop(obj, None, X)
            if spot is not None:
                out.append((None, _place(rest, *spot)))
    return out
