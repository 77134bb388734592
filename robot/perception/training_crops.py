"""The crops one training step of the segmentation net sees, drawn from the training renders."""

from __future__ import annotations

import numpy as np
import torch

from robot.perception.segmentation_net import LEARNED_CLASSES, network_input
from robot.perception.training_renders import TrainingRender

# crops anywhere in the full-resolution renders, for the large classes and their context [px]
SCENE_CROP = (128, 160)
# crops with a lever pixel in their middle half: the lever is 0.07% of all pixels, and a
# uniform crop rarely holds one, so these give it about 1% of the pixels trained on [px]
LEVER_CROP = (64, 64)
_LEVER = LEARNED_CLASSES.index("door_lever")


def stack_renders(
    renders: list[TrainingRender],
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Renders as N x H x W x 3 color, N x H x W depth [m] and N x H x W label tensors."""
    color = torch.from_numpy(np.stack([r.color for r in renders]))
    depth = torch.from_numpy(np.stack([r.depth_m for r in renders]))
    labels = torch.from_numpy(np.stack([r.labels for r in renders]))
    return color, depth, labels


class TrainingCrops:
    """Random crops of the training renders, each mirrored left-right at random.

    Each crop is the net's 1 x 4 x h x w input and its 1 x h x w class labels. A mirrored door
    is a door of the other hand, so mirroring adds views without adding a wrong one.

    Args:
        renders: the training renders, all of one size.

    Raises:
        ValueError: no render, or no render shows a lever.
    """

    def __init__(self, renders: list[TrainingRender]) -> None:
        if not renders:
            raise ValueError("no training renders; ask for at least one image")
        self.color, self.depth, self.labels = stack_renders(renders)
        self.levers = [torch.nonzero(image == _LEVER) for image in self.labels]
        self.lever_images = [i for i, pixels in enumerate(self.levers) if len(pixels)]
        if not self.lever_images:
            raise ValueError(
                f"none of the {len(renders)} training renders shows a lever; render more"
            )

    def pixel_counts(self) -> np.ndarray:
        """Pixels of each class over all training renders."""
        return np.bincount(self.labels.numpy().ravel(), minlength=len(LEARNED_CLASSES))

    def scene_crop(self, generator: torch.Generator) -> tuple[torch.Tensor, torch.Tensor]:
        """A ``SCENE_CROP`` anywhere in any render."""
        image = int(torch.randint(len(self.labels), (1,), generator=generator))
        rows = self.labels.shape[1] - SCENE_CROP[0] + 1
        columns = self.labels.shape[2] - SCENE_CROP[1] + 1
        top = int(torch.randint(rows, (1,), generator=generator))
        left = int(torch.randint(columns, (1,), generator=generator))
        return self._window(image, top, left, SCENE_CROP, generator)

    def lever_crop(self, generator: torch.Generator) -> tuple[torch.Tensor, torch.Tensor]:
        """A ``LEVER_CROP`` with a lever pixel in its middle half (not always at its centre)."""
        pick = int(torch.randint(len(self.lever_images), (1,), generator=generator))
        image = self.lever_images[pick]
        pixels = self.levers[image]
        row, column = pixels[int(torch.randint(len(pixels), (1,), generator=generator))]
        shift = torch.randint(1 << 30, (2,), generator=generator)
        height, width = LEVER_CROP
        top = int(row) - height // 4 - int(shift[0]) % (height // 2)
        left = int(column) - width // 4 - int(shift[1]) % (width // 2)
        top = min(max(top, 0), self.labels.shape[1] - height)
        left = min(max(left, 0), self.labels.shape[2] - width)
        return self._window(image, top, left, LEVER_CROP, generator)

    def _window(
        self,
        image: int,
        top: int,
        left: int,
        size: tuple[int, int],
        generator: torch.Generator,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        flip = bool(torch.randint(2, (1,), generator=generator))
        rows, columns = slice(top, top + size[0]), slice(left, left + size[1])
        inputs = network_input(
            self.color[image : image + 1, rows, columns],
            self.depth[image : image + 1, rows, columns],
        )
        labels = self.labels[image : image + 1, rows, columns].long()
        if flip:
            return inputs.flip(-1), labels.flip(-1)
        return inputs, labels
