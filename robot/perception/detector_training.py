"""Trains the segmentation net from scratch on randomized renders and measures it on others."""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from robot.perception.confidence_calibration import (
    ConfidenceCalibration,
    InstanceOutcome,
    calibration_table,
    instance_outcomes,
)
from robot.perception.logit_offsets import class_iou, confusion, fit_logit_offsets
from robot.perception.segmentation_net import LEARNED_CLASSES, SegmentationNet, network_input
from robot.perception.training_crops import LEVER_CROP, SCENE_CROP, TrainingCrops, stack_renders
from robot.perception.training_renders import TrainingRender, training_renders

MODEL_DIR = Path(__file__).resolve().parent / "models"
WEIGHTS_PATH = MODEL_DIR / "door_segmentation_net.pt"
REPORT_PATH = MODEL_DIR / "door_segmentation_net.json"
# crops of each kind per step [-]
_SCENE_CROPS, _LEVER_CROPS = 6, 16
_PEAK_LR = 3e-3
# the training steps of the shipped weights: bin/train-detector with no arguments makes them [-]
DEFAULT_STEPS = 2000
# held-out renders the training log measures IoU on, as it goes (not used to pick anything) [-]
_PROGRESS_IMAGES = 32
# every this many-th training render is one the logit offsets are fitted on [-]
_OFFSET_RENDER_STRIDE = 10


def _logits(
    net: nn.Module, color: torch.Tensor, depth: torch.Tensor, batch: int = 16
) -> torch.Tensor:
    """The net's logits of N x H x W x 3 color and N x H x W depth, in eval mode."""
    net.eval()
    with torch.inference_mode():
        return torch.cat(
            [
                net(network_input(color[start : start + batch], depth[start : start + batch]))
                for start in range(0, len(color), batch)
            ]
        )


def intersection_over_union(net: nn.Module, renders: list[TrainingRender]) -> dict[str, float]:
    """Per-class IoU over all pixels of ``renders`` (full resolution); NaN for an absent class."""
    color, depth, labels = stack_renders(renders)
    counts = confusion(_logits(net, color, depth), labels, torch.zeros(len(LEARNED_CLASSES)))
    return {name: float(value) for name, value in zip(LEARNED_CLASSES, class_iou(counts))}


def _outcomes(net: nn.Module, renders: list[TrainingRender]) -> list[InstanceOutcome]:
    """The instances the net finds in ``renders``, scored and judged by their labels."""
    color, depth, labels = stack_renders(renders)
    probabilities = _logits(net, color, depth).softmax(dim=1).numpy()
    return instance_outcomes(probabilities, labels.numpy(), LEARNED_CLASSES)


def segmentation_loss(
    logits: list[torch.Tensor], targets: list[torch.Tensor], weights: torch.Tensor
) -> torch.Tensor:
    """Class-weighted cross entropy plus soft Dice of the object classes, over all pixels.

    The Dice term is one minus a soft IoU-like overlap per class, so a class of a few pixels
    (the lever) counts as much as the panel, and predicting it where it is not costs as much
    as missing it.

    Args:
        logits: N x classes x h x w batches (crops of any sizes).
        targets: the matching N x h x w class indices.
        weights: per-class cross-entropy weights.
    """
    classes = logits[0].shape[1]
    flat = torch.cat([batch.permute(0, 2, 3, 1).reshape(-1, classes) for batch in logits])
    target = torch.cat([t.reshape(-1) for t in targets])
    cross_entropy = nn.functional.cross_entropy(flat, target, weight=weights)
    probability = flat.softmax(dim=1)[:, 1:]
    truth = nn.functional.one_hot(target, classes)[:, 1:].to(probability.dtype)
    overlap = (probability * truth).sum(dim=0)
    dice = (2.0 * overlap + 1.0) / (probability.sum(dim=0) + truth.sum(dim=0) + 1.0)
    return cross_entropy + (1.0 - dice).mean()


def _format_iou(iou: dict[str, float]) -> str:
    return " ".join(f"{name} {value:.2f}" for name, value in iou.items())


def train_detector(
    seed: int = 12,
    train_images: int = 640,
    held_out_images: int = 160,
    steps: int = DEFAULT_STEPS,
    threads: int = 1,
    device: str | None = None,
    model_dir: Path = MODEL_DIR,
    log: Callable[[str], None] = print,
) -> dict[str, Any]:
    """Renders the data set, trains from scratch for ``steps``, evaluates, calibrates, saves.

    The held-out renders use another seed, so no held-out scene is in the training set. Each
    step trains on crops anywhere in the renders and on smaller crops around a lever pixel,
    mirrored at random, with :func:`segmentation_loss`; then per-class logit offsets fitted on
    every tenth training render (``fit_logit_offsets``) go into the head's bias. The instance
    confidence curves (:class:`ConfidenceCalibration`) are fitted on a third set of renders
    (seed + 2000, as many as held out), and the held-out renders measure both the IoU and how
    well the confidences track precision. The weights go to
    ``model_dir/door_segmentation_net.pt``, the report (seeds, sizes, times, per-class IoU, the
    confidence curves and their table on the held-out renders) beside them as ``.json``. On
    the CPU with the same seed, threads and torch the weights come out the same.

    Args:
        seed: seeds the training renders, the held-out ones (seed + 1000) and the training.
        train_images: training renders.
        held_out_images: held-out renders.
        steps: training steps.
        threads: CPU threads for torch.
        device: ``cuda`` or ``cpu``; None picks CUDA when present.
        model_dir: where the weights and the report go.
        log: where progress lines go.

    Returns:
        The report.
    """
    if steps < 1:
        raise ValueError(f"train_detector needs at least 1 step; got steps={steps}")
    torch.manual_seed(seed)
    torch.set_num_threads(threads)
    device = device or ("cuda" if torch.cuda.is_available() else "cpu")
    start = time.monotonic()
    data = TrainingCrops(list(training_renders(train_images, seed)))
    held_out = list(training_renders(held_out_images, seed + 1000))
    calibration_renders = list(training_renders(held_out_images, seed + 2000))
    render_s = time.monotonic() - start
    log(
        f"rendered {train_images} training, {held_out_images} held-out and "
        f"{held_out_images} calibration images in {render_s:.0f} s"
    )
    counts = data.pixel_counts().astype(float)
    # rarer classes weigh more in the cross entropy (the Dice term does the rest)
    weights = torch.tensor((counts.sum() / np.maximum(counts, 1.0)) ** 0.25, dtype=torch.float32)
    weights = (weights / weights.mean()).to(device)
    net = SegmentationNet().to(device)
    optimizer = torch.optim.AdamW(net.parameters(), lr=_PEAK_LR, weight_decay=1e-4)
    generator = torch.Generator().manual_seed(seed)
    train_start = time.monotonic()
    cpu_start = time.process_time()
    net.train()
    for step in range(steps):
        progress = step / steps
        for group in optimizer.param_groups:
            # a short warm-up, then a cosine decay
            warm_up = min(1.0, progress / 0.03)
            group["lr"] = _PEAK_LR * warm_up * 0.5 * (1.0 + math.cos(math.pi * progress))
        logits, targets = [], []
        for count, crop in ((_SCENE_CROPS, data.scene_crop), (_LEVER_CROPS, data.lever_crop)):
            crops = [crop(generator) for _ in range(count)]
            logits.append(net(torch.cat([c[0] for c in crops]).to(device)))
            targets.append(torch.cat([c[1] for c in crops]).to(device))
        loss = segmentation_loss(logits, targets, weights)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        if (step + 1) % 250 == 0:
            iou = intersection_over_union(net, held_out[:_PROGRESS_IMAGES])
            net.train()
            log(
                f"step {step + 1}/{steps}  {time.monotonic() - train_start:.0f} s  "
                f"loss {loss.item():.3f}  IoU {_format_iou(iou)}"
            )
    train_s = time.monotonic() - train_start
    train_cpu_s = time.process_time() - cpu_start
    net = net.cpu()
    log(f"before the logit offsets: {_format_iou(intersection_over_union(net, held_out))}")
    fitted = slice(None, None, _OFFSET_RENDER_STRIDE)
    offsets = fit_logit_offsets(
        _logits(net, data.color[fitted], data.depth[fitted]), data.labels[fitted]
    )
    assert net.head.bias is not None  # the head is built with a bias
    with torch.no_grad():
        net.head.bias += offsets
    iou = intersection_over_union(net, held_out)
    objects = [iou[name] for name in LEARNED_CLASSES[1:]]
    calibration = ConfidenceCalibration.fit(_outcomes(net, calibration_renders))
    table = calibration_table(_outcomes(net, held_out), calibration)
    total_s = time.monotonic() - start
    report = {
        "model": "door_segmentation_net",
        "classes": list(LEARNED_CLASSES),
        "seed": seed,
        "held_out_seed": seed + 1000,
        "calibration_seed": seed + 2000,
        "train_images": train_images,
        "held_out_images": held_out_images,
        "calibration_images": held_out_images,
        "image_size": [int(data.labels.shape[2]), int(data.labels.shape[1])],
        "scene_crop": [SCENE_CROP[1], SCENE_CROP[0]],
        "lever_crop": [LEVER_CROP[1], LEVER_CROP[0]],
        "crops_per_step": {"scene": _SCENE_CROPS, "lever": _LEVER_CROPS},
        "steps": steps,
        "render_seconds": round(render_s, 1),
        "train_seconds": round(train_s, 1),
        "train_cpu_seconds": round(train_cpu_s, 1),
        "total_seconds": round(total_s, 1),
        "device": device,
        "threads": threads,
        "torch": torch.__version__,
        "parameters": sum(p.numel() for p in net.parameters()),
        "logit_offsets": {n: float(v) for n, v in zip(LEARNED_CLASSES, offsets)},
        "logit_offset_renders": len(range(0, train_images, _OFFSET_RENDER_STRIDE)),
        "held_out_iou": {name: round(value, 4) for name, value in iou.items()},
        "mean_object_iou": round(float(np.mean(objects)), 4),
        "confidence_calibration": calibration.to_json(),
        "held_out_confidence_table": table,
    }
    model_dir.mkdir(parents=True, exist_ok=True)
    torch.save(net.state_dict(), model_dir / WEIGHTS_PATH.name)
    (model_dir / REPORT_PATH.name).write_text(json.dumps(report, indent=2) + "\n")
    log(f"held-out IoU: {_format_iou(iou)}")
    return report
