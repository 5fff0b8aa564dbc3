"""Bringing the victim and the adversary onto the road: warm-up, insertion, take-over.

:meth:`Insertion.start` warms the traffic up to the victim's depart, inserts (or
takes over) the victim and, when it enters with the victim, the adversary; the
episode starts when they are on the road, the victim under the planner's control.
An adversary on its own route or taken over from the demand may arrive later:
:meth:`Insertion.poll` brings it in during the episode. What happened (when, where,
at which gap, after how long a wait) is an :class:`AdversaryStart`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from sim.path import PathFrame
from sim.preflight import DemandDepartures, check_depart_speed
from sim.scenario import Scenario, ScenarioError
from sim.state import WorldState
from sim.sumo_inputs import VEHICLE_TYPE, RandomDeparture, flow_vehicle
from sim.world import LANE_CHANGE_MODE_ROUTE_ONLY, SumoError, World

INSERTION_TIMEOUT = 30.0
"""s of simulated time to wait for a vehicle SUMO was asked to insert."""
START_GAP_TOLERANCE = 2.0
"""m: how far the achieved lane gap may be from ``adversary.gap`` without ``wait_for_gap``
before it is reported (nominal) or refused (scripted)."""
GAP_MATCH = 1.0
"""m: with ``wait_for_gap`` an insertion counts only this close to the requested gap."""
BESIDE_PATH = 12.0
"""m: an adversary closer than this to the victim's path (four lanes) has a gap along it."""
FREE_CLEARANCE = 12.0
"""m of lane (front bumpers) kept free around each insertion point before trying it."""
VICTIM_DELAY_NOTICE = 1.0
"""s: a victim that enters later than this after its depart gets an event saying so."""


@dataclass
class AdversaryStart:
    """How the adversary entered the episode.

    Attributes:
        time: s, when it started (its script's waypoint 0).
        xy: ``(2,)`` m, its centre then.
        lane: its lane then.
        gap: m along the victim's path from the victim's centre to its centre, None
            when it is not beside or on that path.
        requested_gap: ``adversary.gap`` (relative placement), else None.
        waited: s from its requested depart to its insertion.
        attempts: insertions tried (``wait_for_gap``: one per free gap found).
    """

    time: float
    xy: np.ndarray
    lane: str
    gap: float | None
    requested_gap: float | None
    waited: float
    attempts: int = 1

    def summary(self) -> dict:
        return {"time": self.time, "x": float(self.xy[0]), "y": float(self.xy[1]),
                "lane": self.lane, "gap": self.gap, "requested_gap": self.requested_gap,
                "waited": self.waited, "attempts": self.attempts}


@dataclass
class Insertion:
    """Inserts the victim (id ``victim_id``) and the adversary (``adversary_id``).

    Attributes:
        events: texts of what happened on the way, ``{"time", "text"}``.
        adversary_start: set once the adversary is in (None before, and when it never
            entered).
    """

    scenario: Scenario
    world: World
    victim_id: str
    adversary_id: str
    departures: DemandDepartures
    events: list[dict] = field(default_factory=list)
    adversary_start: AdversaryStart | None = None
    victim_start: dict | None = None
    """``{"requested": s, "entered": s, "waited": s}``: the victim's depart (a taken-over
    vehicle's: the later of ``victim.depart`` and its own), the time of its first step
    and how late SUMO let it in (set by :meth:`start`)."""
    _adversary_added_at: float | None = None
    _adversary_given_up: bool = False
    _pending_beside: AdversaryStart | None = None

    def _fail(self, where: str, text: str) -> ScenarioError:
        return ScenarioError(f"{self.scenario.file}: field '{where}': {text}")

    def _event(self, time: float, text: str) -> None:
        self.events.append({"time": time, "text": text})

    def _warm_up(self, until: float) -> None:
        """Advance to one step before ``until`` s (a vehicle added then enters at it);
        an own-route adversary due meanwhile is inserted on the way."""
        step = self.scenario.step_length
        while self.world.time < until - step - 1e-9:
            self._add_own_route_adversary_if_due()
            self.world.advance()

    def _await_departure(self, vehicle: str, departure: RandomDeparture, field: str) -> float:
        """Advance until ``vehicle`` of a flow with random departures is in the network; the
        time it was found (s). A :class:`ScenarioError` naming ``field`` when a later vehicle
        of its flow departs first while it is not in the network (it left before, or SUMO
        drew no such vehicle) or when the flow's end passes."""
        while not self.world.present(vehicle):
            later = _later_of_flow(vehicle, self.world.departed)
            if later or self.world.time >= departure.end - 1e-9:
                seen = f"{later[-1]} departed" if later else \
                    f"the flow ended at {departure.end:g} s"
                raise self._fail(field, f"{vehicle!r}, of flow {departure.flow!r} whose "
                                        f"departures are random, is not in the network at "
                                        f"{self.world.time:.1f} s and {seen}: it left before "
                                        "victim.depart, or this seed's draw has no such "
                                        "vehicle; choose another number or depart")
            self._add_own_route_adversary_if_due()
            self.world.advance()
        return self.world.time

    def _wait_for(self, ids: tuple[str, ...], what: str, hint: str, field: str) -> WorldState:
        """Step until every one of ``ids`` is in the network; a :class:`ScenarioError` naming
        ``field`` when one is not within :data:`INSERTION_TIMEOUT` s (SUMO held it back: the
        scene does not fit)."""
        deadline = self.world.time + INSERTION_TIMEOUT
        state = self.world.step()
        while not all(state.has(vid) for vid in ids):
            if self.world.time > deadline:
                raise self._fail(field, f"{what} not in the network within "
                                        f"{INSERTION_TIMEOUT} s of its departure ({hint})")
            self._add_own_route_adversary_if_due()
            state = self.world.step()
        return state

    def _hold(self, state: WorldState) -> None:
        """Keep the victim at its speed, SUMO's safety checks on, until the episode starts."""
        self.world.set_speed(self.victim_id, float(state.speed[state.index(self.victim_id)]))

    def start(self) -> WorldState:
        """Warm up and bring the victim in (and the adversary, when it enters with it).

        Returns:
            The snapshot at the episode's start, the victim under the planner's control.

        Raises:
            ScenarioError: the adversary cannot be placed as asked, or a vehicle SUMO was
                asked to insert (or to be taken over) did not enter in time (see the fields).
        """
        v, a = self.scenario.victim, self.scenario.adversary
        requested = max(v.depart, _earliest(self.departures.victim))
        self._warm_up(requested)
        if isinstance(self.departures.victim, RandomDeparture):
            requested = self._await_departure(self.victim_id, self.departures.victim,
                                              "victim.vehicle")
        relative = a is not None and a.placement == "relative"
        if v.vehicle is None and relative:
            state = self._insert_pair()
        elif v.vehicle is None:
            self.world.add_vehicle(self.victim_id, v.route, v.lane, v.depart_pos, v.depart_speed,
                                   VEHICLE_TYPE)
            state = self._wait_for((self.victim_id,), f"victim on {v.route[0]!r}",
                                   "lane or position occupied?", "victim.depart_pos")
        else:
            state = self._wait_for(
                (self.victim_id,), f"demand vehicle {self.victim_id!r}",
                "it may have left the network before victim.depart, or its route files list "
                "vehicles out of departure order, or its place is occupied", "victim.vehicle")
            self._hold(state)
            if relative:
                state = self._place_beside_taken_over(state)
        self.world.take_control(self.victim_id)
        waited = max(0.0, state.time - requested)
        self.victim_start = {"requested": requested, "entered": float(state.time),
                             "waited": waited}
        if waited > VICTIM_DELAY_NOTICE:
            self._event(state.time, f"the victim entered {waited:.1f} s after its depart "
                                    f"({requested:g} s): SUMO held it back (its place on "
                                    "the lane was not free)")
        return state

    # -- the adversary beside the victim -------------------------------------------------

    def _lane_gap(self, state: WorldState) -> float | None:
        """m, adversary lane position minus the victim's when both are on one edge."""
        rows = [state.index(self.victim_id), state.index(self.adversary_id)]
        edges = {state.lane_id[i].rsplit("_", 1)[0] for i in rows}
        if len(edges) != 1:
            return None
        return float(state.lane_position[rows[1]] - state.lane_position[rows[0]])

    def _free(self, state: WorldState, lane: str, position: float) -> bool:
        """Whether no agent's front is within :data:`FREE_CLEARANCE` m of ``position``
        on ``lane`` (the victim aside)."""
        for i, lane_id in enumerate(state.lane_id):
            if lane_id == lane and state.ids[i] != self.victim_id \
                    and abs(state.lane_position[i] - position) < FREE_CLEARANCE:
                return False
        return True

    def _insert_pair(self) -> WorldState:
        """Insert the new victim and the adversary beside it together."""
        v, a = self.scenario.victim, self.scenario.adversary
        lanes = (f"{v.route[0]}_{v.lane}", f"{v.route[0]}_{v.lane + a.lane_offset}")
        where = (v.depart_pos, v.depart_pos + a.gap)

        def try_insert(state: WorldState) -> bool:
            if a.wait_for_gap is not None and not all(
                    self._free(state, lane, pos) for lane, pos in zip(lanes, where, strict=True)):
                return False
            self.world.add_vehicle(self.victim_id, v.route, v.lane, v.depart_pos,
                                   v.depart_speed, VEHICLE_TYPE)
            self.world.add_vehicle(self.adversary_id, v.route, v.lane + a.lane_offset,
                                   v.depart_pos + a.gap, a.speed, VEHICLE_TYPE)
            return True

        def wait() -> WorldState:
            self._hold(self._wait_for((self.victim_id,), f"victim on {v.route[0]!r}",
                                      "lane or position occupied?", "victim.depart_pos"))
            return self._wait_for((self.victim_id, self.adversary_id), "adversary",
                                  "lane or position occupied?", "adversary.gap")

        return self._insert_at_gap(self.world.snapshot(), try_insert, wait, v.depart,
                                   (self.victim_id, self.adversary_id))

    def _place_beside_taken_over(self, state: WorldState) -> WorldState:
        """Insert the adversary beside the taken-over victim."""
        strict = self.scenario.adversary.wait_for_gap is None

        def wait() -> WorldState:
            return self._wait_for((self.victim_id, self.adversary_id), "adversary",
                                  "lane or position occupied?", "adversary.gap")

        return self._insert_at_gap(state, lambda now: self._try_beside(now, strict), wait,
                                   state.time, (self.adversary_id,))

    def _insert_at_gap(self, state: WorldState, try_insert: Callable[[WorldState], bool],
                       wait: Callable[[], WorldState], requested: float,
                       added: tuple[str, ...]) -> WorldState:
        """Insert beside the victim: ``try_insert`` asks SUMO for the vehicles ``added`` (False
        when the place is not usable now). Without ``wait_for_gap`` that first request stands
        (``wait`` for SUMO to take it); with it, each step until SUMO takes them at the
        requested gap (within :data:`GAP_MATCH`), removing them after each miss.

        Raises:
            ScenarioError: no insertion at the gap within ``wait_for_gap`` s.
            SumoError: the taken-over victim left the network meanwhile.
        """
        a = self.scenario.adversary
        deadline = requested + (a.wait_for_gap or 0.0)
        attempts = 0
        while True:
            if try_insert(state):
                attempts += 1
                if a.wait_for_gap is None:
                    return self._arrive_beside(wait(), requested, attempts)
                state = self.world.step()
                if all(state.has(vid) for vid in added) and self._gap_matches(state):
                    self._hold(state)
                    return self._arrive_beside(state, requested, attempts)
                for vid in added:
                    self.world.remove_vehicle(vid)
            if self.world.time >= deadline:
                raise self._fail("adversary.wait_for_gap", self._no_gap_text(attempts))
            state = self.world.step()
            if self.scenario.victim.vehicle is not None and not state.has(self.victim_id):
                raise SumoError(f"the taken-over victim {self.victim_id!r} left the network "
                                "while the adversary waited for its gap")

    def _no_gap_text(self, attempts: int) -> str:
        a = self.scenario.adversary
        return (f"no insertion at gap {a.gap:g} m (within {GAP_MATCH:g} m) in "
                f"{a.wait_for_gap:g} s ({attempts} tried where the lanes were free; SUMO "
                "also refuses a place where the speeds leave no safe gap to the new leader "
                "or follower); wait longer or choose another gap, lane_offset, speed, "
                "depart_speed or depart")

    def _gap_matches(self, state: WorldState) -> bool:
        lane_gap = self._lane_gap(state)
        return lane_gap is not None and abs(lane_gap - self.scenario.adversary.gap) <= GAP_MATCH

    def _try_beside(self, state: WorldState, strict: bool) -> bool:
        """Ask SUMO to insert the adversary beside the taken-over victim now.

        Returns:
            Whether it asked: False when the place is not usable now (``strict``: raise
            instead, naming the field).
        """
        a, vid, world = self.scenario.adversary, self.victim_id, self.world
        me = state.index(vid)
        lane_id = state.lane_id[me]
        if lane_id.startswith(":"):  # a junction's lanes are not its route edge's
            if not strict:
                return False
            raise self._fail("victim.depart", f"the taken-over vehicle {vid!r} is inside a "
                                              f"junction (lane {lane_id!r}) at {state.time:.1f} s, "
                                              "where the adversary cannot be placed beside it; "
                                              "choose a victim.depart when it is on a road")
        lane = int(state.lane_index[me])
        lanes = world.lane_count(vid)
        if not 0 <= lane + a.lane_offset < lanes:
            if not strict:
                return False
            raise self._fail("adversary.lane_offset", f"the taken-over vehicle {vid!r} is in "
                                                      f"lane {lane} of {lanes} at "
                                                      f"{state.time:.1f} s, so lane "
                                                      f"{lane + a.lane_offset} does not exist")
        # SUMO inserts during the next step, after the victim moved on
        ahead = float(state.speed[me]) * self.scenario.step_length
        position = float(state.lane_position[me]) + a.gap + ahead
        length = world.lane_length(vid)
        if not 0.0 <= position <= length:  # SUMO reads a negative position from the end
            if not strict:
                return False
            raise self._fail("adversary.gap", f"the taken-over vehicle {vid!r} is at "
                                              f"{position - a.gap:.1f} m of its {length:.1f} m "
                                              f"lane at {state.time:.1f} s, so the adversary "
                                              f"{a.gap:g} m from it would not be on that lane, "
                                              "where it is inserted")
        target = f"{lane_id.rsplit('_', 1)[0]}_{lane + a.lane_offset}"
        if not strict and not self._free(state, target, position):
            return False
        check_depart_speed(self.scenario, "adversary.speed", a.speed,
                           world.speed_limit(vid, lane + a.lane_offset),
                           f"lane {lane + a.lane_offset} of the taken-over vehicle's "
                           f"edge at {state.time:.1f} s")
        world.add_vehicle(self.adversary_id, world.route_ahead(vid), lane + a.lane_offset,
                          position, a.speed, VEHICLE_TYPE)
        return True

    def _arrive_beside(self, state: WorldState, requested: float, attempts: int) -> WorldState:
        """Record the start of an adversary that entered beside the victim; refuse or report
        a gap far from the requested one."""
        a = self.scenario.adversary
        speeds = state.speed[[state.index(self.victim_id), state.index(self.adversary_id)]]
        tolerance = START_GAP_TOLERANCE + abs(float(speeds[1] - speeds[0])) \
            * self.scenario.step_length
        self._record_start(state, requested, attempts)
        lane_gap = self._lane_gap(state)
        if lane_gap is None or abs(lane_gap - a.gap) > tolerance:
            apart = f"{lane_gap:.1f} m apart" if lane_gap is not None else "on different edges"
            moved = (f"victim and adversary entered {apart} instead of "
                     f"adversary.gap = {a.gap:g} m (SUMO delays a vehicle whose place is "
                     "taken, and the other drives on meanwhile; adversary.wait_for_gap waits "
                     "for a free gap)")
            if a.scripted:  # its first waypoint would be a jump through traffic
                raise self._fail("adversary.gap", f"{moved}; choose another gap, lane_offset "
                                                  "or victim.depart")
            self._event(state.time, moved)
        return state

    # -- an adversary of its own ---------------------------------------------------------

    def _own_depart(self) -> float:
        a = self.scenario.adversary
        depart = self.scenario.victim.depart if a.depart is None else a.depart
        if a.placement == "vehicle":
            depart = max(depart, _earliest(self.departures.adversary))
        return depart

    def _add_own_route_adversary_if_due(self) -> None:
        a = self.scenario.adversary
        if a is None or a.placement != "route" or self._adversary_added_at is not None:
            return
        if self.world.time >= self._own_depart() - self.scenario.step_length - 1e-9:
            self.world.add_vehicle(self.adversary_id, a.route, a.lane, a.depart_pos, a.speed,
                                   VEHICLE_TYPE)
            self._adversary_added_at = self.world.time

    def poll(self, state: WorldState) -> WorldState | None:
        """Bring in an adversary of its own once it is due; call every step.

        Returns:
            At the step it starts, the step's snapshot with it (the world then also
            focuses on it; ``adversary_start`` is set); else None.
        """
        a = self.scenario.adversary
        if a is None or self.adversary_start is not None or self._adversary_given_up:
            return None
        if a.placement == "relative":
            return state if self._started_beside() else None
        self._add_own_route_adversary_if_due()
        due = self._own_depart()
        if state.time >= due - 1e-9 and self.world.present(self.adversary_id):
            if a.placement == "vehicle" and self.adversary_id == self.victim_id:
                raise self._fail("adversary.vehicle", "is the victim")
            if not state.has(self.adversary_id):  # beyond the focus of the victim
                self.world.add_focus(self.adversary_id)
                state = self.world.snapshot()
            random = isinstance(self.departures.adversary, RandomDeparture)
            self._record_start(state, state.time if random else due, 1)
            if not a.scripted and a.lane_changes == "route":
                self.world.set_lane_change_mode(self.adversary_id, LANE_CHANGE_MODE_ROUTE_ONLY)
            return state
        later = self._later_of_its_random_flow()
        if later and self.world.present(self.adversary_id):
            later = []
        if state.time > self._adversary_deadline(due) or later:
            self._adversary_given_up = True
            what = "was not inserted" if a.placement == "route" else "was not in the network"
            when = f"when {later[-1]} of its flow departed" if later else \
                f"by {self._adversary_deadline(due):.1f} s (due at {due:.1f} s)"
            self._event(state.time, f"adversary {self.adversary_id!r} {what} {when}; the "
                                    "episode runs without it")
        return None

    def _adversary_deadline(self, due: float) -> float:
        """s after which an adversary of its own that is not in is given up: the end of its
        flow for a demand vehicle whose departure is random, else :data:`INSERTION_TIMEOUT`
        after ``due``."""
        departure = self.departures.adversary  # set for a taken-over adversary only
        return departure.end if isinstance(departure, RandomDeparture) \
            else due + INSERTION_TIMEOUT

    def _later_of_its_random_flow(self) -> list[str]:
        """The later vehicles of the flow of an adversary whose departure is random that
        departed at the last step (while it is not in the network: it will not come)."""
        if not isinstance(self.departures.adversary, RandomDeparture):
            return []
        return _later_of_flow(self.adversary_id, self.world.departed)

    def _started_beside(self) -> bool:
        """The adversary inserted beside the victim starts with the episode."""
        start, self._pending_beside = self._pending_beside, None
        if start is None:
            return False
        self.adversary_start = start
        if not self.scenario.adversary.scripted \
                and self.scenario.adversary.lane_changes == "route":
            self.world.set_lane_change_mode(self.adversary_id, LANE_CHANGE_MODE_ROUTE_ONLY)
        return True

    def _record_start(self, state: WorldState, requested: float, attempts: int
                      ) -> AdversaryStart:
        a = self.scenario.adversary
        me, it = state.index(self.victim_id), state.index(self.adversary_id)
        gap = None
        path = PathFrame(self.world.path_ahead(self.victim_id))
        (s_me, _), (s_it, d_it) = path.to_frame(state.xy[[me, it]])
        if abs(d_it) < BESIDE_PATH:
            gap = float(s_it - s_me)
        start = AdversaryStart(
            time=state.time, xy=state.xy[it].copy(), lane=state.lane_id[it], gap=gap,
            requested_gap=a.gap if a.placement == "relative" else None,
            waited=max(0.0, state.time - requested), attempts=attempts)
        if a.placement == "relative":
            self._pending_beside = start
        else:
            self.adversary_start = start
        return start


def _earliest(departure: float | RandomDeparture | None) -> float:
    """s: the earliest a demand vehicle can depart (0 when the scenario takes over none)."""
    if isinstance(departure, RandomDeparture):
        return departure.begin
    return departure or 0.0


def _later_of_flow(vehicle: str, departed: tuple[str, ...]) -> list[str]:
    """The vehicles of ``departed`` of the flow of ``vehicle`` (``<flow id>.<n>``) with a
    higher number, in the order given."""
    mine = flow_vehicle(vehicle)
    if mine is None:
        return []
    return [vid for vid, key in zip(departed, map(flow_vehicle, departed), strict=True)
            if key is not None and key[0] == mine[0] and key[1] > mine[1]]
