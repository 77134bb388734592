"""The scene panel: every behavior scene object with its pose and status; freeze and delete."""

from __future__ import annotations

from typing import Any

import dearpygui.dearpygui as dpg
from operator_ui.app import window_tags
from operator_ui.panels.panel import Panel
from operator_ui.widgets.scene_object_summary import scene_object_summary

COLUMNS = ("frozen", "", "object")
DELETING = "deleting: waiting for the robot"


class ScenePanel(Panel):
    """Objects of the replicated behavior scene; ``frozen`` is the operator's to set.

    *Delete* asks the robot to delete an object (``deleteRequested``, sent signed with the
    scene like every operator edit); the row says it waits until the robot's scene drops the
    object, and then it goes.
    """

    tag = window_tags.SCENE
    title = "Scene"
    draws_while_hidden = False

    def build_content(self) -> None:
        self._names: list[str] = []
        dpg.add_text("the behavior scene is empty", tag="scene-empty")
        with dpg.table(tag="scene-table", header_row=True, policy=dpg.mvTable_SizingFixedFit):
            for column in COLUMNS:  # the text takes the width left and wraps in it
                dpg.add_table_column(label=column, width_stretch=column == COLUMNS[-1])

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
                    dpg.add_button(
                        label="Delete",
                        tag=f"scene-delete-{name}",
                        user_data=name,
                        callback=self._delete,
                    )
                    dpg.add_text("", tag=f"scene-text-{name}", wrap=0)  # at the edge
            self._names = names
        for name in names:
            item = scene.objects[name]
            if dpg.get_value(f"scene-frozen-{name}") != item.frozen:
                dpg.set_value(f"scene-frozen-{name}", item.frozen)
            text = scene_object_summary(scene, name)
            dpg.set_value(
                f"scene-text-{name}", f"{text}; {DELETING}" if item.delete_requested else text
            )
            dpg.configure_item(
                f"scene-delete-{name}",
                enabled=not item.delete_requested,
                label="Deleting" if item.delete_requested else "Delete",
            )

    def _freeze(self, sender: int | str, frozen: bool, name: str) -> None:
        self.ui.act(lambda: self.ui.client.scene.set_field(name, "frozen", frozen))

    def _delete(self, sender: int | str, _value: Any, name: str) -> None:
        self.ui.act(
            lambda: self.ui.client.scene.request_delete(name), f"asked the robot to delete {name}"
        )

    def state(self) -> dict[str, Any]:
        return {
            "objects": {
                name: {
                    "frozen": dpg.get_value(f"scene-frozen-{name}"),
                    "text": dpg.get_value(f"scene-text-{name}"),
                    "delete_enabled": dpg.get_item_configuration(f"scene-delete-{name}")["enabled"],
                }
                for name in self._names
            }
        }
