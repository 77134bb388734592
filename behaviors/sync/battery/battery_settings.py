"""The knobs of one randomized replication schedule."""

from __future__ import annotations

from dataclasses import dataclass

from behaviors.sync.battery.battery_host import HOUR_S


@dataclass(frozen=True)
class BatterySettings:
    """How one schedule runs: editing under a bad network, then quiet until replicas agree.

    Attributes:
        ticks: ticks of editing, with loss, duplication, restarts and a late join [30 Hz ticks].
        quiet_ticks: the most ticks the replicas get, once edits stop and the network is
            reliable, to agree; more than two complete header sets (every 30 ticks) so that lost
            headers heal.
        settle_ticks: ticks run after they first agree, before the final check (every delivery
            queued before the agreement has arrived by then); the quiet ticks bound both.
        operators: operator replicas beside the robot; the last one joins late.
        max_delay: the longest delay of one delivery [ticks].
        max_loss: each schedule's loss probability is drawn from [0, max_loss].
        max_duplication: each schedule's duplication probability is drawn from [0, this].
        max_skew_s: each process's clock offset is drawn from [-this, this] [s]; its rate from
            0.5..1.5.
        restart_probability: chance per tick that an operator process restarts while editing.
        tree: the library tree the robot starts with.
    """

    ticks: int = 150
    quiet_ticks: int = 75
    settle_ticks: int = 5
    operators: int = 3
    max_delay: int = 4
    max_loss: float = 0.3
    max_duplication: float = 0.2
    max_skew_s: float = 5 * HOUR_S
    restart_probability: float = 0.006
    tree: str = "door/RightPullDoor.json"

    def __post_init__(self) -> None:
        if self.ticks < 41:
            raise ValueError(
                f"ticks must be >= 41 (the late join falls in 20..ticks-20), not {self.ticks}"
            )
        if self.quiet_ticks < 1 or self.settle_ticks < self.max_delay + 1:
            raise ValueError(
                f"quiet_ticks must be >= 1 and settle_ticks >= max_delay + 1 "
                f"({self.max_delay + 1}); got {self.quiet_ticks} and {self.settle_ticks}"
            )
        if self.operators < 1:
            raise ValueError(f"operators must be >= 1, not {self.operators}")
        if not 0.0 <= self.max_loss < 1.0 or not 0.0 <= self.max_duplication <= 1.0:
            raise ValueError(
                f"max_loss must be in [0, 1) and max_duplication in [0, 1]; got "
                f"{self.max_loss} and {self.max_duplication}"
            )
