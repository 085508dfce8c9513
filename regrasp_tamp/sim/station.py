"""The Drake station: UR5 + gripper + table + the scene's objects (+ RGB-D cameras), built in one place.

`build_station(scene)` writes the scene as Drake model directives, loads them into a
`RobotDiagramBuilder`, adds the cameras, and returns a `Station` with handles on everything.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from pydrake.common.eigen_geometry import Quaternion
from pydrake.geometry import (
    ClippingRange,
    ColorRenderCamera,
    DepthRange,
    DepthRenderCamera,
    MakeRenderEngineVtk,
    Meshcat,
    MeshcatVisualizer,
    MeshcatVisualizerParams,
    RenderCameraCore,
    RenderEngineVtkParams,
    Role,
)
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.parsing import LoadModelDirectivesFromString, ProcessModelDirectives
from pydrake.multibody.plant import ApplyMultibodyPlantConfig, MultibodyPlantConfig
from pydrake.planning import RobotDiagram, RobotDiagramBuilder
from pydrake.systems.sensors import CameraInfo, RgbdSensor

from regrasp_tamp.assets.library import UnknownAssetError, asset_package_uri
from regrasp_tamp.assets.table import table_package_uri
from regrasp_tamp.assets.user import scene_asset
from regrasp_tamp.gripper import GRIPPER_MAX_OPENING_M, MAX_GRASP_WIDTH_M, X_OG_from_grasp
from regrasp_tamp.object_model import ObjectModel
from regrasp_tamp.paths import CACHE_PACKAGE, SDF_DIR, SDF_PACKAGE, cache_dir
from regrasp_tamp.scene import Camera, Scene, SceneError
from regrasp_tamp.sim.resting import check_resting, settled_scene
from regrasp_tamp.sim.robot import ARM_JOINTS, JOINT_POSITION_LIMIT_RAD, ur5_model

ARM = "ur5"
GRIPPER = "gripper"
TABLE_MODEL = "table"  # the table's model instance in the plant
GRIPPER_JOINTS = ("left_finger_joint", "right_finger_joint")
RENDERER = "vtk"
PENETRATION_TOLERANCE_M = 0.002


@dataclass(frozen=True)
class StationConfig:
    """How the plant is simulated. `time_step` 0 gives a continuous plant (planning only)."""

    time_step: float = 0.002
    contact_model: str = "hydroelastic_with_fallback"
    discrete_contact_approximation: str = "lagged"
    cameras: bool = True
    gripper_opening_m: float = GRIPPER_MAX_OPENING_M
    # Refuse objects that start inside each other or not at rest (bad input). Off for a simulator's
    # state (a closed loop's), where compliant contacts overlap by millimetres and objects may move.
    check_scene: bool = True


@dataclass
class Station:
    scene: Scene
    diagram: RobotDiagram
    arm: object  # ModelInstanceIndex
    gripper: object
    objects: dict[str, object]  # scene object name -> ModelInstanceIndex
    cameras: dict[str, RgbdSensor] = field(default_factory=dict)
    camera_specs: tuple[Camera, ...] = ()

    @property
    def plant(self):
        return self.diagram.plant()

    @property
    def scene_graph(self):
        return self.diagram.scene_graph()

    def object_body(self, name: str):
        return self.plant.GetBodyByName(self.scene.object(name).asset, self.objects[name])

    def grasp_frame(self):
        return self.plant.GetFrameByName("grasp_frame", self.gripper)

    def body_to_object(self) -> dict[int, str]:
        """Body index (also the render label of its geometry) -> scene object name."""
        return {int(self.object_body(name).index()): name for name in self.objects}


def _pose_yaml(X: np.ndarray) -> str:
    rpy = RollPitchYaw(X[:3, :3]).vector() * 180.0 / np.pi
    return (f"{{translation: [{X[0, 3]:.9f}, {X[1, 3]:.9f}, {X[2, 3]:.9f}], "
            f"rotation: !Rpy {{deg: [{rpy[0]:.9f}, {rpy[1]:.9f}, {rpy[2]:.9f}]}}}}")


def scene_directives(scene: Scene, gripper_opening_m: float,
                     models: Mapping[str, ObjectModel] | None = None) -> str:
    """The scene as Drake model directives (YAML); each object's SDF from `models[name]` if given,
    else from its library asset."""
    robot = ur5_model()
    rel = robot.urdf_path.relative_to(cache_dir())
    held = scene.held_object
    finger = 0.5 * (held.grasp.width if held is not None else gripper_opening_m)
    q0 = ", ".join(f"{joint}: [{q:.9f}]" for joint, q in zip(ARM_JOINTS, scene.q0))
    fingers = ", ".join(f"{joint}: [{finger:.6f}]" for joint in GRIPPER_JOINTS)
    lines = [
        "directives:",
        f"- add_model: {{name: {ARM}, file: 'package://{CACHE_PACKAGE}/{rel.as_posix()}', "
        f"default_joint_positions: {{{q0}}}}}",
        f"- add_weld: {{parent: world, child: {ARM}::base_link, X_PC: {_pose_yaml(scene.X_WB)}}}",
        f"- add_model: {{name: {GRIPPER}, file: 'package://{SDF_PACKAGE}/gripper.sdf', "
        f"default_joint_positions: {{{fingers}}}}}",
        f"- add_weld: {{parent: {ARM}::tool0, child: {GRIPPER}::gripper_base}}",
        f"- add_model: {{name: {TABLE_MODEL}, file: '{table_package_uri(scene.table_size_m)}'}}",
        f"- add_weld: {{parent: world, child: {TABLE_MODEL}::table_top, X_PC: {_pose_yaml(scene.X_WT)}}}",
    ]
    for i, obj in enumerate(scene.objects):
        try:
            asset = models[obj.name] if models is not None else scene_asset(obj)
        except UnknownAssetError as err:
            raise SceneError(f"{scene.source}: objects[{i}].asset: {err}") from None
        line = f"- add_model: {{name: {obj.name}, file: '{asset_package_uri(asset)}'"
        if obj.X_WO is not None:
            pose = _pose_yaml(obj.X_WO)[1:-1]
            line += f", default_free_body_pose: {{{asset.name}: {{base_frame: world, {pose}}}}}"
        lines.append(line + "}")
    return "\n".join(lines) + "\n"


def _add_camera(builder, scene_graph, spec: Camera) -> RgbdSensor:
    core = RenderCameraCore(RENDERER, CameraInfo(spec.width, spec.height, np.deg2rad(spec.fov_y_deg)),
                            ClippingRange(0.01, 5.0), RigidTransform())
    sensor = builder.AddSystem(RgbdSensor(
        parent_id=scene_graph.world_frame_id(),
        X_PB=RigidTransform(spec.X_WC),
        color_camera=ColorRenderCamera(core, show_window=False),
        depth_camera=DepthRenderCamera(core, DepthRange(0.02, 4.0)),
    ))
    sensor.set_name(spec.name)
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    return sensor


def build_station(scene: Scene, config: StationConfig | None = None, meshcat: Meshcat | None = None,
                  models: Mapping[str, ObjectModel] | None = None) -> Station:
    """Build the station diagram for `scene` and check the scene against its geometry.

    With `meshcat`, a MeshcatVisualizer (illustration geometry) is part of the diagram. `models`: the
    objects' models by scene name, for a planner's view of the scene (`scene.objects[i].asset` then
    names the model's body; estimated shapes may overlap, so the objects are not checked for
    interpenetration: the scene itself is checked when it is built for the cameras). Default: the
    library assets the scene names.
    """
    config = config or StationConfig()
    scene = settled_scene(scene)  # objects marked `settle: true` where they come to rest (sim/resting.py)
    held = scene.held_object
    if held is not None and held.grasp.width > GRIPPER_MAX_OPENING_M:
        raise SceneError(f"{scene.source}: objects.{held.name}.grasp: contact points {held.grasp.width * 1000:.1f} mm "
                         f"apart, wider than the gripper's {GRIPPER_MAX_OPENING_M * 1000:.0f} mm stroke")
    if scene.target_grasp.width > MAX_GRASP_WIDTH_M:
        width_mm = scene.target_grasp.width * 1000
        raise SceneError(f"{scene.source}: target.grasp: contact points {width_mm:.1f} mm apart, "
                         f"the gripper closes on at most {MAX_GRASP_WIDTH_M * 1000:.0f} mm "
                         f"({GRIPPER_MAX_OPENING_M * 1000:.0f} mm open, less the fingers' clearance)")
    for joint, q in zip(ARM_JOINTS, scene.q0):
        if abs(q) > JOINT_POSITION_LIMIT_RAD:
            raise SceneError(f"{scene.source}: robot.q0: {joint} at {q:.3f} rad is outside the UR5's joint limits "
                             f"(+-{JOINT_POSITION_LIMIT_RAD:.3f} rad)")
    directives = scene_directives(scene, config.gripper_opening_m, models)
    robot_builder = RobotDiagramBuilder(time_step=config.time_step)
    plant, scene_graph, parser = robot_builder.plant(), robot_builder.scene_graph(), robot_builder.parser()
    ApplyMultibodyPlantConfig(MultibodyPlantConfig(
        time_step=config.time_step, contact_model=config.contact_model,
        discrete_contact_approximation=config.discrete_contact_approximation if config.time_step > 0 else ""),
        plant)
    parser.package_map().AddPackageXml(str(SDF_DIR / "package.xml"))
    _ensure_cache_package()
    parser.package_map().Add(CACHE_PACKAGE, str(cache_dir()))
    ProcessModelDirectives(LoadModelDirectivesFromString(directives), plant, parser)
    plant.Finalize()

    arm, gripper = plant.GetModelInstanceByName(ARM), plant.GetModelInstanceByName(GRIPPER)
    objects = {obj.name: plant.GetModelInstanceByName(obj.name) for obj in scene.objects}
    if held is not None:
        context = plant.CreateDefaultContext()
        X_WG = plant.CalcRelativeTransform(context, plant.world_frame(), plant.GetFrameByName("grasp_frame", gripper))
        X_WO = X_WG @ RigidTransform(X_OG_from_grasp(held.grasp)).inverse()
        plant.SetDefaultFloatingBaseBodyPose(plant.GetBodyByName(held.asset, objects[held.name]), X_WO)
    _make_default_quaternions_exactly_unit(plant, objects.values())

    cameras, specs = {}, ()
    if config.cameras:
        scene_graph.AddRenderer(RENDERER, MakeRenderEngineVtk(RenderEngineVtkParams()))
        specs = scene.camera_specs()
        cameras = {spec.name: _add_camera(robot_builder.builder(), scene_graph, spec) for spec in specs}
    if meshcat is not None:
        MeshcatVisualizer.AddToBuilder(robot_builder.builder(), scene_graph, meshcat,
                                       MeshcatVisualizerParams(role=Role.kIllustration, prefix="station"))
    station = Station(scene, robot_builder.Build(), arm, gripper, objects, cameras, specs)
    if models is None and config.check_scene:
        _check_no_interpenetration(station)
        check_resting(station, plant.GetModelInstanceByName(TABLE_MODEL))  # none floats or tips off its support
    return station


def _exactly_unit(q: np.ndarray) -> np.ndarray:
    """The fixed point of normalisation near q (so that renormalising it changes no bit)."""
    q = np.asarray(q, dtype=float)
    for _ in range(20):
        normalised = q / np.sqrt(q @ q)
        if np.array_equal(normalised, q):
            break
        q = normalised
    return q


def _make_default_quaternions_exactly_unit(plant, model_instances) -> None:
    """Drake's collision checker asserts that interpolating the default configuration with itself
    returns it bit for bit; a quaternion one ulp off unit norm (from an rpy pose) breaks that."""
    for model in model_instances:
        for index in plant.GetJointIndices(model):
            joint = plant.get_joint(index)
            if joint.type_name() == "quaternion_floating":
                wxyz = joint.get_default_quaternion().wxyz()
                joint.set_default_quaternion(Quaternion(_exactly_unit(wxyz)))


def _ensure_cache_package() -> None:
    xml = cache_dir() / "package.xml"
    if not xml.exists():
        xml.write_text(f'<?xml version="1.0"?>\n<package format="2"><name>{CACHE_PACKAGE}</name>'
                       "<version>0.0.0</version><description>generated meshes</description>"
                       "<maintainer email='dev@regrasp-tamp.invalid'>dev</maintainer>"
                       "<license>BSD-3-Clause</license></package>\n")


def _check_no_interpenetration(station: Station) -> None:
    """Refuse a scene whose objects start inside each other, the table or the robot."""
    plant, scene = station.plant, station.scene
    context = station.diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    query = plant.get_geometry_query_input_port().Eval(plant_context)
    inspector = query.inspector()
    instance_to_object = {int(m): name for name, m in station.objects.items()}
    held = scene.held_object
    fingers = {int(plant.GetBodyByName(n, station.gripper).index()) for n in ("left_finger", "right_finger")}
    for pair in query.ComputePointPairPenetration():
        bodies = [plant.GetBodyFromFrameId(inspector.GetFrameId(g)) for g in (pair.id_A, pair.id_B)]
        names = [instance_to_object.get(int(b.model_instance())) for b in bodies]
        if names[0] is None and names[1] is None:
            continue
        if held is not None and held.name in names and any(int(b.index()) in fingers for b in bodies):
            continue
        if pair.depth > PENETRATION_TOLERANCE_M:
            a, b = (n if n is not None else plant.GetModelInstanceName(body.model_instance())
                    for n, body in zip(names, bodies))
            raise SceneError(f"{scene.source}: objects: '{a}' and '{b}' interpenetrate by "
                             f"{pair.depth * 1000:.1f} mm at the start")
