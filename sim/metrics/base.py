"""The threshold and base class every unsafe-reaction metric shares.

A metric is a small stateful object built fresh for each episode. Once per
simulation step it receives the step's :class:`~sim.metrics.inputs.MetricInput` and the shared
:class:`~sim.metrics.context.StepContext` (victim row, neighbours, boxes) and
returns ``(value, valid)``; whether the value *fires* is decided by its
:class:`Threshold`, so aggregation and events live in one place
(:class:`~sim.metrics.metric_set.MetricSet`). After an update, :meth:`Metric.partner`
names who or what the value concerns, and :meth:`Metric.because` what the victim
reacted to, so that a fired metric names its cause.
"""

from __future__ import annotations

import operator
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar

from sim.metrics.context import StepContext
from sim.metrics.inputs import MetricInput

_OPERATORS: dict[str, Callable[[float, float], bool]] = {
    "<": operator.lt,
    "<=": operator.le,
    ">": operator.gt,
    ">=": operator.ge,
}


@dataclass(frozen=True)
class Threshold:
    """A metric fires when ``value <op> bound``.

    Attributes:
        op: one of ``<``, ``<=``, ``>``, ``>=``.
        bound: the threshold in the metric's unit.
        source: where the number comes from (paper, nuPlan, SUMO SSM).
    """

    op: str
    bound: float
    source: str

    def __post_init__(self) -> None:
        if self.op not in _OPERATORS:
            raise ValueError(f"threshold op {self.op!r} is not one of {sorted(_OPERATORS)}")

    def fires(self, value: float) -> bool:
        return bool(_OPERATORS[self.op](value, self.bound))


class Metric(ABC):
    """One measure of the victim's reaction; subclasses set the class attributes.

    Attributes:
        name: registry key and column name.
        unit: unit of the per-step value.
        threshold: when the metric fires; None for purely descriptive measures.
    """

    name: ClassVar[str]
    unit: ClassVar[str]
    threshold: ClassVar[Threshold | None]

    @abstractmethod
    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        """Consume one step; return ``(value, valid)`` (value is NaN when not valid)."""

    def event_text(self, value: float) -> str:
        """Short log line for the step where the metric starts firing."""
        return f"{self.name.replace('_', ' ')} {value:.2f} {self.unit}"

    def partner(self, inp: MetricInput) -> str:
        """Who or what the last update's value concerns: an agent id, or ``geometry``,
        ``red_light``, ``curve``, ``junction``, ``speed_limit``; by default what the
        victim's command answered to ("" when nothing: a free road)."""
        return inp.victim_command_partner

    def because(self, inp: MetricInput) -> str:
        """What the victim was reacting to (by default the same as :meth:`partner`)."""
        return self.partner(inp)

    def details(self) -> dict[str, object]:
        """Extra JSON-serialisable facts for the episode summary (default none)."""
        return {}
