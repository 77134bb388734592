"""PendingEdits: an edit is pending until the robot shows it; a newer write by another wins."""

from __future__ import annotations

from operator_ui.editing.pending_edits import FieldKey, PendingEdits

from behaviors.fields.last_modified import LastModified

US, OTHER = 11, 22
KEY = FieldKey(5, "pitchInDegrees")


def test_an_edit_is_pending_until_the_robot_shows_our_record() -> None:
    robot = {KEY: LastModified(1, 0.0, OTHER)}
    pending = PendingEdits(US, lambda key: robot.get(key, LastModified()))
    pending.wrote(KEY, LastModified(2, 1.0, US))
    pending.update()
    assert pending.is_pending(KEY)
    robot[KEY] = LastModified(2, 1.0, US)
    pending.update()
    assert not pending.is_pending(KEY)
    assert KEY not in pending.lost


def test_a_concurrent_edit_that_wins_is_reported_with_its_writer() -> None:
    robot = {KEY: LastModified(2, 1.5, OTHER)}  # same number, later: the other write wins
    pending = PendingEdits(US, lambda key: robot.get(key, LastModified()))
    pending.wrote(KEY, LastModified(2, 1.0, US))
    pending.update()
    assert not pending.is_pending(KEY)
    assert pending.lost[KEY].writer_id == OTHER
    pending.wrote(KEY, LastModified(3, 2.0, US))
    assert KEY not in pending.lost  # a new edit clears the report


def test_entries_of_deleted_nodes_are_forgotten() -> None:
    pending = PendingEdits(US, lambda key: LastModified())
    pending.wrote(KEY, LastModified(1, 0.0, US))
    pending.forget(lambda node_id: node_id != KEY.node_id)
    assert not pending.is_pending(KEY)
