"""One Rerun recording per episode, written to an ``.rrd`` file (no viewer spawned).

Entities (2-D, metres, world frame):

- ``world/map/lanes``, ``world/map/internal_lanes`` (the lanes through junctions, darker,
  under the others), ``world/map/junctions``: static line strips.
- ``world/traffic``: every vehicle but the victim and the adversary, one batched
  entity of closed rotated boxes; ``world/victim``, ``world/adversary``: their boxes.
- ``world/labels/victim``, ``world/labels/adversary``: the only labels, each on an invisible
  point outside its box: the southern of the two below its box, the northern above its box
  (:func:`label_anchors`), so the two never cover each other at the zoom of a render.
- ``world/predictions``: the victim's predictions of its neighbours (prediction ticks).
- ``world/adversary_path/nominal`` and ``/executed``: the adversary's paths.
- ``world/attack/target``, ``/history``, ``/prediction``, ``/unattacked``: at attack ticks,
  the future the attack wants the victim to predict, the adversary's perturbed observed
  history, the victim's prediction of it under attack, and the prediction from its
  unperturbed history.
- ``world/defense/flagged``: with a detector defence, a wide outline around the boxes of
  the agents it flagged at the last prediction tick (predicted by its fallback until the
  next one).
- ``metrics/<name>``: one scalar series per metric (valid steps only).
- ``events``: text log (collisions, hard brakes, attack ticks).

The lines carry no labels; :data:`LEGEND` names their colours.

Timelines: ``step`` (sequence) and ``sim_time`` (duration, seconds). Vehicle
boxes and metric values are buffered and sent as columns every
:data:`FLUSH_STEPS` steps and at :meth:`EpisodeRecorder.close`; adversary
paths are logged when they change.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import rerun as rr

from sim.blueprint import EVENTS_ENTITY, METRICS_ROOT, WORLD_ROOT, episode_blueprint
from sim.metrics.boxes import box_corners
from sim.state import RoadMap, WorldState

if TYPE_CHECKING:
    from rerun.experimental import ViewerClient

APPLICATION_ID = "ta4tp-closedloop"
FLUSH_STEPS = 200
VIEW_MARGIN = 40.0  # m around the victim's driven path in the final map view
LANE_COLOR = (64, 120, 184)
INTERNAL_LANE_COLOR = (46, 88, 136)
JUNCTION_COLOR = (48, 84, 124)
TRAFFIC_COLOR = (200, 200, 200)
VICTIM_COLOR = (40, 210, 90)
ADVERSARY_COLOR = (235, 50, 50)
PREDICTION_COLOR = (250, 200, 30)
NOMINAL_COLOR = (170, 110, 240)
EXECUTED_COLOR = (255, 120, 120)
TARGET_COLOR = (255, 60, 200)
ATTACKED_COLOR = (255, 150, 0)
UNATTACKED_COLOR = (120, 220, 255)
FLAGGED_COLOR = (0, 200, 170)
_BOX_RADIUS = 0.15  # m, line half-width of vehicle outlines
_PATH_RADIUS = 0.2  # m
_LANE_GAP = 0.1  # m
LABEL_GAP = 0.5  # m between the southern vehicle's box and the top of its label
LABEL_LIFT = 3.0  # m from the northern vehicle's box up to its label's anchor (text hangs below)
LABEL_HYSTERESIS = 1.0  # m the adversary must pass the victim north or south to swap labels
_SETTLE_SECONDS = 1.0  # s the viewer paints after loading, before the screenshot
_VIEWER_START_SECONDS = 60.0  # s a headless viewer gets to answer on its port
# entity under /world -> (line radius m, colour, draw order)
_STYLES: dict[str, tuple[float, tuple[int, int, int], float]] = {
    "traffic": (_BOX_RADIUS, TRAFFIC_COLOR, 2.0),
    "adversary_path/nominal": (_PATH_RADIUS, NOMINAL_COLOR, 3.0),
    "adversary_path/executed": (_PATH_RADIUS, EXECUTED_COLOR, 3.1),
    "predictions": (_PATH_RADIUS, PREDICTION_COLOR, 4.0),
    "attack/target": (_PATH_RADIUS, TARGET_COLOR, 4.1),
    "attack/history": (_PATH_RADIUS, EXECUTED_COLOR, 4.2),
    "attack/prediction": (_PATH_RADIUS, ATTACKED_COLOR, 4.3),
    "attack/unattacked": (_PATH_RADIUS, UNATTACKED_COLOR, 4.3),
    "defense/flagged": (4 * _BOX_RADIUS, FLAGGED_COLOR, 1.9),  # beneath every box
    "victim": (2 * _BOX_RADIUS, VICTIM_COLOR, 5.0),
    "adversary": (2 * _BOX_RADIUS, ADVERSARY_COLOR, 5.0),
}
_LABELS = {"victim": VICTIM_COLOR, "adversary": ADVERSARY_COLOR}
"""Role -> colour of the label entities ``world/labels/<role>``."""
LEGEND: tuple[tuple[str, tuple[int, int, int]], ...] = (
    ("victim", VICTIM_COLOR),
    ("adversary", ADVERSARY_COLOR),
    ("traffic", TRAFFIC_COLOR),
    ("victim's predictions", PREDICTION_COLOR),
    ("adversary's nominal path", NOMINAL_COLOR),
    ("executed path, perturbed history", EXECUTED_COLOR),
    ("attack target", TARGET_COLOR),
    ("prediction under attack", ATTACKED_COLOR),
    ("unattacked prediction", UNATTACKED_COLOR),
    ("flagged by the victim's detector", FLAGGED_COLOR),
)
"""What each colour of the map shows (the lines carry no labels)."""
_WARNING_WORDS = ("braking", "contact", "ttc", "drac", "jerk", "lat acc", "yaw rate",
                  "off-road", "exposure", "lane change", "stall")


def _closed_boxes(world: WorldState, rows: np.ndarray) -> np.ndarray:
    """``(K, 5, 2)`` closed outlines of the boxes of world ``rows``, metres."""
    corners = box_corners(world.xy[rows], world.yaw[rows], world.length[rows], world.width[rows])
    return np.concatenate([corners, corners[:, :1]], axis=1)


def _strips_column(rows: list[np.ndarray | list[np.ndarray]]):
    """One LineStrips2D column with a row per entry of ``rows`` (arrays ``(n, K, 2)`` or lists).

    Rows that are arrays of one strip shape are concatenated in one go (fast);
    anything else goes through Rerun's per-strip conversion.
    """
    if all(isinstance(r, np.ndarray) for r in rows) and len({r.shape[1:] for r in rows}) == 1:
        flat = np.concatenate(rows)
    else:
        flat = [np.asarray(strip, dtype=float) for row in rows for strip in row]
    return rr.LineStrips2D.columns(strips=flat).partition([len(row) for row in rows])


def label_anchors(
    victim_box: np.ndarray | None, adversary_box: np.ndarray | None, adversary_above: bool
) -> tuple[np.ndarray | None, np.ndarray | None]:
    """Where the victim's and the adversary's labels hang from (world metres, y up).

    The viewer draws a label centred on its anchor horizontally and hanging below it.
    The vehicle labelled above gets its anchor :data:`LABEL_LIFT` above its box, the other
    one its anchor :data:`LABEL_GAP` below its box; a lone victim is labelled below. So a
    horizontal line between the two vehicles separates the labels whenever a label (about
    22 px tall) is shorter than ``LABEL_LIFT + LABEL_GAP`` plus the height of a box, 5 m or
    more: at zooms above about 4.5 px per metre (every render of :mod:`sim.render` at its
    default radius).

    Args:
        victim_box, adversary_box: ``(K, 2)`` outlines, metres; None when off the road.
        adversary_above: label the adversary above its box and the victim below.
    """
    def below(box: np.ndarray) -> np.ndarray:
        return np.array([0.5 * (box[:, 0].min() + box[:, 0].max()), box[:, 1].min() - LABEL_GAP])

    def above(box: np.ndarray) -> np.ndarray:
        return np.array([0.5 * (box[:, 0].min() + box[:, 0].max()), box[:, 1].max() + LABEL_LIFT])

    if victim_box is None or adversary_box is None:
        return (None if victim_box is None else below(victim_box),
                None if adversary_box is None else above(adversary_box))
    if adversary_above:
        return below(victim_box), above(adversary_box)
    return above(victim_box), below(adversary_box)


def _event_level(text: str) -> str:
    lowered = text.lower()
    if "collision" in lowered:
        return rr.TextLogLevel.ERROR
    if any(word in lowered for word in _WARNING_WORDS):
        return rr.TextLogLevel.WARN
    return rr.TextLogLevel.INFO


class EpisodeRecorder:
    """Writes one episode to ``path`` as it runs; call :meth:`close` at the end.

    Args:
        path: ``.rrd`` file to write (parent folders are created).
        road_map: static network, logged once.
        recording_name: recording id (deterministic: the same name gives the same id).
        metric_names: names of the metric series, for the blueprint's plots.
    """

    def __init__(
        self, path: Path, road_map: RoadMap, recording_name: str, metric_names: Sequence[str]
    ) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._metric_names = tuple(metric_names)
        self._rec = rr.RecordingStream(APPLICATION_ID, recording_id=recording_name)
        self._rec.set_log_time_enabled(False)
        self._rec.set_log_tick_enabled(False)
        self._rec.save(self.path, default_blueprint=episode_blueprint(self._metric_names))
        self._rec.send_recording_name(recording_name)
        # entity -> (steps, times, per-step values), sent as columns by _flush
        self._strips: dict[str, tuple[list[int], list[float], list]] = {}
        self._points: dict[str, tuple[list[int], list[float], list[np.ndarray]]] = {}
        self._adversary_above = True
        self._scalars: dict[str, tuple[list[int], list[float], list[float]]] = {}
        self._last_paths: dict[str, np.ndarray] = {}
        self._steps_buffered = 0
        self._closed = False
        self._victim_lo = np.full(2, np.inf)
        self._victim_hi = np.full(2, -np.inf)
        self._log_map(road_map)
        self._log_styles()

    def _log_map(self, road_map: RoadMap) -> None:
        # 2-D views draw y downwards; mirror the world so north is up.
        self._rec.log(WORLD_ROOT, rr.Transform3D(scale=(1.0, -1.0, 1.0)), static=True)
        for entity, lanes, color, order in (
                ("lanes", road_map.lanes, LANE_COLOR, 0.0),
                ("internal_lanes", road_map.internal_lanes, INTERNAL_LANE_COLOR, -0.1)):
            drawn = [lane for lane in lanes if len(lane.shape) >= 2]
            if not drawn:
                continue
            # A thin dark gap between neighbouring lanes shows the lane boundaries.
            self._rec.log(
                f"{WORLD_ROOT}/map/{entity}",
                rr.LineStrips2D([lane.shape for lane in drawn],
                                radii=[0.5 * lane.width - _LANE_GAP for lane in drawn],
                                colors=color, draw_order=order),
                static=True,
            )
        junctions = [np.vstack([shape, shape[:1]]) for shape in road_map.junctions if len(shape)]
        if junctions:
            self._rec.log(
                f"{WORLD_ROOT}/map/junctions",
                rr.LineStrips2D(junctions, radii=0.3, colors=JUNCTION_COLOR, draw_order=0.5),
                static=True,
            )

    def _log_styles(self) -> None:
        """Colours, widths and labels once, statically: each step then logs geometry only."""
        for entity, (radius, color, order) in _STYLES.items():
            self._rec.log(
                f"{WORLD_ROOT}/{entity}",
                rr.LineStrips2D.from_fields(radii=radius, colors=color, draw_order=order),
                static=True,
            )
        for role, color in _LABELS.items():
            self._rec.log(
                f"{WORLD_ROOT}/labels/{role}",
                rr.Points2D.from_fields(radii=0.0, colors=color, labels=role, show_labels=True),
                static=True,
            )

    def log_step(
        self,
        world: WorldState,
        victim_id: str,
        adversary_id: str | None,
        predictions: Mapping[str, np.ndarray] | None,
        adversary_nominal: np.ndarray | None,
        adversary_executed: np.ndarray | None,
        metric_values: Mapping[str, tuple[float, bool]],
        events: Sequence[str],
        flagged: Sequence[str] | None = None,
    ) -> None:
        """Log one step.

        Args:
            world: the step's snapshot.
            victim_id, adversary_id: ids of the two roles (adversary None when absent).
            predictions: neighbour id -> ``(F, 2)`` metres; only at prediction ticks
                (the last ones stay visible until the next tick).
            adversary_nominal: ``(K, 2)`` metres, the nominal path.
            adversary_executed: ``(K, 2)`` metres, the executed path so far.
            metric_values: metric name -> ``(value, valid)``; invalid ones are skipped.
            events: texts logged to the event log at this step.
            flagged: ids a detector defence flagged at the last prediction tick (None: the
                victim has none).
        """
        if self._closed:
            raise RuntimeError(f"recorder for {self.path} is closed")
        self._buffer_vehicles(world, victim_id, adversary_id)
        if flagged is not None:
            rows = np.array([world.index(vid) for vid in flagged if world.has(vid)], dtype=int)
            self._buffer_boxes(world, "defense/flagged", rows)
        if predictions is not None:
            strips = [np.asarray(p, dtype=float) for p in predictions.values()]
            same = len({strip.shape for strip in strips}) == 1
            self._buffer_strips(world, "predictions", np.stack(strips) if same else strips)
        self._log_path_if_changed(world, "nominal", adversary_nominal)
        self._log_path_if_changed(world, "executed", adversary_executed)
        for text in events:
            self.log_event(world.step, world.time, text)
        self._buffer_scalars(world, metric_values)
        self._steps_buffered += 1
        if self._steps_buffered >= FLUSH_STEPS:
            self._flush()

    def _buffer_vehicles(self, world: WorldState, victim_id: str,
                         adversary_id: str | None) -> None:
        """The boxes of traffic, victim and adversary, their labels, and the victim's extent."""
        special = {victim_id, adversary_id}
        traffic = np.array([i for i, vid in enumerate(world.ids) if vid not in special], dtype=int)
        self._buffer_boxes(world, "traffic", traffic)
        victim_boxes = self._buffer_boxes(world, "victim", self._rows_of(world, victim_id))
        if world.has(victim_id):
            xy = world.xy[world.index(victim_id)]
            self._victim_lo, self._victim_hi = np.minimum(self._victim_lo, xy), np.maximum(
                self._victim_hi, xy)
        adversary_boxes = None
        if adversary_id is not None:
            adversary_boxes = self._buffer_boxes(world, "adversary",
                                                 self._rows_of(world, adversary_id))
        self._buffer_labels(world, victim_boxes, adversary_boxes)

    def _buffer_scalars(self, world: WorldState,
                        metric_values: Mapping[str, tuple[float, bool]]) -> None:
        """The step's valid, finite metric values, for the time series of each metric."""
        for name, (value, valid) in metric_values.items():
            if valid and np.isfinite(value):
                steps, times, values = self._scalars.setdefault(name, ([], [], []))
                steps.append(world.step)
                times.append(world.time)
                values.append(float(value))

    def log_attack(self, world: WorldState, strips: Mapping[str, np.ndarray]) -> None:
        """One attack tick: ``name -> (K, 2)`` metres for the ``world/attack/<name>``
        entities (target, history, prediction, unattacked)."""
        if self._closed:
            raise RuntimeError(f"recorder for {self.path} is closed")
        for name, strip in strips.items():
            self._buffer_strips(world, f"attack/{name}", np.asarray(strip, dtype=float)[None])

    def log_event(self, step: int, time: float, text: str) -> None:
        """One line of the event log at ``step`` / ``time`` s (also for a finding made
        later, such as a disagreement of the collision sources)."""
        if self._closed:
            raise RuntimeError(f"recorder for {self.path} is closed")
        self._rec.set_time("step", sequence=step)
        self._rec.set_time("sim_time", duration=time)
        self._rec.log(EVENTS_ENTITY, rr.TextLog(text, level=_event_level(text)))

    @staticmethod
    def _rows_of(world: WorldState, vehicle_id: str) -> np.ndarray:
        """World rows of one vehicle: one row, or none while it is not on the road."""
        return np.array([world.index(vehicle_id)] if world.has(vehicle_id) else [], dtype=int)

    def _buffer_boxes(self, world: WorldState, entity: str, rows: np.ndarray) -> np.ndarray:
        """Queue the boxes of world ``rows``; returns them, ``(K, 5, 2)`` metres."""
        boxes = _closed_boxes(world, rows)
        self._buffer_strips(world, entity, boxes)
        return boxes

    def _buffer_labels(
        self, world: WorldState, victim: np.ndarray, adversary: np.ndarray | None
    ) -> None:
        """Queue the label anchors of the two roles (:func:`label_anchors`); the adversary
        swaps sides only once it is :data:`LABEL_HYSTERESIS` past the victim."""
        victim_box = victim[0] if len(victim) else None
        adversary_box = adversary[0] if adversary is not None and len(adversary) else None
        if victim_box is not None and adversary_box is not None:
            dy = adversary_box[:4, 1].mean() - victim_box[:4, 1].mean()
            if abs(dy) > LABEL_HYSTERESIS:
                self._adversary_above = bool(dy > 0)
        anchors = label_anchors(victim_box, adversary_box, self._adversary_above)
        for role, anchor in zip(_LABELS, anchors, strict=True):
            if anchor is None and role == "adversary" and adversary is None:
                continue  # no adversary in this episode: no entity
            steps, times, rows = self._points.setdefault(role, ([], [], []))
            steps.append(world.step)
            times.append(world.time)
            rows.append(np.empty((0, 2)) if anchor is None else anchor[None])

    def _buffer_strips(
        self, world: WorldState, entity: str, strips: np.ndarray | list[np.ndarray]
    ) -> None:
        """Queue one row of line strips: ``(n, K, 2)`` array or a list of ``(K_i, 2)``."""
        steps, times, rows = self._strips.setdefault(entity, ([], [], []))
        steps.append(world.step)
        times.append(world.time)
        rows.append(strips)

    def _log_path_if_changed(self, world: WorldState, name: str, path: np.ndarray | None) -> None:
        """Queue an adversary path when it differs from the last one (2 points or more)."""
        if path is None or len(path) < 2:
            return
        path = np.asarray(path, dtype=float)
        last = self._last_paths.get(name)
        if last is not None and last.shape == path.shape and np.array_equal(last, path):
            return
        self._last_paths[name] = path.copy()
        self._buffer_strips(world, f"adversary_path/{name}", path[None])

    def _flush(self) -> None:
        """Send the buffered boxes and metric values as columns (one chunk per entity)."""
        for entity, (steps, times, rows) in self._strips.items():
            self._rec.send_columns(
                f"{WORLD_ROOT}/{entity}",
                indexes=[rr.TimeColumn("step", sequence=steps),
                         rr.TimeColumn("sim_time", duration=times)],
                columns=_strips_column(rows),
            )
        for role, (steps, times, rows) in self._points.items():
            self._rec.send_columns(
                f"{WORLD_ROOT}/labels/{role}",
                indexes=[rr.TimeColumn("step", sequence=steps),
                         rr.TimeColumn("sim_time", duration=times)],
                columns=rr.Points2D.columns(positions=np.concatenate(rows)).partition(
                    [len(row) for row in rows]),
            )
        for name, (steps, times, values) in self._scalars.items():
            self._rec.send_columns(
                f"{METRICS_ROOT}/{name}",
                indexes=[rr.TimeColumn("step", sequence=steps),
                         rr.TimeColumn("sim_time", duration=times)],
                columns=rr.Scalars.columns(scalars=values),
            )
        self._strips.clear()
        self._points.clear()
        self._scalars.clear()
        self._steps_buffered = 0

    def close(self) -> None:
        """Send the buffered metrics, frame the map on the victim's path, finish the file.

        Idempotent. The final blueprint replaces the initial one (which shows
        the whole map) once the victim's path is known.
        """
        if self._closed:
            return
        self._flush()
        if np.isfinite(self._victim_lo).all():
            lo, hi = self._victim_lo - VIEW_MARGIN, self._victim_hi + VIEW_MARGIN
            blueprint = episode_blueprint(self._metric_names, bounds=(*lo, *hi))
            self._rec.send_blueprint(blueprint, make_active=True, make_default=True)
        self._rec.flush()
        self._rec.disconnect()
        self._closed = True


def rerun_executable() -> Path | None:
    """The ``rerun`` CLI installed beside this Python (rerun-sdk ships it), else on PATH."""
    beside = Path(sys.executable).parent / "rerun"
    if beside.exists():
        return beside
    found = shutil.which("rerun")
    return Path(found) if found else None


def viewer_env() -> dict[str, str]:
    """Environment for a headless viewer: a private XDG runtime dir when none is set."""
    runtime_dir = Path(tempfile.gettempdir()) / f"rerun-xdg-{os.getuid()}"
    runtime_dir.mkdir(mode=0o700, exist_ok=True)
    return {**os.environ, "XDG_RUNTIME_DIR": os.environ.get("XDG_RUNTIME_DIR", str(runtime_dir))}


def free_port() -> int:
    """A TCP port free on localhost right now (for a private viewer)."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class ViewerError(RuntimeError):
    """The headless Rerun viewer did not start, or did not answer."""


VULKAN_HINT = "headless rendering needs a Vulkan driver: apt-get install mesa-vulkan-drivers"


def _why(output: bytes) -> str:
    """The line of a viewer's output that says why it stopped (its panic), else its end."""
    text = output.decode(errors="replace").strip()
    panics = [line.strip() for line in text.splitlines() if "panicked at" in line]
    return panics[0] if panics else text[-600:]


@contextmanager
def headless_viewer(
    window: tuple[int, int] = (1920, 1080), timeout: float = _VIEWER_START_SECONDS
) -> Iterator[ViewerClient]:
    """A private Rerun viewer, headless (no window; software Vulkan works), while in the block.

    Runs ``rerun --headless --window-size WxH`` on a free port with :func:`viewer_env`
    and connects Rerun's (experimental) viewer-control client to it; the process is
    ended when the block ends.

    Args:
        window: ``(width, height)`` of the viewer, logical points (screenshots: pixels).
        timeout: s the viewer gets to answer.

    Raises:
        FileNotFoundError: the ``rerun`` CLI is missing.
        ViewerError: the viewer exited (no Vulkan driver, for one) or did not answer.
    """
    from rerun.experimental import ViewerClient

    executable = rerun_executable()
    if executable is None:
        raise FileNotFoundError("the rerun CLI is not installed (rerun-sdk provides it)")
    port = free_port()
    command = [str(executable), "--headless", "--hide-welcome-screen", "--port", str(port),
               "--window-size", f"{window[0]}x{window[1]}"]
    with tempfile.TemporaryFile() as log:
        # its own process group: the ``rerun`` script runs the viewer binary as a child,
        # which outlived a terminated script (260-400 MB per render, left running)
        process = subprocess.Popen(command, env=viewer_env(), stdout=log,
                                   stderr=subprocess.STDOUT, start_new_session=True)
        try:
            deadline = time.monotonic() + timeout
            while True:
                if process.poll() is not None:
                    log.seek(0)
                    raise ViewerError(f"the rerun viewer exited with code {process.returncode} "
                                      f"({VULKAN_HINT}): {_why(log.read())}")
                try:
                    viewer = ViewerClient.connect(f"rerun+http://127.0.0.1:{port}/proxy")
                    viewer.get_state()
                    break
                except ConnectionError:
                    if time.monotonic() > deadline:
                        raise ViewerError(f"the rerun viewer did not answer in {timeout} s "
                                          f"({VULKAN_HINT})") from None
                    time.sleep(0.2)
            yield viewer
        finally:
            _end_group(process)


def _end_group(process: subprocess.Popen) -> None:
    """End ``process`` and everything it started (its process group): SIGTERM, up to 10 s
    for it to go, then SIGKILL to whatever of the group is left."""
    with contextlib.suppress(ProcessLookupError):
        os.killpg(process.pid, signal.SIGTERM)
    with contextlib.suppress(subprocess.TimeoutExpired):
        process.wait(timeout=10.0)
    with contextlib.suppress(ProcessLookupError):
        os.killpg(process.pid, signal.SIGKILL)
    process.wait()


def open_recording(viewer: ViewerClient, rrd: Path, timeout: float = 120.0) -> str:
    """Open ``rrd`` in ``viewer`` and wait until it is fully loaded; returns its store id.

    Raises:
        TimeoutError: not loaded within ``timeout`` s.
    """
    deadline = time.monotonic() + timeout
    viewer.open(str(Path(rrd).resolve()))
    while True:
        state = viewer.get_state()
        if not state.loading and state.recordings and state.recordings[0].timelines:
            return state.recordings[0].store_id
        if time.monotonic() > deadline:
            raise TimeoutError(f"rerun viewer did not finish loading {rrd} in {timeout} s")
        time.sleep(0.2)


def render_screenshot(
    rrd: Path, png: Path, at_time: float | None = None, timeout: float = 120.0
) -> None:
    """Render a recording with the Rerun viewer itself, headless, into a PNG (1920x1080).

    Opens the file in a :func:`headless_viewer`, waits until it is fully loaded,
    optionally pauses at ``at_time`` (``sim_time`` seconds; default: the viewer follows
    to the last step), lets it paint, and saves a screenshot of the whole viewer (the
    recording's own layout; :mod:`sim.render` frames the map on the victim instead).
    The CLI's ``rerun FILE --headless --screenshot-to PNG`` paints after a fixed
    number of frames instead, so on a busy machine it shows a half-loaded recording.

    Raises:
        FileNotFoundError: the recording or the ``rerun`` CLI is missing.
        ViewerError: the viewer did not start.
        TimeoutError: the viewer did not finish loading within ``timeout``.
    """
    rrd, png = Path(rrd).resolve(), Path(png).resolve()
    if not rrd.is_file():
        raise FileNotFoundError(f"recording {rrd} does not exist")
    png.parent.mkdir(parents=True, exist_ok=True)
    with headless_viewer() as viewer:
        open_recording(viewer, rrd, timeout)
        if at_time is not None:
            viewer.set_time("sim_time", duration=at_time, play_state="paused")
        time.sleep(_SETTLE_SECONDS)
        viewer.save_screenshot(str(png))
