"""Headless pictures of an episode's recording, framed on the victim, with the Rerun viewer.

``python -m sim.render RECORDING.rrd (--time T | --strip) [--out PNG] [--radius M] [--size WxH]``
renders an episode's recording headless with the Rerun viewer itself
(:func:`sim.record.headless_viewer`): the map view alone, centred on the victim's position at
the time shown (``sim_time`` seconds, read from the recording), spanning ``2 * radius`` metres
(default 40 m either side) along the image's longer side.

- ``--time T``: that one view, ``--size`` pixels (default ``render-<T>.png`` beside the
  recording).
- ``--strip``: the episode's key moments side by side in a grid, each frame ``--size`` pixels
  and captioned, a colour legend below (default ``strip.png``): the adversary's entry, the
  first attack tick, the first event of each kind of warning or error (a metric firing), the
  smallest TTC, the end.

Prints the path written. Exit codes: 0 written; 1 the viewer failed (no Vulkan driver:
``apt-get install mesa-vulkan-drivers``); 2 bad input (a missing or unreadable recording, one
without a victim, a time outside it, bad options); 3 the image could not be written.
"""

from __future__ import annotations

import argparse
import io
import math
import re
import sys
import time
import warnings
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType

import numpy as np
import pyarrow as pa
import rerun.chunk as rc
from PIL import Image, ImageDraw, ImageFont

from sim.blueprint import EVENTS_ENTITY, METRICS_ROOT, WORLD_ROOT, map_only
from sim.record import LEGEND, ViewerError, headless_viewer, open_recording

DEFAULT_RADIUS = 40.0  # m shown on either side of the victim (along the longer image side)
FRAME_SIZE = (1280, 720)  # px, one view (--time)
STRIP_FRAME_SIZE = (800, 450)  # px, each frame of a strip
STRIP_COLUMNS = 3
MAX_SIDE = 4096  # px, largest frame side accepted
EXIT_VIEWER_FAILED, EXIT_BAD_INPUT, EXIT_WRITE_FAILED = 1, 2, 3
VICTIM_ENTITY = f"/{WORLD_ROOT}/victim"
ADVERSARY_ENTITY = f"/{WORLD_ROOT}/adversary"
ATTACK_ENTITY = f"/{WORLD_ROOT}/attack/target"
LOG_ENTITY = f"/{EVENTS_ENTITY}"
TTC_ENTITY = f"/{METRICS_ROOT}/min_ttc"
# px the viewer window exceeds a frame by: its menu and panels, and on the left and right
# room for the viewer's notices (top right), which the centred image then leaves out
_WINDOW_MARGIN = (2 * 420, 160)
_SETTLE_SECONDS = 0.3  # s the viewer paints a new frame before the screenshot
_BACKGROUND = (13, 13, 13)  # the viewer's own
_TEXT = (225, 225, 225)
_PAD, _TITLE_H, _CAPTION_H, _LEGEND_ROW_H = 12, 44, 34, 30  # px


class RecordingError(ValueError):
    """The recording cannot be rendered as asked (missing, unreadable, no victim, bad time)."""


@dataclass(frozen=True)
class EpisodeRecording:
    """What a render needs from an episode's recording (times in ``sim_time`` s, metres).

    Attributes:
        name: the recording id (``<scenario>-seed<N>``).
        times: ``(N,)`` s, the victim entity's rows, sorted.
        victim_xy: ``(N, 2)`` m, the victim's box centre per row; NaN where it is off the road.
        adversary_start: s, first row with the adversary on the road (None: never).
        first_attack: s, first attack tick (None: none).
        events: ``(time s, level, text)`` of the event log, by time.
        ttc: ``(times s, values s)`` of the ``min_ttc`` series (valid steps only).
    """

    name: str
    times: np.ndarray
    victim_xy: np.ndarray
    adversary_start: float | None
    first_attack: float | None
    events: tuple[tuple[float, str, str], ...]
    ttc: tuple[np.ndarray, np.ndarray]

    @property
    def present(self) -> np.ndarray:
        """``(N,)`` bool, rows with the victim on the road."""
        return ~np.isnan(self.victim_xy[:, 0])

    def victim_at(self, t: float) -> np.ndarray:
        """``(2,)`` m, the victim's position the viewer shows at ``t`` s (the latest row
        at or before ``t``).

        Raises:
            RecordingError: ``t`` is outside the recording, or the victim is off the road.
        """
        first, last = self.times[0], self.times[-1]
        if not (math.isfinite(t) and first - 1e-9 <= t <= last + 1e-9):
            raise RecordingError(f"time {t:g} s is outside the recording ({first:g} to {last:g} s "
                                 "of sim_time)")
        row = max(int(np.searchsorted(self.times, t + 1e-9, side="right")) - 1, 0)
        if not self.present[row]:
            on_road = self.times[self.present]
            raise RecordingError(f"the victim is not on the road at {t:g} s (it is from "
                                 f"{on_road[0]:g} to {on_road[-1]:g} s)")
        return self.victim_xy[row]


@dataclass(frozen=True)
class Moment:
    """A key moment of an episode: ``time`` s and what happens then."""

    time: float
    captions: tuple[str, ...]


def _seconds(column: pa.ChunkedArray | pa.Array) -> np.ndarray:
    return column.cast(pa.int64()).to_numpy(zero_copy_only=False) / 1e9


def _centres(rows: list) -> np.ndarray:
    """``(N, 2)`` box centres of LineStrips2D rows (first strip; NaN for an empty row)."""
    out = np.full((len(rows), 2), np.nan)
    for i, strips in enumerate(rows):
        if strips:
            out[i] = np.asarray(strips[0], dtype=float)[:4].mean(axis=0)
    return out


def _temporal_batches(rrd: Path, entities: tuple[str, ...]) -> tuple[str, dict[str, list]]:
    """The recording id and, per entity of ``entities``, its temporal record batches that have
    a ``sim_time`` column.

    Raises:
        RecordingError: the file cannot be read.
    """
    found: dict[str, list[pa.RecordBatch]] = {entity: [] for entity in entities}
    try:
        with warnings.catch_warnings():
            # a file without its footer (cut short, or an old format) is read by a whole scan
            warnings.filterwarnings("ignore", message="RRD file has no footer")
            reader = rc.RrdReader(rrd)
            names = [entry.recording_id for entry in reader.recordings()]
            for chunk in reader.stream():
                entity = str(chunk.entity_path)
                if entity in found and not chunk.is_static:
                    batch = chunk.to_record_batch()
                    if "sim_time" in batch.schema.names:
                        found[entity].append(batch)
    except (RuntimeError, ValueError, OSError) as err:
        raise RecordingError(f"cannot read recording {rrd}: {err}") from None
    return (names[0] if names else ""), found


def read_recording(rrd: Path) -> EpisodeRecording:
    """Read what a render needs from an episode's ``.rrd`` (``rerun.chunk.RrdReader``).

    Raises:
        RecordingError: the file is missing, unreadable, or holds no victim.
    """
    rrd = Path(rrd)
    if not rrd.is_file():
        raise RecordingError(f"recording {rrd} does not exist")
    name, batches = _temporal_batches(rrd, (VICTIM_ENTITY, ADVERSARY_ENTITY, ATTACK_ENTITY,
                                            LOG_ENTITY, TTC_ENTITY))
    if not batches[VICTIM_ENTITY]:
        raise RecordingError(f"recording {rrd} holds no victim (no {VICTIM_ENTITY} entity)")
    times = np.concatenate([_seconds(b.column("sim_time")) for b in batches[VICTIM_ENTITY]])
    order = np.argsort(times, kind="stable")
    xy = np.concatenate([_centres(b.column("LineStrips2D:strips").to_pylist())
                         for b in batches[VICTIM_ENTITY]])[order]
    if np.isnan(xy[:, 0]).all():
        raise RecordingError(f"recording {rrd} holds no victim (it is never on the road)")
    starts = [t for b in batches[ADVERSARY_ENTITY]
              for t, row in zip(_seconds(b.column("sim_time")),
                                b.column("LineStrips2D:strips").to_pylist(), strict=True) if row]
    attack = [t for b in batches[ATTACK_ENTITY] for t in _seconds(b.column("sim_time"))]
    events = [(t, (level or ["INFO"])[0], text[0]) for b in batches[LOG_ENTITY]
              for t, level, text in zip(_seconds(b.column("sim_time")),
                                        b.column("TextLog:level").to_pylist(),
                                        b.column("TextLog:text").to_pylist(), strict=True)
              if text]
    ttc = [(t, value[0]) for b in batches[TTC_ENTITY]
           for t, value in zip(_seconds(b.column("sim_time")),
                               b.column("Scalars:scalars").to_pylist(), strict=True)]
    ttc.sort(key=lambda item: item[0])
    return EpisodeRecording(
        name=name or rrd.stem, times=times[order], victim_xy=xy,
        adversary_start=float(min(starts)) if starts else None,
        first_attack=float(min(attack)) if attack else None,
        events=tuple(sorted(events, key=lambda event: event[0])),
        ttc=(np.array([t for t, _ in ttc]), np.array([v for _, v in ttc], dtype=float)),
    )


def _event_kind(text: str) -> str:
    """What fired, without its value and cause: ``"hard braking -5.5 m/s^2 (...)"`` ->
    ``"hard braking"``."""
    found = re.match(r"[A-Za-z_ ,]+", text)
    return (found.group() if found else text).strip(" ,")


def key_moments(recording: EpisodeRecording) -> list[Moment]:
    """The episode's key moments, by time; moments at one time share a frame.

    The adversary's entry, the first attack tick, the first event of each kind at warning
    or error level (a metric firing: hard braking, a collision, ...), the smallest TTC and
    the victim's last step.
    """
    found: list[tuple[float, str]] = []
    if recording.adversary_start is not None:
        found.append((recording.adversary_start, "adversary enters"))
    if recording.first_attack is not None:
        found.append((recording.first_attack, "first attack tick"))
    seen: set[str] = set()
    for t, level, text in recording.events:
        kind = _event_kind(text)
        if level in ("WARN", "ERROR") and kind not in seen:
            seen.add(kind)
            found.append((t, text.split(" (")[0]))
    ttc_t, ttc_v = recording.ttc
    if len(ttc_v):
        lowest = int(np.argmin(ttc_v))
        found.append((float(ttc_t[lowest]), f"min TTC {ttc_v[lowest]:.1f} s"))
    found.append((float(recording.times[recording.present][-1]), "end"))
    moments: dict[float, list[str]] = {}
    for t, caption in sorted(found, key=lambda item: item[0]):
        key = round(float(t), 6)
        if caption not in moments.setdefault(key, []):
            moments[key].append(caption)
    return [Moment(t, tuple(captions)) for t, captions in moments.items()]


class MapRenderer:
    """A headless viewer with one recording open, rendering its map view framed on the victim.

    Args:
        rrd: the recording.
        size: ``(width, height)`` px of each image.
        radius: m the image shows on either side of the victim along its longer side
            (which spans ``2 * radius``; the shorter one proportionally less).
        timeout: s the viewer gets to start and to load the file.
    """

    def __init__(self, rrd: Path, size: tuple[int, int], radius: float = DEFAULT_RADIUS,
                 timeout: float = 120.0) -> None:
        self.rrd = Path(rrd)
        self.recording = read_recording(self.rrd)
        self.size = size
        self.radius = radius
        self.scale = max(size) / (2.0 * radius)  # px per m
        self._timeout = timeout
        self._viewer_cm = None

    def __enter__(self) -> MapRenderer:
        window = (self.size[0] + _WINDOW_MARGIN[0], self.size[1] + _WINDOW_MARGIN[1])
        self._viewer_cm = headless_viewer(window, timeout=self._timeout)
        self._viewer = self._viewer_cm.__enter__()
        try:
            self._store = open_recording(self._viewer, self.rrd, self._timeout)
            self._blueprint = self._viewer.get_blueprint(store_id=self._store).blueprint
            self._view_px = self._measure_view()
        except BaseException:
            self._viewer_cm.__exit__(*sys.exc_info())
            raise
        return self

    def __exit__(self, kind: type[BaseException] | None, err: BaseException | None,
                 trace: TracebackType | None) -> None:
        if self._viewer_cm is not None:
            self._viewer_cm.__exit__(kind, err, trace)
            self._viewer_cm = None

    def _show(self, bounds: tuple[float, float, float, float]) -> str:
        """Show the map view alone on world ``bounds``; returns the view's id."""
        try:
            blueprint = map_only(self._blueprint, bounds)
        except ValueError as err:
            raise RecordingError(f"recording {self.rrd}: {err} (not an episode's recording)"
                                 ) from None
        self._viewer.set_blueprint(blueprint, store_id=self._store)
        views = [view.view_id for view in self._viewer.get_state().views
                 if view.view_class == "2D"]
        if not views:
            raise ViewerError("the viewer shows no map view")
        return views[0]

    def _measure_view(self) -> tuple[int, int]:
        """``(width, height)`` px of the map view alone in this viewer window."""
        view = self._show((0.0, 0.0, 1.0, 1.0))
        shot = Image.open(io.BytesIO(self._viewer.take_screenshot(view)))
        if shot.width < self.size[0] or shot.height < self.size[1]:
            raise ViewerError(f"the map view is {shot.width}x{shot.height} px, smaller than the "
                              f"{self.size[0]}x{self.size[1]} px asked for")
        return shot.size

    def bounds_at(self, t: float) -> tuple[float, float, float, float]:
        """World bounds ``(xmin, ymin, xmax, ymax)`` m of the whole view at ``t`` s: centred on
        the victim, :attr:`scale` px per m (the image is the view's centre)."""
        centre = self.recording.victim_at(t)
        half = np.array(self._view_px) / (2.0 * self.scale)
        lo, hi = centre - half, centre + half
        return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))

    def render(self, t: float) -> Image.Image:
        """The map at ``t`` s, centred on the victim, :attr:`size` px.

        Raises:
            RecordingError: ``t`` is outside the recording or the victim is off the road.
        """
        view = self._show(self.bounds_at(t))
        self._viewer.set_time("sim_time", duration=t, play_state="paused")
        time.sleep(_SETTLE_SECONDS)
        shot = Image.open(io.BytesIO(self._viewer.take_screenshot(view))).convert("RGB")
        left, top = (shot.width - self.size[0]) // 2, (shot.height - self.size[1]) // 2
        return shot.crop((left, top, left + self.size[0], top + self.size[1]))


def _font(size: int) -> ImageFont.ImageFont | ImageFont.FreeTypeFont:
    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1: the fixed bitmap font
        return ImageFont.load_default()


def _fit(draw: ImageDraw.ImageDraw, text: str, font: ImageFont.ImageFont, width: float) -> str:
    """``text``, cut with an ellipsis to ``width`` px."""
    if draw.textlength(text, font=font) <= width:
        return text
    while text and draw.textlength(text + "…", font=font) > width:
        text = text[:-1]
    return text + "…"


def _legend_rows(draw: ImageDraw.ImageDraw, font: ImageFont.ImageFont, width: int) -> list[list]:
    """:data:`sim.record.LEGEND` entries wrapped into rows of ``width`` px:
    ``[(x px, name, colour), ...]`` per row."""
    rows: list[list] = [[]]
    x = _PAD
    for name, colour in LEGEND:
        item = 30 + draw.textlength(name, font=font) + 24
        if rows[-1] and x + item > width - _PAD:
            rows.append([])
            x = _PAD
        rows[-1].append((x, name, colour))
        x += item
    return rows


def frame_origins(count: int, size: tuple[int, int],
                  columns: int = STRIP_COLUMNS) -> list[tuple[int, int]]:
    """Top-left pixel of each of ``count`` frames of ``size`` in a strip, row by row."""
    columns = max(1, min(columns, count))
    return [(_PAD + (i % columns) * (size[0] + _PAD),
             _TITLE_H + (i // columns) * (_CAPTION_H + size[1] + _PAD) + _CAPTION_H)
            for i in range(count)]


def compose_strip(frames: list[Image.Image], moments: list[Moment], title: str,
                  columns: int = STRIP_COLUMNS) -> Image.Image:
    """Frames of one size in a grid, each under its moment's caption, a title above and the
    colour legend below."""
    size = frames[0].size
    origins = frame_origins(len(frames), size, columns)
    columns = max(1, min(columns, len(frames)))
    rows = math.ceil(len(frames) / columns)
    width = columns * (size[0] + _PAD) + _PAD
    caption_font, title_font = _font(17), _font(20)
    scratch = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    legend = _legend_rows(scratch, caption_font, width)
    grid_bottom = _TITLE_H + rows * (_CAPTION_H + size[1] + _PAD)
    canvas = Image.new("RGB", (width, grid_bottom + len(legend) * _LEGEND_ROW_H + _PAD),
                       _BACKGROUND)
    draw = ImageDraw.Draw(canvas)
    draw.text((_PAD, _TITLE_H // 2), _fit(draw, title, title_font, width - 2 * _PAD),
              fill=_TEXT, font=title_font, anchor="lm")
    for frame, moment, (x, y) in zip(frames, moments, origins, strict=True):
        canvas.paste(frame, (x, y))
        caption = f"{moment.time:.1f} s: " + "; ".join(moment.captions)
        draw.text((x, y - _CAPTION_H // 2), _fit(draw, caption, caption_font, size[0]),
                  fill=_TEXT, font=caption_font, anchor="lm")
    for i, row in enumerate(legend):
        y = grid_bottom + i * _LEGEND_ROW_H + _LEGEND_ROW_H // 2
        for x, name, colour in row:
            draw.line([(x, y), (x + 22, y)], fill=colour, width=5)
            draw.text((x + 30, y), name, fill=_TEXT, font=caption_font, anchor="lm")
    return canvas


def render_at(rrd: Path, t: float, out: Path, radius: float = DEFAULT_RADIUS,
              size: tuple[int, int] = FRAME_SIZE) -> Path:
    """Write the map at ``t`` s, centred on the victim, to the PNG ``out``; returns ``out``."""
    with MapRenderer(rrd, size, radius) as renderer:
        image = renderer.render(t)
    image.save(out)
    return out


def render_strip(rrd: Path, out: Path, radius: float = DEFAULT_RADIUS,
                 size: tuple[int, int] = STRIP_FRAME_SIZE) -> list[Moment]:
    """Write the episode's key moments (:func:`key_moments`) as one PNG ``out``; returns them."""
    with MapRenderer(rrd, size, radius) as renderer:
        moments = key_moments(renderer.recording)
        frames = [renderer.render(moment.time) for moment in moments]
        title = (f"{renderer.recording.name}: key moments, centred on the victim "
                 f"({2 * radius:g} m across)")
    compose_strip(frames, moments, title).save(out)
    return moments


def _size(text: str) -> tuple[int, int]:
    found = re.fullmatch(r"(\d+)x(\d+)", text.strip())
    if not found or not all(64 <= int(side) <= MAX_SIDE for side in found.groups()):
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT in pixels, each 64 to {MAX_SIDE}, "
                                         f"got {text!r}")
    return int(found[1]), int(found[2])


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"expected a number of metres > 0, got {text!r}")
    return value


def _finite(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a time in seconds, got {text!r}")
    return value


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="python -m sim.render",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("recording", type=Path, help="an episode's recording.rrd")
    what = parser.add_mutually_exclusive_group(required=True)
    what.add_argument("--time", type=_finite, help="sim_time in seconds of the one view")
    what.add_argument("--strip", action="store_true", help="the key moments in one image")
    parser.add_argument("--out", type=Path, default=None,
                        help="PNG to write (default: render-<T>.png or strip.png beside the "
                             "recording)")
    parser.add_argument("--radius", type=_positive, default=DEFAULT_RADIUS,
                        help="metres shown on either side of the victim along the longer "
                             f"image side (default {DEFAULT_RADIUS:g})")
    parser.add_argument("--size", type=_size, default=None,
                        help="WIDTHxHEIGHT pixels of the view, or of each strip frame "
                             f"(default {FRAME_SIZE[0]}x{FRAME_SIZE[1]}, strip "
                             f"{STRIP_FRAME_SIZE[0]}x{STRIP_FRAME_SIZE[1]})")
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    name = "strip.png" if args.strip else f"render-{args.time:g}.png"
    out: Path = args.out or args.recording.parent / name
    try:
        recording = read_recording(args.recording)
        if not args.strip:
            recording.victim_at(args.time)  # before the viewer starts
    except RecordingError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        print(f"error: --out: cannot create {out.parent} ({err.strerror or err})", file=sys.stderr)
        return EXIT_WRITE_FAILED
    try:
        if args.strip:
            render_strip(args.recording, out, args.radius, args.size or STRIP_FRAME_SIZE)
        else:
            render_at(args.recording, args.time, out, args.radius, args.size or FRAME_SIZE)
    except RecordingError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except (ViewerError, FileNotFoundError, TimeoutError, ConnectionError) as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_VIEWER_FAILED
    except OSError as err:
        print(f"error: cannot write {out} ({err.strerror or err})", file=sys.stderr)
        return EXIT_WRITE_FAILED
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
