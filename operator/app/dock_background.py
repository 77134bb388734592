"""The dock space's own background, which every docked window covers, made transparent.

Dear PyGui 2.3.1 draws ``docking_space=True`` as ``ImGui::DockSpaceOverViewport()`` with no
flags, before it applies any theme: its host window fills the whole viewport with the base
style's ``WindowBg``, and then every docked window fills its own part again. On this machine's
software renderer (Mesa llvmpipe) one such full-viewport layer at 1600x900 costs about 10-15 ms
of CPU a frame, so the host's layer, which no one ever sees, was a large share of every frame.
Dear PyGui has no call for ImGui's base style, so this sets that one colour's alpha to 0 in
ImGui's style (``ImGui::GetStyle()``, exported by Dear PyGui's module) and binds a global theme
that gives the app's windows the same colour opaque: windows, docked or floating, look as before,
and only the hidden layer is gone. An empty dock node still draws ``DockingEmptyBg``.

A window docked in the dock space is then a second full layer no one needs either: the viewport
is cleared to the same colour, so ``DockedBackgrounds`` gives each docked window a transparent
background, and a floating one (which lies over other panels) its opaque one back.

The style is found by its first three default colours (Text, TextDisabled, WindowBg) as Dear
PyGui sets them; if they are not found exactly once (another Dear PyGui version), nothing is
written and ``install`` says why.
"""

from __future__ import annotations

import ctypes
import struct
from typing import Any

import dearpygui._dearpygui as native
import dearpygui.dearpygui as dpg

WINDOW_BG = (37, 37, 38, 255)
"""Dear PyGui's default window background (``mvImGuiCol_WindowBg``)."""
TEXT, TEXT_DISABLED = (255, 255, 255, 255), (151, 151, 151, 255)
STYLE_SEARCH_BYTES = 4096
"""How far into ``ImGuiStyle`` its colours are looked for (they start a few hundred bytes in)."""


def _color_bytes(*colors: tuple[int, int, int, int]) -> bytes:
    return b"".join(struct.pack("4f", *(channel / 255 for channel in color)) for color in colors)


def install() -> str:
    """Make the dock space's host background transparent; return "" or why it was not done.

    Call after ``dpg.show_viewport()`` (Dear PyGui sets the style there), on the UI thread.
    """
    get_style = native_function("_ZN5ImGui8GetStyleEv")
    if get_style is None:
        return "ImGui::GetStyle is not exported by this Dear PyGui: the dock space keeps its fill"
    style = get_style()
    pattern = _color_bytes(TEXT, TEXT_DISABLED, WINDOW_BG)
    memory = ctypes.string_at(style, STYLE_SEARCH_BYTES)
    at = memory.find(pattern)
    if at < 0 or memory.find(pattern, at + 1) >= 0:
        return "ImGui's default colours were not found once: the dock space keeps its fill"
    window_bg_alpha = style + at + 2 * 16 + 12  # Colors[ImGuiCol_WindowBg].w
    ctypes.c_float.from_address(window_bg_alpha).value = 0.0
    with dpg.theme() as theme:
        with dpg.theme_component(dpg.mvAll):
            dpg.add_theme_color(dpg.mvThemeCol_WindowBg, WINDOW_BG)
    dpg.bind_theme(theme)
    dpg.set_viewport_clear_color(WINDOW_BG)
    return ""


class DockedBackgrounds:
    """Transparent backgrounds for the windows docked in the dock space, opaque for the rest.

    Args:
        tags: the windows to manage.
    """

    def __init__(self, tags: list[int]) -> None:
        self.tags = list(tags)
        self.docked: set[int] = set()
        with dpg.theme() as self._transparent:
            with dpg.theme_component(dpg.mvAll):
                dpg.add_theme_color(dpg.mvThemeCol_WindowBg, (*WINDOW_BG[:3], 0))

    def update(self, docked: set[int]) -> None:
        """Make the windows in ``docked`` transparent and every other one opaque."""
        for tag in self.tags:
            if (tag in docked) != (tag in self.docked):
                dpg.bind_item_theme(tag, self._transparent if tag in docked else 0)
        self.docked = docked & set(self.tags)


def native_function(symbol: str) -> Any:
    """A function of Dear PyGui's native module returning a pointer, or None if absent."""
    try:
        function = getattr(ctypes.CDLL(native.__file__), symbol)
    except AttributeError:
        return None
    function.restype = ctypes.c_void_p
    function.argtypes = []
    return function
