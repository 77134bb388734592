"""A small encoder-decoder segmentation net: RGB + depth in, class logits at full resolution."""

from __future__ import annotations

import torch
from torch import nn

# the classes the learned detector knows, index 0 background; the library's door and table
LEARNED_CLASSES: tuple[str, ...] = ("background", "door_panel", "door_lever", "door_frame", "table")
# depth is fed as metres divided by this, so the inputs share a range [m]
DEPTH_SCALE_M = 4.0


def _conv(inputs: int, outputs: int, stride: int = 1) -> nn.Sequential:
    return nn.Sequential(
        nn.Conv2d(inputs, outputs, 3, stride=stride, padding=1, bias=False),
        nn.BatchNorm2d(outputs),
        nn.ReLU(inplace=True),
    )


class SegmentationNet(nn.Module):
    """Four stride-2 stages down to 1/16, four upsampling stages with skips back to full size.

    The skips keep thin objects (a lever is 2 to 6 pixels wide at 320 x 240) that a plain
    encoder loses; the last stage, at full resolution, sees the input itself beside the
    upsampled features, so a lever's edges are placed to the pixel rather than to the pixel
    pair (at half resolution its mask had no interior left). That last stage is linear (its
    features are not rectified), so every class, the lever too, can take any logit margin. The
    decoder's wide stages are 1x1 convolutions and the full-resolution one is 8 channels wide,
    so the cost stays near the encoder's. Input: N x 4 x H x W (RGB in 0..1, depth /
    ``DEPTH_SCALE_M``), H and W multiples of 16. Output: N x classes x H x W logits.

    Args:
        classes: number of classes, background included.
    """

    def __init__(self, classes: int = len(LEARNED_CLASSES)) -> None:
        super().__init__()
        self.down1 = nn.Sequential(_conv(4, 16, 2), _conv(16, 16))
        self.down2 = nn.Sequential(_conv(16, 32, 2), _conv(32, 32))
        self.down3 = nn.Sequential(_conv(32, 48, 2), _conv(48, 48))
        self.down4 = nn.Sequential(_conv(48, 64, 2), _conv(64, 64))
        self.up3 = nn.Sequential(nn.Conv2d(64 + 48, 48, 1, bias=False), _conv(48, 48))
        self.up2 = nn.Sequential(nn.Conv2d(48 + 32, 32, 1, bias=False), _conv(32, 32))
        self.up1 = nn.Sequential(nn.Conv2d(32 + 16, 16, 1, bias=False), _conv(16, 16))
        # no ReLU before the head: with 8 rectified channels the lever was the class of "no
        # channel on", its probability capped by the biases near 0.5
        self.up0 = nn.Sequential(
            nn.Conv2d(16 + 4, 8, 1, bias=False),
            nn.Conv2d(8, 8, 3, padding=1, bias=False),
            nn.BatchNorm2d(8),
        )
        self.head = nn.Conv2d(8, classes, 1)

    @staticmethod
    def _up(x: torch.Tensor, skip: torch.Tensor) -> torch.Tensor:
        x = nn.functional.interpolate(x, size=skip.shape[-2:], mode="nearest")
        return torch.cat([x, skip], dim=1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        d1 = self.down1(x)
        d2 = self.down2(d1)
        d3 = self.down3(d2)
        d4 = self.down4(d3)
        u3 = self.up3(self._up(d4, d3))
        u2 = self.up2(self._up(u3, d2))
        u1 = self.up1(self._up(u2, d1))
        return self.head(self.up0(self._up(u1, x)))


def network_input(color: "torch.Tensor", depth_m: "torch.Tensor") -> torch.Tensor:
    """N x H x W x 3 uint8 color and N x H x W depth [m] to the net's N x 4 x H x W input."""
    rgb = color.permute(0, 3, 1, 2).float() / 255.0
    depth = (depth_m.float() / DEPTH_SCALE_M).unsqueeze(1)
    return torch.cat([rgb, depth], dim=1)
