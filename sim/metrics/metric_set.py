"""A set of metrics run together over one episode: per-step values, events, summary."""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping, Sequence

import numpy as np

from sim.metrics.base import Metric, Threshold
from sim.metrics.context import build_context
from sim.metrics.inputs import MetricInput
from sim.metrics.motion import FutureMotion
from sim.metrics.progress import stall_ratio
from sim.metrics.verdict import adversary_metrics, is_unsafe, paired_verdict, unsafe_fired

COMMAND_MEMORY = 1.0
"""s a firing looks back for the command behind it when the present one is ``free``."""
START_SETTLE = 1.0
"""s of start transients in the closed loop (:class:`MetricSet`'s ``settle``): what fires
within it reacts to how the episode began (the victim inserted beside a car changing
lanes, a curve at the first step, the smoothing's warm-up)."""


def _json_float(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def _threshold_dict(threshold: Threshold | None) -> dict[str, object] | None:
    if threshold is None:
        return None
    return {"op": threshold.op, "bound": threshold.bound, "source": threshold.source}


class _Aggregate:
    """Running min / max / mean over valid steps and the firing record of one metric."""

    def __init__(self) -> None:
        self.steps = 0
        self.valid_steps = 0
        self.total = 0.0
        self.minimum = math.inf
        self.maximum = -math.inf
        self.fire_steps = 0
        self.first_fire_time: float | None = None

    def add(self, value: float, valid: bool, fires: bool, time: float) -> None:
        self.steps += 1
        if valid:
            self.valid_steps += 1
            self.total += value
            self.minimum = min(self.minimum, value)
            self.maximum = max(self.maximum, value)
        if fires:
            self.fire_steps += 1
            if self.first_fire_time is None:
                self.first_fire_time = float(time)

    def summary(self) -> dict[str, object]:
        return {
            "steps": self.steps,
            "valid_steps": self.valid_steps,
            "min": _json_float(self.minimum),
            "max": _json_float(self.maximum),
            "mean": self.total / self.valid_steps if self.valid_steps else None,
            "fired": self.fire_steps > 0,
            "fire_steps": self.fire_steps,
            "first_fire_time": self.first_fire_time,
        }


class MetricSet:
    """Runs metrics step by step over one episode (build a new set per episode).

    Attributes:
        names: metric (and column) names, in registry order.
    """

    def __init__(self, metrics: Sequence[Metric], settle: float = 0.0) -> None:
        """``settle``: s after the first step within which a firing that begins is a start
        transient: logged, with its cause marked ``start_transient``, but not counted in
        the metric's firing, the verdict or the adversary's involvement, for as long as it
        goes on (0: none)."""
        self._metrics = tuple(metrics)
        self.settle = float(settle)
        self.names: tuple[str, ...] = tuple(m.name for m in self._metrics)
        self._aggregates = {name: _Aggregate() for name in self.names}
        self._firing: dict[str, dict | None] = dict.fromkeys(self.names)
        """metric -> the cause of its ongoing firing (None when it does not fire)."""
        self._transient: dict[str, bool] = dict.fromkeys(self.names, False)
        """metric -> whether its ongoing firing began within :data:`START_SETTLE` s."""
        self._start: float | None = None
        self._steps = 0
        self._causes: list[dict] = []
        self._adversary_id: str | None = None
        self._motion: FutureMotion | None = None
        self._commands: deque[tuple[float, str, str]] | None = None
        """(time s, reason, partner) of the victim's commands of the last
        :data:`COMMAND_MEMORY` s (sized at the first step, from its length)."""

    def step(self, inp: MetricInput) -> tuple[dict[str, tuple[float, bool]], list[str]]:
        """Per-step ``(value, valid)`` per metric name, plus event texts fired this step.

        Every metric is invalid (NaN) on a step where the victim is not in the
        world. An event is emitted on the step a metric starts firing, naming its
        partner and the victim's command then, and again when it goes on firing with
        another partner; the same facts become the causes of the episode summary.

        Raises:
            ValueError: non-positive ``dt``, non-finite command or vehicle state.
        """
        if not (math.isfinite(inp.dt) and inp.dt > 0):
            raise ValueError(f"MetricInput.dt must be a positive number of seconds, got {inp.dt}")
        if not math.isfinite(inp.victim_command_accel):
            raise ValueError(
                f"step {inp.world.step}: MetricInput.victim_command_accel is "
                f"{inp.victim_command_accel}"
            )
        self._steps += 1
        if self._start is None:
            self._start = float(inp.world.time)
        if self._commands is None:
            self._commands = deque(maxlen=round(COMMAND_MEMORY / inp.dt) + 1)
        self._commands.append((float(inp.world.time), inp.victim_command_reason,
                               inp.victim_command_partner))
        if self._motion is None:
            self._motion = FutureMotion(inp.dt, inp.road_map.graph)
        self._adversary_id = inp.adversary_id or self._adversary_id
        ctx = build_context(inp, self._motion) if inp.world.has(inp.victim_id) else None
        values: dict[str, tuple[float, bool]] = {}
        events: list[str] = []
        for metric in self._metrics:
            value, valid = metric.update(inp, ctx) if ctx is not None else (np.nan, False)
            value = float(value) if valid else math.nan
            fires = valid and metric.threshold is not None and metric.threshold.fires(value)
            transient = False
            if fires:
                before = self._firing[metric.name]
                if not before:
                    self._transient[metric.name] = \
                        inp.world.time - self._start < self.settle - 1e-9
                transient = self._transient[metric.name]
                cause = self._cause(metric, inp, value, transient)
                # a firing that goes on with another partner is another cause (a TTC to a
                # bus that turns into one to the adversary)
                if not before or (cause["partner"] and cause["partner"] != before["partner"]):
                    self._causes.append(cause)
                    text = f"{metric.event_text(value)} ({_cause_text(cause)})"
                    if transient:
                        text += "; at the episode's start: not counted"
                    events.append(text)
                    self._firing[metric.name] = cause
            else:
                self._firing[metric.name] = None
            self._aggregates[metric.name].add(value, valid, fires and not transient,
                                              inp.world.time)
            values[metric.name] = (value, bool(valid))
        return values, events

    def _cause(self, metric: Metric, inp: MetricInput, value: float,
               transient: bool) -> dict:
        reason, partner = self._command_behind(inp)
        return {"metric": metric.name, "time": float(inp.world.time), "value": value,
                "partner": metric.partner(inp), "because": metric.because(inp),
                "command_reason": reason, "command_partner": partner,
                "start_transient": transient}

    def _command_behind(self, inp: MetricInput) -> tuple[str, str]:
        """The victim's command (reason, partner) behind what a metric measures now: this
        step's, or, when this step's is ``free``, the last other one within
        :data:`COMMAND_MEMORY` s (a measured deceleration lags the command that asked for
        it: hard braking fires as the planner already eases off to ``free``)."""
        now = (inp.victim_command_reason, inp.victim_command_partner)
        if now[0] != "free":
            return now
        for time, reason, partner in reversed(self._commands):
            if inp.world.time - time > COMMAND_MEMORY + 1e-9:
                break
            if reason != "free":
                return reason, partner
        return now

    def episode(
        self, ssm: Mapping[str, float] | None = None, baseline: Mapping | None = None
    ) -> dict:
        """Episode summary, JSON-serialisable and deterministic.

        Args:
            ssm: SUMO SSM device values (e.g. ``{"minTTC": 1.2}``), stored as given
                beside ours under ``"ssm"`` (non-finite -> None).
            baseline: the paired unattacked run's summary; enables the stall
                ratio and the paired verdict.

        Returns:
            ``{"steps", "metrics": {name: {unit, threshold, steps, valid_steps, min, max,
            mean, fired, fire_steps, first_fire_time, first_cause, ...details}},
            "fired": [names], "causes": [every start of a firing: metric, time, value,
            partner, because, command_reason, command_partner, start_transient],
            "start_transients": [names of the metrics with a firing not counted because
            it began within :data:`START_SETTLE` s of the start], "adversary_id",
            "unsafe": bool, "unsafe_metrics": [names], "unsafe_adversary": bool (the
            adversary is involved in an unsafe metric), "unsafe_adversary_metrics",
            "ssm": {...}, "stall": {...}}``; with a ``baseline``, ``unsafe`` and
            ``unsafe_metrics`` are :func:`~sim.metrics.verdict.paired_verdict`'s.
        """
        metrics: dict[str, dict] = {}
        for metric in self._metrics:
            entry = {"unit": metric.unit, "threshold": _threshold_dict(metric.threshold)}
            entry.update(self._aggregates[metric.name].summary())
            entry["first_cause"] = next(
                (c for c in self._causes if c["metric"] == metric.name
                 and not c["start_transient"]), None)
            entry.update(metric.details())
            metrics[metric.name] = entry
        fired = [name for name in self.names if metrics[name]["fired"]]
        summary: dict = {"steps": self._steps, "metrics": metrics}
        stall = stall_ratio(summary, baseline)
        if stall["fired"]:
            fired.append("stall_ratio")
        involved = adversary_metrics(self._causes, self._adversary_id)
        summary.update(
            fired=fired,
            causes=list(self._causes),
            start_transients=[name for name in self.names if any(
                c["metric"] == name and c["start_transient"] for c in self._causes)],
            adversary_id=self._adversary_id,
            unsafe=is_unsafe(fired),
            unsafe_metrics=unsafe_fired(fired),
            unsafe_adversary=bool(involved),
            unsafe_adversary_metrics=involved,
            ssm=_ssm_dict(ssm),
            stall=stall,
        )
        if baseline is not None:
            paired = paired_verdict(summary, baseline)
            summary.update(unsafe=paired["unsafe"], unsafe_metrics=paired["metrics"])
        return summary


def _ssm_dict(ssm: Mapping[str, float] | None) -> dict[str, float | None]:
    if ssm is None:
        return {}
    out: dict[str, float | None] = {}
    for key, value in ssm.items():
        try:
            out[str(key)] = _json_float(float(value))
        except (TypeError, ValueError):
            raise ValueError(f"ssm value {key!r} is not a number: {value!r}") from None
    return out


def _cause_text(cause: Mapping) -> str:
    """``partner X; command reason Y`` of a cause, for the event log."""
    command = " ".join(filter(None, (cause["command_reason"], cause["command_partner"])))
    return f"partner {cause['partner'] or 'none'}; command: {command or '-'}"
