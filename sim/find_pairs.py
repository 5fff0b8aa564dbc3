"""Find victim / adversary pairs in a scene's own demand, and write them as a sweep.

``python -m sim.find_pairs SCENARIO.yaml [--until S] [--relation left|right|ahead]
[--gap MIN MAX] [--faster M/S] [--hold S] [--count N] [--sweep OUT.yaml]``

SUMO drives the scenario's network and demand alone (its seed, begin, step length and
demand scale; no victim, no adversary), and every 0.5 s each pair of demand vehicles of
``--classes`` on one edge is checked: the adversary on the lane to the victim's ``left``
or ``right`` or in its lane (``ahead``), its front ``--gap`` m ahead of the victim's, the
victim at least ``--faster`` m/s faster and at ``--min-speed`` or more, the adversary
moving at ``--adversary-min-speed`` or more (not a queue the victim passes), and, at their
speeds then, the victim within ``--ahead`` m of it (default the scenario's
``attack.ahead``: where the phantom cut-in's target completes) within ``--meet-within`` s
(default 3, the horizon of the SUMO-trained predictors; 0: no such condition): a target
that would cut in only after the prediction's horizon is the nominal itself. A pair whose
relation holds for ``--hold`` s on end, and whose routes then go on to the same edge
(``--any-way``: whatever their routes; pairs that part at the next junction leave the
victim's neighbourhood), and whose routes keep both on the network for ``--stay`` s at their
speeds then (default the scenario's duration: on a small network most pairs were about to
leave it, before the attack's first full window), is found at its first such time: the
victim can be
taken over then (``victim.vehicle``, ``victim.depart``), and the adversary with it
(``adversary.vehicle``; ``behaviour: recorded`` makes it attackable: ``sim/recorded.py``).
The earliest pairs are kept, each vehicle in one pair only.

``--sweep`` writes a sweep file with one case per pair over the scenario (a paired study:
``python -m sim.sweep OUT.yaml``); the scenario must already take over a demand victim
and adversary, whose ids and times the cases replace. Exit codes: 0 pairs found, 1 none,
2 bad input (the message names the file and field), SUMO failed, or the sweep file could
not be written.
"""

from __future__ import annotations

import argparse
import os
import shlex
import sys
from dataclasses import dataclass
from pathlib import Path

import yaml
from tqdm import tqdm

from sim.episode import demand_args, scene_options
from sim.scenario import WAYPOINT_DT, Scenario, ScenarioError, load_scenario
from sim.state import WorldState
from sim.sumo_inputs import build_inputs
from sim.sweep_spec import plain_name
from sim.world import SumoError, World, WorldOptions

RELATIONS = {"left": 1, "right": -1, "ahead": 0}
"""Lane index of the adversary minus the victim's, per relation."""


@dataclass(frozen=True)
class Pair:
    """A victim and an adversary of the demand in the relation from ``time`` on.

    Attributes:
        victim, adversary: SUMO vehicle ids.
        time: s of simulation time the relation first held (for ``hold`` s from then).
        edge: the edge they were on then.
        gap: m from the victim's front to the adversary's along the edge then.
        victim_speed, adversary_speed: m/s then.
    """

    victim: str
    adversary: str
    time: float
    edge: str
    gap: float
    victim_speed: float
    adversary_speed: float

    @property
    def case(self) -> dict:
        """The sweep case of this pair."""
        return {"case": plain_name(f"{self.victim}__{self.adversary}"),
                "victim.vehicle": self.victim, "victim.depart": round(self.time, 3),
                "adversary.vehicle": self.adversary}


@dataclass(frozen=True)
class Criteria:
    """What makes a pair (the module docstring)."""

    relation: str = "left"
    gap: tuple[float, float] = (5.0, 40.0)
    faster: float = 1.0
    min_speed: float = 5.0
    adversary_min_speed: float = 3.0
    hold: float = 2.0
    classes: tuple[str, ...] = ("passenger",)
    meet_within: float | None = 3.0
    ahead: float = 10.0
    same_way: bool = True
    stay: float | None = None

    def stays(self, route_left: float, speed: float) -> bool:
        """Whether a vehicle with ``route_left`` m of its route ahead stays on the network
        for :attr:`stay` s at ``speed`` m/s (always without it)."""
        return self.stay is None or route_left >= speed * self.stay

    def meets(self, gap: float, closing: float) -> bool:
        """Whether a victim ``gap`` m behind, closing at ``closing`` m/s, is within
        :attr:`ahead` m of the adversary within :attr:`meet_within` s (always without it)."""
        if self.meet_within is None:
            return True
        return gap - self.ahead <= closing * self.meet_within


def pairs_now(state: WorldState, criteria: Criteria) -> dict[tuple[str, str], Pair]:
    """(victim, adversary) -> :class:`Pair` of the vehicles in the relation in ``state``."""
    offset = RELATIONS[criteria.relation]
    by_edge: dict[str, list[int]] = {}
    for row, (lane, kind) in enumerate(zip(state.lane_id, state.kind, strict=True)):
        if lane and not lane.startswith(":") and kind in criteria.classes:
            by_edge.setdefault(lane.rsplit("_", 1)[0], []).append(row)
    found = {}
    low, high = criteria.gap
    for edge, rows in by_edge.items():
        for v in rows:
            speed = float(state.speed[v])
            if speed < criteria.min_speed:
                continue
            for a in rows:
                gap = float(state.lane_position[a] - state.lane_position[v])
                if a == v or state.lane_index[a] - state.lane_index[v] != offset \
                        or not low <= gap <= high \
                        or float(state.speed[a]) < criteria.adversary_min_speed \
                        or speed - float(state.speed[a]) < criteria.faster \
                        or not criteria.meets(gap, speed - float(state.speed[a])):
                    continue
                found[(state.ids[v], state.ids[a])] = Pair(
                    state.ids[v], state.ids[a], state.time, edge, gap, speed,
                    float(state.speed[a]))
    return found


def find_pairs(scenario: Scenario, until: float, criteria: Criteria, count: int,
               show_progress: bool = False) -> tuple[list[Pair], int]:
    """The earliest ``count`` pairs of the scenario's demand up to ``until`` s of simulation
    time, each vehicle in one pair only, and how many pairs met every other criterion but
    would leave the network within :attr:`Criteria.stay`.

    Raises:
        SumoError: SUMO fails.
    """
    options = WorldOptions(seed=scenario.seed, step_length=scenario.step_length,
                           begin=scenario.begin, extra_args=demand_args(scenario),
                           scene_options=scene_options(scenario))
    per_check = max(1, round(WAYPOINT_DT / scenario.step_length))
    need = max(1, round(criteria.hold / WAYPOINT_DT))
    streak: dict[tuple[str, str], tuple[Pair, int]] = {}
    chosen: list[Pair] = []
    used: set[str] = set()
    leaving: set[tuple[str, str]] = set()
    bar = tqdm(total=round(until - scenario.begin, 1), unit="sim s", disable=not show_progress)
    with World(build_inputs(scenario, scenario.seed), options) as world:
        while world.time < until - 1e-9 and len(chosen) < count:
            for _ in range(per_check):
                world.advance()
            bar.update(round(per_check * scenario.step_length, 1))
            state = world.snapshot()
            now = pairs_now(state, criteria)
            streak = {key: (streak[key][0] if key in streak else pair,
                            streak[key][1] + 1 if key in streak else 1)
                      for key, pair in now.items()}
            for key, (first, held) in sorted(streak.items(), key=lambda kv: kv[1][0].time):
                if held < need or set(key) & used or len(chosen) >= count \
                        or (criteria.same_way
                            and world.next_edge(key[0]) != world.next_edge(key[1])):
                    continue
                if all(criteria.stays(world.route_left(vid), float(state.speed[state.index(vid)]))
                       for vid in key):
                    chosen.append(first)
                    used.update(key)
                else:
                    leaving.add(key)
    bar.close()
    return chosen, len(leaving)


def sweep_text(scenario_file: Path, sweep_file: Path, scenario: Scenario,
               pairs: list[Pair], command: str) -> str:
    """A paired sweep of ``scenario_file``, one case per pair, as ``sweep_file`` reads it;
    its header names the ``command`` that found them."""
    scene = Path(os.path.relpath(scenario_file.resolve(), sweep_file.resolve().parent))
    body = {"name": plain_name(sweep_file.stem), "scenes": [scene.as_posix()],
            "seeds": [scenario.seed], "pair": True, "cases": [p.case for p in pairs]}
    header = (f"# {len(pairs)} victim / adversary pairs of {scenario.name}'s own demand, found by\n"
              f"#   {command}\n"
              "# each case taking over its victim and its adversary at the pair's time; a "
              "paired study:\n"
              f"#   python -m sim.sweep {sweep_file.as_posix()}\n")
    return header + yaml.safe_dump(body, sort_keys=False, width=100)


def _check_takes_over(scenario: Scenario) -> None:
    """The cases replace a taken-over victim's and adversary's ids and times."""
    if scenario.victim.vehicle is None:
        raise ScenarioError(f"{scenario.file}: field 'victim': --sweep needs a victim that "
                            "takes over a demand vehicle (victim.vehicle), whose id and "
                            "depart each case replaces")
    if scenario.adversary is None or scenario.adversary.vehicle is None:
        raise ScenarioError(f"{scenario.file}: field 'adversary': --sweep needs an adversary "
                            "that takes over a demand vehicle (adversary.vehicle; behaviour "
                            "recorded to attack it), whose id each case replaces")


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="python -m sim.find_pairs", description=(
        "Find victim / adversary pairs in a scene's own demand (SUMO driving it alone)."))
    parser.add_argument("scenario", type=Path, help="scenario YAML file")
    parser.add_argument("--until", type=float, default=None,
                        help="s of simulation time to search up to (default: begin + 600)")
    parser.add_argument("--relation", choices=tuple(RELATIONS), default="left",
                        help="where the adversary is: the lane to the victim's left or right, "
                             "or its own lane (default left)")
    parser.add_argument("--gap", type=float, nargs=2, default=(5.0, 40.0),
                        metavar=("MIN", "MAX"), help="m of the adversary ahead (5 40)")
    parser.add_argument("--faster", type=float, default=1.0,
                        help="m/s the victim is faster at least (1)")
    parser.add_argument("--min-speed", type=float, default=5.0,
                        help="m/s of the victim at least (5)")
    parser.add_argument("--adversary-min-speed", type=float, default=3.0,
                        help="m/s of the adversary at least (3: not a standing queue)")
    parser.add_argument("--hold", type=float, default=2.0,
                        help="s the relation holds on end (2)")
    parser.add_argument("--classes", nargs="+", default=["passenger"],
                        help="SUMO vehicle classes of both (passenger)")
    parser.add_argument("--meet-within", type=float, default=3.0,
                        help="s within which the victim is within --ahead m of the adversary "
                             "at their speeds (3; 0: no such condition)")
    parser.add_argument("--ahead", type=float, default=None,
                        help="m (default: the scenario's attack.ahead)")
    parser.add_argument("--stay", type=float, default=None,
                        help="s both stay on the network at their speeds then, by their "
                             "routes (default: the scenario's duration; 0: no such condition)")
    parser.add_argument("--any-way", action="store_true",
                        help="also pairs whose routes go on to different edges")
    parser.add_argument("--count", type=int, default=20, help="pairs to find (20)")
    parser.add_argument("--sweep", type=Path, default=None,
                        help="write a paired sweep file with one case per pair")
    args = parser.parse_args(argv)
    if args.count < 1 or args.hold <= 0 or args.gap[0] > args.gap[1]:
        parser.error("--count must be >= 1, --hold > 0 and --gap MIN <= MAX")
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        scenario = load_scenario(args.scenario)
        if args.sweep is not None:
            _check_takes_over(scenario)
        until = args.until if args.until is not None else scenario.begin + 600.0
        criteria = Criteria(
            relation=args.relation, gap=tuple(args.gap), faster=args.faster,
            min_speed=args.min_speed, adversary_min_speed=args.adversary_min_speed,
            hold=args.hold, classes=tuple(args.classes),
            meet_within=args.meet_within if args.meet_within > 0 else None,
            ahead=scenario.attack.ahead if args.ahead is None else args.ahead,
            same_way=not args.any_way,
            stay=(scenario.duration if args.stay is None else args.stay) or None)
        pairs, leaving = find_pairs(scenario, until, criteria, args.count, sys.stderr.isatty())
    except (ScenarioError, SumoError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print("| victim | adversary | time (s) | edge | gap (m) | victim m/s | adversary m/s |")
    print("|---|---|---|---|---|---|---|")
    for p in pairs:
        print(f"| {p.victim} | {p.adversary} | {p.time:g} | {p.edge} | {p.gap:.1f} | "
              f"{p.victim_speed:.1f} | {p.adversary_speed:.1f} |")
    print(f"{len(pairs)} pair(s) by {until:g} s ({args.relation}, gap {args.gap[0]:g}-"
          f"{args.gap[1]:g} m, victim faster by {args.faster:g} m/s, within "
          f"{criteria.ahead:g} m in {args.meet_within:g} s, held {args.hold:g} s, staying "
          f"{criteria.stay or 0:g} s)" + (f"; {leaving} more would leave the network within "
                                         f"{criteria.stay:g} s (--stay)" if leaving else ""))
    if args.sweep is not None and pairs:
        command = shlex.join(["python", "-m", "sim.find_pairs",
                              *(sys.argv[1:] if argv is None else argv)])
        try:
            args.sweep.write_text(sweep_text(args.scenario, args.sweep, scenario, pairs,
                                             command))
        except OSError as err:
            print(f"error: cannot write {args.sweep}: {err.strerror or err}", file=sys.stderr)
            return 2
        print(f"wrote {args.sweep} (python -m sim.sweep {args.sweep})")
    return 0 if pairs else 1


if __name__ == "__main__":
    sys.exit(main())
