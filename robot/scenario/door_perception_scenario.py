"""The ``door_perception`` scenario: the robot identifies a door by its own perception.

Sim (door world, head camera), estimator and whole-body controller run in lockstep with the
perception process's pipeline and a behavior host on one in-process LCM (``DynamicSession``).
The host runs the door part of ``door/DoorTraversal.json`` that perceives: configure the
detector, look at the door, acquire the panel and lever detections, set up the door panel and
the door frame. The result is judged against the simulator's door.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from types import MappingProxyType
from typing import Any

from behaviors.io.behavior_file_loader import BehaviorFileLoader
from behaviors.nodes.base.node_definition import NodeDefinition
from behaviors.nodes.scene.scene_action_definition import SceneActionDefinition
from behaviors.registry.node_registry import by_json_type
from lcmtypes import controller_mode_t
from robot.demo.dynamic_session import DEFAULT_SETTLE_S, DynamicSession
from robot.perception.detector_registry import DETECTORS
from robot.perception.perception_config import PerceptionConfig
from robot.perception.perception_process import PerceptionProcess
from robot.perception.sim_segmentation_detector import SIM_SEGMENTATION, SegmentationNoise
from robot.scenario.door_perception_metrics import DoorTruth, door_metrics
from robot.scenario.scenario_definition import ScenarioDefinition, StringParameter
from robot.scenario.scenario_errors import ScenarioError, ScenarioParameterError
from robot.scenario.scenario_runner import ScenarioResult
from robot.sim.camera_renderer import CameraRenderer

DOOR_PERCEPTION_STACK = "door_perception"
DOOR_FRAME_OBJECT = "DoorFrame"
DOOR_PANEL_OBJECT = "DoorPanel"
# the DoorTraversal nodes this scenario runs, in order, and the sequence each is taken from
_NODES = (
    ("Identify door", "Look at door"),
    ("Approach door", "Acquire YOLO door panel"),
    ("Approach door", "Acquire YOLO door lever"),
    ("Identify door", "Set up door panel"),
    ("Identify door", "Set up door frame"),
)
_LIMITS = {
    "max_open_angle_error_deg": 5.0,
    "max_door_frame_position_error_m": 0.03,
    "max_door_frame_yaw_error_deg": 3.0,
    "max_lever_position_error_m": 0.02,
}


def _check(params: Mapping[str, float]) -> None:
    if not 0.0 <= params["open_angle_deg"] <= 90.0:
        raise ScenarioParameterError(
            f"open_angle_deg must be 0 to 90, got {params['open_angle_deg']:g}"
        )
    if not 0.0 <= params["miss_probability"] <= 1.0:
        raise ScenarioParameterError(
            f"miss_probability must be 0 to 1, got {params['miss_probability']:g}"
        )


DOOR_PERCEPTION_SCENARIO = ScenarioDefinition(
    name="door_perception",
    description="identifies a door (type, hinge, angle, frame, lever) with the robot's perception",
    defaults=MappingProxyType(
        {
            "duration_s": 12.0,
            "min_pelvis_height_m": 0.6,
            "settle_s": DEFAULT_SETTLE_S,
            "open_angle_deg": 0.0,
            "distance_m": 1.6,
            "pose_jitter_m": 0.1,
            "yaw_jitter_deg": 8.0,
            "miss_probability": 0.0,
            **_LIMITS,
        }
    ),
    stack=DOOR_PERCEPTION_STACK,
    help=MappingProxyType(
        {
            "hinge": "the door's hinge side as seen by the robot",
            "opening": "PUSH opens away from the robot, PULL toward it",
            "detector": "the detection model the behavior configures",
            "duration_s": "robot time the identification may take [s]",
            "min_pelvis_height_m": "a true pelvis below this height means the robot fell [m]",
            "settle_s": "sim time the controller balances before the behavior starts [s]",
            "open_angle_deg": "the door's opening, 0 closed [deg]",
            "distance_m": "the door plane's distance ahead of the robot [m]",
            "pose_jitter_m": "door position jitter drawn from the seed, each way [m]",
            "yaw_jitter_deg": "door yaw jitter drawn from the seed, each way [deg]",
            "miss_probability": "sim_segmentation: chance a detection is missed [-]",
            **{key: f"success needs {key.removeprefix('max_')} at most this" for key in _LIMITS},
        }
    ),
    strings=MappingProxyType(
        {
            "hinge": StringParameter("LEFT", lambda: ("LEFT", "RIGHT")),
            "opening": StringParameter("PUSH", lambda: ("PUSH", "PULL")),
            "detector": StringParameter(SIM_SEGMENTATION, lambda: tuple(DETECTORS)),
        }
    ),
    check=_check,
)


def identification_tree(detector: str) -> NodeDefinition:
    """The perceiving part of ``door/DoorTraversal.json``, preceded by CONFIGURE_DETECTION."""
    library = BehaviorFileLoader().load("door/DoorTraversal.json").root
    sequences = {child.name: child for child in library.children}
    root = by_json_type("ActionSequenceDefinition").definition_class(name="Identify door")
    configure = SceneActionDefinition(
        name="Configure detection", scene_action_type="CONFIGURE_DETECTION"
    )
    configure.scene_object_definition = {
        **configure.scene_object_definition,
        "yoloModelName": detector,
    }
    root.children.append(configure)
    for sequence, name in _NODES:
        # the library tree is loaded afresh and thrown away, so its nodes can move here
        node: Any = next(child for child in sequences[sequence].children if child.name == name)
        if (
            isinstance(node, SceneActionDefinition)
            and node.scene_object_definition["yoloModelName"]
        ):
            node.scene_object_definition = {
                **node.scene_object_definition,
                "yoloModelName": detector,
            }
        node.execute_after_action = "Previous"
        root.children.append(node)
    return root


class DoorPerceptionScenario:
    """Runs the identification on a door world and judges it by ground truth.

    Args:
        definition: the scenario (``DOOR_PERCEPTION_SCENARIO``).
        params: its checked numeric parameters.
        strings: its checked string parameters (``hinge``, ``opening``, ``detector``).
        seed: seeds the door's pose jitter and the noise.
    """

    def __init__(
        self,
        definition: ScenarioDefinition,
        params: Mapping[str, float],
        strings: Mapping[str, str],
        *,
        seed: int = 0,
    ) -> None:
        self.definition = definition
        self.params = dict(params)
        self.strings = dict(strings)
        self.seed = seed

    def _world(self) -> dict[str, Any]:
        p = self.params
        return {
            "hinge": self.strings["hinge"],
            "opening": self.strings["opening"],
            "open_angle_deg": p["open_angle_deg"],
            "distance_m": p["distance_m"],
            "pose_jitter_m": p["pose_jitter_m"],
            "yaw_jitter_deg": p["yaw_jitter_deg"],
        }

    def run(self) -> ScenarioResult:
        """Runs the identification to its end, a failure or ``duration_s``.

        Raises:
            ScenarioError: the stack cannot be built (e.g. no offscreen GL for the camera).
        """
        start_s = time.monotonic()
        seed = self.seed
        try:
            session = DynamicSession(
                identification_tree(self.strings["detector"]),
                world="door",
                seed=seed,
                settle_s=self.params["settle_s"],
                world_params=self._world(),
                camera_rate_hz=10.0,
                renderer_factory=lambda model: CameraRenderer(model, seed=seed),
            )
        except Exception as error:  # noqa: BLE001 - GL back ends fail in many ways
            raise ScenarioError(f"cannot build the door stack: {error}") from None
        noise = SegmentationNoise(miss_probability=self.params["miss_probability"])
        perception = PerceptionProcess(session.lc, PerceptionConfig(), noise, seed)
        setup_s = time.monotonic() - start_s
        pelvis_min_m = float("inf")
        while session.elapsed_s < self.params["duration_s"] and not session.done:
            session.step()
            pelvis = session.true_frame_pose_in_world("Pelvis").translation
            pelvis_min_m = min(pelvis_min_m, float(pelvis[2]))
        perception.close()
        session.sim_process.close()
        return self._result(session, perception, pelvis_min_m, setup_s, start_s)

    def _result(
        self,
        session: DynamicSession,
        perception: PerceptionProcess,
        pelvis_min_m: float,
        setup_s: float,
        start_s: float,
    ) -> ScenarioResult:
        params = self.params
        scene = session.host.scene.objects
        failures = [f"{name}: {reason}" for name, reason in session.failures().items()]
        metrics: dict[str, float] = {
            "robot_time_s": session.elapsed_s,
            "setup_wall_time_s": setup_s,
            "pelvis_height_min_m": pelvis_min_m,
            "detection_lists": float(perception.published_detections),
            "perception_rejected": float(sum(perception.rejected.values())),
        }
        frame, panel = scene.get(DOOR_FRAME_OBJECT), scene.get(DOOR_PANEL_OBJECT)
        judged = frame is not None and panel is not None and session.succeeded
        if judged:
            assert frame is not None and panel is not None
            truth = DoorTruth(session.sim)
            camera = session.true_frame_pose_in_world("Camera").translation
            frame_pose = session.host.context.frames.pose_in_world(DOOR_FRAME_OBJECT)
            lever = session.host.context.frames.pose_in_world(DOOR_PANEL_OBJECT).translation
            metrics.update(
                door_metrics(
                    truth,
                    camera,
                    str(frame.door_type),
                    str(frame.hinge_side),
                    float(frame.open_angle_in_degrees),
                    frame_pose,
                    lever,
                )
            )
            metrics["true_open_angle_deg"] = truth.open_angle_deg
            metrics["open_angle_deg"] = float(frame.open_angle_in_degrees)
            for key in ("door_type_correct", "hinge_side_correct"):
                if metrics[key] != 1.0:
                    failures.append(f"{key}: perceived {frame.door_type}, true {truth.door_type}")
            for key, limit in params.items():
                metric = key.removeprefix("max_")
                if key.startswith("max_") and metrics.get(metric, 0.0) > limit:
                    failures.append(f"{metric} {metrics[metric]:.3f} > {limit:g}")
        elif not session.done:
            failures.append(f"not finished after {params['duration_s']:g} s of robot time")
        fell = pelvis_min_m < params["min_pelvis_height_m"]
        damping = session.controller.mode != controller_mode_t.WALKING
        error = f"the controller left WALKING: {session.controller.mode_reason}" if damping else ""
        return ScenarioResult(
            scenario=self.definition.name,
            params={**self.strings, **params},
            success=judged and not failures and not fell and not damping,
            fell=fell,
            metrics=metrics,
            robot_time_s=session.elapsed_s,
            wall_time_s=time.monotonic() - start_s,
            error=error,
            failures=failures,
        )
