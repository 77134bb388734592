"""An image shown from a static texture that is replaced only when a new image arrives."""

from __future__ import annotations

from collections.abc import Callable

import dearpygui.dearpygui as dpg
import numpy as np


class ImageTexture:
    """A texture for images that change now and then (the twin's render, the head camera).

    Dear PyGui re-uploads every raw and dynamic texture on every frame, changed or not and
    shown or not (its texture registry draws each one each frame); on this machine's software
    renderer a 480x320 float RGB upload was several milliseconds of every frame. A static
    texture is uploaded once, so each new image becomes a new static texture, the items that
    draw it are pointed at it, and the old one is deleted.

    Args:
        registry: the texture registry to add textures to.
        width: image width [px].
        height: image height [px].
    """

    def __init__(self, registry: int | str, width: int, height: int) -> None:
        self.registry = registry
        self.width, self.height = width, height
        self.rgb = np.zeros((height, width, 3), dtype=np.float32)
        """The image shown, RGB in [0, 1], rows top first."""
        self._rgba = np.ones((height, width, 4), dtype=np.float32)
        self._users: list[Callable[[int | str], None]] = []
        self.tag: int | str = self._add()
        self.uploads = 0
        """Images uploaded since the texture was made (not counting the first, black one)."""

    def use(self, point_at: Callable[[int | str], None]) -> None:
        """Call ``point_at(tag)`` now and with each new texture (an item that draws it)."""
        self._users.append(point_at)
        point_at(self.tag)

    def show(self, rgb: np.ndarray) -> None:
        """Show ``rgb`` (height x width x 3, uint8 or float in [0, 1]); raises ValueError."""
        if rgb.shape != (self.height, self.width, 3):
            raise ValueError(
                f"image of shape {rgb.shape} for a {self.width}x{self.height} RGB texture"
            )
        if rgb.dtype == np.uint8:
            np.multiply(rgb, np.float32(1 / 255), out=self.rgb, casting="unsafe")
        else:
            self.rgb[:] = rgb
        old = self.tag
        self.tag = self._add()
        for point_at in self._users:
            point_at(self.tag)
        dpg.delete_item(old)
        self.uploads += 1

    def delete(self) -> None:
        """Delete the texture (the items that draw it go first)."""
        dpg.delete_item(self.tag)

    def _add(self) -> int | str:
        self._rgba[:, :, :3] = self.rgb
        return dpg.add_static_texture(
            self.width, self.height, self._rgba.reshape(-1), parent=self.registry
        )
