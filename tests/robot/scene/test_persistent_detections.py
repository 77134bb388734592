"""Persistent detections: matching, establishment by rate and confidence, deletion, freezing."""

from __future__ import annotations

import numpy as np

from robot.scene.persistent_detection import DetectionSettings
from robot.scene.persistent_detections import Observation, PersistentDetections


def seen(tracker: PersistentDetections, time_s: float, *observations: Observation) -> None:
    tracker.add(time_s, observations)
    tracker.update(time_s)


def lever(x: float = 2.0, confidence: float = 0.9) -> Observation:
    return Observation("door_lever", confidence, np.array([x, 0.3, 1.0]))


def test_an_object_seen_at_camera_rate_is_established_within_a_second() -> None:
    tracker = PersistentDetections()
    for frame in range(10):
        seen(tracker, frame * 0.1, lever())
    assert [name for name, _ in tracker.named()] == ["door_lever"]
    assert tracker.objects[0].is_established


def test_thirty_percent_missed_detections_never_flicker_out() -> None:
    rng = np.random.default_rng(3)
    tracker = PersistentDetections()
    established = []
    for frame in range(200):
        time_s = frame * 0.1
        observations = [lever(2.0 + 0.01 * rng.standard_normal())] if rng.random() > 0.3 else []
        seen(tracker, time_s, *observations)
        if frame >= 15:
            established.append(dict(tracker.named()).get("door_lever") is not None)
    assert all(established)
    assert len(tracker.objects) == 1


def test_a_false_positive_seen_once_is_never_established_and_is_deleted() -> None:
    tracker = PersistentDetections()
    seen(tracker, 0.0, Observation("table", 0.99, np.array([1.0, 1.0, 0.7])))
    for frame in range(1, 40):
        seen(tracker, frame * 0.1)
        assert not any(item.is_established for item in tracker.objects)
    assert tracker.objects == []  # unseen past the 2 s deletion timeout


def test_low_confidence_detections_are_not_established() -> None:
    tracker = PersistentDetections()
    for frame in range(20):
        seen(tracker, frame * 0.1, lever(confidence=0.5))
    assert list(tracker.named()) == []


def test_detections_match_by_class_and_distance_closest_first() -> None:
    tracker = PersistentDetections(DetectionSettings(match_distance_m=0.5))
    for frame in range(10):
        seen(
            tracker,
            frame * 0.1,
            lever(2.0),
            lever(2.3),
            Observation("door_panel", 0.9, np.array([2.0, 0.3, 1.0])),
        )
    names = dict(tracker.named())
    assert set(names) == {"door_lever", "door_lever_2", "door_panel"}
    positions = sorted(float(item.position_m[0]) for item in tracker.objects)
    np.testing.assert_allclose(positions, [2.0, 2.0, 2.3])


def test_a_frozen_object_stops_moving_and_is_not_deleted() -> None:
    tracker = PersistentDetections()
    for frame in range(10):
        seen(tracker, frame * 0.1, lever(2.0))
    item = tracker.objects[0]
    item.frozen = True
    for frame in range(10, 20):
        seen(tracker, frame * 0.1, lever(2.4))
    assert float(item.position_m[0]) == 2.0
    seen(tracker, 10.0)
    assert tracker.objects == [item]


def test_the_position_follows_the_detections_through_the_filter() -> None:
    tracker = PersistentDetections()
    for frame in range(60):
        seen(tracker, frame * 0.1, lever(2.0 if frame < 10 else 2.2))
    assert abs(float(tracker.objects[0].position_m[0]) - 2.2) < 1e-3
