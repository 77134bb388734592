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

from robot.perception.segmentation_net import LEARNED_CLASSES, SegmentationNet, network_input
from robot.perception.training_renders import TrainingRender, training_renders

MODEL_DIR = Path(__file__).resolve().parent / "models"
WEIGHTS_PATH = MODEL_DIR / "door_segmentation_net.pt"
REPORT_PATH = MODEL_DIR / "door_segmentation_net.json"
# training crops of the full-resolution renders, multiples of 16 [px]
_CROP = (128, 160)


def _stack(renders: list[TrainingRender]) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    color = torch.from_numpy(np.stack([r.color for r in renders]))
    depth = torch.from_numpy(np.stack([r.depth_m for r in renders]))
    labels = torch.from_numpy(np.stack([r.labels for r in renders]))
    return color, depth, labels


def logits_at(net: nn.Module, inputs: torch.Tensor) -> torch.Tensor:
    """The net's logits upsampled to the input's resolution."""
    return nn.functional.interpolate(
        net(inputs), size=inputs.shape[-2:], mode="bilinear", align_corners=False
    )


def intersection_over_union(
    net: nn.Module, renders: list[TrainingRender], batch: int = 16
) -> dict[str, float]:
    """Per-class IoU over all pixels of ``renders`` (full resolution)."""
    classes = len(LEARNED_CLASSES)
    intersection = np.zeros(classes)
    union = np.zeros(classes)
    net.eval()
    with torch.inference_mode():
        for start in range(0, len(renders), batch):
            color, depth, labels = _stack(renders[start : start + batch])
            predicted = logits_at(net, network_input(color, depth)).argmax(dim=1)
            for c in range(classes):
                p, t = predicted == c, labels.long() == c
                intersection[c] += int((p & t).sum())
                union[c] += int((p | t).sum())
    return {
        name: float(intersection[c] / union[c]) if union[c] else float("nan")
        for c, name in enumerate(LEARNED_CLASSES)
    }


def _spent_s(device: str, cpu_start_s: float, wall_start_s: float) -> float:
    if device == "cpu":
        return time.process_time() - cpu_start_s
    return time.monotonic() - wall_start_s


def train_detector(
    seed: int = 12,
    train_images: int = 1200,
    held_out_images: int = 160,
    budget_s: float = 300.0,
    threads: int = 2,
    device: str | None = None,
    log: Callable[[str], None] = print,
) -> dict[str, Any]:
    """Renders the data set, trains from scratch within ``budget_s``, evaluates, saves.

    The held-out renders use another seed, so no held-out scene is in the training set. The
    weights go to ``WEIGHTS_PATH``, the report (seeds, sizes, times, per-class IoU) to
    ``REPORT_PATH``.

    Args:
        seed: seeds the training renders, the held-out ones (seed + 1000) and the training.
        train_images: training renders.
        held_out_images: held-out renders.
        budget_s: training time: CPU time of this process on the CPU (all its threads), wall
            time on CUDA [s].
        threads: CPU threads for torch.
        device: ``cuda`` or ``cpu``; None picks CUDA when present.
        log: where progress lines go.

    Returns:
        The report.
    """
    torch.manual_seed(seed)
    torch.set_num_threads(threads)
    device = device or ("cuda" if torch.cuda.is_available() else "cpu")
    start = time.monotonic()
    train = list(training_renders(train_images, seed))
    held_out = list(training_renders(held_out_images, seed + 1000))
    render_s = time.monotonic() - start
    log(f"rendered {len(train)} training and {len(held_out)} held-out images in {render_s:.0f} s")
    color, depth, labels = _stack(train)
    counts = np.bincount(labels.numpy().ravel(), minlength=len(LEARNED_CLASSES)).astype(float)
    # rare classes (the lever is a fraction of a percent of the pixels) weigh more
    weights = torch.tensor((counts.sum() / np.maximum(counts, 1.0)) ** 0.5, dtype=torch.float32)
    weights = (weights / weights.mean()).to(device)
    net = SegmentationNet().to(device)
    optimizer = torch.optim.AdamW(net.parameters(), lr=3e-3, weight_decay=1e-4)
    loss_fn = nn.CrossEntropyLoss(weight=weights)
    generator = torch.Generator().manual_seed(seed)
    batch, steps = 16, 0
    train_start = time.monotonic()
    cpu_start = time.process_time()
    net.train()
    # the budget is this process's CPU time, so a loaded machine trains as much, only slower
    while (elapsed := _spent_s(device, cpu_start, train_start)) < budget_s:
        for group in optimizer.param_groups:
            group["lr"] = 3e-3 * 0.5 * (1.0 + math.cos(math.pi * min(elapsed / budget_s, 1.0)))
        index = torch.randint(len(train), (batch,), generator=generator)
        top = int(torch.randint(color.shape[1] - _CROP[0] + 1, (1,), generator=generator))
        left = int(torch.randint(color.shape[2] - _CROP[1] + 1, (1,), generator=generator))
        window = (slice(None), slice(top, top + _CROP[0]), slice(left, left + _CROP[1]))
        inputs = network_input(color[index][window], depth[index][window]).to(device)
        target = labels[index][window].long().to(device)
        loss = loss_fn(logits_at(net, inputs), target)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        steps += 1
        if steps % 100 == 0:
            log(f"step {steps}  {elapsed:.0f} s  loss {loss.item():.3f}")
    train_s = time.monotonic() - train_start
    train_cpu_s = time.process_time() - cpu_start
    net = net.cpu()
    iou = intersection_over_union(net, held_out)
    objects = [iou[name] for name in LEARNED_CLASSES[1:]]
    report = {
        "model": "door_segmentation_net",
        "classes": list(LEARNED_CLASSES),
        "seed": seed,
        "held_out_seed": seed + 1000,
        "train_images": train_images,
        "held_out_images": held_out_images,
        "image_size": [int(color.shape[2]), int(color.shape[1])],
        "training_crop": [_CROP[1], _CROP[0]],
        "steps": steps,
        "batch": batch,
        "render_seconds": round(render_s, 1),
        "train_seconds": round(train_s, 1),
        "train_cpu_seconds": round(train_cpu_s, 1),
        "device": device,
        "torch": torch.__version__,
        "parameters": sum(p.numel() for p in net.parameters()),
        "held_out_iou": {name: round(value, 4) for name, value in iou.items()},
        "mean_object_iou": round(float(np.mean(objects)), 4),
    }
    MODEL_DIR.mkdir(exist_ok=True)
    torch.save(net.state_dict(), WEIGHTS_PATH)
    REPORT_PATH.write_text(json.dumps(report, indent=2) + "\n")
    log(json.dumps(report["held_out_iou"]))
    return report
