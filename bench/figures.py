"""One benchmark figure with its target and its ratio to a baseline measured in the same run."""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from typing import NamedTuple


class Figure(NamedTuple):
    """A measured figure, judged by its ratio to a same-run baseline where it has one.

    Machines here differ by several times in speed from one day to the next, so the ratio is
    what a target is judged on; the absolute target is printed beside it.

    Attributes:
        name: what was measured, e.g. ``controller tick median (quadprog)``.
        value: the figure, in ``unit``.
        unit: e.g. ``ms``.
        target: the absolute target, or None.
        ratio: value / baseline, or None where the figure has no baseline.
        ratio_target: the target of the ratio, or None.
        baseline: what the ratio divides by, with its value, e.g. ``MuJoCo step 0.161 ms``.
        higher_is_better: targets are minimums rather than maximums.
    """

    name: str
    value: float
    unit: str
    target: float | None
    ratio: float | None = None
    ratio_target: float | None = None
    baseline: str = ""
    higher_is_better: bool = False

    def _within(self, value: float | None, target: float | None) -> bool | None:
        if value is None or target is None or math.isnan(value):
            return None if target is None else False
        return value >= target if self.higher_is_better else value <= target

    @property
    def met(self) -> bool | None:
        """The ratio's target where there is one, else the absolute one; None if neither."""
        if self.ratio_target is not None:
            return self._within(self.ratio, self.ratio_target)
        return self._within(self.value, self.target)

    def as_json(self) -> dict[str, object]:
        """The figure as a JSON-ready mapping, with ``met``."""
        return {**self._asdict(), "met": self.met}


def fitted_exponent(sizes: Sequence[float], costs: Sequence[float]) -> float:
    """The slope of log(cost) against log(size), least squares: cost grows as size^slope."""
    xs = [math.log(size) for size in sizes]
    ys = [math.log(cost) for cost in costs]
    mean_x, mean_y = sum(xs) / len(xs), sum(ys) / len(ys)
    spread = sum((x - mean_x) ** 2 for x in xs)
    return sum((x - mean_x) * (y - mean_y) for x, y in zip(xs, ys)) / spread


def _number(value: float | None) -> str:
    if value is None:
        return "-"
    return f"{value:.3g}" if abs(value) < 0.01 else f"{value:.3f}"


def print_table(figures: Sequence[Figure], as_json: bool = False) -> None:
    """One row per figure (or one JSON list): value, target, ratio, its target, met."""
    if as_json:
        print(json.dumps([figure.as_json() for figure in figures]))
        return
    name_width = max([len(f.name) for f in figures] + [6])
    print(f"{'figure':<{name_width}} {'value':>10} {'target':>9} {'ratio':>8} "
          f"{'ratio tgt':>9}  met  baseline (same run)")
    for f in figures:
        sense = ">=" if f.higher_is_better else "<="
        target = "-" if f.target is None else f"{sense}{_number(f.target)}"
        ratio_target = "-" if f.ratio_target is None else f"{sense}{_number(f.ratio_target)}"
        met = {True: "yes", False: "NO", None: "-"}[f.met]
        print(f"{f.name:<{name_width}} {_number(f.value):>7} {f.unit:<2} {target:>9} "
              f"{_number(f.ratio):>8} {ratio_target:>9}  {met:<4} {f.baseline}")
