"""Tests of LastModified: the merge order every replica agrees on."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from behaviors.fields.last_modified import LastModified

records = st.builds(LastModified, st.integers(0, 5), st.sampled_from([0.0, 1.0, 2.5]),
                    st.sampled_from([3, 7, 2**62]))


def test_a_never_written_record_has_number_zero() -> None:
    assert LastModified().number == 0
    assert LastModified() < LastModified(1, 0.0, 0)


def test_higher_modification_number_wins_over_a_later_timestamp() -> None:
    assert LastModified(3, 1.0, 1) > LastModified(2, 99.0, 9)


def test_equal_numbers_are_settled_by_timestamp() -> None:
    assert LastModified(2, 5.0, 1) > LastModified(2, 4.0, 9)


def test_equal_numbers_and_timestamps_are_settled_by_writer_id() -> None:
    assert LastModified(2, 5.0, 9) > LastModified(2, 5.0, 1)


def test_next_numbers_one_higher_with_the_new_writer_and_time() -> None:
    assert LastModified(4, 1.0, 1).next(writer_id=8, timestamp_s=2.5) == LastModified(5, 2.5, 8)


def test_records_are_immutable() -> None:
    with pytest.raises(AttributeError):
        LastModified().number = 3  # type: ignore[misc]


@given(st.lists(records, min_size=1, max_size=8), st.randoms(use_true_random=False))
def test_every_replica_picks_the_same_winner_whatever_the_order_of_arrival(
        seen: list[LastModified], random: object) -> None:
    shuffled = list(seen)
    random.shuffle(shuffled)  # type: ignore[attr-defined]
    assert max(shuffled) == max(seen)
