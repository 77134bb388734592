"""Training crops: scene crops anywhere, lever crops around a lever, both mirrored at random."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from robot.perception.segmentation_net import LEARNED_CLASSES
from robot.perception.training_crops import LEVER_CROP, SCENE_CROP, TrainingCrops
from robot.perception.training_renders import TrainingRender

LEVER = LEARNED_CLASSES.index("door_lever")


def render(lever_at: tuple[int, int] | None) -> TrainingRender:
    labels = np.zeros((240, 320), dtype=np.uint8)
    labels[40:200, 100:220] = LEARNED_CLASSES.index("door_panel")
    color = np.zeros((240, 320, 3), dtype=np.uint8)
    if lever_at is not None:
        row, column = lever_at
        labels[row : row + 3, column : column + 12] = LEVER
    # the color's red channel says which column it is, so a mirrored crop shows
    color[:, :, 0] = np.arange(320)[None, :] * 255 // 319
    return TrainingRender(color, np.full((240, 320), 2.0, dtype=np.float32), labels)


def test_lever_crops_hold_the_lever_even_at_the_image_border() -> None:
    crops = TrainingCrops([render((120, 150)), render(None), render((236, 306))])
    generator = torch.Generator().manual_seed(3)
    for _ in range(200):
        inputs, labels = crops.lever_crop(generator)
        assert inputs.shape == (1, 4, *LEVER_CROP) and labels.shape == (1, *LEVER_CROP)
        assert int((labels == LEVER).sum()) > 0


def test_scene_crops_cover_the_image_and_are_mirrored_half_the_time() -> None:
    crops = TrainingCrops([render((120, 150))])
    generator = torch.Generator().manual_seed(4)
    mirrored = 0
    for _ in range(200):
        inputs, labels = crops.scene_crop(generator)
        assert inputs.shape == (1, 4, *SCENE_CROP) and labels.shape == (1, *SCENE_CROP)
        red = inputs[0, 0, 0]
        mirrored += bool(red[0] > red[-1])
    assert 60 < mirrored < 140


def test_renders_without_a_lever_are_refused() -> None:
    with pytest.raises(ValueError, match="shows a lever"):
        TrainingCrops([render(None)])
    with pytest.raises(ValueError, match="no training renders"):
        TrainingCrops([])
