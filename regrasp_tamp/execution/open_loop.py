"""Simulated execution of a plan: the station in a Drake time-stepping simulation, under joint-level control.

`execute(plan, scene)` builds the station (`build_station`, discrete plant, hydroelastic contact
with point-contact fallback) inside a diagram with
- the arm: an `InverseDynamicsController` on a plant of the UR5 alone (the gripper as one rigid
  payload on `tool0`) tracks the planned joint trajectories (q, v and the reference acceleration
  of a shape-preserving cubic through the planned knots), its torques saturated at the UR5's
  effort limits;
- the gripper: `GripperController`, a PD on the finger opening whose force is clamped to the grip
  force (`grip_force_n`, 100 N a finger, under the fingers' effort limit of 235 N in resources/sdf/gripper.sdf)
  and a PD that keeps the fingers centred on G.
  Where the plan has the hand closed on the object, the fingers are commanded `squeeze_m` past the
  grasp width, so the object is held by the force-limited squeeze and friction alone (nothing is
  welded or attached).

After each step a `StepRecord` says what really happened; at the end the grasp achieved on the
target (its pose in the gripper frame G and the actual finger opening, `grasp_from_X_OG`) is
compared with `scene.target_grasp` by `grasps_match`. Failures are results, not exceptions.

Frames: W world, G the gripper's `grasp_frame`, O an object's body frame.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from pydrake.geometry import Meshcat, MeshcatVisualizer, MeshcatVisualizerParams, Role
from pydrake.math import RigidTransform
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.analysis import Simulator
from pydrake.systems.controllers import InverseDynamicsController
from pydrake.systems.framework import BasicVector, Diagram, DiagramBuilder, LeafSystem
from pydrake.systems.primitives import Demultiplexer, Saturation, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from regrasp_tamp.gripper import GRIPPER_MAX_OPENING_M, X_OG_from_grasp, grasp_from_X_OG, grasps_match
from regrasp_tamp.paths import CACHE_PACKAGE, cache_dir
from regrasp_tamp.plan import Plan, Step
from regrasp_tamp.scene import Grasp, Scene
from regrasp_tamp.sim.resting import settled_scene
from regrasp_tamp.sim.robot import ur5_model
from regrasp_tamp.sim.station import GRIPPER_JOINTS, Station, StationConfig, build_station
from regrasp_tamp.sim.visualization import record_step_labels

CLOSED_TOL_M = 1e-3  # a planned opening within this of the grasp width means "closed on the object"
EMPTY_HAND_M = 1e-3  # fingers closed to less than this apart hold nothing


@dataclass(frozen=True)
class ExecutionConfig:
    """Simulation, control gains and the tolerances that decide success."""

    time_step_s: float = 0.001  # at 2 ms light objects resting on rims jitter and creep (degrees in a second)
    contact_model: str = "hydroelastic_with_fallback"
    arm_kp: float = 400.0  # 1/s^2: the inverse dynamics scales the PD by the arm's mass matrix
    arm_kd: float = 40.0  # 1/s
    finger_kp: float = 5000.0  # N/m, per finger
    finger_kd: float = 10.0  # N s/m
    centring_kp: float = 2000.0  # N/m, on the offset of the fingers' midpoint from G
    centring_kd: float = 10.0
    squeeze_m: float = 0.025  # per finger: the closed hand is commanded this far past the contact (saturates the PD)
    grip_force_n: float = 100.0  # per finger, the force limit of the closing PD (40 N let hammers turn in the fingers)
    settle_s: float = 0.3  # the arm holds its start while the gripper takes a held object's weight
    place_dwell_s: float = 0.0  # the arm holds still this long at the end of each place (the object comes to rest)
    monitor_dt_s: float = 0.02  # how often poses are checked during a step
    hold_tol_m: float = 0.02  # slip of the object in G that counts as "out of the hand"
    hold_tol_deg: float = 15.0
    placement_tol_m: float = 0.02  # placed pose against the plan's X_WO
    placement_tol_deg: float = 10.0
    grasp_drift_tol_m: float = 0.02  # after a pick: the object's pose in G against the planned grasp's
    grasp_drift_tol_deg: float = 10.0
    disturbance_tol_m: float = 0.02  # any other object moving more than this during a step
    disturbance_tol_deg: float = 10.0
    grasp_tol_m: float = 0.005  # final grasp: contact points against the target grasp's
    grasp_tol_deg: float = 5.0  # final grasp: approach direction against the target's
    pose_noise_m: float = 0.0  # with a seed: uniform xy noise on the resting objects' start poses
    stop_on_loss: bool = True  # stop once a step has lost its object from the hand (nothing left to do); off,
    # with `stop_after_each_step` or `stop_on_drift`, a lost object stops the run as a drift (a closed loop
    # looks again and re-plans)
    stop_on_drift: bool = False  # stop after a step that went off plan (for re-planning, see closed_loop)
    stop_after_each_step: bool = False  # stop after every step but the last (to look again, see closed_loop)
    check_scene: bool = True  # refuse a start with objects inside each other (off for a simulator's state)


@dataclass(frozen=True)
class StepRecord:
    """What really happened in step `index` (1-based). Poses X_WO are 4x4 in W.

    `X_WO_actual`: for a pick, the object's pose when the fingers have closed (the pose it was
    picked from); for a place, at the end of the step (where it came to rest). The errors compare
    it with the plan's `X_WO_planned`. `slip_m`/`slip_deg`: the largest change of the object's
    pose in G while it should be held (pick: during the lift; place: transfer and descent).
    `rise_m`/`hand_rise_m` (picks): how far the object and G rose during the lift.
    `grasp_off_m`/`grasp_off_deg` (picks): the object's pose in G at the end of the step against
    the planned grasp's.
    `moved`: every other object's (name, translation m, rotation deg) over the step."""

    index: int
    kind: str
    object_name: str
    support: str
    t_start_s: float
    t_end_s: float
    X_WO_planned: np.ndarray = field(repr=False)
    X_WO_actual: np.ndarray = field(repr=False)
    position_error_m: float
    rotation_error_deg: float
    in_hand: bool
    slip_m: float
    slip_deg: float
    rise_m: float
    hand_rise_m: float
    opening_m: float
    moved: tuple[tuple[str, float, float], ...]
    success: bool
    reason: str = ""
    grasp_off_m: float = 0.0
    grasp_off_deg: float = 0.0


@dataclass(frozen=True)
class Execution:
    """The outcome of `execute`: success if the grasp achieved on the target at the end matches
    `scene.target_grasp` within the tolerances. Steps that went off plan (a placement that settled
    elsewhere, a support pushed) are recorded in `steps` and named in `reason`, but decide nothing
    by themselves; a step that loses its object from the hand ends the run."""

    success: bool
    reason: str
    steps: tuple[StepRecord, ...]
    achieved_grasp: Grasp | None
    grasp_position_error_m: float
    grasp_angle_error_deg: float
    sim_time_s: float
    wall_time_s: float
    config: ExecutionConfig = field(repr=False)
    drifted: bool = False  # stopped before the end: after a step that went off plan (`stop_on_drift`), or
    # after any step (`stop_after_each_step`)
    final_X_WO: dict = field(default_factory=dict, repr=False)  # every object's pose when the run ended
    final_q: np.ndarray | None = field(default=None, repr=False)  # the arm's joint angles then
    final_held: Grasp | None = None  # stopped after a pick: the grasp its object is held with then

    def to_dict(self) -> dict:
        steps = [{"index": r.index, "kind": r.kind, "object": r.object_name, "support": r.support,
                  "success": r.success, "reason": r.reason, "position_error_m": round(r.position_error_m, 5),
                  "rotation_error_deg": round(r.rotation_error_deg, 3), "in_hand": r.in_hand,
                  "slip_m": round(r.slip_m, 5), "slip_deg": round(r.slip_deg, 3), "opening_m": round(r.opening_m, 5),
                  "moved": [[n, round(d_m, 5), round(d_deg, 3)] for n, d_m, d_deg in r.moved]} for r in self.steps]
        return {"success": self.success, "reason": self.reason, "steps": steps,
                "achieved_grasp": self.achieved_grasp.to_yaml_dict() if self.achieved_grasp is not None else None,
                "grasp_position_error_m": _rounded(self.grasp_position_error_m, 5),
                "grasp_angle_error_deg": _rounded(self.grasp_angle_error_deg, 3),
                "sim_time_s": round(self.sim_time_s, 4), "wall_time_s": round(self.wall_time_s, 3)}

    def summary_lines(self) -> list[str]:
        head = "executed" if self.success else f"execution failed: {self.reason}"
        lines = [f"{head} ({self.sim_time_s:.1f} s simulated in {self.wall_time_s:.1f} s)"]
        for r in self.steps:
            lines.append(f"  {r.index} {r.kind} {r.object_name}: pose error {r.position_error_m * 100:.1f} cm / "
                         f"{r.rotation_error_deg:.1f} deg, slip {r.slip_m * 1000:.1f} mm / {r.slip_deg:.1f} deg"
                         + ("" if r.success else f"  FAILED: {r.reason}"))
        if self.achieved_grasp is not None:
            lines.append(f"  final grasp: contact points {self.grasp_position_error_m * 1000:.1f} mm, approach "
                         f"{self.grasp_angle_error_deg:.1f} deg from the target grasp")
        return lines


def _rounded(x: float, digits: int) -> float | None:
    return round(float(x), digits) if np.isfinite(x) else None


def pose_error(X_A: np.ndarray, X_B: np.ndarray) -> tuple[float, float]:
    """(translation m, rotation deg) between two 4x4 poses."""
    R = X_A[:3, :3].T @ X_B[:3, :3]
    angle = np.degrees(np.arccos(np.clip(0.5 * (np.trace(R) - 1.0), -1.0, 1.0)))
    return float(np.linalg.norm(X_A[:3, 3] - X_B[:3, 3])), float(angle)


def grasp_error(a: Grasp, b: Grasp) -> tuple[float, float]:
    """(contact-point distance m, either finger order, approach angle deg), as `grasps_match` measures."""
    same = max(np.linalg.norm(a.p_Op - b.p_Op), np.linalg.norm(a.p_Oq - b.p_Oq))
    swapped = max(np.linalg.norm(a.p_Op - b.p_Oq), np.linalg.norm(a.p_Oq - b.p_Op))
    cos = np.dot(a.d_O, b.d_O) / (np.linalg.norm(a.d_O) * np.linalg.norm(b.d_O))
    return float(min(same, swapped)), float(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))))


class GripperController(LeafSystem):
    """Force-limited control of the two fingers (joint positions q = [q_left, q_right], each the
    distance of a finger's inner face from G, so the opening is w = q_left + q_right).

    Per finger: f = clamp(kp (w_d - w) / 2 + kd (wdot_d - wdot) / 2, +-grip_force) opens, and a PD
    on the midpoint offset c = (q_right - q_left) / 2 keeps the fingers centred on G, within the
    actuators' `effort_limit` (above the grip force: a squeezing hand still keeps its centre, as the
    coupled fingers of a real parallel gripper do, when gravity pulls the object along x_G)."""

    def __init__(self, config: ExecutionConfig, grip_force_n: float, effort_limit_n: float):
        super().__init__()
        self._config, self._force_limit, self._effort_limit = config, grip_force_n, max(effort_limit_n, grip_force_n)
        self._command = self.DeclareVectorInputPort("opening_command", 2)  # [w_d, wdot_d]
        self._state = self.DeclareVectorInputPort("gripper_state", 4)  # [q_l, q_r, v_l, v_r]
        self.DeclareVectorOutputPort("actuation", 2, self._calc)

    def command_input_port(self):
        return self._command

    def state_input_port(self):
        return self._state

    def _calc(self, context, output: BasicVector) -> None:
        c = self._config
        w_d, wdot_d = self._command.Eval(context)
        q_l, q_r, v_l, v_r = self._state.Eval(context)
        f_open = c.finger_kp * 0.5 * (w_d - q_l - q_r) + c.finger_kd * 0.5 * (wdot_d - v_l - v_r)
        f_open = np.clip(f_open, -self._force_limit, self._force_limit)
        f_shift = -c.centring_kp * 0.5 * (q_r - q_l) - c.centring_kd * 0.5 * (v_r - v_l)  # along +x_G
        u = np.array([f_open - 0.5 * f_shift, f_open + 0.5 * f_shift])
        output.SetFromVector(np.clip(u, -self._effort_limit, self._effort_limit))


@dataclass(frozen=True)
class _Timeline:
    """The plan on the simulation clock: step i runs over [starts[i], starts[i] + durations[i]]."""

    starts: tuple[float, ...]
    durations: tuple[float, ...]
    arm: PiecewisePolynomial  # q(t) of the UR5
    opening: PiecewisePolynomial  # commanded finger opening w_d(t)

    @property
    def end(self) -> float:
        return self.starts[-1] + self.durations[-1] if self.starts else 0.0


def _closed(step: Step, opening: np.ndarray) -> np.ndarray:
    return opening <= step.grasp.width + CLOSED_TOL_M


def _timeline(plan: Plan, scene: Scene, config: ExecutionConfig) -> _Timeline:
    """The arm and opening commands for the whole plan, after a settling hold at the start."""
    held = scene.held_object
    q_first = plan.steps[0].trajectory.q[0] if plan.steps else np.asarray(scene.q0, float)
    if held is not None:
        w0 = held.grasp.width - 2 * config.squeeze_m  # squeeze the held object from the start
    else:
        w0 = plan.steps[0].trajectory.opening[0] if plan.steps else GRIPPER_MAX_OPENING_M
    # The settling hold: the arm at q0, the gripper at w0, until 10 ms before the plan starts.
    times, qs, widths = [0.0, config.settle_s - 0.01], [np.asarray(scene.q0, float), q_first], [w0, w0]
    t, starts, durations = config.settle_s, [], []
    for step in plan.steps:
        traj = step.trajectory
        rel = traj.times - traj.times[0]
        w_cmd = np.where(_closed(step, traj.opening), traj.opening - 2 * config.squeeze_m, traj.opening)
        for k in range(len(rel)):
            if t + rel[k] - times[-1] < 1e-4:  # merge knots closer than 0.1 ms (step boundaries)
                qs[-1], widths[-1] = traj.q[k], w_cmd[k]
                continue
            times.append(t + rel[k]), qs.append(traj.q[k]), widths.append(w_cmd[k])
        duration = float(rel[-1])
        if step.kind == "place" and config.place_dwell_s > 0.0:
            duration += config.place_dwell_s
            times.append(t + duration), qs.append(qs[-1]), widths.append(widths[-1])
        starts.append(t), durations.append(duration)
        t += duration
    times.append(t + 1.0), qs.append(qs[-1]), widths.append(widths[-1])  # the end, held still
    times = np.asarray(times)
    arm = PiecewisePolynomial.CubicShapePreserving(times, np.asarray(qs).T, zero_end_point_derivatives=True)
    opening = PiecewisePolynomial.FirstOrderHold(times, np.asarray(widths)[None, :])
    return _Timeline(tuple(starts), tuple(durations), arm, opening)


def _arm_control_plant(station: Station) -> MultibodyPlant:
    """The UR5 alone, base at the scene's X_WB, with the gripper (at its start opening) as one rigid
    payload welded to `tool0`: the model the inverse dynamics controller uses."""
    plant = MultibodyPlant(time_step=0.0)
    parser = Parser(plant)
    parser.package_map().Add(CACHE_PACKAGE, str(cache_dir()))
    arm = parser.AddModels(str(ur5_model().urdf_path))[0]
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", arm), RigidTransform(station.scene.X_WB))
    station_plant = station.plant
    tool0 = station_plant.GetFrameByName("tool0", station.arm)
    M_GripperTool0_Tool0 = station_plant.CalcSpatialInertia(
        station_plant.CreateDefaultContext(), tool0, station_plant.GetBodyIndices(station.gripper))
    payload = plant.AddRigidBody("gripper_payload", arm, M_GripperTool0_Tool0)
    plant.WeldFrames(plant.GetFrameByName("tool0", arm), payload.body_frame())
    plant.Finalize()
    return plant


def build_execution_diagram(plan: Plan, scene: Scene, config: ExecutionConfig,
                            meshcat: Meshcat | None = None) -> tuple[Diagram, Station, _Timeline]:
    """The station, its arm and gripper controllers and the plan's commands, as one diagram."""
    station = build_station(scene, StationConfig(  # without extra systems: all ports exported
        time_step=config.time_step_s, contact_model=config.contact_model, cameras=False,
        check_scene=config.check_scene))
    timeline = _timeline(plan, scene, config)
    plant = station.plant
    builder = DiagramBuilder()
    sim = builder.AddNamedSystem("station", station.diagram)

    control_plant = _arm_control_plant(station)
    n = control_plant.num_positions()
    kp, kd = np.full(n, config.arm_kp), np.full(n, config.arm_kd)
    controller = builder.AddNamedSystem("arm_controller", InverseDynamicsController(
        control_plant, kp, np.zeros(n), kd, has_reference_acceleration=True))
    arm_reference = builder.AddNamedSystem("arm_reference", TrajectorySource(timeline.arm, output_derivative_order=2))
    split = builder.AddSystem(Demultiplexer([2 * n, n]))
    limits = np.array([plant.get_joint_actuator(i).effort_limit() for i in plant.GetJointActuatorIndices(station.arm)])
    saturation = builder.AddNamedSystem("arm_torque_limits", Saturation(-limits, limits))
    builder.Connect(arm_reference.get_output_port(), split.get_input_port())
    builder.Connect(split.get_output_port(0), controller.get_input_port_desired_state())
    builder.Connect(split.get_output_port(1), controller.get_input_port_desired_acceleration())
    builder.Connect(sim.GetOutputPort("plant_ur5_state"), controller.get_input_port_estimated_state())
    builder.Connect(controller.get_output_port_control(), saturation.get_input_port())
    builder.Connect(saturation.get_output_port(), sim.GetInputPort("plant_ur5_actuation"))

    joints = [plant.GetJointByName(j, station.gripper) for j in GRIPPER_JOINTS]
    assert [j.position_start() for j in joints] == sorted(j.position_start() for j in joints)
    actuators = plant.GetJointActuatorIndices(station.gripper)
    effort_limit = min(plant.get_joint_actuator(i).effort_limit() for i in actuators)
    gripper = builder.AddNamedSystem("gripper_controller", GripperController(
        config, min(config.grip_force_n, effort_limit), effort_limit))
    opening_reference = builder.AddNamedSystem(
        "opening_reference", TrajectorySource(timeline.opening, output_derivative_order=1))
    builder.Connect(opening_reference.get_output_port(), gripper.command_input_port())
    builder.Connect(sim.GetOutputPort("plant_gripper_state"), gripper.state_input_port())
    builder.Connect(gripper.get_output_port(), sim.GetInputPort("plant_gripper_actuation"))
    if meshcat is not None:
        MeshcatVisualizer.AddToBuilder(builder, sim.GetOutputPort("scene_graph_query"), meshcat,
                                       MeshcatVisualizerParams(role=Role.kIllustration, prefix="station"))
    return builder.Build(), station, timeline


class _Probe:
    """Reads poses out of the running simulation (all 4x4, in W unless named otherwise)."""

    def __init__(self, station: Station, context):
        self.station, self.plant = station, station.plant
        self.plant_context = self.plant.GetMyContextFromRoot(context)
        self.G = station.grasp_frame()
        self.fingers = [self.plant.GetJointByName(j, station.gripper) for j in GRIPPER_JOINTS]

    def X_WO(self, name: str) -> np.ndarray:
        return self.station.object_body(name).EvalPoseInWorld(self.plant_context).GetAsMatrix4()

    def X_WG(self) -> np.ndarray:
        return self.G.CalcPoseInWorld(self.plant_context).GetAsMatrix4()

    def X_GO(self, name: str) -> np.ndarray:
        return np.linalg.inv(self.X_WG()) @ self.X_WO(name)

    def opening(self) -> float:
        return float(sum(j.get_translation(self.plant_context) for j in self.fingers))

    def q_arm(self) -> np.ndarray:
        return self.plant.GetPositions(self.plant_context, self.station.arm).copy()

    def X_OC(self, name: str) -> np.ndarray:
        """The frame C midway between the finger faces (G shifted along x_G if the fingers are off
        centre), in the object frame O."""
        q_left, q_right = (j.get_translation(self.plant_context) for j in self.fingers)
        X_GC = np.eye(4)
        X_GC[0, 3] = 0.5 * (q_right - q_left)
        return np.linalg.inv(self.X_GO(name)) @ X_GC


def _still_interval(step: Step) -> tuple[float, float]:
    """(start, end), relative to the step, of its longest interval with the arm still: the fingers
    closing on the object (pick) or releasing it (place)."""
    traj = step.trajectory
    still = np.flatnonzero(np.abs(np.diff(traj.q, axis=0)).max(axis=1) < 1e-9)
    if not len(still):
        return (traj.duration, traj.duration) if step.kind == "place" else (0.0, 0.0)
    k = still[np.argmax(traj.times[still + 1] - traj.times[still])]
    return float(traj.times[k] - traj.times[0]), float(traj.times[k + 1] - traj.times[0])


def still_configuration(step: Step) -> np.ndarray:
    """The arm's configuration during the step's `_still_interval`: where the fingers close on the
    object (pick) or let it go (place)."""
    times = step.trajectory.times - step.trajectory.times[0]
    return step.trajectory.q[int(np.searchsorted(times, _still_interval(step)[0] - 1e-9))]


def _perturb(station: Station, context, scene: Scene, config: ExecutionConfig, seed: int) -> None:
    """Shift the resting objects' start poses by uniform xy noise of +-`pose_noise_m`."""
    if config.pose_noise_m <= 0.0:
        return
    rng = np.random.default_rng(seed)
    plant_context = station.plant.GetMyContextFromRoot(context)
    for obj in scene.objects:
        if obj.X_WO is not None:
            X = obj.X_WO.copy()
            X[:2, 3] += rng.uniform(-config.pose_noise_m, config.pose_noise_m, 2)
            station.plant.SetFreeBodyPose(plant_context, station.object_body(obj.name), RigidTransform(X))


def _run_step(i: int, step: Step, t0: float, duration: float, simulator: Simulator, probe: _Probe,
              config: ExecutionConfig, scene: Scene) -> StepRecord:
    """Simulate step i (1-based) over [t0, t0 + duration] and record what happened."""
    name, what = step.object_name, f"step {i} ({step.describe()})"
    others = {o.name: probe.X_WO(o.name) for o in scene.objects if o.name != name}
    still_start, still_end = _still_interval(step)
    # Held: pick from the end of closing to the end; place from the start until the release begins.
    hold = (t0 + still_end, t0 + duration) if step.kind == "pick" else (t0, t0 + still_start)
    times = np.unique(np.concatenate([np.arange(t0, t0 + duration, config.monitor_dt_s), [*hold, t0 + duration]]))
    X_GO_ref = X_WO_grasped = None
    slip_m = slip_deg = 0.0
    for t in times:
        if t > simulator.get_context().get_time():
            simulator.AdvanceTo(t)
        if step.kind == "pick" and X_WO_grasped is None and t >= hold[0] - 1e-9:
            X_WO_grasped = probe.X_WO(name)
        if hold[0] - 1e-9 <= t <= hold[1] + 1e-9:
            X_WG, X_GO = probe.X_WG(), probe.X_GO(name)
            if X_GO_ref is None:
                X_GO_ref, X_WG_ref, X_WO_ref = X_GO, X_WG, probe.X_WO(name)
            d_m, d_deg = pose_error(X_GO_ref, X_GO)
            slip_m, slip_deg = max(slip_m, d_m), max(slip_deg, d_deg)
    X_WO = X_WO_grasped if X_WO_grasped is not None else probe.X_WO(name)
    err_m, err_deg = pose_error(step.X_WO, X_WO)
    held = slip_m <= config.hold_tol_m and slip_deg <= config.hold_tol_deg
    rise_m = hand_rise_m = grasp_off_m = grasp_off_deg = 0.0
    reason = ""
    X_GO_planned = np.linalg.inv(X_OG_from_grasp(step.grasp))
    if X_GO_ref is not None:
        rise_m = float(probe.X_WO(name)[2, 3] - X_WO_ref[2, 3]) if step.kind == "pick" else 0.0
        hand_rise_m = float(probe.X_WG()[2, 3] - X_WG_ref[2, 3]) if step.kind == "pick" else 0.0
        off_m, off_deg = pose_error(X_GO_planned, X_GO_ref)
        slip = f"it moved {slip_m * 100:.1f} cm / {slip_deg:.0f} deg relative to the hand"
        if step.kind == "place" and (off_m > config.hold_tol_m or off_deg > config.hold_tol_deg):
            held = False
            reason = (f"{name} is not in the hand at the start of {what}: {off_m * 100:.1f} cm / {off_deg:.0f} deg "
                      "from the planned grasp")
        elif step.kind == "place" and not held:
            reason = f"{name} slipped out of the hand during {what}: {slip}"
        elif not held and rise_m < 0.5 * hand_rise_m:
            reason = (f"{name} was not lifted with the hand in {what}: it rose {round(rise_m * 100, 1) + 0.0} cm, "
                      f"the hand {round(hand_rise_m * 100, 1) + 0.0} cm")
        elif not held:
            reason = f"{name} slipped in the hand during {what}: {slip}"
        if step.kind == "pick":
            grasp_off_m, grasp_off_deg = pose_error(X_GO_planned, probe.X_GO(name))
            if not reason and (grasp_off_m > config.grasp_drift_tol_m or grasp_off_deg > config.grasp_drift_tol_deg):
                reason = (f"{name} is held {grasp_off_m * 100:.1f} cm / {grasp_off_deg:.0f} deg off the planned grasp "
                          f"after {what}")
    if not reason and step.kind == "place" and (err_m > config.placement_tol_m or err_deg > config.placement_tol_deg):
        where = f" on {step.support}" if step.support else ""
        reason = f"placement of {name}{where} off by {err_m * 100:.1f} cm / {err_deg:.0f} deg in {what}"
    moved = tuple((other, *pose_error(X, probe.X_WO(other))) for other, X in others.items())
    for other, d_m, d_deg in moved:
        if not reason and (d_m > config.disturbance_tol_m or d_deg > config.disturbance_tol_deg):
            reason = f"{other} moved {d_m * 100:.1f} cm / {d_deg:.0f} deg during {what}"
    return StepRecord(i, step.kind, name, step.support, t0, simulator.get_context().get_time(), step.X_WO.copy(),
                      X_WO, err_m, err_deg, held, slip_m, slip_deg, rise_m, hand_rise_m, probe.opening(), moved,
                      not reason, reason, grasp_off_m, grasp_off_deg)


def execute(plan: Plan, scene: Scene, *, meshcat: Meshcat | None = None, seed: int = 0,
            config: ExecutionConfig | None = None) -> Execution:
    """Run `plan` on the simulated station; with `meshcat`, record the run as a MeshCat animation.

    `seed` draws the start-pose noise when `config.pose_noise_m` > 0 (the nominal run is deterministic)."""
    config = config or ExecutionConfig()
    scene = settled_scene(scene)  # `settle: true` objects where they come to rest, as the planner had them
    start = time.perf_counter()

    def result(success: bool, reason: str, steps=(), grasp=None, errors=(np.inf, np.inf), sim_time=0.0,
               drifted: bool = False, held: Grasp | None = None):
        final = {} if probe is None else {o.name: probe.X_WO(o.name) for o in scene.objects}
        q = None if probe is None else probe.q_arm()
        return Execution(success, reason, tuple(steps), grasp, errors[0], errors[1], sim_time,
                         time.perf_counter() - start, config, drifted, final, q, held)

    probe = None

    if not plan.success:
        return result(False, f"nothing to execute: the plan failed ({plan.reason})")
    diagram, station, timeline = build_execution_diagram(plan, scene, config, meshcat)
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    _perturb(station, context, scene, config, seed)
    probe = _Probe(station, context)
    if meshcat is not None:
        meshcat.StartRecording(set_visualizations_while_recording=False)
    simulator.Initialize()
    simulator.AdvanceTo(config.settle_s)
    records: list[StepRecord] = []
    try:
        for i, (step, t0, duration) in enumerate(zip(plan.steps, timeline.starts, timeline.durations), start=1):
            try:
                records.append(_run_step(i, step, t0, duration, simulator, probe, config, scene))
            except RuntimeError as err:  # e.g. an object flung off the table until its pose is no longer finite
                message = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
                return result(False, f"the simulation failed during step {i} ({step.describe()}): {message}",
                              records, sim_time=context.get_time())
            lost = not records[-1].in_hand
            if lost and config.stop_on_loss:
                return result(False, records[-1].reason, records, sim_time=context.get_time())
            off_plan = config.stop_on_drift and not records[-1].success
            if (i < len(plan.steps) or lost) and (config.stop_after_each_step or off_plan):
                # What the hand holds, as its sensors tell: after a pick, the grasp the fingers' midpoint
                # and opening give, unless they closed on nothing.
                holding = step.kind == "pick" and probe.opening() > EMPTY_HAND_M
                held = grasp_from_X_OG(probe.X_OC(step.object_name), probe.opening()) if holding else None
                return result(False, records[-1].reason, records, sim_time=context.get_time(), drifted=True, held=held)
        off_plan = [r for r in records if not r.success]
        first = f" (first off-plan step: {off_plan[0].reason})" if off_plan else ""
        target = scene.target_object
        achieved = grasp_from_X_OG(probe.X_OC(target), probe.opening())
        errors = grasp_error(achieved, scene.target_grasp)
        sim_time = context.get_time()
        if errors[0] > config.hold_tol_m:
            return result(False, f"{target} is not in the hand at the end: the grasp achieved is "
                                 f"{errors[0] * 100:.1f} cm off the target grasp{first}", records, achieved, errors,
                          sim_time)
        if not grasps_match(achieved, scene.target_grasp, position_tol_m=config.grasp_tol_m,
                            angle_tol_deg=config.grasp_tol_deg):
            return result(False, f"final grasp of {target} off the target grasp: contact points {errors[0] * 1000:.1f}"
                                 f" mm, approach {errors[1]:.1f} deg (tolerance {config.grasp_tol_m * 1000:.0f} mm, "
                                 f"{config.grasp_tol_deg:.0f} deg){first}", records, achieved, errors, sim_time)
        return result(True, f"target grasp reached{first}" if off_plan else "", records, achieved, errors, sim_time)
    finally:
        if meshcat is not None:
            record_step_labels(meshcat, plan.step_labels(), list(timeline.starts), context.get_time(),
                               cache_dir() / "labels")
            meshcat.StopRecording()
            meshcat.PublishRecording()

