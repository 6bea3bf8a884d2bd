"""Bad scenario files stop with a ScenarioError naming file, element and expectation."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest
import sim_kit as kit

from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import ScenarioError, load_scenario

EGO = kit.ego_xml(f"{kit.ARTERIAL} c1r2_c2r2")
STUCK = kit.stuck_xml("stuck", kit.ARTERIAL, 60.0)
RUNNER_EDGES = "c1r1_c1r2 c1r2_c1r3"


@dataclass(frozen=True)
class Case:
    text: str
    element: str
    """``tag id`` the message must point at (its line is looked up in ``text``), or a literal."""
    expected: tuple[str, ...]


def _line_of(text: str, needle: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), start=1) if needle in line)


def _element(case: Case) -> str:
    """``<tag id="x"> (line N)`` for a ``<tag x`` case, with N looked up in the file text."""
    if not case.element.startswith("<") or "(" in case.element:
        return case.element
    tag, ident = case.element[1:].split(" ", 1)
    opening = f'<{tag} id="{ident}"'
    return f"{opening}> (line {_line_of(case.text, opening)})"


CASES: dict[str, Case] = {
    "malformed_xml": Case(
        kit.scenario_text(EGO.replace("</vehicle>", "</vehicl>"), STUCK),
        "XML (line 10",
        ("well-formed XML", "mismatched tag"),
    ),
    "no_ego": Case(
        kit.scenario_text(STUCK), "<routes> (line 2)", ("exactly one <vehicle>", "none found")
    ),
    "two_egos": Case(
        kit.scenario_text(EGO, kit.ego_xml(kit.ARTERIAL, ego_id="ego2")),
        "<vehicle ego2",
        ("exactly one <vehicle>", '<vehicle id="ego"> (line 7)'),
    ),
    "unknown_kind": Case(
        kit.scenario_text(EGO, STUCK.replace('value="stuck_vehicle"', 'value="flying_saucer"')),
        "<vehicle stuck",
        ("defix.kind one of", "stuck_vehicle", "'flying_saucer'"),
    ),
    "unknown_ego_edge": Case(
        kit.scenario_text(kit.ego_xml(f"{kit.ARTERIAL} nowhere_edge")),
        "<vehicle ego",
        ("exist in the network", "'nowhere_edge'"),
    ),
    "unknown_actor_edge": Case(
        kit.scenario_text(EGO, kit.stuck_xml("stuck", "nowhere_edge", 10.0)),
        "<vehicle stuck",
        ("exist in the network", "'nowhere_edge'"),
    ),
    "disconnected_route": Case(
        kit.scenario_text(kit.ego_xml(f"{kit.ARTERIAL} c3r0_c4r0")),
        "<vehicle ego",
        ("a connected route", f"'{kit.ARTERIAL}'", "'c3r0_c4r0'"),
    ),
    "param_not_a_number": Case(
        kit.scenario_text(EGO, kit.runner_xml(edges=RUNNER_EDGES, junction="c1r2", speed="fast")),
        "<vehicle runner",
        ("param defix.speed_mps", "a number", "'fast'"),
    ),
    "param_negative": Case(
        kit.scenario_text(EGO, kit.runner_xml(edges=RUNNER_EDGES, junction="c1r2", speed="-3")),
        "<vehicle runner",
        ("param defix.speed_mps", ">= 0.5", "'-3'"),
    ),
    "param_negative_trigger": Case(
        kit.scenario_text(
            EGO,
            kit.runner_xml(
                edges=RUNNER_EDGES,
                junction="c1r2",
                extra_params='        <param key="defix.trigger_m" value="-5"/>\n',
            ),
        ),
        "<vehicle runner",
        ("param defix.trigger_m", "'-5'"),
    ),
    "param_infinite": Case(
        kit.scenario_text(EGO, kit.runner_xml(edges=RUNNER_EDGES, junction="c1r2", speed="inf")),
        "<vehicle runner",
        ("param defix.speed_mps", "finite", "'inf'"),
    ),
    "missing_required_param": Case(
        kit.scenario_text(EGO, kit.runner_xml(edges=RUNNER_EDGES, junction="")),
        "<vehicle runner",
        ('<param key="defix.junction">',),
    ),
    "missing_cross_edge": Case(
        kit.scenario_text(
            EGO,
            kit.jaywalker_xml(cross_edge="").replace(
                '        <param key="defix.cross_edge" value=""/>\n', ""
            ),
        ),
        "<person jaywalker",
        ('<param key="defix.cross_edge">',),
    ),
    "unknown_param": Case(
        kit.scenario_text(
            EGO,
            STUCK.replace(
                "</vehicle>", '    <param key="defix.trigger" value="3"/>\n    </vehicle>'
            ),
        ),
        "<vehicle stuck",
        ("params of kind 'stuck_vehicle'", "defix.trigger"),
    ),
    "depart_pos_not_a_number": Case(
        kit.scenario_text(EGO, STUCK.replace('departPos="60.0"', 'departPos="far"')),
        "<vehicle stuck",
        ("attribute departPos", "a number", "'far'"),
    ),
    "actor_type_names_no_vtype": Case(
        kit.scenario_text(EGO, STUCK.replace("adversary_car", "no_such_type")),
        "<vehicle stuck",
        ('type="no_such_type"', "<vType>"),
    ),
    "ego_type_names_no_vtype": Case(
        kit.scenario_text(EGO.replace("ego_car", "no_such_type")),
        "<vehicle ego",
        ('type="no_such_type"', "<vType>"),
    ),
    "ego_longer_than_a_car": Case(
        kit.scenario_text(
            EGO,
            vtypes=kit.VTYPES.replace(
                'id="ego_car" vClass="passenger" length="4.6"',
                'id="ego_car" vClass="passenger" length="40"',
            ),
        ),
        '<vType id="ego_car"> (the ego\'s type)',
        ("attribute length", "within [2.5, 7.5] m", "got 40"),
    ),
    "ego_narrower_than_a_car": Case(
        kit.scenario_text(
            EGO,
            vtypes=kit.VTYPES.replace(
                'length="4.6" width="1.9" sigma="0"/>\n    <vType id="adversary',
                'length="4.6" width="0.3" sigma="0"/>\n    <vType id="adversary',
            ),
        ),
        '<vType id="ego_car"> (the ego\'s type)',
        ("attribute width", "within [1.4, 2.6] m", "got 0.3"),
    ),
    "traffic_type_names_no_vtype": Case(
        kit.scenario_text(
            EGO,
            '    <vehicle id="car" type="no_such_type" depart="0">'
            f'<route edges="{kit.ARTERIAL}"/></vehicle>\n',
        ),
        "<vehicle car",
        ('type="no_such_type"', "<vType>"),
    ),
    "jaywalker_cross_edge_off_route": Case(
        kit.scenario_text(EGO, kit.jaywalker_xml()),
        "<person jaywalker",
        ("defix.cross_edge", "ego route", f"'{kit.JAYWALK_EDGE}'"),
    ),
    "unknown_junction": Case(
        kit.scenario_text(EGO, kit.runner_xml(edges=RUNNER_EDGES, junction="nowhere")),
        "<vehicle runner",
        ("defix.junction", "'nowhere'"),
    ),
    "stuck_vehicle_off_route": Case(
        kit.scenario_text(EGO, kit.stuck_xml("stuck", "c3r0_c4r0", 10.0)),
        "<vehicle stuck",
        ("an edge of the ego route", "'c3r0_c4r0'"),
    ),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_scenario_raises_scenario_error(name: str, town: NetworkMap, tmp_path: Path) -> None:
    case = CASES[name]
    path = tmp_path / f"{name}.rou.xml"
    path.write_text(case.text)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path, town)
    message = str(info.value)
    assert message.startswith(f"{path}: ")
    assert info.value.path == str(path)
    assert _element(case) in message, message
    for part in case.expected:
        assert part in message, f"{part!r} not in {message!r}"


def test_sumo_default_types_are_accepted(
    town: NetworkMap, scenario_file: Callable[..., Path]
) -> None:
    path = scenario_file(
        "defaults",
        EGO.replace("ego_car", "DEFAULT_VEHTYPE"),
        '    <vehicle id="car" type="DEFAULT_VEHTYPE" depart="0">'
        f'<route edges="{kit.ARTERIAL}"/></vehicle>\n',
    )
    scenario = load_scenario(path, town)
    assert scenario.ego.vtype == "DEFAULT_VEHTYPE"


def test_bundled_route_sets_are_valid(town: NetworkMap) -> None:
    files = sorted((kit.REPO_ROOT / "routes").glob("*/*.rou.xml"))
    assert len(files) >= 40
    for path in files:
        load_scenario(path, town)


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "DEFIX_SUMO_ROOT": str(kit.REPO_ROOT)}
    return subprocess.run(
        [sys.executable, "-m", "defix_sumo", *args],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )


def _assert_clean_failure(rc: int, stdout: str, stderr: str, out: Path, *needles: str) -> None:
    assert rc == 2, stderr
    assert "Traceback" not in stderr + stdout
    error = [line for line in stderr.splitlines() if line.startswith("error: ")]
    assert len(error) == 1, stderr
    for needle in needles:
        assert needle in error[0], error[0]
    # nothing that looks like a result: no summary, no route result, no log
    assert not (out / "summary.json").exists()
    assert not list(out.rglob("*.json")) and not list(out.rglob("*.mcap"))


def test_cli_evaluate_bad_file_exits_2_without_traceback(tmp_path: Path) -> None:
    bad = kit.write_scenario(tmp_path, "bad", EGO.replace('value="ego"', 'value="driver"'))
    out = tmp_path / "out"
    proc = _cli("evaluate", "--routes", str(bad), "--out", str(out), cwd=tmp_path)
    _assert_clean_failure(
        proc.returncode, proc.stdout, proc.stderr, out, str(bad), "exactly one <vehicle>"
    )


def test_cli_evaluate_stops_before_any_simulation(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A set with a good file before a bad one runs nothing (in-process: same main as -m)."""
    from defix_sumo.cli import main

    routes = tmp_path / "routes"
    kit.write_scenario(routes, "a_good", kit.ego_xml(kit.ARTERIAL))
    bad = kit.write_scenario(routes, "b_bad", EGO.replace("c1r2_c2r2", "c3r0_c4r0"))
    out = tmp_path / "out"
    rc = main(["evaluate", "--routes", str(routes), "--out", str(out), "--no-log"])
    captured = capsys.readouterr()
    _assert_clean_failure(rc, captured.out, captured.err, out, str(bad), "a connected route")

    rc = main(["evaluate", "--routes", str(tmp_path / "nope"), "--out", str(out)])
    captured = capsys.readouterr()
    _assert_clean_failure(rc, captured.out, captured.err, out, "nope")


@pytest.mark.parametrize("name", sorted(CASES))
def test_validate_finds_what_evaluate_finds_without_simulating(
    name: str, town: NetworkMap, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``validate FILE`` reports the reader's error as FILE:LINE, exits 2, in well under 1 s."""
    from defix_sumo.cli import main

    case = CASES[name]
    path = tmp_path / f"{name}.rou.xml"
    path.write_text(case.text)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path, town)
    rc = main(["validate", str(path)])
    captured = capsys.readouterr()
    err = captured.err.splitlines()
    assert rc == 2
    (line,) = [e for e in err if e.startswith(f"{path}:")]
    where, _, what = line.partition(": ")
    assert where.split(":")[-1].isdigit()  # FILE:LINE
    assert what == str(info.value)[len(f"{path}: ") :]
    slowest_ms = float(captured.out.rsplit("slowest file ", 1)[1].split(" ms")[0])
    assert slowest_ms < 1000.0  # reading and checking the file, the network loaded once


def test_validate_warns_of_what_the_format_does_not_honour(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from defix_sumo.cli import main

    ego = EGO.replace('depart="0"', 'depart="30" departSpeed="5"')
    stuck = STUCK.replace('depart="0"', 'depart="abc"')
    path = kit.write_scenario(tmp_path, "late", ego, stuck)
    assert main(["validate", str(path)]) == 0
    err = capsys.readouterr().err
    assert "depart='30' is not honoured (the ego starts at t = 0)" in err
    assert "attribute departSpeed='5' is not honoured" in err
    assert "depart='abc' is not honoured (a scenario actor starts by its trigger" in err


def test_a_scenario_vehicle_nine_metres_wide_is_refused(town: NetworkMap, tmp_path: Path) -> None:
    wide = '    <vType id="wide" vClass="passenger" length="4.6" width="9"/>\n'
    path = kit.write_scenario(tmp_path, "wide", wide, EGO, STUCK.replace("adversary_car", "wide"))
    with pytest.raises(ScenarioError, match=r"width within \[0.5, 3.5\] m .*got 9"):
        load_scenario(path, town)
