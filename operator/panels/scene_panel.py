"""The scene panel: every behavior scene object with its pose and status; freeze toggles."""

from __future__ import annotations

from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import window_tags
from operator_ui.panels.panel import Panel
from operator_ui.widgets.scene_object_summary import scene_object_summary

COLUMNS = ("frozen", "object")


class ScenePanel(Panel):
    """Objects of the replicated behavior scene; ``frozen`` is the operator's to set.

    Deleting an object is the robot's (a SceneAction); the scene replica refuses it from an
    operator, so this panel offers no delete.
    """

    tag = window_tags.SCENE
    title = "Scene"

    def build_content(self) -> None:
        self._names: list[str] = []
        dpg.add_text("the behavior scene is empty", tag="scene-empty")
        with dpg.table(tag="scene-table", header_row=True, policy=dpg.mvTable_SizingFixedFit):
            for column in COLUMNS:
                dpg.add_table_column(label=column)

    def draw(self) -> None:
        scene = self.ui.client.scene
        names = sorted(scene.objects)
        dpg.configure_item("scene-empty", show=not names)
        dpg.configure_item("scene-table", show=bool(names))
        if names != self._names:
            dpg.delete_item("scene-table", children_only=True, slot=1)
            for name in names:
                with dpg.table_row(parent="scene-table"):
                    dpg.add_checkbox(
                        tag=f"scene-frozen-{name}", user_data=name, callback=self._freeze
                    )
                    dpg.add_text("", tag=f"scene-text-{name}", wrap=600)
            self._names = names
        for name in names:
            item = scene.objects[name]
            if dpg.get_value(f"scene-frozen-{name}") != item.frozen:
                dpg.set_value(f"scene-frozen-{name}", item.frozen)
            dpg.set_value(f"scene-text-{name}", scene_object_summary(scene, name))

    def _freeze(self, sender: int | str, frozen: bool, name: str) -> None:
        self.ui.act(lambda: self.ui.client.scene.set_field(name, "frozen", frozen))

    def state(self) -> dict[str, Any]:
        return {
            "objects": {
                name: {
                    "frozen": dpg.get_value(f"scene-frozen-{name}"),
                    "text": dpg.get_value(f"scene-text-{name}"),
                }
                for name in self._names
            }
        }
