# SPDX-License-Identifier: MIT
"""analyze() and areas() against the command's report.json: for every shipped scenario the
module's JSON text is the file's text byte for byte, and to_dict() is the parsed file."""

import copy
import pathlib

import pytest

import collmap
from conftest import read_json

SCENARIOS = sorted(
    (pathlib.Path(__file__).resolve().parents[2] / "data" / "scenarios").glob("*.yaml"))


def test_every_shipped_scenario_is_compared():
    # The list comes from the source tree; an empty list would make the next test vacuous.
    assert len(SCENARIOS) >= 10


def without_the_planner(report: dict) -> dict:
    """The report with the OMPL space-time planner's results taken out of every pair whose low
    robot tried it: `avoidance.chosen` keeps only its collision-map outcomes. The planner ends
    its rounds at wall-clock limits (space_time_planner.hpp: runs are reproducible only when
    every round ends by finding a solution), so that on a loaded machine two runs may end with
    different motions; nothing else in a report depends on it."""
    report = copy.deepcopy(report)
    for pair in report["pairs"]:
        chosen = pair["avoidance"]["chosen"]
        outcomes = [o for o in chosen["outcomes"] if o["method"] != "space_time_plan"]
        if len(outcomes) != len(chosen["outcomes"]):
            pair["avoidance"]["chosen"] = {"outcomes": outcomes, "space_time_plan": "tried"}
    return report


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_analyze_equals_the_command_report(path, data_dir, run_collmap, tmp_path):
    # The same path string on both sides: the report's "scenario" key is the path as given.
    scenario_path = str(data_dir / "scenarios" / path.name)
    run_collmap("analyze", scenario_path, "--out", tmp_path)
    written = tmp_path / "report.json"
    report = read_json(written)

    result = collmap.analyze(scenario_path)

    got = result.to_dict()
    if without_the_planner(report) == report:
        # No pair tried the planner: the same bytes.
        assert result.to_json() == written.read_text(encoding="utf-8")
        assert got == report
    else:
        # Both tried it (the fallback is on, as in the command); all else is equal.
        assert without_the_planner(got) == without_the_planner(report)
        assert without_the_planner(got) != got
    assert result.scenario.source == scenario_path
    # The typed views are the same values as the dictionary.
    assert [p.high for p in result.pairs] == [p["high"] for p in got["pairs"]]
    assert [p.chosen_method for p in result.pairs] == [
        p["avoidance"]["chosen"]["method"] for p in got["pairs"]]
    assert [p.collides for p in result.pairs] == [p["collides"] for p in got["pairs"]]


def test_a_shipped_scenario_uses_the_planner():
    # corridor_bay: the fallback is compared as tried, not as run (see without_the_planner).
    names = [p.stem for p in SCENARIOS]
    assert "corridor_bay" in names
    report = collmap.analyze(str(SCENARIOS[names.index("corridor_bay")])).to_dict()
    assert without_the_planner(report) != report


def test_areas_equals_the_command_report(data_dir, run_collmap, tmp_path):
    scenario_path = str(data_dir / "scenarios" / "paper_table1.yaml")
    run_collmap("areas", scenario_path, "--tolerance", "0.002", "--window", "-2,-2,2,2",
                "--out", tmp_path)
    result = collmap.areas(scenario_path, tolerance=0.002, window=(-2, -2, 2, 2))
    assert result.to_json() == (tmp_path / "report.json").read_text(encoding="utf-8")

    areas = result.pairs[0].areas
    assert areas.status == "computed"
    assert areas.window == (-2.0, -2.0, 2.0, 2.0)
    assert areas.collision and areas.free
    for polygon in areas.collision + areas.free:
        assert polygon["outer"].dtype == "float64" and polygon["outer"].shape[1] == 2
    # The free areas' start points are their outer rings moved to the low robot's start.
    start = result.robots[1].path[0, :2]
    free = areas.free[0]
    assert (abs(free["start_points"] - (free["outer"] + start)) < 1e-12).all()
    # A plain analysis has no areas.
    assert collmap.analyze(scenario_path).pairs[0].areas is None


def test_analyze_with_two_jobs_gives_the_same_report(data_dir):
    path = data_dir / "scenarios" / "mir100_vs_jackal.yaml"
    assert collmap.analyze(path, jobs=2).to_dict() == collmap.analyze(path).to_dict()
    with pytest.raises(collmap.InvalidInput, match="jobs: expected a number from 1 to 256"):
        collmap.analyze(path, jobs=0)
