"""Perception: from the head camera to point clouds and detections."""
