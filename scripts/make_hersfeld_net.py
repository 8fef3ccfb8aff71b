#!/usr/bin/env python3
"""Rebuild ``sumo_nets/hersfeld/`` from an OpenStreetMap extract of Bad Hersfeld.

A maintainer's tool, not run by the tests: it documents (and repeats) how the
shipped plain-XML net and its demand were made. Input: the OpenStreetMap
extract ``BadHersfeld/osm/osm_bbox.osm.xml.gz`` of the public repository
DLR-TS/sumo-scenarios (commit 629e34c; an Overpass export of 2021-10-27,
data (c) OpenStreetMap contributors, ODbL). Steps:

1. crop the extract to the town-centre box :data:`BOX` (the highway ways that
   touch it, clipped to it; turn restrictions among them kept);
2. import it with netconvert (:data:`OSM_OPTIONS`) and write netconvert's
   plain XML (nodes, edges, connections with the crossings, signal programs,
   types) into ``sumo_nets/hersfeld/``;
3. write the demand ``hersfeld.rou.xml`` (:func:`demand`) from a seeded
   generator: the ego and a flow of cars ahead of it on the ego's route, car
   flows between the district's fringe edges, and person flows between its
   sidewalks.

Usage: ``make_hersfeld_net.py OSM_FILE [--out DIR]`` (exit status 2 on bad input).
"""

from __future__ import annotations

import gzip
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import sumolib

from pedrisk_sumo import paths
from pedrisk_sumo.cli.common import Parser, UsageError, usage_error
from pedrisk_sumo.sumo.binaries import binary
from pedrisk_sumo.sumo.net import HERSFELD_NETCONVERT_OPTIONS, HERSFELD_SOURCES

PROG = "make_hersfeld_net.py"
#: (west, south, east, north) [degrees]: the south-west of Bad Hersfeld's
#: town-centre ring (Vitalisstrasse, Nachtigallenstrasse, Hainstrasse), about
#: 850 m x 800 m; chosen here: a 1 km route through seven signals.
BOX = (9.69735, 50.86349, 9.70954, 50.87061)

#: netconvert's OSM import: sidewalks on every road (so pedestrians keep off
#: the carriageway), crossings where sidewalks meet and where OpenStreetMap
#: maps one, OpenStreetMap's signals (joined where they control one junction),
#: fixed-time programs, cars' roads only (footpaths dropped: they would double
#: the net), no U-turns.
OSM_OPTIONS = (
    "--type-files",
    "{typemap}/osmNetconvert.typ.xml,{typemap}/osmNetconvertUrbanDe.typ.xml",
    "--sidewalks.guess",
    "--osm.crossings",
    "--crossings.guess",
    "--walkingareas",
    "--tls.guess-signals",
    "--tls.default-type",
    "static",
    "--junctions.join",
    "--geometry.remove",
    "--roundabouts.guess",
    "--keep-edges.by-vclass",
    "passenger",
    "--remove-edges.isolated",
    "--no-turnarounds",
    "--output.street-names",
    "--no-warnings",
)

#: The ego's route: south-west along Vitalisstrasse, left at its signal into
#: Gerwigstrasse, round the ring (Nachtigallenstrasse, Eichhofstrasse) and east
#: along Hainstrasse through five more signals; 911 m.
EGO_ROUTE = (
    "-266888337#4 -104709807#0 -244486738#1 -244486738#0 -34750450#1 -244486730 "
    "-104709800#4 -104709800#3 -244486735#3 -244486735#1 -244486735#0 -34750555#0 "
    "-244486732#0 -101371626#3 -101371626#0"
)
EGO_DEPART_S = 30.0  #: [s]; chosen here: the flow ahead has built its queues by then
SEED = 2024  #: the demand generator's seed
CAR_FLOWS = 16  #: car flows between fringe edges; chosen here: queues at the signals
CAR_PERIOD_S = 60.0  #: [s] per flow; with CAR_FLOWS, a car every 3.75 s into the district
LEADER_PERIOD_S = 12.0  #: [s]: the flow ahead of the ego on its own route
#: Person flows between sidewalks, persons per flow spread along its first
#: edge at t = 0, and one per flow every PERSON_PERIOD_S [s] afterwards: 120
#: persons at the start, 170 by the ego's arrival. Chosen here: with a crowd
#: of 500-1000 (3-4 times as many people per crossing) the proposed
#: controller's yield rule keeps the ego waiting at crossings for minutes (see
#: docs/attach.md), which is the controller's matter, not the example's.
PERSON_FLOWS = 40
PERSONS_AT_START = 3
PERSON_PERIOD_S = 120.0
MIN_WALK_M = 250.0  #: [m]; chosen here: walks that cross the district
DEMAND_END_S = 600.0  #: [s]: longer than any run of the example


def crop(source: Path, box: tuple[float, float, float, float]) -> ET.Element:
    """The highway ways of ``source`` inside ``box``, clipped to it."""
    opener = gzip.open if source.suffix == ".gz" else open
    with opener(source, "rb") as handle:
        root = ET.parse(handle).getroot()
    west, south, east, north = box
    nodes = {n.get("id"): n for n in root.iter("node")}

    def inside(ref: str) -> bool:
        n = nodes[ref]
        lat, lon = float(n.get("lat")), float(n.get("lon"))
        return west <= lon <= east and south <= lat <= north

    out = ET.Element("osm", version="0.6", generator="make_hersfeld_net.py")
    note = ET.SubElement(out, "note")
    note.text = (
        "The data included in this document is from www.openstreetmap.org. "
        "The data is made available under ODbL."
    )
    ways, used = [], set()
    for way in root.iter("way"):
        tags = list(way.iter("tag"))
        kinds = {t.get("k"): t.get("v") for t in tags}
        if "highway" not in kinds or kinds.get("area") == "yes":
            continue
        runs, run = [], []
        for ref in (nd.get("ref") for nd in way.iter("nd")):
            if inside(ref):
                run.append(ref)
            else:
                if len(run) > 1:
                    runs.append(run)
                run = []
        if len(run) > 1:
            runs.append(run)
        for k, run in enumerate(runs):  # a way that leaves the box and comes back: two ways
            part = ET.Element("way", id=way.get("id") if k == 0 else f"{way.get('id')}{k:02d}")
            for ref in run:
                ET.SubElement(part, "nd", ref=ref)
                used.add(ref)
            part.extend(tags)
            ways.append(part)
    for ref in sorted(used, key=int):
        node = nodes[ref]
        out.append(ET.Element("node", {k: node.get(k) for k in ("id", "lat", "lon")}))
        out[-1].extend(node.iter("tag"))
    out.extend(ways)
    kept = {w.get("id") for w in ways}
    for relation in root.iter("relation"):
        kinds = {t.get("k"): t.get("v") for t in relation.iter("tag")}
        members = list(relation.iter("member"))
        if kinds.get("type") == "restriction" and all(
            m.get("ref") in (kept if m.get("type") == "way" else used) for m in members
        ):
            out.append(relation)
    return out


def _strip_header(text: str) -> str:
    """netconvert's plain XML without its generated comment (local paths, a date)."""
    body = re.sub(r"<!-- generated on .*?-->\s*", "", text, count=1, flags=re.S)
    return body.replace(
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<?xml version="1.0" encoding="UTF-8"?>\n<!-- Bad Hersfeld, Germany: data (c) '
        "OpenStreetMap contributors, ODbL 1.0; converted by scripts/make_hersfeld_net.py "
        "(see README.md). -->",
        1,
    )


def convert(osm: ET.Element, out_dir: Path) -> Path:
    """netconvert the cropped extract; plain XML into ``out_dir``; returns the built net."""
    typemap = Path(binary("netconvert")).parents[1] / "data" / "typemap"
    with tempfile.TemporaryDirectory() as tmp:
        tmp_dir = Path(tmp)
        ET.ElementTree(osm).write(tmp_dir / "crop.osm.xml", encoding="utf-8", xml_declaration=True)
        options = [o.format(typemap=typemap) for o in OSM_OPTIONS]
        args = [binary("netconvert"), "--osm-files", str(tmp_dir / "crop.osm.xml"), *options]
        args += ["--plain-output-prefix", str(tmp_dir / "hersfeld"), "-o", str(tmp_dir / "x.xml")]
        done = subprocess.run(args, capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"netconvert failed: {done.stderr.strip()}")
        for name in HERSFELD_SOURCES:
            text = (tmp_dir / name).read_text(encoding="utf-8")
            (out_dir / name).write_text(_strip_header(text), encoding="utf-8")
        net = out_dir / "build.net.xml"
        args = [binary("netconvert")]
        for flag, name in zip(
            (
                "--node-files",
                "--edge-files",
                "--connection-files",
                "--tllogic-files",
                "--type-files",
            ),
            HERSFELD_SOURCES,
            strict=True,
        ):
            args += [flag, str(out_dir / name)]
        done = subprocess.run(
            [*args, *HERSFELD_NETCONVERT_OPTIONS, "-o", str(net)], capture_output=True, text=True
        )
        if done.returncode != 0:
            raise RuntimeError(f"netconvert failed: {done.stderr.strip()}")
    return net


def demand(net_file: Path, out: Path, seed: int = SEED) -> None:
    """Write the routes: ego, the flow ahead of it, car flows, person flows."""
    rng = np.random.default_rng(seed)
    net = sumolib.net.readNet(str(net_file))
    cars = [e for e in net.getEdges() if e.allows("passenger")]
    sources = [e for e in cars if not any(i.allows("passenger") for i in e.getIncoming())]
    sinks = [e for e in cars if not any(o.allows("passenger") for o in e.getOutgoing())]
    pairs = []
    while len(pairs) < CAR_FLOWS:
        a, b = sources[rng.integers(len(sources))], sinks[rng.integers(len(sinks))]
        path, _ = net.getShortestPath(a, b, vClass="passenger")
        if path and a.getToNode() != b.getFromNode() and (a.getID(), b.getID()) not in pairs:
            pairs.append((a.getID(), b.getID()))
    walks = [e for e in net.getEdges() if e.allows("pedestrian") and e.getLength() > 20.0]
    persons = []
    while len(persons) < PERSON_FLOWS:
        a, b = walks[rng.integers(len(walks))], walks[rng.integers(len(walks))]
        (ax, ay), (bx, by) = a.getShape()[0], b.getShape()[-1]
        if ((ax - bx) ** 2 + (ay - by) ** 2) ** 0.5 >= MIN_WALK_M:
            persons.append((a.getID(), b.getID()))
    timed = [  # (begin [s], line): SUMO reads route files in departure order
        (
            0.0,
            f'    <flow id="ahead" type="car" route="ego_route" begin="0" end="{DEMAND_END_S:g}" '
            f'period="{LEADER_PERIOD_S:g}" departLane="best"/>',
        ),
        (
            EGO_DEPART_S,
            f'    <vehicle id="ego" type="ego_type" route="ego_route" '
            f'depart="{EGO_DEPART_S:g}" departLane="best"/>',
        ),
    ]
    for k, (a, b) in enumerate(pairs):
        begin = round(float(rng.uniform(0, CAR_PERIOD_S)), 1)
        timed.append(
            (
                begin,
                f'    <flow id="cars{k}" type="car" from="{a}" to="{b}" begin="{begin:g}" '
                f'end="{DEMAND_END_S:g}" period="{CAR_PERIOD_S:g}" departLane="best"/>',
            )
        )
    for k, (a, b) in enumerate(persons):
        walk = f'<walk from="{a}" to="{b}"/>'
        timed.append(
            (
                0.0,
                f'    <personFlow id="start{k}" type="walker" begin="0" end="1" '
                f'number="{PERSONS_AT_START}" departPos="random">{walk}</personFlow>',
            )
        )
        begin = round(float(rng.uniform(1, PERSON_PERIOD_S)), 1)
        timed.append(
            (
                begin,
                f'    <personFlow id="walk{k}" type="walker" begin="{begin:g}" '
                f'end="{DEMAND_END_S:g}" period="{PERSON_PERIOD_S:g}">{walk}</personFlow>',
            )
        )
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<!-- The city example's demand (written by scripts/make_hersfeld_net.py, seed "
        f"{seed}): the ego, a flow of cars ahead of it on its route, {CAR_FLOWS} car flows "
        f"between the district's fringe edges and {PERSON_FLOWS} person flows between its "
        "sidewalks (persons spread along their first edge at t = 0, then one per flow every "
        f"{PERSON_PERIOD_S:g} s). -->",
        "<routes>",
        '    <vType id="ego_type" vClass="passenger" length="4.5" width="1.8" sigma="0"/>',
        '    <vType id="car" vClass="passenger"/>',
        '    <vType id="walker" vClass="pedestrian" width="0.5" length="0.3"/>',
        f'    <route id="ego_route" edges="{EGO_ROUTE}"/>',
        *(line for _, line in sorted(timed, key=lambda t: t[0])),
        "</routes>",
    ]
    out.write_text("\n".join(lines) + "\n", encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    p = Parser(prog=PROG, description=__doc__.splitlines()[0])
    p.add_argument(
        "osm", type=Path, help="osm_bbox.osm.xml(.gz) of DLR-TS/sumo-scenarios/BadHersfeld"
    )
    p.add_argument("--out", type=Path, default=paths.nets_dir() / "hersfeld")
    try:
        args = p.parse_args(argv)
        if not args.osm.is_file():
            raise UsageError(f"{args.osm}: no such file")
    except UsageError as exc:
        return usage_error(PROG, exc)
    args.out.mkdir(parents=True, exist_ok=True)
    net = convert(crop(args.osm, BOX), args.out)
    demand(net, args.out / "hersfeld.rou.xml")
    net.unlink()
    print(f"wrote {', '.join(HERSFELD_SOURCES)} and hersfeld.rou.xml into {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
