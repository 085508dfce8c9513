"""The stability oracle on PyBullet (DIRECT): fast; it labels the dataset and runs the planner's checks."""

from __future__ import annotations

import functools

import numpy as np
from scipy.spatial.transform import Rotation

from regrasp_tamp.assets.library import asset_sdf
from regrasp_tamp.object_model import ObjectModel
from regrasp_tamp.physics.protocol import (
    NOMINAL,
    TILT_AXES,
    Dynamics,
    OracleConfig,
    StabilityResult,
    pose_change,
    verdict,
)

__all__ = ["BulletOracle", "bullet_oracle"]

_MAX_COMPOUND = 16


class BulletOracle:
    """The oracle on PyBullet (DIRECT). One instance per process; collision shapes are cached."""

    def __init__(self, config: OracleConfig | None = None):
        import pybullet

        self.config = config or OracleConfig()
        self.pb = pybullet
        self.client = pybullet.connect(pybullet.DIRECT)
        self._shapes: dict[str, int] = {}
        self._settled: dict[str, np.ndarray] = {}
        plane = pybullet.createCollisionShape(pybullet.GEOM_PLANE, physicsClientId=self.client)
        self.ground = pybullet.createMultiBody(0, plane, physicsClientId=self.client)

    def _shapes_of(self, asset: ObjectModel) -> list[int]:
        """Compound collision shapes of the asset's convex parts (PyBullet takes <= 16 per compound)."""
        if asset.name not in self._shapes:
            folder = asset_sdf(asset).parent
            files = [str(folder / f"collision_{i:02d}.obj") for i in range(len(asset.parts))]
            chunks = [files[i:i + _MAX_COMPOUND] for i in range(0, len(files), _MAX_COMPOUND)]
            self._shapes[asset.name] = [
                self.pb.createCollisionShapeArray(shapeTypes=[self.pb.GEOM_MESH] * len(chunk), fileNames=chunk,
                                                  physicsClientId=self.client)
                for chunk in chunks]
        return self._shapes[asset.name]

    @staticmethod
    def _principal(asset: ObjectModel) -> np.ndarray:
        """X_OI: the inertial frame I (centre of mass, principal axes) in the asset frame O."""
        values, vectors = np.linalg.eigh(asset.I_SScm_O)
        if np.linalg.det(vectors) < 0:
            vectors[:, 0] *= -1
        X = np.eye(4)
        X[:3, :3], X[:3, 3] = vectors, asset.p_OScm
        return X

    def _create(self, asset: ObjectModel, X_WO: np.ndarray, dynamics: Dynamics) -> int:
        X_OI = self._principal(asset)
        inertia_diag = np.linalg.eigh(asset.I_SScm_O)[0] * dynamics.mass_scale
        shapes = self._shapes_of(asset)
        # Parts beyond the first compound ride on massless-ish links welded at the body frame O.
        extra = len(shapes) - 1
        body = self.pb.createMultiBody(
            baseMass=asset.mass_kg * dynamics.mass_scale,
            baseCollisionShapeIndex=shapes[0],
            basePosition=X_WO[:3, 3].tolist(),
            baseOrientation=Rotation.from_matrix(X_WO[:3, :3]).as_quat().tolist(),
            baseInertialFramePosition=X_OI[:3, 3].tolist(),
            baseInertialFrameOrientation=Rotation.from_matrix(X_OI[:3, :3]).as_quat().tolist(),
            linkMasses=[1e-6] * extra, linkCollisionShapeIndices=shapes[1:], linkVisualShapeIndices=[-1] * extra,
            linkPositions=[[0.0, 0.0, 0.0]] * extra, linkOrientations=[[0.0, 0.0, 0.0, 1.0]] * extra,
            linkInertialFramePositions=[[0.0, 0.0, 0.0]] * extra,
            linkInertialFrameOrientations=[[0.0, 0.0, 0.0, 1.0]] * extra,
            linkParentIndices=[0] * extra, linkJointTypes=[self.pb.JOINT_FIXED] * extra,
            linkJointAxis=[[0.0, 0.0, 1.0]] * extra,
            physicsClientId=self.client,
        )
        c = self.config
        friction = {
            "lateralFriction": c.friction if dynamics.friction is None else dynamics.friction,
            "spinningFriction": c.spinning_friction if dynamics.spinning_friction is None
            else dynamics.spinning_friction,
            "rollingFriction": c.rolling_friction if dynamics.rolling_friction is None else dynamics.rolling_friction,
        }
        self.pb.changeDynamics(body, -1, localInertiaDiagonal=inertia_diag.tolist(), physicsClientId=self.client,
                               **friction)
        for link in range(extra):
            self.pb.changeDynamics(body, link, physicsClientId=self.client, **friction)
        return body

    def _pose(self, body: int, X_OI: np.ndarray) -> np.ndarray:
        """X_WO from PyBullet's base pose, which is that of the inertial frame I."""
        position, quaternion = self.pb.getBasePositionAndOrientation(body, physicsClientId=self.client)
        X_WI = np.eye(4)
        X_WI[:3, :3], X_WI[:3, 3] = Rotation.from_quat(quaternion).as_matrix(), position
        return X_WI @ np.linalg.inv(X_OI)

    def _simulate(self, watch: int) -> tuple[float, bool]:
        """Step until `watch` settles or the simulated-time limit; (simulated time, settled)."""
        c = self.config
        t, still = 0.0, 0
        while t < c.max_sim_time_s:
            self.pb.stepSimulation(physicsClientId=self.client)
            t += c.time_step_s
            v, w = self.pb.getBaseVelocity(watch, physicsClientId=self.client)
            if t >= c.min_sim_time_s and np.linalg.norm(v) < c.settle_linear_m_s and \
                    np.linalg.norm(w) < c.settle_angular_rad_s:
                still += 1
                if still >= c.settled_steps:
                    return t, True
            else:
                still = 0
        return t, False

    def settled_support_pose(self, support: ObjectModel, dynamics: Dynamics = NOMINAL) -> np.ndarray:
        """X_WS of the support after it settles on the ground from its canonical pose."""
        key = support.name if dynamics == NOMINAL else None
        if key in self._settled:
            return self._settled[key]
        self._world(dynamics)
        body = self._create(support, np.eye(4), dynamics)
        self._simulate(body)
        X_WS = self._pose(body, self._principal(support))
        self.pb.removeBody(body, physicsClientId=self.client)
        if key is not None:
            self._settled[key] = X_WS
        return X_WS

    def _world(self, dynamics: Dynamics) -> None:
        self.pb.setGravity(*dynamics.gravity, physicsClientId=self.client)
        self.pb.setPhysicsEngineParameter(fixedTimeStep=self.config.time_step_s, numSolverIterations=50,
                                          physicsClientId=self.client)

    def drop(self, obj: ObjectModel, support: ObjectModel | None, X_SO_start: np.ndarray,
             dynamics: Dynamics = NOMINAL) -> np.ndarray:
        """Release the object at X_SO_start above the settled support; return its resting X_SO."""
        X_WS = self.settled_support_pose(support, dynamics) if support is not None else np.eye(4)
        self._world(dynamics)
        support_body = self._create(support, X_WS, dynamics) if support is not None else None
        body = self._create(obj, X_WS @ X_SO_start, dynamics)
        try:
            self._simulate(body)
            X_WS_rest = self._pose(support_body, self._principal(support)) if support is not None else X_WS
            return np.linalg.inv(X_WS_rest) @ self._pose(body, self._principal(obj))
        finally:
            for b in (body, support_body):
                if b is not None:
                    self.pb.removeBody(b, physicsClientId=self.client)

    def recovers(self, obj: ObjectModel, support: ObjectModel | None, X_SO: np.ndarray, tilt_deg: float = 3.0,
                 tol_m: float = 0.01, tol_deg: float = 5.0) -> bool:
        """Whether the resting pose X_SO is a stable equilibrium, not a balanced one (a hammer standing
        on its handle, which a deterministic simulation may keep upright): released tilted by
        +-`tilt_deg` about either horizontal axis through the centre of mass (`TILT_AXES`, raised clear
        of the support), the object comes back to rest within `tol_m` / `tol_deg` of X_SO."""
        return all(self.recovers_from_tilt(obj, support, X_SO, axis, tilt_deg, tol_m, tol_deg)
                   for axis in range(len(TILT_AXES)))

    def recovers_from_tilt(self, obj: ObjectModel, support: ObjectModel | None, X_SO: np.ndarray, axis: int,
                           tilt_deg: float = 3.0, tol_m: float = 0.01, tol_deg: float = 5.0) -> bool:
        """`recovers` for one of its tilts: about `TILT_AXES[axis]` (in W)."""
        X_WS = self.settled_support_pose(support) if support is not None else np.eye(4)
        X_WO = X_WS @ X_SO
        p_WScm = X_WO[:3, :3] @ obj.p_OScm + X_WO[:3, 3]
        lift_m = 0.5 * float(np.max(obj.extents_m)) * np.sin(np.radians(tilt_deg)) + self.config.raise_m
        R = Rotation.from_rotvec(np.radians(tilt_deg) * TILT_AXES[axis]).as_matrix()
        X_start = np.eye(4)
        X_start[:3, :3] = R @ X_WO[:3, :3]
        X_start[:3, 3] = R @ (X_WO[:3, 3] - p_WScm) + p_WScm + [0.0, 0.0, lift_m]
        d_m, d_deg = pose_change(X_SO, self.drop(obj, support, np.linalg.inv(X_WS) @ X_start))
        return d_m <= tol_m and d_deg <= tol_deg

    def rest_pose(self, obj: ObjectModel, support: ObjectModel | None, X_SO: np.ndarray,
                  max_shift_m: float) -> np.ndarray | None:
        """Where the object released at X_SO comes to rest (X_SO) if the protocol passes it there; one
        that fails by coming to rest within `max_shift_m` (toppled, slid or still moving: a tilted
        proposal that falls flat) gets a second check from its resting pose. None if neither passes."""
        result = self.check(obj, support, X_SO)
        if not result.stable:
            if result.reason not in ("toppled", "slid", "not_settled") or result.object_translation_m > max_shift_m:
                return None
            result = self.check(obj, support, result.X_SO_rest)
            if not result.stable:
                return None
        return result.X_SO_rest

    def check(self, obj: ObjectModel, support: ObjectModel | None, X_SO: np.ndarray,
              dynamics: Dynamics = NOMINAL) -> StabilityResult:
        c = self.config
        X_WS = self.settled_support_pose(support, dynamics) if support is not None else np.eye(4)
        self._world(dynamics)
        support_body = self._create(support, X_WS, dynamics) if support is not None else None
        X_WO_target = X_WS @ X_SO
        X_WO_start = X_WO_target.copy()
        X_WO_start[2, 3] += c.raise_m
        body = self._create(obj, X_WO_start, dynamics)
        bodies = [b for b in (body, support_body) if b is not None]
        try:
            self.pb.performCollisionDetection(physicsClientId=self.client)
            depth = 0.0
            for other in (self.ground, support_body):
                if other is not None:
                    points = self.pb.getClosestPoints(body, other, 0.0, physicsClientId=self.client)
                    depth = max([depth] + [-p[8] for p in points])
            if depth > c.penetration_tol_m:
                return StabilityResult(False, "penetration", X_SO.copy(), np.zeros((0, 3)), 0.0, 0.0, 0.0, 0.0, 0.0)
            sim_time, settled = self._simulate(body)
            X_WO_rest = self._pose(body, self._principal(obj))
            X_WS_rest = self._pose(support_body, self._principal(support)) if support is not None else X_WS
            on_support = self.pb.getContactPoints(body, support_body, physicsClientId=self.client) \
                if support is not None else self.pb.getContactPoints(body, self.ground, physicsClientId=self.client)
            on_ground = self.pb.getContactPoints(body, self.ground, physicsClientId=self.client)
            stable, reason, dp, dth, sp, sth = verdict(
                c, X_WO_target, X_WO_rest, X_WS, X_WS_rest, bool(on_support), bool(on_ground), settled,
                support is not None)
            X_SW = np.linalg.inv(X_WS_rest)
            contacts_W = np.array([p[6] for p in on_support]).reshape(-1, 3)
            contacts_S = contacts_W @ X_SW[:3, :3].T + X_SW[:3, 3]
            return StabilityResult(stable, reason, X_SW @ X_WO_rest, contacts_S, dp, dth, sp, sth, sim_time)
        finally:
            for b in bodies:
                self.pb.removeBody(b, physicsClientId=self.client)


@functools.cache
def bullet_oracle() -> BulletOracle:
    """The process's shared PyBullet oracle."""
    return BulletOracle()
