"""Perception stops and restarts under a running behavior: actions fail saying why, then refill."""

from __future__ import annotations

import pytest

from behaviors.registry.node_registry import by_json_type
from robot.demo.dynamic_session import DynamicSession
from robot.perception.perception_process import PerceptionProcess
from robot.sim.camera_renderer import CameraRenderer

pytestmark = pytest.mark.slow


def acquire(name: str, timeout_s: float) -> object:
    node = by_json_type("SceneActionDefinition").definition_class(
        name=f"Acquire {name}", scene_action_type="SETUP_OBJECT", timeout=timeout_s
    )
    spec = dict(node.scene_object_definition)
    spec.update(objectType="YOLO_ONLY", objectName=name, yoloClassName=name)
    node.scene_object_definition = spec
    return node


def test_a_stopped_perception_times_actions_out_with_a_reason_and_a_new_one_refills() -> None:
    root = by_json_type("ActionSequenceDefinition").definition_class(name="perceive")
    wait = by_json_type("WaitActionDefinition").definition_class(name="Wait", wait_duration=1.0)
    root.children.extend([acquire("door_panel", 3.0), wait, acquire("door_lever", 3.0)])
    try:
        session = DynamicSession(
            root,
            world="door",
            seed=1,
            camera_rate_hz=10.0,
            renderer_factory=lambda model: CameraRenderer(model),
        )
    except Exception as error:  # noqa: BLE001 - each GL back end fails its own way
        pytest.skip(f"no offscreen GL (MUJOCO_GL=egl or osmesa needed): {error}")
    perception = PerceptionProcess(session.lc)
    scene = session.host.scene.objects
    while "door_panel" not in scene and session.elapsed_s < 3.0:
        session.step()
    assert scene["door_panel"].is_established
    perception.close()  # as if its process were killed: nothing more arrives
    session.run(limit_s=10.0)
    failures = session.failures()
    assert set(failures) == {"Acquire door_lever"}
    assert "perception's newest DETECTIONS are" in failures["Acquire door_lever"]
    assert "is bin/perception running?" in failures["Acquire door_lever"]
    assert "door_panel" not in scene  # unseen past the deletion timeout
    restarted = PerceptionProcess(session.lc)
    start_s = session.elapsed_s
    while "door_panel" not in scene and session.elapsed_s < start_s + 3.0:
        session.step()
    assert scene["door_panel"].is_established and scene["door_lever"].is_established
    restarted.close()
    session.sim_process.close()
