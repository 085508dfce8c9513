"""Validity of grasping and placement operations in an arrangement, with their arm configurations.

A grasping operation (object at X_WO, grasp G): the hand is empty and open (`approach_opening_m`).
1. IK for G at X_WG = X_WO X_OG (or G turned by pi about z_G: the fingers are interchangeable, and
   the returned grasp then has p and q swapped), collision-free against everything, the object
   included (the open fingers must straddle it).
2. Approach: pre-grasp at X_WG translated by -`approach_offset_m` along z_G; the joint-space
   segment pre-grasp -> grasp is checked densely and must track the straight line.
3. Closing: the fingers, at the grasp configuration, are checked every 2 mm from open down to just
   above the grasp width plus `finger_clearance_m` per side: nothing may be met before the contacts.
4. Lift (retreat with the object): G raised by `lift_m` along +z_W (a retreat along -z_G would drag
   a side-grasped object across its support). The robot is checked over the whole segment without
   the object; the object, attached to the gripper, over the part where it has risen by at least
   `contact_tolerance_m` (it starts in resting contact with its support).

A placement operation (object held with grasp G, placed at X_WO'): the mirror image. The place
configuration puts G at X_WO' X_OG (no flip: the object turns with G); the descent from `lift_m`
above is checked like the lift; then the fingers open (checked at the closing check's openings, the
object now in the scene at X_WO'), and the gripper retreats by `approach_offset_m` along -z_G.
"""

from __future__ import annotations

import enum
import time
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from regrasp_tamp.gripper import (
    FINGER_CLEARANCE_M,
    GRIPPER_MAX_OPENING_M,
    MAX_GRASP_WIDTH_M,
    GripperGeometry,
    X_OG_from_grasp,
    X_OGs_from_grasps,
)
from regrasp_tamp.manip.collision import DEFAULT_STEP_M, TABLE_BODY, CollisionWorld, HeldObject
from regrasp_tamp.manip.grasp_synthesis import GraspCandidate
from regrasp_tamp.manip.gripper_probe import GripperProbe
from regrasp_tamp.manip.kinematics import ArmIK, IkFailure, IkResult
from regrasp_tamp.object_model import ObjectModel
from regrasp_tamp.scene import Grasp, Scene

TARGET_GRASP_SURFACE_TOL_M = 0.006  # a target grasp's contacts may lie this far from the target's mesh


class OperationFailure(enum.Enum):
    TOO_WIDE = "too_wide"
    UNREACHABLE = "unreachable"
    GRASP_IN_COLLISION = "grasp_in_collision"
    APPROACH_IN_COLLISION = "approach_in_collision"
    FINGERS_BLOCKED = "fingers_blocked"
    LIFT_IN_COLLISION = "lift_in_collision"
    PLACE_IN_COLLISION = "place_in_collision"
    DESCENT_IN_COLLISION = "descent_in_collision"
    RELEASE_IN_COLLISION = "release_in_collision"
    RETREAT_IN_COLLISION = "retreat_in_collision"


@dataclass(frozen=True)
class OperationConfig:
    approach_offset_m: float = 0.05  # pre-grasp and post-release retreat distance along -z_G
    lift_m: float = 0.05  # lift after grasping, and height of the pre-place pose, along +z_W
    contact_tolerance_m: float = 0.005  # height over which the object is in contact with its support
    finger_clearance_m: float = FINGER_CLEARANCE_M  # closing is checked down to width + 2x this
    # The arm's clearance from the table at the grasp and place configurations, if less than the IK's
    # (elsewhere, and from everything else, the IK's 1 mm): a pinch of a thin object lying there
    # reaches down to the table. None: the IK's.
    table_clearance_at_object_m: float | None = None
    approach_opening_m: float = GRIPPER_MAX_OPENING_M  # the open hand, for approach and release
    step_m: float = DEFAULT_STEP_M  # dense checks: no robot point moves more than this between samples
    max_line_deviation_m: float = 0.005  # straight-line segments: G's distance from the Cartesian line
    # The fingers may come this much farther into the model of the object they close on or let go of than
    # the robot's padding against objects allows (an estimated model's surface stands out of the true one)
    grip_tolerance_m: float = 0.0


@dataclass(frozen=True)
class GraspOperation:
    """Picking `object_name` at X_WO with `grasp` (as executed: p and q swapped if the IK flipped G)."""

    object_name: str
    grasp: Grasp
    X_WO: np.ndarray = field(repr=False)
    X_WG: np.ndarray = field(repr=False)
    q_pregrasp: np.ndarray | None = field(repr=False)
    q_grasp: np.ndarray | None = field(repr=False)
    q_lift: np.ndarray | None = field(repr=False)
    failure: OperationFailure | None
    message: str
    approach_opening_m: float = GRIPPER_MAX_OPENING_M
    time_s: float = 0.0

    @property
    def success(self) -> bool:
        return self.failure is None

    @property
    def held(self) -> HeldObject:
        return HeldObject(self.object_name, self.grasp)


@dataclass(frozen=True)
class PlaceOperation:
    """Placing the held `object_name` (held with `grasp`) at X_WO."""

    object_name: str
    grasp: Grasp
    X_WO: np.ndarray = field(repr=False)
    X_WG: np.ndarray = field(repr=False)
    q_preplace: np.ndarray | None = field(repr=False)
    q_place: np.ndarray | None = field(repr=False)
    q_retreat: np.ndarray | None = field(repr=False)
    failure: OperationFailure | None
    message: str
    release_opening_m: float = GRIPPER_MAX_OPENING_M
    time_s: float = 0.0

    @property
    def success(self) -> bool:
        return self.failure is None


@dataclass(frozen=True)
class GraspSearch:
    """Valid grasping operations found among ranked candidates, and why the others failed."""

    operations: tuple[GraspOperation, ...]
    num_checked: int
    failures: dict[str, int]
    time_s: float


def _translate(X: np.ndarray, d: np.ndarray) -> np.ndarray:
    out = X.copy()
    out[:3, 3] += d
    return out


def target_grasp_infeasibility(scene: Scene, target: ObjectModel | None = None,
                               covering: bool = False) -> str | None:
    """Why the scene's target grasp can never be achieved by this gripper, or None: its contact
    points wider apart than the open gripper (less the finger clearance), or (given the target's
    model `target`, the grasp in its frame) off the model's surface. `covering`: the model is an
    estimate that contains the object and reaches beyond it (filled cavities, a hull over a
    handle), so a contact inside one of its parts counts as on it."""
    import trimesh

    grasp = scene.target_grasp
    if grasp.width > MAX_GRASP_WIDTH_M:
        return (f"target grasp infeasible for the gripper: its contact points are {grasp.width * 1000:.1f} mm "
                f"apart, the gripper closes on at most {MAX_GRASP_WIDTH_M * 1000:.0f} mm")
    if target is None:
        return None
    contacts_O = np.stack([grasp.p_Op, grasp.p_Oq])
    _, distance, _ = trimesh.proximity.closest_point(target.mesh, contacts_O)
    if covering:
        distance[np.any([part.mesh.contains(contacts_O) for part in target.parts], axis=0)] = 0.0
    if distance.max() > TARGET_GRASP_SURFACE_TOL_M:
        return (f"target grasp infeasible: a contact point lies {distance.max() * 1000:.1f} mm from the surface of "
                f"'{scene.target_object}' as modelled ({target.name})")
    return None


def _swapped(grasp: Grasp) -> Grasp:
    return Grasp(grasp.p_Oq.copy(), grasp.p_Op.copy(), grasp.d_O.copy())


class _Fail(Exception):
    def __init__(self, failure: OperationFailure, message: str):
        super().__init__(message)
        self.failure, self.message = failure, message


class OperationChecker:
    """Checks grasping and placement operations in a `CollisionWorld` (its current arrangement)."""

    def __init__(self, world: CollisionWorld, ik: ArmIK | None = None, config: OperationConfig | None = None):
        self.world = world
        self.ik = ik or ArmIK(world)
        self.config = config or OperationConfig()
        self._corners_G = GripperGeometry().corners_G(self.config.approach_opening_m)
        self._table = self._table_slab()
        self._probe: GripperProbe | None = None

    def _table_slab(self) -> tuple[np.ndarray, np.ndarray] | None:
        """(lower, upper) corners of the table's box in W (axis-aligned tables only), or None."""
        from pydrake.geometry import Box

        plant = self.world.plant
        inspector = self.world.checker.model().scene_graph().model_inspector()
        body = plant.GetBodyByName(TABLE_BODY)
        X_WT = self.world.scene.X_WT
        for g in plant.GetCollisionGeometriesForBody(body):
            shape = inspector.GetShape(g)
            if isinstance(shape, Box) and np.allclose(np.abs(X_WT[:3, :3]), np.eye(3)):
                X_WB = X_WT @ inspector.GetPoseInFrame(g).GetAsMatrix4()
                half = 0.5 * np.abs(X_WT[:3, :3] @ np.asarray(shape.size()))
                return X_WB[:3, 3] - half, X_WB[:3, 3] + half
        return None

    def gripper_in_table(self, X_WG: np.ndarray) -> bool:
        """Does a corner of the open gripper at X_WG lie inside the table's slab? (no IK needed)"""
        return bool(self.grippers_in_table(np.asarray(X_WG)[None])[0])

    def grippers_in_table(self, X_WGs: np.ndarray) -> np.ndarray:
        """`gripper_in_table` for each pose X_WGs (N, 4, 4): (N,) bool."""
        if self._table is None:
            return np.zeros(len(X_WGs), bool)
        corners = np.einsum("cj,nij->nci", self._corners_G, X_WGs[:, :3, :3]) + X_WGs[:, None, :3, 3]
        lower, upper = self._table
        return np.any(np.all((corners > lower) & (corners < upper), axis=2), axis=1)

    def gripper_collides(self, X_WG: np.ndarray, arrangement: dict[str, np.ndarray],
                         opening_m: float | None = None) -> bool:
        """Does the gripper alone (open, or at `opening_m`), with G at X_WG, meet the table or an
        object of `arrangement`? (`GripperProbe`, built on first use; no IK.)"""
        if self._probe is None:
            self._probe = GripperProbe(self.world.scene, self.world.models, self.config.approach_opening_m)
        return self._probe.collides(X_WG, arrangement, opening_m)

    # ---- helpers ---------------------------------------------------------------------------

    def _solve(self, X_WG: np.ndarray, q_ref, in_collision: OperationFailure, what: str,
               allow_flip: bool = False, at_object: bool = False) -> IkResult:
        """IK for G at X_WG; `at_object` (the grasp and place configurations): closer to the table
        than the IK's clearance is allowed down to `table_clearance_at_object_m`."""
        result = self.ik.solve(X_WG, q_ref=q_ref, allow_flip=allow_flip)
        nearest = self.config.table_clearance_at_object_m
        if not result.success and at_object and nearest is not None and result.failure is IkFailure.IN_COLLISION:
            nearer = self.ik.solve(X_WG, q_ref=q_ref, allow_flip=allow_flip, min_distance_m=nearest)
            if nearer.success and all(c.other_body == TABLE_BODY
                                      for c in self.world.contacts(nearer.q, self.ik.config.min_distance_m)):
                return nearer
        if result.success:
            return result
        failure = OperationFailure.UNREACHABLE if result.failure is IkFailure.UNREACHABLE else in_collision
        raise _Fail(failure, f"{what}: {result.message}")

    def _line_samples(self, q_a: np.ndarray, q_b: np.ndarray, failure: OperationFailure,
                      what: str) -> tuple[np.ndarray, np.ndarray]:
        """Dense samples of the joint segment q_a -> q_b and G's positions; G must keep to its line."""
        samples = self.world.segment_samples(q_a, q_b, self.config.step_m)
        p = self.world.p_WG(samples)
        a, b = p[0], p[-1]
        u = (b - a) / max(np.linalg.norm(b - a), 1e-12)
        off_line = np.linalg.norm((p - a) - np.outer((p - a) @ u, u), axis=1).max()
        if off_line > self.config.max_line_deviation_m:
            raise _Fail(failure, f"{what}: the arm leaves the straight line by {off_line * 1000:.1f} mm")
        return samples, p

    def _check_samples(self, samples: np.ndarray, failure: OperationFailure, what: str,
                       index: np.ndarray | None = None) -> None:
        """Collision check of samples (or of samples[index]) in the world's current state."""
        index = np.arange(len(samples)) if index is None else index
        bad = self.world.first_collision_certified(samples[index])
        if bad is not None:
            k = int(index[bad])
            raise _Fail(failure, f"{what} collides {k}/{len(samples) - 1} of the way: "
                                 f"{self.world.describe_collision(samples[k])}")

    def _free_finger_widths(self, grasp: Grasp, step_m: float = 0.002) -> np.ndarray:
        """Openings, widest last, at which the fingers must be clear of everything when closing on or
        releasing `grasp`: every `step_m` above its width plus `finger_clearance_m` per side (the same
        set for picking and placing) up to the open hand."""
        cfg = self.config
        return np.arange(cfg.approach_opening_m, grasp.width + 2 * cfg.finger_clearance_m, -step_m)[::-1]

    def _check_fingers(self, q: np.ndarray, widths: np.ndarray, failure: OperationFailure, what: str,
                       grasped: str | None = None) -> None:
        """The robot clear of everything at q at each finger opening of `widths`; the fingers may come
        `grip_tolerance_m` into `grasped`, the object they close on or let go of."""
        world, tolerance = self.world, self.config.grip_tolerance_m
        for width in widths:
            world.set_gripper_opening(float(width))
            if world.is_collision_free(q):
                continue
            contacts = world.contacts(q)
            if not contacts or tolerance <= 0.0 or grasped is None or any(
                    c.other_body != grasped or "finger" not in c.robot_body or c.distance_m < -tolerance
                    for c in contacts):
                raise _Fail(failure, f"{what} at {width * 1000:.0f} mm: {world.describe_collision(q)}")

    # ---- grasping --------------------------------------------------------------------------

    def check_grasp(self, name: str, grasp: Grasp, *, X_WO: np.ndarray | None = None,
                    q_ref: np.ndarray | None = None) -> GraspOperation:
        """Is picking `name` (at X_WO, default its pose in the world) with `grasp` possible?"""
        start = time.perf_counter()
        cfg, world = self.config, self.world
        X_WO = world.object_pose(name) if X_WO is None else np.asarray(X_WO, float)
        X_WG = X_WO @ X_OG_from_grasp(grasp)
        q = {"pre": None, "grasp": None, "lift": None}
        try:
            if grasp.width > cfg.approach_opening_m - 2 * cfg.finger_clearance_m:
                raise _Fail(OperationFailure.TOO_WIDE, f"grasp {grasp.width * 1000:.1f} mm wide, the open hand "
                                                       f"{cfg.approach_opening_m * 1000:.0f} mm")
            with world.scoped():
                world.set_held(None)
                world.set_arrangement({name: X_WO})
                world.set_gripper_opening(cfg.approach_opening_m)
                result = self._solve(X_WG, q_ref, OperationFailure.GRASP_IN_COLLISION, "grasp", allow_flip=True,
                                     at_object=True)
                if result.flipped:
                    grasp = _swapped(grasp)
                    X_WG = X_WO @ X_OG_from_grasp(grasp)
                q["grasp"] = result.q
                X_pre = X_WG.copy()
                X_pre[:3, 3] -= cfg.approach_offset_m * X_WG[:3, 2]
                q["pre"] = self._solve(X_pre, q["grasp"], OperationFailure.APPROACH_IN_COLLISION, "pre-grasp").q
                samples, _ = self._line_samples(q["pre"], q["grasp"], OperationFailure.APPROACH_IN_COLLISION,
                                                "approach")
                self._check_samples(samples, OperationFailure.APPROACH_IN_COLLISION, "approach")
                closing = self._free_finger_widths(grasp)[::-1]
                self._check_fingers(q["grasp"], closing, OperationFailure.FINGERS_BLOCKED, "closing fingers", name)
                # The robot alone over the whole lift, then the object too once it is off its support.
                world.set_held(HeldObject(name, grasp), attached=False)
                X_lift = _translate(X_WG, [0.0, 0.0, cfg.lift_m])
                q["lift"] = self._solve(X_lift, q["grasp"], OperationFailure.LIFT_IN_COLLISION, "lift").q
                samples, p = self._line_samples(q["grasp"], q["lift"], OperationFailure.LIFT_IN_COLLISION, "lift")
                self._check_samples(samples, OperationFailure.LIFT_IN_COLLISION, "lift")
                world.set_held(HeldObject(name, grasp))
                off_support = np.flatnonzero(p[:, 2] - X_WG[2, 3] >= cfg.contact_tolerance_m)
                self._check_samples(samples, OperationFailure.LIFT_IN_COLLISION, "lift with the object", off_support)
        except _Fail as fail:
            return GraspOperation(name, grasp, X_WO, X_WG, q["pre"], q["grasp"], q["lift"], fail.failure,
                                  fail.message, cfg.approach_opening_m, time.perf_counter() - start)
        return GraspOperation(name, grasp, X_WO, X_WG, q["pre"], q["grasp"], q["lift"], None, "valid",
                              cfg.approach_opening_m, time.perf_counter() - start)

    def screen_grasp(self, name: str, grasp: Grasp, X_WO: np.ndarray | None = None) -> OperationFailure | None:
        """Cheap necessary test: the open gripper clear of the table's slab, then closed-form IK and one
        collision check per solution (no optimizer)."""
        X_WO = self.world.object_pose(name) if X_WO is None else X_WO
        return self.screen_grasps(name, [grasp], [X_WO])[0]

    def screen_place(self, name: str, grasp: Grasp, X_WO: np.ndarray) -> OperationFailure | None:
        """Cheap necessary test for `check_place`: `screen_grasp` (the open hand letting go), and the
        hand still closed on the object (at the grasp's width) clear of everything else."""
        return self.screen_grasps(name, [grasp], [X_WO], placing=True)[0]

    def screen_grasps(self, name: str, grasps: Sequence[Grasp], X_WOs: Sequence[np.ndarray],
                      placing: bool = False, until_pass: bool = False) -> list[OperationFailure | None]:
        """`screen_grasp` (with `placing`, `screen_place`) of each pair (grasps[k], X_WOs[k]); the
        frames, the table test and the closed-form IK of all pairs computed together. With
        `until_pass`, the list ends at the first pair that passes."""
        if not len(grasps):
            return []
        world = self.world
        X_WOs = np.asarray(X_WOs, float).reshape(-1, 4, 4)
        X_WGs = X_WOs @ X_OGs_from_grasps(grasps)
        X_flips = X_WGs.copy()  # the fingers swapped: G turned by pi about its z axis
        X_flips[:, :3, :2] *= -1.0
        in_table = self.grippers_in_table(X_WGs)  # the flipped pose has the same corners
        solutions = self.ik.analytic_solutions_batch(np.concatenate([X_WGs, X_flips]))
        arrangement = world.arrangement()
        others = {n: X for n, X in arrangement.items() if n != name}
        out: list[OperationFailure | None] = []
        for k, grasp in enumerate(grasps):
            out.append(self._screened(name, grasp, X_WOs[k], X_WGs[k], bool(in_table[k]), arrangement, others,
                                      np.concatenate([solutions[k], solutions[len(grasps) + k]]), placing))
            if until_pass and out[-1] is None:
                break
        return out

    def _screened(self, name: str, grasp: Grasp, X_WO: np.ndarray, X_WG: np.ndarray, in_table: bool,
                  arrangement: dict[str, np.ndarray], others: dict[str, np.ndarray], solutions: np.ndarray,
                  placing: bool) -> OperationFailure | None:
        """The rest of `screen_grasps` for one pair, given its table test and closed-form solutions."""
        cfg, world = self.config, self.world
        if grasp.width > cfg.approach_opening_m - 2 * cfg.finger_clearance_m:
            return OperationFailure.TOO_WIDE
        if in_table or self.gripper_collides(X_WG, {**arrangement, name: X_WO}):  # the flip has the same shape
            return OperationFailure.GRASP_IN_COLLISION
        if not len(solutions):
            return OperationFailure.UNREACHABLE
        with world.scoped():
            world.set_held(None)
            world.set_arrangement({name: X_WO})
            world.set_gripper_opening(cfg.approach_opening_m)
            free = any(world.is_collision_free(q) for q in solutions)  # most pass with the first
        if not free:
            return OperationFailure.GRASP_IN_COLLISION
        if placing and self.gripper_collides(X_WG, others, opening_m=grasp.width):
            return OperationFailure.PLACE_IN_COLLISION
        return None

    def valid_grasps(self, name: str, candidates: list[GraspCandidate] | tuple[GraspCandidate, ...], *,
                     max_valid: int = 10, max_checked: int | None = None, q_ref: np.ndarray | None = None,
                     one_per_pair: bool = False) -> GraspSearch:
        """Full checks of the ranked candidates, in order, until `max_valid` operations are valid.

        With `one_per_pair`, a contact pair that already gave a valid operation is not checked again
        (its other approach directions are skipped), for a more varied list."""
        start = time.perf_counter()
        failures: Counter[str] = Counter()
        valid, checked, done_pairs = [], 0, set()
        X_WO = self.world.object_pose(name)
        for candidate in candidates[:max_checked]:
            if len(valid) >= max_valid:
                break
            if one_per_pair and candidate.pair_index in done_pairs:
                continue
            checked += 1
            screened = self.screen_grasp(name, candidate.grasp, X_WO)
            if screened is not None:
                failures[screened.value] += 1
                continue
            op = self.check_grasp(name, candidate.grasp, X_WO=X_WO, q_ref=q_ref)
            if op.success:
                valid.append(op)
                done_pairs.add(candidate.pair_index)
            else:
                failures[op.failure.value] += 1
        return GraspSearch(tuple(valid), checked, dict(failures), time.perf_counter() - start)

    # ---- placement -------------------------------------------------------------------------

    def check_place(self, name: str, grasp: Grasp, X_WO: np.ndarray, *,
                    q_ref: np.ndarray | None = None) -> PlaceOperation:
        """Can the object `name`, held with `grasp`, be put down at X_WO (and let go)?"""
        start = time.perf_counter()
        cfg, world = self.config, self.world
        X_WO = np.asarray(X_WO, float)
        X_WG = X_WO @ X_OG_from_grasp(grasp)
        q = {"pre": None, "place": None, "retreat": None}
        held = HeldObject(name, grasp)
        try:
            with world.scoped():
                world.set_held(held, attached=False)
                q["place"] = self._solve(X_WG, q_ref, OperationFailure.PLACE_IN_COLLISION, "place", at_object=True).q
                X_pre = _translate(X_WG, [0.0, 0.0, cfg.lift_m])
                q["pre"] = self._solve(X_pre, q["place"], OperationFailure.DESCENT_IN_COLLISION, "pre-place").q
                samples, p = self._line_samples(q["pre"], q["place"], OperationFailure.DESCENT_IN_COLLISION,
                                                "descent")
                self._check_samples(samples, OperationFailure.DESCENT_IN_COLLISION, "descent")
                world.set_held(held)
                off_support = np.flatnonzero(p[:, 2] - X_WG[2, 3] >= cfg.contact_tolerance_m)
                self._check_samples(samples, OperationFailure.DESCENT_IN_COLLISION, "descent with the object",
                                    off_support)
                world.set_held(None)
                world.set_arrangement({name: X_WO})
                opening = self._free_finger_widths(grasp)
                self._check_fingers(q["place"], opening, OperationFailure.RELEASE_IN_COLLISION, "opening fingers", name)
                world.set_gripper_opening(cfg.approach_opening_m)
                X_ret = X_WG.copy()
                X_ret[:3, 3] -= cfg.approach_offset_m * X_WG[:3, 2]
                q["retreat"] = self._solve(X_ret, q["place"], OperationFailure.RETREAT_IN_COLLISION, "retreat").q
                samples, _ = self._line_samples(q["place"], q["retreat"], OperationFailure.RETREAT_IN_COLLISION,
                                                "retreat")
                self._check_samples(samples, OperationFailure.RETREAT_IN_COLLISION, "retreat")
        except _Fail as fail:
            return PlaceOperation(name, grasp, X_WO, X_WG, q["pre"], q["place"], q["retreat"], fail.failure,
                                  fail.message, cfg.approach_opening_m, time.perf_counter() - start)
        return PlaceOperation(name, grasp, X_WO, X_WG, q["pre"], q["place"], q["retreat"], None, "valid",
                              cfg.approach_opening_m, time.perf_counter() - start)
