"""The 2 Hz observation history that feeds the victim's predictor.

At each prediction tick (every ``dt`` = 0.5 s) the episode pushes the current
:class:`~sim.state.WorldState`; :meth:`AgentHistory.build` returns the last
``P`` ticks of the victim and its neighbours as predictor input.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence

import numpy as np
import torch

from sim.state import WorldState


class AgentHistory:
    """The last ``P`` snapshots at 2 Hz, turned into ``(1, A, P, 2)`` predictor input."""

    def __init__(self, P: int, radius: float) -> None:
        """``P`` observed frames; neighbours within ``radius`` m of the centre agent."""
        self.P, self.radius = P, radius
        self.frames: deque[WorldState] = deque(maxlen=P)

    def push(self, world: WorldState) -> None:
        """Record one 2 Hz tick."""
        self.frames.append(world)

    def build(self, centre_id: str, agents: Sequence[str] | None = None
              ) -> tuple[torch.Tensor, torch.Tensor, tuple[str, ...]]:
        """Predictor input around ``centre_id`` (which must be in the latest frame).

        Args:
            centre_id: the agent at the centre (the victim).
            agents: the other agents to include (ids of the latest frame); None: every
                agent within ``radius`` m of the centre.

        Returns:
            history: ``(1, A, P, 2)`` float32 centre positions, metres; frames before
                the first tick or where an agent was absent repeat its earliest seen
                position (masked out).
            mask: ``(1, A, P)`` bool, True where the agent was observed.
            ids: ``(A,)`` agent ids; ``ids[0] == centre_id``, then the others in
                the latest frame's order (or in the order of ``agents``).
        """
        latest = self.frames[-1]
        if agents is None:
            centre = latest.xy[latest.index(centre_id)]
            near = np.linalg.norm(latest.xy - centre, axis=1) <= self.radius
            agents = [vid for vid, ok in zip(latest.ids, near, strict=True) if ok]
        ids = (centre_id,) + tuple(vid for vid in agents if vid != centre_id)
        history = np.zeros((len(ids), self.P, 2))
        mask = np.zeros((len(ids), self.P), dtype=bool)
        offset = self.P - len(self.frames)
        for t, frame in enumerate(self.frames):
            for a, vid in enumerate(ids):
                if frame.has(vid):
                    history[a, offset + t] = frame.xy[frame.index(vid)]
                    mask[a, offset + t] = True
        for a in range(len(ids)):
            seen = np.flatnonzero(mask[a])
            history[a, ~mask[a]] = history[a, seen[0]]
        return (
            torch.from_numpy(history).float().unsqueeze(0),
            torch.from_numpy(mask).unsqueeze(0),
            ids,
        )

    def positions(self, agent_id: str, count: int) -> np.ndarray:
        """``(count, 2)`` float64 metres: ``agent_id``'s centre in the last ``count`` frames
        (SUMO's positions, before the float32 of :meth:`build`).

        Raises:
            ValueError: it is absent from one of them.
        """
        return np.array([frame.xy[frame.index(agent_id)] for frame in list(self.frames)[-count:]])
