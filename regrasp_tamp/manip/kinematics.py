"""Inverse kinematics of the UR5 for the gripper's grasp frame G: analytic seeds, Drake IK, typed results.

`ur5_analytic_ik` solves the published UR5 DH model in closed form (up to 8 solutions). `ArmIK`
poses the problem in Drake's `InverseKinematics` on the planning plant of a `CollisionWorld`:
a position and an orientation constraint on `grasp_frame`, the arm inside the planning joint box,
every other position (fingers, objects) fixed to the world's current state, and a
`MinimumDistanceLowerBoundConstraint` built on the world's `SceneGraphCollisionChecker` (so it sees
the arrangement and the held object). SNOPT (IPOPT when SNOPT is not available) solves it from the
collision-free closed-form solutions first, then from random seeds, up to `IkConfig.max_restarts`
solves; when the closed form finds nothing (near a singular wrist or the workspace boundary),
`fallback_restarts` solves without the collision constraint look for the pose first. With the
full pose fixed the arm has no redundancy: if every closed-form solution collides the answer is
IN_COLLISION at once, without futile restarts. Every returned solution is verified afterwards
(pose error by forward kinematics, collision by the checker). Failures are values with a reason,
never exceptions.

Planning joint box (`PLANNING_Q_LOWER`, `PLANNING_Q_UPPER`): the UR5 model allows +-2 pi on every
joint (manual); planning uses [-pi, pi] on every joint (one turn: no cable wind-up, and every
angle still has a representative) and restricts the shoulder lift to [-pi, 0], which keeps the
upper arm above the table plane the robot stands on.
"""

from __future__ import annotations

import enum
import time
from dataclasses import dataclass, field

import numpy as np
from pydrake.common.eigen_geometry import AngleAxis
from pydrake.math import RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics, MinimumDistanceLowerBoundConstraint
from pydrake.solvers import IpoptSolver, SnoptSolver, SolverOptions

from regrasp_tamp.manip.collision import CollisionWorld
from regrasp_tamp.sim.robot import HOME_Q, UR5_DH_A, UR5_DH_D, ur5_dh_forward_kinematics

PLANNING_Q_LOWER = np.array([-np.pi, -np.pi, -np.pi, -np.pi, -np.pi, -np.pi])
PLANNING_Q_UPPER = np.array([np.pi, 0.0, np.pi, np.pi, np.pi, np.pi])
R_FLIP = np.diag([-1.0, -1.0, 1.0])  # G rotated by pi about its z axis: the same grasp, fingers swapped


class IkFailure(enum.Enum):
    UNREACHABLE = "unreachable"  # no arm configuration in the planning box reaches the pose
    IN_COLLISION = "in_collision"  # the pose is reachable, but every solution found collides


@dataclass(frozen=True)
class IkConfig:
    """Tolerances and effort of `ArmIK.solve`."""

    position_tolerance_m: float = 1e-4  # verified on the result; the constraints ask for half
    orientation_tolerance_rad: float = 1e-3
    min_distance_m: float = 0.001  # robot clearance required from everything (and from itself)
    influence_distance_offset_m: float = 0.02
    max_restarts: int = 10  # optimizer solves, analytic seeds included
    fallback_restarts: int = 4  # solves without collision constraint when the closed form finds nothing
    seed: int = 0


@dataclass(frozen=True)
class IkResult:
    """Arm configuration q (6,) with G at the target pose, or a failure with its reason."""

    q: np.ndarray | None = field(repr=False)
    failure: IkFailure | None
    message: str
    position_error_m: float = float("nan")
    orientation_error_rad: float = float("nan")
    clearance_m: float = float("nan")
    flipped: bool = False  # True when q reaches the target rotated by pi about z_G (symmetric gripper)
    attempts: int = 0
    solve_time_s: float = 0.0

    @property
    def success(self) -> bool:
        return self.failure is None


def ur5_analytic_ik(X_DF: np.ndarray) -> np.ndarray:
    """All closed-form solutions (k, 6), k <= 8, for the flange pose X_DF in the UR5 DH base frame D.

    Angles are in (-pi, pi]ish (not wrapped); wrist-singular branches (sin q5 = 0) are skipped.
    """
    q, valid = ur5_analytic_ik_batch(np.asarray(X_DF, float)[None])
    return q[0][valid[0]]


def ur5_analytic_ik_batch(X_DF: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """`ur5_analytic_ik` for N flange poses X_DF (N, 4, 4) at once: every branch q (N, 8, 6) and
    whether it is a solution (N, 8), in the order (shoulder, wrist, elbow) branch."""
    d1, _, _, d4, d5, d6 = UR5_DH_D
    _, a2, a3, _, _, _ = UR5_DH_A
    R, p_F = X_DF[:, :3, :3], X_DF[:, :3, 3]
    p5 = p_F - d6 * R[:, :, 2]  # wrist centre (origin of DH frame 5)
    r = np.hypot(p5[:, 0], p5[:, 1])
    ok_r = r >= abs(d4) + 1e-12
    phi, offset = np.arctan2(p5[:, 1], p5[:, 0]), np.arcsin(np.clip(d4 / np.maximum(r, 1e-12), -1.0, 1.0))
    q1 = np.stack([phi + offset, phi + np.pi - offset], axis=1)  # (N, 2)
    s1, c1 = np.sin(q1), np.cos(q1)
    c5 = R[:, None, 0, 2] * s1 - R[:, None, 1, 2] * c1  # z_F . z_1
    ok5 = np.abs(c5) <= 1.0 + 1e-9
    zero, one = np.zeros_like(c1), np.ones_like(c1)
    R_D1 = np.stack([np.stack([c1, zero, s1], -1), np.stack([s1, zero, -c1], -1), np.stack([zero, one, zero], -1)],
                    -2)  # (N, 2, 3, 3)
    M = np.einsum("nbji,njk->nbik", R_D1, R)  # = Rz(q2 + q3 + q4) Ry(-q5) Rz(q6)
    p1 = np.einsum("nbji,nj->nbi", R_D1, p5 - np.array([0.0, 0.0, d1]))
    acos5 = np.arccos(np.clip(c5, -1, 1))
    q5 = np.stack([acos5, -acos5], axis=2)  # (N, 2, 2)
    sb = np.sin(-q5)
    ok_sb = np.abs(sb) >= 1e-9
    sb = np.where(ok_sb, sb, 1.0)
    q234 = np.arctan2(M[:, :, None, 1, 2] / sb, M[:, :, None, 0, 2] / sb)
    q6 = np.arctan2(M[:, :, None, 2, 1] / sb, -M[:, :, None, 2, 0] / sb)
    x = p1[:, :, None, 0] - d5 * np.sin(q234)
    y = p1[:, :, None, 1] + d5 * np.cos(q234)
    c3 = (x * x + y * y - a2 * a2 - a3 * a3) / (2 * a2 * a3)
    ok3 = np.abs(c3) <= 1.0 + 1e-9
    acos3 = np.arccos(np.clip(c3, -1, 1))
    q3 = np.stack([acos3, -acos3], axis=3)  # (N, 2, 2, 2)
    q2 = np.arctan2(y, x)[..., None] - np.arctan2(a3 * np.sin(q3), a2 + a3 * np.cos(q3))
    shape = q3.shape
    q = np.stack([np.broadcast_to(q1[:, :, None, None], shape), q2, q3, q234[..., None] - q2 - q3,
                  np.broadcast_to(q5[..., None], shape), np.broadcast_to(q6[..., None], shape)], axis=-1)
    valid = ok_r[:, None, None, None] & ok5[:, :, None, None] & ok_sb[..., None] & ok3[..., None]
    return q.reshape(-1, 8, 6), np.broadcast_to(valid, shape).reshape(-1, 8)


_TURNS = np.arange(-3.0, 4.0)  # 2-pi turns tried per joint: closed-form angles lie well within 7 pi


def wrap_into_box(q: np.ndarray, q_ref: np.ndarray, lower: np.ndarray = PLANNING_Q_LOWER,
                  upper: np.ndarray = PLANNING_Q_UPPER) -> np.ndarray:
    """Per configuration of q (k, 6), its 2-pi equivalent inside [lower, upper] closest to q_ref;
    the rows (m, 6), m <= k, of the configurations whose every joint fits."""
    wrapped, fits = _wrapped(q, q_ref, lower, upper)
    return wrapped[fits]


def _wrapped(q: np.ndarray, q_ref: np.ndarray, lower: np.ndarray = PLANNING_Q_LOWER,
             upper: np.ndarray = PLANNING_Q_UPPER) -> tuple[np.ndarray, np.ndarray]:
    """`wrap_into_box` for every row (k, 6), and whether the row fits (k,)."""
    q = np.asarray(q, float).reshape(-1, 6)
    candidates = q[:, :, None] + 2 * np.pi * _TURNS  # (k, 6, turns)
    eps = 2 * np.pi * 1e-9
    fits = (candidates >= lower[:, None] - eps) & (candidates <= upper[:, None] + eps)
    distance = np.where(fits, np.abs(candidates - np.asarray(q_ref, float)[:, None]), np.inf)
    best = np.take_along_axis(candidates, distance.argmin(axis=2)[:, :, None], axis=2)[:, :, 0]
    return np.clip(best, lower, upper), fits.any(axis=2).all(axis=1)


def pose_error(X_a: np.ndarray, X_b: np.ndarray) -> tuple[float, float]:
    """(position error in m, rotation angle in rad) between two poses."""
    dR = X_a[:3, :3].T @ X_b[:3, :3]
    angle = float(np.arccos(np.clip((np.trace(dR) - 1.0) / 2.0, -1.0, 1.0)))
    return float(np.linalg.norm(X_a[:3, 3] - X_b[:3, 3])), angle


class ArmIK:
    """IK for G on the UR5 of a `CollisionWorld`, collision-aware through the world's checker."""

    def __init__(self, world: CollisionWorld, config: IkConfig | None = None):
        self.world = world
        self.config = config or IkConfig()
        self._checker_context = world.checker.MakeStandaloneModelContext()
        self._solver = SnoptSolver() if SnoptSolver().available() and SnoptSolver().enabled() else IpoptSolver()
        self._options = SolverOptions()
        if self._solver.solver_id() == SnoptSolver.id():
            self._options.SetOption(SnoptSolver.id(), "Major feasibility tolerance", 1e-8)
        else:
            self._options.SetOption(IpoptSolver.id(), "constr_viol_tol", 1e-8)
        self._rng = np.random.default_rng(self.config.seed)
        plant = world.plant
        self._G = plant.GetFrameByName("grasp_frame", world.gripper)
        self._arm_index = world.arm_position_indices
        self._fixed_index = np.setdiff1d(np.arange(plant.num_positions()), self._arm_index)

    @property
    def solver_name(self) -> str:
        return self._solver.solver_id().name()

    def analytic_solutions(self, X_WG: np.ndarray, q_ref: np.ndarray | None = None) -> np.ndarray:
        """Closed-form configurations (k, 6) inside the planning box reaching X_WG, nearest q_ref first."""
        return self.analytic_solutions_batch(np.asarray(X_WG, float)[None], q_ref)[0]

    def analytic_solutions_batch(self, X_WGs: np.ndarray, q_ref: np.ndarray | None = None) -> list[np.ndarray]:
        """`analytic_solutions` for N poses X_WGs (N, 4, 4) of G in W, computed together."""
        q_ref = np.asarray(HOME_Q if q_ref is None else q_ref, float)
        X_DFs = np.linalg.inv(self.world.X_W_dh) @ np.asarray(X_WGs, float) @ np.linalg.inv(self.world.X_flange_G)
        q, valid = ur5_analytic_ik_batch(X_DFs)
        wrapped, fits = _wrapped(q.reshape(-1, 6), q_ref)
        wrapped, valid = wrapped.reshape(q.shape), valid & fits.reshape(valid.shape)
        error = np.abs(ur5_dh_forward_kinematics(wrapped) - X_DFs[:, None])
        valid &= np.all(error <= 1e-6 + 1e-5 * np.abs(X_DFs[:, None]), axis=(2, 3))
        out = []
        for q_k, ok in zip(wrapped, valid):
            q_k = q_k[ok]
            out.append(q_k[np.argsort(np.linalg.norm(q_k - q_ref, axis=1))] if len(q_k) else q_k)
        return out

    def _program(self, X_WG: np.ndarray, with_collision: bool, min_distance_m: float):
        plant, cfg = self.world.plant, self.config
        context = self._checker_context.plant_context()
        ik = InverseKinematics(plant, context, with_joint_limits=False)
        q = ik.q()
        p = X_WG[:3, 3]
        tol = 0.5 * cfg.position_tolerance_m / np.sqrt(3.0)  # half: the solver's feasibility tolerance
        ik.AddPositionConstraint(self._G, np.zeros(3), plant.world_frame(), p - tol, p + tol)
        ik.AddOrientationConstraint(plant.world_frame(), RotationMatrix(X_WG[:3, :3]), self._G, RotationMatrix(),
                                    0.5 * cfg.orientation_tolerance_rad)
        prog = ik.get_mutable_prog()
        fixed = self._fixed_index
        template = self.world.full_q(np.zeros(6))
        prog.AddBoundingBoxConstraint(template[fixed], template[fixed], q[fixed])
        prog.AddBoundingBoxConstraint(PLANNING_Q_LOWER, PLANNING_Q_UPPER, q[self._arm_index])
        if with_collision:
            constraint = MinimumDistanceLowerBoundConstraint(
                self.world.checker, min_distance_m, self._checker_context, None, cfg.influence_distance_offset_m)
            prog.AddConstraint(constraint, q)
        return prog, q, template

    def _solve_from(self, prog, q, template: np.ndarray, seed: np.ndarray) -> np.ndarray | None:
        guess = template.copy()
        guess[self._arm_index] = seed
        result = self._solver.Solve(prog, guess, self._options)
        return result.GetSolution(q)[self._arm_index] if result.is_success() else None

    def _verify(self, q: np.ndarray, X_WG: np.ndarray, check_collision: bool, min_distance_m: float):
        pos, ang = pose_error(self.world.X_WG(q), X_WG)
        ok = pos <= self.config.position_tolerance_m and ang <= self.config.orientation_tolerance_rad
        ok &= bool(np.all(q >= PLANNING_Q_LOWER - 1e-9) and np.all(q <= PLANNING_Q_UPPER + 1e-9))
        clearance = self.world.clearance_m(q) if check_collision else float("nan")
        if check_collision:
            ok &= self.world.is_collision_free(q) and clearance >= min_distance_m - 1e-5
        return ok, pos, ang, clearance

    def solve(self, X_WG: np.ndarray, *, q_ref: np.ndarray | None = None, seeds: np.ndarray | None = None,
              check_collision: bool = True, allow_flip: bool = False, min_distance_m: float | None = None) -> IkResult:
        """An arm configuration putting G at X_WG (4x4, in W), nearest q_ref's branch first.

        `seeds` (k, 6) are tried after the analytic solutions; `allow_flip` also accepts G rotated
        by pi about z_G (the two-finger gripper is symmetric). The world's current arrangement,
        finger opening and held object are what the collision constraint sees.
        """
        start = time.perf_counter()
        cfg = self.config
        min_distance = cfg.min_distance_m if min_distance_m is None else min_distance_m
        q_ref = np.asarray(HOME_Q if q_ref is None else q_ref, float)
        targets = [(X_WG, False)]
        if allow_flip:
            X_flip = X_WG.copy()
            X_flip[:3, :3] = X_WG[:3, :3] @ R_FLIP
            targets.append((X_flip, True))
        # The closed form gives every solution (away from singular wrists); with the pose fixed the arm
        # has no redundancy, so a colliding analytic solution cannot be repaired and the free ones
        # are the seeds worth solving from.
        seeds_free, colliding = [], []
        for k, solutions in enumerate(self.analytic_solutions_batch(np.array([X for X, _ in targets]), q_ref)):
            for q in solutions:
                free = not check_collision or (self.world.is_collision_free(q)
                                               and self.world.clearance_m(q) >= min_distance)
                (seeds_free if free else colliding).append((q, k))
        seeds_free.sort(key=lambda s: np.linalg.norm(s[0] - q_ref))
        extra = [(q, k) for q in ([] if seeds is None else np.atleast_2d(seeds)) for k in range(len(targets))]
        attempts = 0
        if not seeds_free and not colliding:
            # Near a singular wrist or the workspace boundary: look for the pose without collisions.
            for seed in self._fallback_seeds(targets[0][0], q_ref, extra):
                attempts += 1
                sol = self._solve_from(*self._program(targets[0][0], False, min_distance), seed)
                if sol is not None and self._verify(sol, targets[0][0], False, min_distance)[0]:
                    if not check_collision or (self.world.is_collision_free(sol)
                                               and self.world.clearance_m(sol) >= min_distance):
                        seeds_free.append((sol, 0))
                    else:
                        colliding.append((sol, 0))
                    break
        random = [(q, i % len(targets)) for i, q in
                  enumerate(self._rng.uniform(PLANNING_Q_LOWER, PLANNING_Q_UPPER, (cfg.max_restarts, 6)))]
        # Random restarts only back up free seeds that the optimizer failed to polish: when every
        # closed-form solution collides, no other solution exists for them to find.
        candidates = seeds_free + extra + (random if seeds_free else [])
        programs: dict[int, tuple] = {}
        for seed, k in candidates[:max(cfg.max_restarts - attempts, len(seeds_free))]:
            X, flip = targets[k]
            if k not in programs:
                programs[k] = self._program(X, check_collision, min_distance)
            attempts += 1
            sol = self._solve_from(*programs[k], seed)
            if sol is None:
                continue
            ok, pos, ang, clearance = self._verify(sol, X, check_collision, min_distance)
            if ok:
                return IkResult(sol, None, f"solved ({self.solver_name})", pos, ang, clearance, flip, attempts,
                                time.perf_counter() - start)
        elapsed = time.perf_counter() - start
        if colliding or seeds_free:
            example = (colliding or seeds_free)[0][0]
            return IkResult(None, IkFailure.IN_COLLISION,
                            f"pose reachable but no solution keeps {min_distance * 1000:.1f} mm clearance "
                            f"(e.g. {self.world.describe_collision(example, min_distance)})",
                            attempts=attempts, solve_time_s=elapsed)
        p = X_WG[:3, 3]
        return IkResult(None, IkFailure.UNREACHABLE,
                        f"no arm configuration in the planning joint box puts G at "
                        f"[{p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}] with that orientation",
                        attempts=attempts, solve_time_s=elapsed)

    def _fallback_seeds(self, X_WG: np.ndarray, q_ref: np.ndarray, extra: list) -> list[np.ndarray]:
        """Seeds when the closed form finds nothing: analytic solutions of slightly rotated targets,
        the caller's seeds, then random configurations; `IkConfig.fallback_restarts` of them."""
        seeds = [q for q, _ in extra]
        for axis in np.eye(3):
            X = X_WG.copy()
            X[:3, :3] = X_WG[:3, :3] @ RotationMatrix(AngleAxis(0.02, axis)).matrix()
            seeds.extend(self.analytic_solutions(X, q_ref)[:1])
        seeds.extend(self._rng.uniform(PLANNING_Q_LOWER, PLANNING_Q_UPPER, (self.config.fallback_restarts, 6)))
        return seeds[:self.config.fallback_restarts]
