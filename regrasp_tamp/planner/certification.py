"""Placements certified in physics on the planner's object models.

Every placement the search builds an edge to is first checked with the dataset's PyBullet protocol
on the planner's object models, the estimates with `knowledge="perceived"` (`certified`: moved to
where physics brings it to rest, or dropped); the verdicts are shared by the nodes where the same
two bodies meet in the same poses. A candidate
plan's placements may also have to hold in Drake, the engine plans are executed in
(`holds_in_drake`, `PlannerConfig.drake_check_plans`), and a plan's picks of what it placed are
aimed where Drake brings it to rest (`aimed_pick`). With `CertificationConfig.enabled` false there
is no physics in the planner at all (the paper's setting: the sampler's classifier is the only
judge of stability): placements are taken as sampled, no tilts, no aimed picks, no Drake checks.
"""

from __future__ import annotations

import numpy as np

from regrasp_tamp.manip.collision import CollisionWorld
from regrasp_tamp.manip.operations import GraspOperation, OperationChecker
from regrasp_tamp.physics.bullet import bullet_oracle
from regrasp_tamp.physics.drake import drake_oracle
from regrasp_tamp.physics.protocol import TILT_AXES, pose_change
from regrasp_tamp.physics.worker import Pending, in_worker, tilt_verdicts
from regrasp_tamp.plan import TABLE, Node, Placement
from regrasp_tamp.planner.config import CertificationConfig
from regrasp_tamp.planner.models import ObjectModel
from regrasp_tamp.planner.streams import StageTimer

# `recovers`'s tilts checked as an edge is built: +-x_W caught 24 of the 27 failing poses of 7 benchmark
# scenes (+x_W alone 19)
EAGER_TILTS = 2
UPRIGHT_TOL_DEG = 3.0  # `drake_rest_pose`: no prediction on a support whose z_S is tipped further from z_W


class PhysicsCertification:
    """The physics checks of one search, with their verdicts kept. `models`: the object models by
    scene name; `table_z`: the table top's height in W; `world` and `checker` re-check aimed picks."""

    def __init__(self, config: CertificationConfig, models: dict[str, ObjectModel], table_z: float,
                 world: CollisionWorld, checker: OperationChecker, timer: StageTimer):
        self.config, self.models, self.table_z = config, models, table_z
        self.world, self.checker, self.timer = world, checker, timer
        self._rest_poses: dict[tuple, np.ndarray | None] = {}  # `certified`: the same check, at another node
        self._ahead: dict[tuple, Pending] = {}  # `certified`'s checks under way in the physics worker
        self._recoveries: dict[tuple, bool] = {}  # (rest pose key, tilt axis) -> `recovers_from_tilt`
        self._drake_verdicts: dict[int, bool] = {}  # child id -> `holds_in_drake`
        self._drake_rests: dict[tuple, np.ndarray | None] = {}  # `drake_rest_pose`'s X_SO at rest, per trial
        self._drake_ahead: dict[tuple, Pending] = {}  # its trials under way in the physics worker

    def certified(self, node: Node, placement: Placement, recovery: bool = True,
                  ahead: Placement | None = None) -> Placement | None:
        """The placement moved to where physics brings it to rest (the dataset's PyBullet protocol, on
        the scene's models), if it passes the protocol; a proposal that fails it by settling on the
        same support nearby (a tilted proposal that falls flat) gets a second check from its resting
        pose. None if neither passes, or if the rest pose is a balanced one that the first
        `EAGER_TILTS` small tilts of `recovers` topple (`recovery=False` leaves that to the caller;
        the other tilts wait for a candidate plan, `realise`). (The protocol lets a stable object move up to
        3 cm / 30 deg: the rest pose, not the proposal, is where a later pick will find it.)
        `ahead`: the placement the caller will likely ask about next, checked meanwhile in the
        physics worker (`physics.worker.in_worker`)."""
        if not self.config.enabled:
            return placement
        obj, support_asset, X_WS, key = self._keyed_frame(node, placement)
        if key not in self._rest_poses:
            with self.timer.time("placement_check"):
                if ahead is not None:
                    self._check_ahead(node, ahead)
                pending = self._ahead.pop(key, None)
                X_SO = np.linalg.inv(X_WS) @ placement.X_WO
                X_SO_rest = pending.result() if pending is not None else \
                    bullet_oracle().rest_pose(obj, support_asset, X_SO, self.config.max_settle_shift_m)
                self._rest_poses[key] = None if X_SO_rest is None else X_WS @ X_SO_rest
        X_WO = self._rest_poses[key]
        if X_WO is None:
            return None
        rested = Placement(placement.object_name, placement.support, X_WO, placement.score)
        return rested if not recovery or self.recovers(node, rested) else None

    def _check_ahead(self, node: Node, placement: Placement) -> None:
        obj, support_asset, X_WS, key = self._keyed_frame(node, placement)
        if key not in self._rest_poses and key not in self._ahead:
            pending = in_worker("rest_pose", obj, support_asset, np.linalg.inv(X_WS) @ placement.X_WO,
                                self.config.max_settle_shift_m)
            if pending is not None:
                self._ahead[key] = pending

    def recovers(self, node: Node, placement: Placement, all_tilts: bool = False) -> bool:
        """Whether a certified placement is a stable equilibrium, not a balanced one (a hammer standing
        on its handle, which a deterministic simulation may keep upright): `BulletOracle.recovers`
        from tilts of `recovery_tilt_deg` (0: not checked), from the first `EAGER_TILTS` only unless
        `all_tilts`; kept per rest pose and tilt. (A pose that fails mostly fails the first two,
        +-x_W, while one that passes costs all four drops: the search asks for the first two as it
        builds an edge, and `realise` for the rest only for a candidate plan's placements.)"""
        tilt = self.config.recovery_tilt_deg
        if tilt <= 0.0 or not self.config.enabled:
            return True
        obj, support_asset, X_WS, key = self._keyed_frame(node, placement)
        axes = range(len(TILT_AXES) if all_tilts else EAGER_TILTS)
        for pair in (axes[i:i + 2] for i in range(0, len(axes), 2)):  # two at a time (`tilt_verdicts`)
            todo = [axis for axis in pair if (key, axis) not in self._recoveries]
            if todo:
                with self.timer.time("placement_check"):
                    verdicts = tilt_verdicts(obj, support_asset, np.linalg.inv(X_WS) @ placement.X_WO, todo, tilt)
                self._recoveries.update({(key, axis): ok for axis, ok in verdicts.items()})
            if not all(self._recoveries.get((key, axis), False) for axis in pair):
                return False
        return True

    def _keyed_frame(self, node: Node, placement: Placement):
        """`oracle_frame` and a key for the verdicts on it (the two bodies and their poses)."""
        obj, support_asset, X_WS = self.oracle_frame(node, placement)
        return obj, support_asset, X_WS, (obj.name, support_asset and support_asset.name, X_WS.tobytes(),
                                          placement.X_WO.tobytes())

    def oracle_frame(self, node: Node, placement: Placement):
        """(object asset, support asset or None for the table, X_WS) to judge `placement` at `node`."""
        obj, support = self.models[placement.object_name], placement.support.name
        if placement.support.is_table:
            return obj, None, self._table_frame()
        return obj, self.models[support], node.poses[support]

    def holds_in_drake(self, parent: Node, child_id: int, placement: Placement) -> bool:
        """Whether Drake's hydroelastic physics (the engine plans are executed in) agrees with the
        placement that made child `child_id` from `parent`: the protocol passes there too and the
        object comes to rest within `drake_agreement` of the planned pose (~0.5 s a check, so only
        for a candidate plan's edges; kept per child)."""
        if not self.config.enabled:
            return True
        if child_id not in self._drake_verdicts:
            with self.timer.time("placement_check"):
                obj, support_asset, X_WS = self.oracle_frame(parent, placement)
                X_SO = np.linalg.inv(X_WS) @ placement.X_WO
                result = drake_oracle().check(obj, support_asset, X_SO)
                shift_m, turn_deg = pose_change(X_SO, result.X_SO_rest)
                tol_m, tol_deg = self.config.drake_agreement
            self._drake_verdicts[child_id] = result.stable and shift_m <= tol_m and turn_deg <= tol_deg
        return self._drake_verdicts[child_id]

    def drake_rest_pose(self, poses: dict[str, np.ndarray], name: str, support: str) -> np.ndarray | None:
        """X_WO where Drake's hydroelastic physics (the engine plans are executed in) brings `name`, let
        go at `poses[name]`, to rest on `support` (`DrakeOracle.rest_pose`: where it stays, or where it
        topples or slides to and then stays): the table, or a support upright on the table (z_S up, as
        `DrakeOracle` settles it) that itself stays where it is let go at `poses[support]`. None where
        that is not predicted: a support tipped over or moving, or an object that falls off. (Both
        bodies sink into what they rest on, ~1 mm each with the library's compliance: the certified
        poses are PyBullet's.)"""
        trials = self._let_go_trials(poses, name, support) if self.config.enabled else None
        if trials is None:
            return None
        X_WS_rest = self._table_frame()
        for key, args in reversed(trials):  # the support's first
            if key not in self._drake_rests:
                pending = self._drake_ahead.pop(key, None)
                with self.timer.time("placement_check"):
                    self._drake_rests[key] = pending.result() if pending is not None else \
                        drake_oracle().rest_pose(*args)
            if self._drake_rests[key] is None:
                return None
            X_WS_rest = X_WS_rest @ self._drake_rests[key]
        return X_WS_rest

    def drake_rests_ahead(self, aims: list[tuple[dict[str, np.ndarray], str, str]]) -> None:
        """Start the trials of `drake_rest_pose` for each (arrangement, object, support) of `aims` in
        the physics worker (`physics.worker.in_worker`), to be taken up when asked for."""
        for poses, name, support in aims if self.config.enabled else ():
            for key, args in self._let_go_trials(poses, name, support) or ():
                if key not in self._drake_rests and key not in self._drake_ahead:
                    pending = in_worker("drake_rest_pose", *args)
                    if pending is not None:
                        self._drake_ahead[key] = pending

    def _let_go_trials(self, poses: dict[str, np.ndarray], name: str, support: str) -> list[tuple] | None:
        """(key, `DrakeOracle.rest_pose` arguments) of each Drake trial `drake_rest_pose` needs: `name`
        on `support`, free to topple or slide, then each support on the table, where it must stay;
        None if a support is tipped over."""
        trials = []
        while support != TABLE:
            support_asset = self.models[support]
            if poses[support][2, 2] < np.cos(np.radians(UPRIGHT_TOL_DEG)):  # the library's supports stand on z_S
                return None
            trials.append((name, support_asset, poses[support]))
            name, support = support, TABLE
        trials.append((name, None, self._table_frame()))
        max_shifts_m = [self.config.max_settle_shift_m] + [0.0] * (len(trials) - 1)
        return [((name, support_asset and support_asset.name, poses[name].tobytes(), X_WS.tobytes(), max_shift_m),
                 (self.models[name], support_asset, np.linalg.inv(X_WS) @ poses[name], max_shift_m))
                for (name, support_asset, X_WS), max_shift_m in zip(trials, max_shifts_m)]

    def _table_frame(self) -> np.ndarray:
        X_WT = np.eye(4)
        X_WT[2, 3] = self.table_z
        return X_WT

    def aimed_pick(self, poses: dict[str, np.ndarray], op: GraspOperation,
                   support: str) -> tuple[dict[str, np.ndarray], GraspOperation]:
        """(the arrangement, the grasping operation) to pick `op`'s object, which the plan placed on
        `support`: at `drake_rest_pose` when the same grasp is a valid operation there too (the
        plan is executed in Drake, and the placement's sink would take the contact points 3-4 mm from
        the grasp's), else `poses` and `op`."""
        X_WO = self.drake_rest_pose(poses, op.object_name, support)
        if X_WO is None:
            return poses, op
        aimed = {**poses, op.object_name: X_WO}
        with self.timer.time("edges"), self.world.at(aimed):
            if self.checker.screen_grasp(op.object_name, op.grasp, X_WO) is not None:
                return poses, op
            aimed_op = self.checker.check_grasp(op.object_name, op.grasp, X_WO=X_WO)
        return (aimed, aimed_op) if aimed_op.success else (poses, op)


__all__ = ["PhysicsCertification"]
