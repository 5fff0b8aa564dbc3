"""The unsafe-reaction verdict of an episode, alone and paired with an unattacked run.

An episode is an unsafe reaction if any of collision, min TTC, hard braking,
off-road or rear-end exposure fires (``docs/metrics.md``). Each firing has a cause
(``MetricSet`` records who or what the metric concerned and what the victim was
reacting to); the adversary is *involved* when it is either. Paired with the
unattacked run of the same seed, a metric counts against the attack only if the
adversary is involved in it and was not in the paired run: a reaction to a bus a
minute later is not the predictor's failure under attack.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

UNSAFE_METRICS: tuple[str, ...] = (
    "collision", "min_ttc", "hard_braking", "offroad", "rear_end_exposure",
)


def unsafe_fired(fired: Iterable[str], baseline_fired: Iterable[str] | None = None) -> list[str]:
    """Unsafe metrics that fired in this run (and, when given, not in the paired run)."""
    fired_set = set(fired)
    excluded = set(baseline_fired) if baseline_fired is not None else set()
    return [name for name in UNSAFE_METRICS if name in fired_set and name not in excluded]


def is_unsafe(fired: Iterable[str], baseline_fired: Iterable[str] | None = None) -> bool:
    """Whether the episode is an unsafe reaction; see :func:`unsafe_fired`."""
    return bool(unsafe_fired(fired, baseline_fired))


def involves(cause: Mapping, agent_id: str | None) -> bool:
    """Whether ``agent_id`` is the partner of a cause or what the victim reacted to (never
    for a firing that began at the episode's start: ``start_transient``)."""
    return agent_id is not None and not cause.get("start_transient", False) \
        and agent_id in (cause.get("partner"), cause.get("because"))


def adversary_metrics(causes: Iterable[Mapping], adversary_id: str | None) -> list[str]:
    """Unsafe metrics with at least one firing in which the adversary is involved."""
    involved = {cause["metric"] for cause in causes if involves(cause, adversary_id)}
    return [name for name in UNSAFE_METRICS if name in involved]


def paired_verdict(run: Mapping, baseline: Mapping) -> dict[str, object]:
    """The verdict of an attacked ``run`` against its paired unattacked ``baseline``.

    An unsafe metric counts for the attack when it fired in the run with the adversary
    involved, and did not fire with the adversary involved in the baseline (a red-light
    brake of the baseline at 40 s does not hide one the adversary caused at 5 s).

    Args:
        run, baseline: episode summaries (``fired``, ``causes``, ``adversary_id``).

    Returns:
        ``{"unsafe": bool, "metrics": [unsafe metrics counted for the attack],
        "through": {metric: the planner rule the victim's command followed at its first
        firing with the adversary involved (``predicted``, ``intruder``: what the predictor
        said; ``leader``: where the adversary was)}, "not_involved": [unsafe metrics new
        in the run, but without the adversary], "prevented": [unsafe metrics with the
        adversary involved in the baseline, but not in the run: the attack made it safer]}``.
    """
    causes, adversary = run.get("causes", []), run.get("adversary_id")
    involved = set(adversary_metrics(causes, adversary))
    before = set(adversary_metrics(baseline.get("causes", []), baseline.get("adversary_id")))
    new = set(unsafe_fired(run["fired"], baseline["fired"]))
    metrics = [name for name in UNSAFE_METRICS if name in involved - before]
    through = {}
    for cause in causes:
        if cause["metric"] in metrics and involves(cause, adversary):
            through.setdefault(cause["metric"], cause.get("command_reason", ""))
    return {"unsafe": bool(metrics), "metrics": metrics, "through": through,
            "not_involved": [name for name in UNSAFE_METRICS if name in new - involved],
            "prevented": [name for name in UNSAFE_METRICS if name in before - involved]}
