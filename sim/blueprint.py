"""Default Rerun blueprint of an episode: 2-D map, metric plots, event log.

Layout: the map (``/world``) on the left; on the right the event log above
tabs of time-series plots, one tab per unit so values of one scale share a
plot, each showing the last :data:`PLOT_WINDOW` seconds up to the time cursor
(the acceleration tab open); the time panel follows the newest step.
:func:`map_only` turns a blueprint, in the JSON form the viewer-control client reads
and writes, into the map view alone, framed on given bounds (headless renders, :mod:`sim.render`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import rerun.blueprint as rrb
from rerun.encodings import TimeRange

from sim.metrics.registry import REGISTRY

WORLD_ROOT = "world"
METRICS_ROOT = "metrics"
EVENTS_ENTITY = "events"
MAP_VIEW_NAME = "map"
_TAB_OF_UNIT = {"s": "TTC (s)", "m/s^2": "acceleration (m/s^2)", "m/s^3": "jerk (m/s^3)",
                "rad/s": "yaw rate (rad/s)", "m": "distance (m)"}
_OTHER_TAB = "collisions and flags"
SHOWN_TAB = _TAB_OF_UNIT["m/s^2"]
"""The tab open by default: accelerations are valid at every step (TTC only in conflicts)."""
PLOT_WINDOW = 30.0
"""s of ``sim_time`` each metric plot shows, ending at the time cursor."""


def metric_tabs(metric_names: Sequence[str]) -> dict[str, list[str]]:
    """Tab title -> metric names plotted in it; TTC first, then the other units."""
    tabs: dict[str, list[str]] = {title: [] for title in (*_TAB_OF_UNIT.values(), _OTHER_TAB)}
    for name in metric_names:
        unit = REGISTRY[name].unit if name in REGISTRY else ""
        tabs[_TAB_OF_UNIT.get(unit, _OTHER_TAB)].append(name)
    return {title: names for title, names in tabs.items() if names}


def view_ranges(
    bounds: tuple[float, float, float, float],
) -> tuple[tuple[float, float], tuple[float, float]]:
    """The map view's ``(x_range, y_range)`` showing world ``bounds`` ``(xmin, ymin, xmax, ymax)``
    (metres, y up): the view's y axis points down and ``/world`` is mirrored to y up."""
    xmin, ymin, xmax, ymax = (float(b) for b in bounds)
    return (xmin, xmax), (-ymax, -ymin)


def map_only(
    blueprint: dict[str, Any], bounds: tuple[float, float, float, float]
) -> dict[str, Any]:
    """The map view alone, framed on world ``bounds`` (metres, y up), as a whole blueprint.

    Args:
        blueprint: an episode's blueprint in the viewer-control JSON form
            (``ViewerClient.get_blueprint``): entity path -> archetype -> field.
        bounds: ``(xmin, ymin, xmax, ymax)`` the view shows (it keeps the aspect ratio:
            the larger of the two spans the view's width or height, centred).

    Returns:
        The blueprint for ``ViewerClient.set_blueprint``: panels as they were, the root
        container holding only the map view, the other views and containers left out.

    Raises:
        ValueError: ``blueprint`` has no view named :data:`MAP_VIEW_NAME`.
    """
    views = [path for path, fields in blueprint.items()
             if fields.get("ViewBlueprint", {}).get("display_name") == MAP_VIEW_NAME]
    if not views:
        raise ValueError(f"the blueprint has no view named {MAP_VIEW_NAME!r}")
    view = views[0]
    root = blueprint["/viewport"]["ViewportBlueprint"]["root_container"]
    kept = {path: fields for path, fields in blueprint.items()
            if path == view or path.startswith(f"{view}/")
            or not path.startswith(("/view/", "/container/"))}
    x_range, y_range = view_ranges(bounds)
    kept[f"/container/{root}"] = {"ContainerBlueprint": {
        "container_kind": "Horizontal", "contents": [view.removeprefix("/")]}}
    kept[f"{view}/VisualBounds2D"] = {"VisualBounds2D": {"range": {
        "x_range": list(x_range), "y_range": list(y_range)}}}
    return kept


def episode_blueprint(
    metric_names: Sequence[str],
    bounds: tuple[float, float, float, float] | None = None,
) -> rrb.Blueprint:
    """Blueprint for one episode.

    Args:
        metric_names: metric entity names under ``/metrics``.
        bounds: ``(xmin, ymin, xmax, ymax)`` metres (world frame, y up) the map view
            shows; None = fit all.
    """
    ranges = None if bounds is None else view_ranges(bounds)
    map_view = rrb.Spatial2DView(
        origin="/", contents=f"/{WORLD_ROOT}/**", name=MAP_VIEW_NAME,
        visual_bounds=None if ranges is None else rrb.VisualBounds2D(
            x_range=ranges[0], y_range=ranges[1]
        ),
    )
    window = rrb.TimeAxis(view_range=TimeRange(
        start=rrb.TimeRangeBoundary.cursor_relative(seconds=-PLOT_WINDOW),
        end=rrb.TimeRangeBoundary.cursor_relative(seconds=0.0),
    ))
    tabs = metric_tabs(metric_names)
    plots = [
        rrb.TimeSeriesView(
            origin=f"/{METRICS_ROOT}", name=title,
            contents=[f"/{METRICS_ROOT}/{name}" for name in names], axis_x=window,
        )
        for title, names in tabs.items()
    ]
    log_view = rrb.TextLogView(origin=f"/{EVENTS_ENTITY}", name="events")
    shown = list(tabs).index(SHOWN_TAB) if SHOWN_TAB in tabs else 0
    right = (
        rrb.Vertical(log_view, rrb.Tabs(*plots, active_tab=shown), row_shares=[1, 2])
        if plots else log_view
    )
    return rrb.Blueprint(
        rrb.Horizontal(map_view, right, column_shares=[3, 2]),
        rrb.TimePanel(timeline="sim_time", play_state="following", state="collapsed"),
        collapse_panels=True,
    )
