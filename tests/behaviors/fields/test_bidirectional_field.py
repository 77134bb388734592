"""Tests of BidirectionalField: local writes, last-writer-wins merge, convergence."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from behaviors.fields.bidirectional_field import BidirectionalField
from behaviors.fields.last_modified import LastModified
from behaviors.fields.modification_stamper import ModificationStamper
from behaviors.nodes.motion.neck_action_definition import NeckActionDefinition

WRITERS = (11, 22, 33)

# Distinct (number, timestamp, writer) keys; the value is tied to its record, as it is for real
# writes (a writer never issues two different values under one record).
record_keys = st.tuples(st.integers(1, 4), st.sampled_from([0.0, 0.5, 1.0]),
                        st.sampled_from(WRITERS))
record_sets = st.sets(record_keys, min_size=1, max_size=10).map(
    lambda keys: [LastModified(*key) for key in sorted(keys)])


def _value_of(record: LastModified) -> str:
    return f"v{record.number}-{record.timestamp_s}-{record.writer_id}"


def _apply(field: BidirectionalField[str], received: list[LastModified]) -> None:
    for record in received:
        field.merge(_value_of(record), record)


def test_a_new_field_holds_its_value_with_a_never_written_record() -> None:
    field = BidirectionalField(1.5)
    assert field.value == 1.5
    assert field.modified == LastModified()


def test_a_local_write_stamps_writer_time_and_the_next_number() -> None:
    stamper = ModificationStamper(writer_id=42, now_s=3.25)
    field = BidirectionalField("a")
    field.write("b", stamper)
    assert (field.value, field.modified) == ("b", LastModified(1, 3.25, 42))


def test_a_local_write_numbers_the_highest_seen_plus_one() -> None:
    field = BidirectionalField("a")
    assert field.merge("peer", LastModified(7, 1.0, 99))
    field.write("mine", ModificationStamper(writer_id=1, now_s=0.5))
    assert field.modified.number == 8
    # ...so it beats the peer's edit everywhere, even with an earlier timestamp.
    other = BidirectionalField("peer", LastModified(7, 1.0, 99))
    assert other.merge(field.value, field.modified)
    assert other.value == "mine"


def test_merge_takes_a_higher_number_and_reports_it() -> None:
    field = BidirectionalField("old", LastModified(2, 9.0, 1))
    assert field.merge("new", LastModified(3, 1.0, 2)) is True
    assert (field.value, field.modified) == ("new", LastModified(3, 1.0, 2))


def test_merge_keeps_the_local_value_against_a_lower_number() -> None:
    field = BidirectionalField("mine", LastModified(3, 1.0, 1))
    assert field.merge("stale", LastModified(2, 50.0, 2)) is False
    assert (field.value, field.modified) == ("mine", LastModified(3, 1.0, 1))


def test_an_equal_number_race_goes_to_the_later_timestamp() -> None:
    field = BidirectionalField("early", LastModified(2, 1.0, 9))
    assert field.merge("late", LastModified(2, 2.0, 1))
    assert field.value == "late"


def test_an_equal_number_and_time_race_goes_to_the_higher_writer_id() -> None:
    low = BidirectionalField("low", LastModified(2, 1.0, 1))
    high = BidirectionalField("high", LastModified(2, 1.0, 5))
    low.merge(high.value, high.modified)
    high.merge("low", LastModified(2, 1.0, 1))
    assert low.value == high.value == "high"


def test_receiving_the_same_record_again_changes_nothing() -> None:
    field = BidirectionalField("a", LastModified(2, 1.0, 1))
    assert field.merge("a", LastModified(2, 1.0, 1)) is False
    assert field.modified == LastModified(2, 1.0, 1)


def test_two_operators_editing_different_fields_of_one_node_both_keep_their_edit() -> None:
    first = NeckActionDefinition(ModificationStamper(writer_id=1, now_s=1.0))
    second = NeckActionDefinition(ModificationStamper(writer_id=2, now_s=1.0))
    first.pitch_in_degrees = 20.0
    second.yaw_in_degrees = -30.0
    for source, target in ((first, second), (second, first)):
        for name, field in source.fields.items():
            target.fields[name].merge(field.value, field.modified)  # type: ignore[union-attr]
    for replica in (first, second):
        assert (replica.pitch_in_degrees, replica.yaw_in_degrees) == (20.0, -30.0)


@given(record_sets)
def test_merge_is_commutative(received: list[LastModified]) -> None:
    forward, backward = BidirectionalField("init"), BidirectionalField("init")
    _apply(forward, received)
    _apply(backward, list(reversed(received)))
    assert (forward.value, forward.modified) == (backward.value, backward.modified)


@given(record_sets, st.data())
def test_merge_is_idempotent(received: list[LastModified], data: st.DataObject) -> None:
    field = BidirectionalField("init")
    _apply(field, received)
    before = (field.value, field.modified)
    _apply(field, data.draw(st.lists(st.sampled_from(received), max_size=10)))
    assert (field.value, field.modified) == before


@settings(max_examples=60)
@given(record_sets, st.lists(st.randoms(use_true_random=False), min_size=2, max_size=4),
       st.data())
def test_any_order_and_grouping_of_the_same_records_gives_the_same_value(
        received: list[LastModified], randoms: list[object], data: st.DataObject) -> None:
    finals = set()
    for random in randoms:
        order = list(received)
        random.shuffle(order)  # type: ignore[attr-defined]
        # Grouping: merge a prefix into an intermediate replica first, then pass its result on.
        split = data.draw(st.integers(0, len(order)))
        intermediate, field = BidirectionalField("init"), BidirectionalField("init")
        _apply(intermediate, order[:split])
        field.merge(intermediate.value, intermediate.modified)
        _apply(field, order[split:])
        finals.add((field.value, field.modified))
    winner = max(received)
    assert finals == {(_value_of(winner), winner)}


writes = st.lists(st.tuples(st.sampled_from(range(3)), st.sampled_from([0.0, 1.0, 2.0])),
                  min_size=1, max_size=12)
deliveries = st.lists(st.tuples(st.sampled_from(range(3)), st.sampled_from(range(3))), max_size=12)


@settings(max_examples=60)
@given(st.lists(st.one_of(writes.map(lambda w: ("write", w)),
                          deliveries.map(lambda d: ("deliver", d))), max_size=6))
def test_three_replicas_converge_once_every_record_is_delivered(
        steps: list[tuple[str, list[tuple[int, float]] | list[tuple[int, int]]]]) -> None:
    stampers = [ModificationStamper(writer_id=writer) for writer in WRITERS]
    replicas = [BidirectionalField("init") for _ in WRITERS]
    edits = 0
    for kind, items in steps:
        for a, b in items:
            if kind == "write":
                stampers[a].now_s = b
                edits += 1
                replicas[a].write(f"edit {edits}", stampers[a])
            else:
                replicas[b].merge(replicas[a].value, replicas[a].modified)
    for source in list(replicas):
        for target in replicas:
            target.merge(source.value, source.modified)
    assert len({(replica.value, replica.modified) for replica in replicas}) == 1
