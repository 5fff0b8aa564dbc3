"""Additional files that write outputs of their own get copies that write nothing."""

from __future__ import annotations

import gzip
import os
import xml.etree.ElementTree as ET
from pathlib import Path

from sim.additional_outputs import rewrite_without_outputs, writes_outputs
from sim.sumo_inputs import without_outputs

WITH_OUTPUTS = """<additional>
    <vType id="slow" maxSpeed="5"/>
    <timedEvent type="SaveTLSSwitchStates" dest="tlsstate.xml"/>
    <edgeData id="dump" file="netstate.xml" excludeEmpty="true"/>
    <inductionLoop id="d" lane="a_0" pos="10" period="60" file="out/e1.xml"/>
    <calibrator id="c" edge="a" pos="0" output="calib.xml"/>
    <rerouter id="r" edges="a" file="rerouter_defs.xml"/>
    <include href="more.add.xml"/>
</additional>
"""


def test_outputs_go_nowhere_and_inputs_keep_their_files(tmp_path: Path) -> None:
    source = tmp_path / "scene" / "detectors.add.xml"
    source.parent.mkdir()
    source.write_text(WITH_OUTPUTS)
    assert writes_outputs(source)
    target = tmp_path / "copy.add.xml"
    rewrite_without_outputs(source, target)
    root = ET.parse(target).getroot()
    by_tag = {element.tag: element for element in root}
    for tag, attribute in (("timedEvent", "dest"), ("edgeData", "file"),
                           ("inductionLoop", "file"), ("calibrator", "output")):
        assert by_tag[tag].get(attribute) == os.devnull
    assert by_tag["rerouter"].get("file") == str(source.parent.resolve() / "rerouter_defs.xml")
    assert by_tag["include"].get("href") == str(source.parent.resolve() / "more.add.xml")
    assert by_tag["vType"].attrib == {"id": "slow", "maxSpeed": "5"}
    assert not writes_outputs(target)


def test_only_files_with_outputs_are_copied(tmp_path: Path, sumo_cache: Path) -> None:
    quiet = tmp_path / "types.add.xml"
    quiet.write_text('<additional><vType id="a"/><calibrator id="c" edge="e" pos="0"/>'
                     "</additional>")
    assert not writes_outputs(quiet)  # a calibrator without output writes nothing
    assert without_outputs(quiet) == quiet
    loud = tmp_path / "loud.add.xml.gz"
    with gzip.open(loud, "wt") as handle:
        handle.write(WITH_OUTPUTS)
    copy = without_outputs(loud)
    assert copy.name == "loud.add.xml" and sumo_cache in copy.parents
    assert not writes_outputs(copy)
    assert without_outputs(loud) == copy  # cached
