"""Outputs that a SUMO additional file writes itself: detectors, edge and lane data, timed
events. Redirected to nothing, so that a run writes no file into a scene's folder.

SUMO writes the ``file`` of a detector or a mean-data definition (and the ``dest`` of a
timed event) relative to the additional file that names it: SUMO's own
``tools/game/input_additional.add.xml`` made every run of its scenes write ``netstate.xml``
and ``tlsstate.xml`` into the installed package. :func:`rewrite_without_outputs` writes a
copy whose outputs go to the null device and whose other file references (a rerouter's or a
speed sign's definitions, an include) point at the original files.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path

from sim.sumo_tools import open_xml

OUTPUT_ATTRIBUTES = {
    **dict.fromkeys((
        "e1Detector", "inductionLoop", "instantInductionLoop", "e2Detector",
        "laneAreaDetector", "e3Detector", "entryExitDetector", "edgeData", "laneData",
        "edgeRelations", "tazRelations", "routeProbe", "vTypeProbe",
    ), "file"),
    "timedEvent": "dest",
    "calibrator": "output",
}
"""element -> the attribute naming the file it writes."""
INPUT_ATTRIBUTES = ("file", "href")
"""Attributes of other elements that name files SUMO reads, relative to the additional file."""


def _output(element: ET.Element) -> str | None:
    """The attribute through which ``element`` writes a file, None when it writes none (or
    only to the null device)."""
    attribute = OUTPUT_ATTRIBUTES.get(element.tag)
    if attribute is None or element.get(attribute) in (None, "", os.devnull):
        return None
    return attribute


def writes_outputs(path: Path) -> bool:
    """Whether the additional file ``path`` defines an output (a detector, mean data, ...)."""
    with open_xml(path) as source:
        return any(_output(element) for _, element in ET.iterparse(source))


def rewrite_without_outputs(source: Path, target: Path) -> None:
    """Write ``source`` to ``target`` with every output sent to the null device and every
    relative input file made absolute against ``source``'s folder."""
    with open_xml(source) as handle:
        tree = ET.parse(handle)
    folder = source.resolve().parent
    for element in tree.iter():
        output = _output(element)
        if output is not None:
            element.set(output, os.devnull)
            continue
        for attribute in INPUT_ATTRIBUTES:
            value = element.get(attribute)
            if value and not Path(value).is_absolute():
                element.set(attribute, str(folder / value))
    tree.write(target, encoding="UTF-8", xml_declaration=True)
