"""Which agents can touch: the network's topology decides, not its drawing.

Roads drawn across each other need not meet. A bridge or a tunnel (a motorway over a city
street: SUMO's A10 interchange near Berlin, whose network has no heights) crosses without
a junction, and SUMO lets the vehicles of the two roads pass through each other's drawn
boxes. Seen in 2-D, a car on the street below is a leader on the victim's motorway lane
and a collision, neither real. Two agents can touch only where their lanes' reaches share
a junction (:meth:`sim.lane_graph.LaneGraph.can_meet`: the same edge, consecutive edges,
edges into one junction, within 80 m on); an agent off every lane, or on a lane the graph
does not know, may meet anyone.
"""

from __future__ import annotations

import numpy as np

from sim.lane_graph import LaneGraph
from sim.state import WorldState


def may_meet(world: WorldState, graph: LaneGraph | None, row: int, rows: np.ndarray
             ) -> np.ndarray:
    """``(K,)`` bool: whether the agent of world row ``row`` may touch each of world ``rows``
    ``(K,)`` (all True without a graph)."""
    rows = np.asarray(rows, dtype=int)
    if graph is None or not len(rows):
        return np.ones(len(rows), dtype=bool)
    lane = world.lane_id[row]
    if not lane:
        return np.ones(len(rows), dtype=bool)
    lanes = world.lane_id
    return np.fromiter((not lanes[i] or graph.can_meet(lane, lanes[i]) for i in rows.tolist()),
                       dtype=bool, count=len(rows))
