"""How long the victim stood, and behind what: a single run's sign of a stall.

A pair measures a stall against its nominal run (``stall_ratio``); a single run had no sign
of one: on a real street the victim queued 30 s behind a parked delivery car and the run
read plain "safe". :class:`StandstillLog` gives an event once the victim has stood for
:data:`STANDSTILL_NOTICE` s, naming what its command answered to, and the episode's
totals.
"""

from __future__ import annotations

STANDING_SPEED = 0.1
"""m/s below which the victim stands."""
STANDSTILL_NOTICE = 10.0
"""s of standing after which an event names what the victim waits for."""


class StandstillLog:
    """Feed every step's victim speed and command to :meth:`update`."""

    def __init__(self) -> None:
        self.seconds = 0.0
        self.longest = 0.0
        self.longest_start: float | None = None
        self.longest_behind = ""
        self._start: float | None = None
        self._behind = ""
        self._told = False
        self._last: float | None = None

    def update(self, time: float, speed: float, reason: str, partner: str) -> list[str]:
        """This step (``time`` s, the victim's ``speed`` m/s, its command's ``reason`` and
        ``partner``); returns the event texts of the step (the notice, once per spell)."""
        step = 0.0 if self._last is None else time - self._last
        self._last = time
        if speed >= STANDING_SPEED:
            self._start = None
            return []
        if self._start is None:
            self._start, self._told = time, False
            self._behind = " ".join(filter(None, (reason, partner)))
            return []
        self.seconds += step
        spell = time - self._start
        if spell > self.longest:
            self.longest, self.longest_start, self.longest_behind = \
                spell, self._start, self._behind
        if spell >= STANDSTILL_NOTICE - 1e-9 and not self._told:
            self._told = True
            return [f"the victim has stood for {spell:.0f} s (since {self._start:g} s; "
                    f"command: {self._behind or '-'})"]
        return []

    def summary(self) -> dict:
        """``{"seconds": s standing in all, "longest": s of the longest spell, "longest_start":
        s of simulation time it began (None: never stood), "longest_behind": the command
        (reason and partner) when it began}``."""
        return {"seconds": self.seconds, "longest": self.longest,
                "longest_start": self.longest_start, "longest_behind": self.longest_behind}
