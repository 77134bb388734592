"""Behavior files: loading, saving, and where they live."""

from __future__ import annotations

from behaviors.io.behavior_file_loader import BehaviorFileLoader, LoadedBehavior
from behaviors.io.behavior_file_saver import definition_to_json, render_files, save_tree
from behaviors.io.behavior_library import DEFAULT_LIBRARY, BehaviorLibrary
from behaviors.io.load_problem import BehaviorFileError, LoadProblem

__all__ = [
    "DEFAULT_LIBRARY",
    "BehaviorFileError",
    "BehaviorFileLoader",
    "BehaviorLibrary",
    "LoadProblem",
    "LoadedBehavior",
    "definition_to_json",
    "render_files",
    "save_tree",
]
