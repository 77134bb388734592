"""The ``door_segmentation_net`` backend: the project's own segmentation net, trained on renders."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import torch
from torch import nn

from robot.perception.confidence_calibration import ConfidenceCalibration
from robot.perception.detector import Detector, DetectorInput, InstanceMask
from robot.perception.detector_registry import LEARNED_MODEL_NAME
from robot.perception.detector_training import WEIGHTS_PATH
from robot.perception.instance_masks import components
from robot.perception.perception_errors import DetectorError
from robot.perception.segmentation_net import LEARNED_CLASSES, SegmentationNet, network_input


class LearnedSegmentationDetector(Detector):
    """Instances from the trained net: per-pixel classes, one connected component each.

    Each instance's raw score is the mean softmax probability of its class over its pixels; its
    confidence is that score through the class's calibration curve written beside the weights
    (:class:`ConfidenceCalibration`: the precision measured at that score), or the raw score
    when the report has no curves.
    The net runs traced and frozen, channels-last, on ``threads`` CPU threads (CUDA when
    present); images are padded to multiples of 16.

    Args:
        weights_path: the state dict written by ``bin/train-detector``.
        threads: CPU threads for inference.

    Raises:
        DetectorError: the weights are missing or do not fit the net.
    """

    model_name = LEARNED_MODEL_NAME
    classes = LEARNED_CLASSES[1:]

    def __init__(self, weights_path: Path = WEIGHTS_PATH, threads: int = 1) -> None:
        if not weights_path.is_file():
            raise DetectorError(
                f"no weights for {LEARNED_MODEL_NAME} at {weights_path}; run bin/train-detector"
            )
        net = SegmentationNet()
        try:
            net.load_state_dict(torch.load(weights_path, map_location="cpu", weights_only=True))
        except (RuntimeError, ValueError) as error:
            raise DetectorError(
                f"{weights_path} does not fit {LEARNED_MODEL_NAME} ({error}); run "
                "bin/train-detector"
            ) from None
        self.device = "cuda" if torch.cuda.is_available() else "cpu"
        if self.device == "cpu":
            torch.set_num_threads(threads)
        self.net: nn.Module = net.eval().to(self.device)
        self.net.to(memory_format=torch.channels_last)  # type: ignore[call-overload]
        self._traced: dict[tuple[int, int], torch.jit.ScriptModule] = {}
        report = weights_path.with_suffix(".json")
        self.report = json.loads(report.read_text()) if report.is_file() else {}
        self.calibration = ConfidenceCalibration.from_json(
            self.report.get("confidence_calibration", {})
        )

    def _module(self, height: int, width: int) -> torch.jit.ScriptModule:
        key = (height, width)
        if key not in self._traced:
            example = torch.zeros(1, 4, height, width, device=self.device).to(
                memory_format=torch.channels_last
            )
            with torch.inference_mode():
                self._traced[key] = torch.jit.freeze(torch.jit.trace(self.net, example))
        return self._traced[key]

    def probabilities(self, color: np.ndarray, depth_m: np.ndarray) -> torch.Tensor:
        """Class probabilities at full resolution, classes x H x W."""
        height, width = depth_m.shape
        pad_h, pad_w = (-height) % 16, (-width) % 16
        # images decoded from LCM are read-only views of the message; torch wants writable ones
        inputs = network_input(
            torch.from_numpy(np.require(color, requirements=("C", "W")))[None],
            torch.from_numpy(np.require(depth_m, np.float32, ("C", "W")))[None],
        )
        if pad_h or pad_w:
            inputs = nn.functional.pad(inputs, (0, pad_w, 0, pad_h))
        inputs = inputs.to(self.device).contiguous(memory_format=torch.channels_last)
        with torch.inference_mode():
            logits = self._module(*inputs.shape[-2:])(inputs)
            return torch.softmax(logits[0, :, :height, :width], dim=0).cpu()

    def detect(self, inputs: DetectorInput) -> list[InstanceMask]:
        probabilities = self.probabilities(inputs.color, inputs.depth_m)
        score, labels = probabilities.max(dim=0)
        labels_np = labels.numpy().astype(np.uint8)
        score_np = score.numpy()
        calibrated = self.calibration.confidence
        return [
            InstanceMask(name, calibrated(name, float(score_np[mask].mean())), mask)
            for name, mask in components(labels_np, LEARNED_CLASSES)
        ]
