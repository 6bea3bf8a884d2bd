"""Fuzzing the scenario reader: every bad input gives ScenarioError, never a deep traceback.

Three generators feed :func:`load_scenario` (with and without the network): raw bytes, random
element trees built from the format's vocabulary (so many inputs get deep into validation), and
random edits of the bundled route files. A file the reader accepts must also give a route
geometry (or our ``NetworkError``). Set ``DEFIX_FUZZ_EXAMPLES`` to fuzz longer than the default.
"""

# ruff: noqa: E501 - the tables of bad inputs read better one case per line

from __future__ import annotations

import os
import re
import tempfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from defix_sumo.resources import project_root
from defix_sumo.sim.network import NetworkError, NetworkMap
from defix_sumo.sim.scenario_file import ScenarioError, load_scenario
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS

ROOT = project_root()

EXAMPLES = int(os.environ.get("DEFIX_FUZZ_EXAMPLES", "120"))
FUZZ = settings(
    max_examples=EXAMPLES,
    deadline=None,
    database=None,
    derandomize="DEFIX_FUZZ_EXAMPLES" not in os.environ,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)

BUNDLED = [
    ROOT / "routes" / "short" / "short_00.rou.xml",
    ROOT / "routes" / "long" / "long_00.rou.xml",
]


def check(data: bytes, network: NetworkMap | None) -> str:
    """Feed ``data`` to the reader; return the outcome or fail on a foreign exception."""
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "fuzz.rou.xml"
        path.write_bytes(data)
        try:
            scenario = load_scenario(path, network)
        except ScenarioError as exc:
            assert str(path) in str(exc)  # every error names the file
            return "rejected"
        if network is not None:
            try:
                network.route_geometry(scenario.ego.edges, scenario.ego.depart_lane)
            except NetworkError:
                return "accepted, unusable route (NetworkError)"
        return "accepted"


# ------------------------------------------------------------------------------ generators

EDGES = [
    "c3r0_c2r0",
    "c2r0_c2r1",
    "c2r1_c3r1",
    "c3r1_c3r0",
    "c2r1_c2r0",
    "c1r3_c1r4",
    ":c2r0_0",
    "nope",
    "",
]
NUMBERS = st.one_of(
    st.sampled_from(
        ["0", "10", "80.0", "-1", "1e999", "nan", "-inf", "", "abc", "base", " 3", "0x1"]
    ),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-3, 400).map(str),
)
TEXT = st.text(max_size=8)
PARAM_KEYS = ["defix.role", "defix.kind", "defix.route_id", "defix.junction", "defix.cross_edge",
              "defix.trigger_m", "defix.speed_mps", "defix.length_m", "defix.cross_pos_m",
              "defix.decel_mps2", "defix.bogus", "other", ""]  # fmt: skip
PARAM_VALUES = st.one_of(
    st.sampled_from(["ego", *SCENARIO_KINDS, "nope", "c2r0", "c3r1", *EDGES]), NUMBERS, TEXT
)
edges_value = st.lists(st.sampled_from(EDGES), max_size=4).map(" ".join)


def _el(tag: str, attrs: dict[str, str], children: list[str]) -> str:
    a = "".join(f" {k}={quoteattr(v)}" for k, v in attrs.items())
    return f"<{tag}{a}>{''.join(children)}</{tag}>" if children else f"<{tag}{a}/>"


param = st.builds(
    lambda k, v: _el("param", {"key": k, "value": v}, []), st.sampled_from(PARAM_KEYS), PARAM_VALUES
)
route_child = st.builds(lambda e: _el("route", {"edges": e}, []), edges_value)
walk_child = st.builds(lambda e: _el("walk", {"edges": e}, []), edges_value)
actor_attrs = st.fixed_dictionaries(
    {},
    optional={
        "id": st.sampled_from(["ego", "a", "b", "", "stuck_vehicle_0"]),
        "type": st.sampled_from(["ego_car", "adversary_car", "t1", ""]),
        "departPos": NUMBERS,
        "departLane": NUMBERS,
        "route": st.sampled_from(["r1", "nope", ""]),
        "depart": NUMBERS,
    },
)
actor = st.builds(
    _el,
    st.sampled_from(["vehicle", "person", "flow", "trip", "personFlow"]),
    actor_attrs,
    st.lists(st.one_of(param, route_child, walk_child), max_size=5),
)
vtype = st.builds(
    lambda i, attrs: _el("vType", {"id": i, **attrs}, []),
    st.sampled_from(["ego_car", "adversary_car", "t1", ""]),
    st.fixed_dictionaries({}, optional={"length": NUMBERS, "width": NUMBERS, "vClass": TEXT}),
)
named_route = st.builds(
    lambda i, e: _el("route", {"id": i, "edges": e}, []), st.sampled_from(["r1", ""]), edges_value
)
VALID_EGO = (
    '<vType id="ego_car"/><vType id="adversary_car"/>'
    '<vehicle id="ego" type="ego_car" departPos="10" departLane="1">'
    '<route edges="c3r0_c2r0 c2r0_c2r1"/><param key="defix.role" value="ego"/></vehicle>'
)
near_valid_actor = st.builds(
    lambda kind, pos, lane, params: _el(
        "person" if kind == "jaywalker" else "vehicle",
        {"id": "adv", "type": "adversary_car", "departPos": pos, "departLane": lane},
        ['<route edges="c2r0_c2r1"/>' if kind != "jaywalker" else '<walk edges="c2r0_c2r1 c2r1_c2r0"/>',
         _el("param", {"key": "defix.kind", "value": kind}, []), *params],
    ),
    st.sampled_from(sorted(SCENARIO_KINDS)),
    NUMBERS,
    NUMBERS,
    st.lists(param, max_size=3),
)  # fmt: skip
document = st.builds(
    lambda root, with_ego, items, junk: (
        f"<{root}>{VALID_EGO if with_ego else ''}{''.join(items)}{junk}</{root}>"
    ),
    st.sampled_from(["routes"] * 9 + ["additional"]),
    st.booleans(),
    st.lists(st.one_of(actor, near_valid_actor, near_valid_actor, vtype, named_route), max_size=5),
    st.sampled_from([""] * 8 + ["<junk/>", "<param/>"]),
)


@FUZZ
@given(data=st.binary(max_size=400))
def test_fuzz_raw_bytes(data: bytes, town: NetworkMap) -> None:
    check(data, None)
    check(data, town)


@FUZZ
@given(doc=document)
def test_fuzz_element_trees(doc: str, town: NetworkMap) -> None:
    check(doc.encode(), None)
    check(doc.encode(), town)


_ATTR = re.compile(rb'="([^"]*)"')


@FUZZ
@given(
    which=st.sampled_from(BUNDLED),
    edits=st.lists(
        st.tuples(st.sampled_from(["value", "cut", "delete", "dup"]), st.integers(0, 10**6),
                  st.integers(0, 200), st.one_of(NUMBERS, st.sampled_from(EDGES), TEXT)),
        min_size=1, max_size=3,
    ),
)  # fmt: skip
def test_fuzz_edits_of_bundled_routes(
    which: Path, edits: list[tuple[str, int, int, str]], town: NetworkMap
) -> None:
    data = which.read_bytes()
    for op, pos, span, token in edits:
        if op == "value":
            values = list(_ATTR.finditer(data))
            if not values:
                continue
            m = values[pos % len(values)]
            data = data[: m.start(1)] + token.encode("utf-8", "replace") + data[m.end(1) :]
        else:
            i = pos % max(len(data), 1)
            if op == "cut":
                data = data[:i]
            elif op == "delete":
                data = data[:i] + data[i + span :]
            else:
                data = data[:i] + data[i : i + span] + data[i:]
    check(data, town)


# ------------------------------------------------------------------------------ named bad inputs

SHORT = (ROOT / "routes" / "short" / "short_00.rou.xml").read_text()
STUCK0 = (
    '<vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="80.0" departLane="1">'
)


@pytest.mark.parametrize(
    ("name", "text", "expected"),
    [
        ("empty file", "", "well-formed XML"),
        ("not XML", "hello", "well-formed XML"),
        ("UTF-16 bytes", SHORT.encode("utf-16").decode("latin-1"), "well-formed XML"),
        ("unclosed element", SHORT[:-12], "well-formed XML"),
        ("wrong root", "<additional/>", "a <routes> root element"),
        ("no ego", SHORT.replace('value="ego"', 'value="driver"'), "exactly one <vehicle>"),
        ("two egos", SHORT.replace(STUCK0, STUCK0 + '<param key="defix.role" value="ego"/>'), "exactly one"),
        ("ego as a trip", "<routes><trip id='e'><param key='defix.role' value='ego'/></trip></routes>", "the ego to be a <vehicle>"),
        ("ego without edges", SHORT.replace('edges="c3r0_c2r0 c2r0_c2r1 c2r1_c3r1 c3r1_c3r0"', 'edges=""'), "at least one edge"),
        ("unknown ego edge", SHORT.replace("c3r0_c2r0 c2r0", "c9r9_c2r0 c2r0"), "'c9r9_c2r0' does not"),
        ("internal edge", SHORT.replace("c3r0_c2r0 c2r0", ":c2r0_0 c2r0"), "':c2r0_0' does not"),
        ("disconnected ego route", SHORT.replace("c2r0_c2r1 c2r1_c3r1", "c2r1_c3r1 c2r0_c2r1"), "a connected route"),
        ("departPos nan", SHORT.replace('departPos="10.0"', 'departPos="nan"'), "a finite number"),
        ("departPos text", SHORT.replace('departPos="10.0"', 'departPos="ten"'), "a number, got 'ten'"),
        ("departPos past the edge", SHORT.replace('departPos="10.0"', 'departPos="999"'), "departPos within [0, 165.0]"),
        ("unknown kind", SHORT.replace('value="stuck_vehicle"', 'value="flying_car"', 1), "defix.kind one of"),
        ("kind on the wrong element", SHORT.replace('value="stuck_vehicle"', 'value="jaywalker"', 1), "a <person> element"),
        ("unknown param", SHORT.replace('<param key="defix.kind" value="stuck_vehicle"/>', '<param key="defix.kind" value="stuck_vehicle"/><param key="defix.speed" value="3"/>', 1), "params of kind 'stuck_vehicle'"),
        ("param not a number", SHORT.replace('value="stuck_vehicle"/>', 'value="static_obstacle"/><param key="defix.length_m" value="big"/>', 1), "param defix.length_m: a number"),
        ("param below minimum", SHORT.replace('value="stuck_vehicle"/>', 'value="static_obstacle"/><param key="defix.length_m" value="0"/>', 1), ">= 0.1"),
        ("missing required param", SHORT.replace('value="stuck_vehicle"/>', 'value="red_light_runner"/>', 1), 'a <param key="defix.junction">'),
        ("unknown junction", SHORT.replace('value="stuck_vehicle"/>', 'value="red_light_runner"/><param key="defix.junction" value="nowhere"/>', 1), "naming a network junction"),
        ("actor off the ego route", SHORT.replace('<route edges="c2r0_c2r1"/>', '<route edges="c1r3_c1r4"/>'), "an edge of the ego route"),
        ("undefined route ref", SHORT.replace('<route edges="c2r0_c2r1"/>', "", 1).replace('id="stuck_vehicle_0"', 'id="stuck_vehicle_0" route="r9"'), 'route="r9" to name a <route>'),
        ("actor without id", SHORT.replace('id="stuck_vehicle_0" ', ""), "an id attribute"),
        ("duplicate id", SHORT.replace('id="stuck_vehicle_1"', 'id="stuck_vehicle_0"'), "a unique id"),
        ("actor vType missing", SHORT.replace('type="adversary_car"', 'type="tank"', 1), 'type="tank" to name a <vType>'),
        ("foreign element", SHORT.replace("</routes>", "<additional/></routes>"), "one of <vType>, <route>"),
    ],
)  # fmt: skip
def test_named_bad_inputs(
    name: str, text: str, expected: str, tmp_path: Path, town: NetworkMap
) -> None:
    path = tmp_path / "bad.rou.xml"
    path.write_text(text)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path, town)
    assert expected in str(info.value), f"{name}: {info.value}"
    assert str(path) in str(info.value)


def test_xml_entities_are_not_a_way_in(tmp_path: Path) -> None:
    path = tmp_path / "x.rou.xml"
    path.write_text(
        '<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a SYSTEM "file:///etc/passwd">]><routes>&a;</routes>'
    )
    with pytest.raises(ScenarioError, match="exactly one"):
        load_scenario(path)


def test_unreadable_path(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="a readable route file"):
        load_scenario(tmp_path / "missing.rou.xml")
    with pytest.raises(ScenarioError, match="a readable route file"):
        load_scenario(tmp_path)  # a directory


# ------------------------------------------------------------------------------ reader bugs fixed
# Regression tests of bugs this suite found: bad ego vType sizes and impossible departLanes.


@pytest.mark.parametrize("length", ["abc", "-3", "0", "inf"])
def test_bad_ego_vtype_length_is_a_scenario_error(
    length: str, tmp_path: Path, town: NetworkMap
) -> None:
    # regression: "abc" gave a bare ValueError from float(); "-3"/"0" were accepted, then SUMO
    # refused to start; "inf" was accepted and run with an infinite ego
    path = tmp_path / "v.rou.xml"
    path.write_text(
        SHORT.replace(
            'id="ego_car" vClass="passenger" length="4.6"',
            f'id="ego_car" vClass="passenger" length="{length}"',
        )
    )
    with pytest.raises(ScenarioError):
        load_scenario(path, town)


@pytest.mark.parametrize("who", ["ego", "actor"])
def test_departlane_beyond_the_edge_is_a_scenario_error(
    who: str, tmp_path: Path, town: NetworkMap
) -> None:
    # regression: these were accepted; the ego's made libsumo raise in World.start, and the
    # actor silently never spawned
    path = tmp_path / "l.rou.xml"
    old = 'departPos="10.0" departLane="1"' if who == "ego" else 'departPos="80.0" departLane="1"'
    path.write_text(SHORT.replace(old, old.replace('departLane="1"', 'departLane="7"'), 1))
    with pytest.raises(ScenarioError):
        load_scenario(path, town)
