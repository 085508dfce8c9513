"""Collision queries for planning: Drake's `SceneGraphCollisionChecker` over a planning station.

The robot is the UR5 and the gripper (model instances `ur5` and `gripper`); everything else (table,
objects) is environment. A `CollisionWorld` owns one checker and the rest of the configuration:

- the arrangement: object name -> X_WO (4x4), written into the objects' floating-body positions;
- the finger opening (each finger at half of it);
- the held object: convex hulls covering its collision pieces (`held_shapes.held_object_hulls`)
  are added to the gripper's `gripper_base` body with `AddCollisionShapes`, at X_BO = X_BG X_GO
  from its grasp, and its own floating body is parked far below the table. Shapes on
  `gripper_base` inherit that body's filters: they are not checked against the fingers (their
  joint makes them adjacent), the palm, the flange and `wrist_3` (welded), whose poses relative to
  the object never change while it is held and are checked once when the grasp itself is checked
  (see `operations.py`); they are checked against the rest of the arm and the whole environment.

Arm configurations `q` are the 6 UR5 joint angles; `full_q` adds the rest of the plant's positions.
Dense checks sample a joint-space segment so that no point of the robot or of the held object moves
more than `step_m` between samples (a bound from `sweep_radii`, see there; `dense.py`).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.tree import BodyIndex
from pydrake.planning import BodyShapeDescription, SceneGraphCollisionChecker

from regrasp_tamp.assets.user import true_models
from regrasp_tamp.errors import InputError
from regrasp_tamp.gripper import GRIPPER_MAX_OPENING_M, X_OG_from_grasp
from regrasp_tamp.manip.dense import compute_sweep_radii, first_collision_certified
from regrasp_tamp.manip.held_shapes import convex_shape, held_object_hulls
from regrasp_tamp.object_model import ObjectModel
from regrasp_tamp.scene import Grasp, Scene
from regrasp_tamp.sim.robot import ARM_JOINTS, ur5_dh_forward_kinematics
from regrasp_tamp.sim.station import GRIPPER_JOINTS, Station, StationConfig, build_station

Arrangement = Mapping[str, np.ndarray]  # scene object name -> X_WO (4x4)
PLANNING_STATION_CONFIG = StationConfig(time_step=0.0, cameras=False)
PARKED_P_WO = np.array([0.0, 0.0, -10.0])  # where a held (or hidden) object's own body waits
HELD_GROUP = "held_object"
DEFAULT_STEP_M = 0.001
TABLE_BODY = "table_top"  # the table's body in the station (and its name in `Contact`s)


@dataclass(frozen=True)
class Contact:
    """A robot body closer than the query margin to another body (negative distance: penetration)."""

    robot_body: str
    other_body: str
    distance_m: float

    def __str__(self) -> str:
        return f"{self.robot_body} vs {self.other_body} ({self.distance_m * 1000:+.1f} mm)"


@dataclass(frozen=True)
class HeldObject:
    """The object in the gripper and its grasp G (in the object frame O)."""

    name: str
    grasp: Grasp


@dataclass(frozen=True)
class _State:
    q_template: np.ndarray
    held: HeldObject | None
    attached: bool
    parked: frozenset[str]


class CollisionWorld:
    """Drake's collision checker for one scene, with an arrangement, a finger opening and a held object.

    `scene` gives the objects (their initial poses) and `models` their shapes by scene name (default:
    the library assets the scene names); `build_station` is called with `PLANNING_STATION_CONFIG`
    (continuous plant, no cameras) and the checker takes ownership of its diagram. A scene object
    held in the gripper starts attached, fingers at its grasp width; otherwise the fingers start
    fully open. `object_padding_m` is added to `padding_m` between the robot (and what it holds, whose
    shapes ride on the palm) and the objects: negative lets the robot that far into an object's model
    (an estimate whose surface is that uncertain; the table keeps `padding_m`).
    """

    def __init__(self, scene: Scene, models: Mapping[str, ObjectModel] | None = None, *, padding_m: float = 0.0,
                 object_padding_m: float = 0.0):
        models = true_models(scene) if models is None else models
        station = build_station(scene, PLANNING_STATION_CONFIG, models=models)
        self.scene, self.models = scene, dict(models)
        self.arm, self.gripper, self.object_instances = station.arm, station.gripper, dict(station.objects)
        self._body_names = self._name_bodies(station)
        self.checker = SceneGraphCollisionChecker(
            model=station.diagram, robot_model_instances=[station.arm, station.gripper],
            edge_step_size=0.01, env_collision_padding=padding_m, self_collision_padding=0.0)
        plant = self.plant
        self._arm_index = np.array([plant.GetJointByName(j, self.arm).position_start() for j in ARM_JOINTS])
        self._finger_index = np.array([plant.GetJointByName(j, self.gripper).position_start() for j in GRIPPER_JOINTS])
        self._object_start = {name: plant.GetBodyByName(self.models[name].name, m).floating_positions_start()
                              for name, m in self.object_instances.items()}
        if object_padding_m != 0.0:
            robot = [*plant.GetBodyIndices(self.arm), *plant.GetBodyIndices(self.gripper)]
            for instance in self.object_instances.values():
                for body in plant.GetBodyIndices(instance):
                    for part in robot:
                        self.checker.SetPaddingBetween(part, body, padding_m + object_padding_m)
        self.gripper_base = plant.GetBodyByName("gripper_base", self.gripper)
        self.X_BG = plant.GetFrameByName("grasp_frame", self.gripper).GetFixedPoseInBodyFrame().GetAsMatrix4()
        context = plant.CreateDefaultContext()
        world = plant.world_frame()
        self.X_W_dh = plant.CalcRelativeTransform(context, world, plant.GetFrameByName("base", self.arm)).GetAsMatrix4()
        self.X_flange_G = plant.CalcRelativeTransform(
            context, plant.GetFrameByName("tool0", self.arm), plant.GetFrameByName("grasp_frame", self.gripper)
        ).GetAsMatrix4()
        self._q = plant.GetPositions(self.checker.plant_context()).copy()
        self._held: HeldObject | None = None
        self._attached = False
        self._parked_names: set[str] = set()
        self._radii: dict[tuple, np.ndarray] = {}  # `sweep_radii` per held object and grasp (values)
        self._depth = self._chain_depths()
        held = scene.held_object
        if held is not None:
            self.set_held(HeldObject(held.name, held.grasp))
        else:
            self.set_gripper_opening(GRIPPER_MAX_OPENING_M)

    def _chain_depths(self) -> np.ndarray:
        """For each body index, how many arm joints lie between it and the world (0 for the environment)."""
        plant = self.plant
        depth = np.zeros(plant.num_bodies(), dtype=int)
        for k, name in enumerate(ARM_JOINTS):
            child = plant.GetJointByName(name, self.arm).child_body()
            for body in plant.GetBodiesWeldedTo(child):
                depth[int(body.index())] = k + 1
        for body_index in plant.GetBodyIndices(self.gripper):
            depth[int(body_index)] = len(ARM_JOINTS)  # the fingers do not move during a motion
        return depth

    @staticmethod
    def _name_bodies(station: Station) -> dict[int, str]:
        plant, names = station.plant, {}
        instance_to_object = {int(m): name for name, m in station.objects.items()}
        for i in range(plant.num_bodies()):
            body = plant.get_body(BodyIndex(i))
            names[i] = instance_to_object.get(int(body.model_instance()), body.name())
        return names

    # ---- state -------------------------------------------------------------------------------

    @property
    def plant(self):
        return self.checker.plant()

    @property
    def arm_position_indices(self) -> np.ndarray:
        """Where the 6 arm joint angles sit in the plant's position vector."""
        return self._arm_index.copy()

    @property
    def held(self) -> HeldObject | None:
        return self._held if self._attached else None

    @property
    def gripper_opening_m(self) -> float:
        return float(self._q[self._finger_index].sum())

    def arrangement(self) -> dict[str, np.ndarray]:
        """Current X_WO of every object in the scene (not held, hidden or parked after leaving the hand)."""
        return {name: self.object_pose(name) for name in self.object_instances if name not in self._parked_names}

    def object_pose(self, name: str) -> np.ndarray:
        s = self._object_start[name]
        wxyz = self._q[s:s + 4]
        return RigidTransform(Quaternion(wxyz / np.linalg.norm(wxyz)), self._q[s + 4:s + 7]).GetAsMatrix4()

    def set_arrangement(self, arrangement: Arrangement) -> None:
        """Move the named objects to their X_WO (objects not named keep their pose)."""
        for name, X_WO in arrangement.items():
            if name not in self._object_start:
                raise KeyError(f"'{name}' is not an object of scene '{self.scene.name}'")
            self._write_object_pose(name, np.asarray(X_WO, dtype=float))
            self._parked_names.discard(name)

    def _write_object_pose(self, name: str, X_WO: np.ndarray) -> None:
        s = self._object_start[name]
        self._q[s:s + 4] = RotationMatrix(X_WO[:3, :3]).ToQuaternion().wxyz()
        self._q[s + 4:s + 7] = X_WO[:3, 3]

    def set_gripper_opening(self, width_m: float) -> None:
        """Open the fingers to `width_m` between their pads (0 to 85 mm)."""
        if not 0.0 <= width_m <= GRIPPER_MAX_OPENING_M + 1e-9:
            raise ValueError(f"finger opening {width_m * 1000:.1f} mm outside "
                             f"[0, {GRIPPER_MAX_OPENING_M * 1000:.0f}] mm")
        self._q[self._finger_index] = 0.5 * min(width_m, GRIPPER_MAX_OPENING_M)

    def set_held(self, held: HeldObject | None, *, attached: bool = True) -> None:
        """Put `held` in the gripper (fingers at its grasp width), or empty the hand with None.

        With `attached=False` the object is only taken out of the scene (its body parked, no shape
        on the gripper): the robot is then checked without it. An object that leaves the hand stays
        parked until `set_arrangement` gives it its new pose; the fingers stay where they are.
        """
        # Re-attaching the same grasp is a no-op for the checker (its shapes are rebuilt on every change).
        same = (self._attached and attached and held is not None and self._held is not None
                and held.name == self._held.name and held.grasp is self._held.grasp)
        if self._attached and not same:
            self.checker.RemoveAllAddedCollisionShapes()
        self._held, self._attached = held, held is not None and attached
        if held is None:
            return
        if held.grasp.width > GRIPPER_MAX_OPENING_M:
            raise InputError(f"grasp of '{held.name}' is {held.grasp.width * 1000:.1f} mm wide, wider than the gripper")
        self._write_object_pose(held.name, self._parked())
        self._parked_names.add(held.name)
        self.set_gripper_opening(held.grasp.width)
        if attached and not same:
            X_BO = RigidTransform(self.X_BG @ np.linalg.inv(X_OG_from_grasp(held.grasp)))
            model = self.models[held.name]
            shapes = [BodyShapeDescription(convex_shape(h, f"{model.name}_{i}"), X_BO, self.plant.GetModelInstanceName(
                self.gripper), "gripper_base") for i, h in enumerate(held_object_hulls(model))]
            if self.checker.AddCollisionShapes(HELD_GROUP, shapes) != len(shapes):
                raise RuntimeError(f"could not attach the collision shapes of '{held.name}' to the gripper")

    @staticmethod
    def _parked() -> np.ndarray:
        X = np.eye(4)
        X[:3, 3] = PARKED_P_WO
        return X

    def _state(self) -> _State:
        return _State(self._q.copy(), self._held, self._attached, frozenset(self._parked_names))

    def _restore(self, state: _State) -> None:
        if (state.held, state.attached) != (self._held, self._attached):
            self.set_held(state.held, attached=state.attached)
        self._q = state.q_template.copy()
        self._parked_names = set(state.parked)

    @contextmanager
    def at(self, arrangement: Arrangement, held: HeldObject | None = None) -> Iterator[CollisionWorld]:
        """The world for the queries inside the block: `held` in the hand (None: empty) and the other
        objects at `arrangement`. Nothing is undone after it (re-attaching a held object rebuilds the
        checker's shapes): every query states the arrangement it needs in its own block."""
        self.set_held(held)
        self.set_arrangement(arrangement)
        yield self

    @contextmanager
    def scoped(self) -> Iterator[CollisionWorld]:
        """Changes made to arrangement, opening and held object inside the block are undone after it."""
        saved = self._state()
        try:
            yield self
        finally:
            self._restore(saved)

    @contextmanager
    def padded(self, padding_m: float) -> Iterator[CollisionWorld]:
        """Inside the block, the gripper's palm and a held object (its shapes ride on the palm's
        body) count as colliding within `padding_m` of the environment and of the arm's links they
        are checked against (a held object that sits a little off its grasp would otherwise brush
        the forearm as the wrist folds)."""
        saved = np.array(self.checker.GetPaddingMatrix())  # a copy: the getter returns a view
        palm = self.gripper_base.index()
        self.checker.SetPaddingOneRobotBodyAllEnvironmentPairs(palm, padding_m)
        for body in self.plant.GetBodyIndices(self.arm):
            if body != palm and not self.checker.IsCollisionFilteredBetween(palm, body):
                self.checker.SetPaddingBetween(palm, body, padding_m)
        try:
            yield self
        finally:
            self.checker.SetPaddingMatrix(saved)

    # ---- configurations --------------------------------------------------------------------

    def full_q(self, q: np.ndarray) -> np.ndarray:
        full = self._q.copy()
        full[self._arm_index] = q
        return full

    def full_qs(self, qs: np.ndarray) -> list[np.ndarray]:
        qs = np.atleast_2d(qs)
        full = np.tile(self._q, (len(qs), 1))
        full[:, self._arm_index] = qs
        return list(full)

    def X_WG(self, q: np.ndarray) -> np.ndarray:
        """Pose of the gripper's grasp frame G in W at arm configuration q (UR5 DH kinematics); q of
        shape (..., 6) gives poses (..., 4, 4)."""
        return self.X_W_dh @ ur5_dh_forward_kinematics(q) @ self.X_flange_G

    def p_WG(self, qs: np.ndarray) -> np.ndarray:
        """Positions (N, 3) of G's origin in W for configurations qs (N, 6)."""
        return self.X_WG(np.atleast_2d(qs))[:, :3, 3]

    # ---- queries ---------------------------------------------------------------------------

    def is_collision_free(self, q: np.ndarray) -> bool:
        self._q[self._arm_index] = q  # the template's arm entries are scratch space
        return bool(self.checker.CheckConfigCollisionFree(self._q))

    def are_collision_free(self, qs: np.ndarray, parallel: bool | None = None) -> np.ndarray:
        """Collision-free flag for each row of qs (N, 6); threads only for large batches by default
        (starting them costs more than a few checks, and little is gained on a busy 2-core machine)."""
        if len(qs) == 0:
            return np.zeros(0, dtype=bool)
        parallel = len(qs) >= 1000 if parallel is None else parallel
        return np.asarray(self.checker.CheckConfigsCollisionFree(self.full_qs(qs), parallelize=parallel), dtype=bool)

    def contacts(self, q: np.ndarray, margin_m: float = 0.0) -> list[Contact]:
        """Robot body pairs closer than `margin_m` at q, closest first (penetrations have distance < 0)."""
        clearance = self.checker.CalcRobotClearance(self.full_q(q), influence_distance=max(margin_m, 0.0) + 1e-3)
        held = self.held
        out = []
        for r, o, d in zip(clearance.robot_indices(), clearance.other_indices(), clearance.distances()):
            if d < margin_m:
                robot = self._body_names[int(r)]
                if held is not None and int(r) == int(self.gripper_base.index()):
                    robot = f"gripper_base/held {held.name}"
                out.append(Contact(robot, self._body_names[int(o)], float(d)))
        return sorted(out, key=lambda c: c.distance_m)

    def clearance_m(self, q: np.ndarray, influence_m: float = 0.05) -> float:
        """Smallest signed distance between the robot and anything at q (inf beyond `influence_m`)."""
        d = self.checker.CalcRobotClearance(self.full_q(q), influence_distance=influence_m).distances()
        return float(np.min(d)) if len(d) else float("inf")

    def describe_collision(self, q: np.ndarray, margin_m: float = 0.0) -> str:
        """The closest contacts at q (up to 3) as text."""
        contacts = self.contacts(q, margin_m)
        return ", ".join(str(c) for c in contacts[:3]) if contacts else "no contact found"

    # ---- dense checks ----------------------------------------------------------------------

    def sweep_radii(self) -> np.ndarray:
        """r_i (6,): no point of the robot (or the held object) is farther than r_i from joint i's axis.

        A point then moves at most sum_i r_i |dq_i| for a joint step dq (arc length bound), which
        `segment_samples` uses to space its samples. Computed from the collision geometry: r_i =
        max(rho_i, l_i + r_{i+1}), rho_i the largest distance of a vertex rigidly moving with joint i
        from a point on its axis, l_i the distance between consecutive joint origins; the fingers are
        taken at both ends of their stroke.
        """
        held = self.held
        key = None if held is None else (held.name, held.grasp.p_Op.tobytes(), held.grasp.p_Oq.tobytes(),
                                         held.grasp.d_O.tobytes())
        if key not in self._radii:
            held_vertices_B = None
            if held is not None:
                X_BO = self.X_BG @ np.linalg.inv(X_OG_from_grasp(held.grasp))
                vertices_O = np.concatenate([h.vertices for h in held_object_hulls(self.models[held.name])])
                held_vertices_B = vertices_O @ X_BO[:3, :3].T + X_BO[:3, 3]
            self._radii[key] = compute_sweep_radii(self.checker, self.arm, self.gripper, self.gripper_base,
                                                   held_vertices_B)
        return self._radii[key]

    def segment_samples(self, q_a: np.ndarray, q_b: np.ndarray, step_m: float = DEFAULT_STEP_M) -> np.ndarray:
        """Configurations from q_a to q_b (both included) no robot point moving more than step_m apart."""
        q_a, q_b = np.asarray(q_a, float), np.asarray(q_b, float)
        sweep = float(np.dot(self.sweep_radii(), np.abs(q_b - q_a)))
        n = max(1, int(np.ceil(sweep / step_m)))
        return q_a + np.linspace(0.0, 1.0, n + 1)[:, None] * (q_b - q_a)

    def path_samples(self, waypoints: np.ndarray, step_m: float = DEFAULT_STEP_M) -> np.ndarray:
        """Dense samples along a piecewise-linear joint path (see `segment_samples`)."""
        waypoints = np.atleast_2d(waypoints)
        parts = [waypoints[:1]]
        for a, b in zip(waypoints[:-1], waypoints[1:]):
            parts.append(self.segment_samples(a, b, step_m)[1:])
        return np.concatenate(parts)

    def max_step_m(self, qs: np.ndarray) -> float:
        """The largest bound on any robot point's displacement between consecutive rows of qs."""
        if len(qs) < 2:
            return 0.0
        return float(np.max(np.abs(np.diff(qs, axis=0)) @ self.sweep_radii()))

    def first_collision(self, qs: np.ndarray) -> int | None:
        """Index of the first colliding row of qs (N, 6), or None when all are free (one check each)."""
        free = self.are_collision_free(np.asarray(qs))
        bad = np.flatnonzero(~free)
        return int(bad[0]) if len(bad) else None

    def first_collision_certified(self, qs: np.ndarray, influence_m: float = 0.05) -> int | None:
        """Same answer as `first_collision` for the rows of qs, with fewer queries
        (`dense.first_collision_certified`: conservative advancement)."""
        return first_collision_certified(
            qs, self.is_collision_free,
            lambda q, influence: self.checker.CalcRobotClearance(self.full_q(q), influence_distance=influence),
            self.sweep_radii(), self._depth, influence_m)
