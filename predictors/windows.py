"""Scene windows: P observed + F future frames of every agent of a scene.

A window ends its observation at frame ``t``; its agents are every object
present at ``t`` (scene context), ordered by object id. Focal agents (the
accuracy and attack targets) are vehicles (types 1-2) observed in all P + F
frames whose mean speed over the window is at least :data:`MIN_FOCAL_SPEED`.
Only windows with at least one focal agent are kept.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from predictors.apolloscape import VEHICLE_TYPES, Tracks
from predictors.stats import KinematicStats

MIN_FOCAL_SPEED: float = 0.5  # m/s, mean over the P + F frames


@dataclass(frozen=True)
class SceneWindows:
    """N scene windows of P observed + F future frames at ``dt`` seconds; A = max agents (padded).

    Attributes:
        history: ``(N, A, P, 2)`` float32 metres from the window's ``origin``; 0 where
            unobserved.
        history_mask: ``(N, A, P)`` bool.
        future: ``(N, A, F, 2)`` float32 metres from ``origin``; 0 where unobserved.
        future_mask: ``(N, A, F)`` bool.
        agent_type: ``(N, A)`` int8, Apolloscape types 1-5; 0 padding.
        focal: ``(N, A)`` bool, accuracy/attack targets (see module docstring).
        source: ``(N,)`` file each window came from.
        frame: ``(N,)`` int64 frame id of the last observed frame.
        origin: ``(N, 2)`` float64 world metres of each window's local frame (whole
            metres near its agents at the last observed frame): world = ``origin`` +
            local. Positions far from the world origin (UTM-like) keep their centimetres
            in float32 this way, and the models, which normalise positions themselves,
            see the same numbers wherever the data lies.
        P, F: observed / future frames; dt: seconds between frames.
        stats: kinematic statistics over the vehicles of the files of this
            split (for the ``test`` split that is the paper's rule).
    """

    history: np.ndarray
    history_mask: np.ndarray
    future: np.ndarray
    future_mask: np.ndarray
    agent_type: np.ndarray
    focal: np.ndarray
    source: tuple[str, ...]
    frame: np.ndarray
    origin: np.ndarray
    P: int
    F: int
    dt: float
    stats: KinematicStats

    def __len__(self) -> int:
        return int(self.history.shape[0])

    def subset(self, index: np.ndarray) -> SceneWindows:
        """The windows at ``index`` (``(K,)`` int or ``(N,)`` bool), same A, P, F and stats."""
        index = np.asarray(index)
        if index.dtype == bool:
            index = np.flatnonzero(index)
        return SceneWindows(
            history=self.history[index],
            history_mask=self.history_mask[index],
            future=self.future[index],
            future_mask=self.future_mask[index],
            agent_type=self.agent_type[index],
            focal=self.focal[index],
            source=tuple(self.source[i] for i in index),
            frame=self.frame[index],
            origin=self.origin[index],
            P=self.P,
            F=self.F,
            dt=self.dt,
            stats=self.stats,
        )

    def cases(self) -> np.ndarray:
        """``(M, 2)`` int64 rows (window, agent) of every focal agent, by window then agent."""
        return np.argwhere(self.focal).astype(np.int64)


@dataclass(frozen=True)
class WindowArrays:
    """Windows of one file before padding to a common A; fields as in :class:`SceneWindows`."""

    history: list[np.ndarray]
    history_mask: list[np.ndarray]
    future: list[np.ndarray]
    future_mask: list[np.ndarray]
    agent_type: list[np.ndarray]
    focal: list[np.ndarray]
    frame: list[int]
    origin: list[np.ndarray]
    source: str


def file_windows(tracks: Tracks, P: int, F: int, dt: float, stride: int = 1) -> WindowArrays:
    """Cut one file's tracks into windows ending every ``stride`` frames.

    The file is cut at gaps in its frame ids and every run of consecutive frames
    is windowed alone (no window can span a gap: its focal agents must be seen in
    every frame), so memory grows with the frames present, not with the span of
    the frame ids (a stray id near 1e9 no longer allocates a billion rows).

    Args:
        tracks: one recording.
        P, F: observed and future frames; dt: seconds between frames.
        stride: frames between the last observed frames of consecutive windows,
            counted from the first frame of each run.
    """
    out = WindowArrays([], [], [], [], [], [], [], [], tracks.source)
    frames = np.unique(tracks.frame)
    if len(frames) == 0:
        return out
    run_starts = frames[np.r_[0, np.flatnonzero(np.diff(frames) > 1) + 1]]
    run_ends = frames[np.r_[np.flatnonzero(np.diff(frames) > 1), len(frames) - 1]]
    for start, end in zip(run_starts, run_ends, strict=True):
        if end - start + 1 < P + F:
            continue  # too short for one window
        rows = slice(int(np.searchsorted(tracks.frame, start, "left")),
                     int(np.searchsorted(tracks.frame, end, "right")))  # rows sort by frame
        _run_windows(tracks, rows, int(start), int(end), P, F, dt, stride, out)
    return out


def _run_windows(
    tracks: Tracks,
    rows: slice,
    first: int,
    last: int,
    P: int,
    F: int,
    dt: float,
    stride: int,
    out: WindowArrays,
) -> None:
    """Append to ``out`` the windows of the rows ``rows`` (frames ``first..last``)."""
    ids = np.unique(tracks.object_id[rows])
    n_frames = last - first + 1
    column = np.searchsorted(ids, tracks.object_id[rows])
    row = tracks.frame[rows] - first
    xy = np.zeros((n_frames, len(ids), 2), dtype=np.float64)
    present = np.zeros((n_frames, len(ids)), dtype=bool)
    kind = np.zeros((n_frames, len(ids)), dtype=np.int8)
    xy[row, column] = tracks.xy[rows]
    present[row, column] = True
    kind[row, column] = tracks.object_type[rows]
    for t in range(P - 1, n_frames - F, stride):
        agents = np.flatnonzero(present[t])
        span = slice(t - P + 1, t + F + 1)
        seen = present[span, agents].T  # (A, P+F)
        path = xy[span, agents].transpose(1, 0, 2)  # (A, P+F, 2)
        length = np.linalg.norm(np.diff(path, axis=1), axis=-1).sum(-1)
        mean_speed = length / ((P + F - 1) * dt)
        is_vehicle = np.isin(kind[t, agents], VEHICLE_TYPES)
        focal = is_vehicle & seen.all(axis=1) & (mean_speed >= MIN_FOCAL_SPEED)
        if not focal.any():
            continue
        origin = np.round(path[:, P - 1].mean(axis=0))  # every agent is seen at t
        path = np.where(seen[..., None], path - origin, 0.0).astype(np.float32)
        out.history.append(path[:, :P])
        out.history_mask.append(seen[:, :P])
        out.future.append(path[:, P:])
        out.future_mask.append(seen[:, P:])
        out.agent_type.append(kind[t, agents])
        out.focal.append(focal)
        out.frame.append(t + first)
        out.origin.append(origin)


def stack_windows(
    parts: list[WindowArrays], P: int, F: int, dt: float, stats: KinematicStats
) -> SceneWindows:
    """Pad every window to the largest agent count and stack them in order."""
    count = sum(len(part.frame) for part in parts)
    A = max((len(a) for part in parts for a in part.agent_type), default=1)
    history = np.zeros((count, A, P, 2), dtype=np.float32)
    history_mask = np.zeros((count, A, P), dtype=bool)
    future = np.zeros((count, A, F, 2), dtype=np.float32)
    future_mask = np.zeros((count, A, F), dtype=bool)
    agent_type = np.zeros((count, A), dtype=np.int8)
    focal = np.zeros((count, A), dtype=bool)
    source: list[str] = []
    frame: list[int] = []
    origin: list[np.ndarray] = []
    n = 0
    for part in parts:
        for i in range(len(part.frame)):
            a = len(part.agent_type[i])
            history[n, :a] = part.history[i]
            history_mask[n, :a] = part.history_mask[i]
            future[n, :a] = part.future[i]
            future_mask[n, :a] = part.future_mask[i]
            agent_type[n, :a] = part.agent_type[i]
            focal[n, :a] = part.focal[i]
            n += 1
        source.extend([part.source] * len(part.frame))
        frame.extend(part.frame)
        origin.extend(part.origin)
    return SceneWindows(
        history=history,
        history_mask=history_mask,
        future=future,
        future_mask=future_mask,
        agent_type=agent_type,
        focal=focal,
        source=tuple(source),
        frame=np.array(frame, dtype=np.int64),
        origin=np.array(origin, dtype=np.float64).reshape(-1, 2),
        P=P,
        F=F,
        dt=dt,
        stats=stats,
    )
