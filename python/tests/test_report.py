# SPDX-License-Identifier: MIT
"""analyze() and areas() against the command's report.json: for every shipped scenario the
module's JSON text is the file's text byte for byte, and to_dict() is the parsed file."""

import pathlib

import pytest

import collmap
from conftest import read_json

SCENARIOS = sorted(
    (pathlib.Path(__file__).resolve().parents[2] / "data" / "scenarios").glob("*.yaml"))


def test_every_shipped_scenario_is_compared():
    # The list comes from the source tree; an empty list would make the next test vacuous.
    assert len(SCENARIOS) >= 10


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_analyze_equals_the_command_report(path, data_dir, run_collmap, tmp_path):
    # The same path string on both sides: the report's "scenario" key is the path as given.
    scenario_path = str(data_dir / "scenarios" / path.name)
    run_collmap("analyze", scenario_path, "--out", tmp_path)
    written = tmp_path / "report.json"

    result = collmap.analyze(scenario_path)

    assert result.to_dict() == read_json(written)
    assert result.to_json() == written.read_text(encoding="utf-8")
    assert result.scenario.source == scenario_path
    # The typed views are the same values as the dictionary.
    report = read_json(written)
    assert [p.high for p in result.pairs] == [p["high"] for p in report["pairs"]]
    assert [p.chosen_method for p in result.pairs] == [
        p["avoidance"]["chosen"]["method"] for p in report["pairs"]]
    assert [p.collides for p in result.pairs] == [p["collides"] for p in report["pairs"]]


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
