# SPDX-License-Identifier: MIT
"""plan() on a generated warehouse against `collmap plan`, and the GIL released while it runs."""

import threading

import numpy as np
import pytest

import collmap
from conftest import read_json


@pytest.fixture(scope="module")
def warehouse(tmp_path_factory, run_collmap):
    folder = tmp_path_factory.mktemp("warehouse")
    path = folder / "warehouse.yaml"
    run_collmap("generate", "warehouse", "--robots", "8", "--seed", "3", "-o", path)
    out = folder / "plan"
    code, _, err = run_collmap("plan", path, "--out", out, check=False)
    assert code in (0, 1), err
    return str(path), out, code


def test_plan_equals_the_command_outputs(warehouse):
    path, out, code = warehouse
    result = collmap.plan(path)
    assert result.to_dict() == read_json(out / "report.json")
    assert result.to_json() == (out / "report.json").read_text(encoding="utf-8")
    assert result.trajectories_csv() == (out / "trajectories.csv").read_text(encoding="utf-8")
    assert result.resolved.to_yaml() == (out / "resolved.yaml").read_text(encoding="utf-8")
    assert result.all_certified == (code == 0)
    assert [r["name"] for r in result.robots] == list(result.trajectories)


def test_plan_trajectories_are_the_csv_rows(warehouse):
    path, out, _ = warehouse
    result = collmap.plan(path)
    rows = (out / "trajectories.csv").read_text(encoding="utf-8").splitlines()[1:]
    by_robot = {}
    for row in rows:
        name, *numbers = row.split(",")
        by_robot.setdefault(name, []).append([float(x) for x in numbers])
    assert list(by_robot) == list(result.trajectories)
    k = len(next(iter(by_robot.values())))
    for name, samples in by_robot.items():
        array = result.trajectories[name]
        assert array.dtype == np.float64 and array.shape == (k, 5)
        # The CSV holds 10 significant digits.
        assert np.allclose(array, np.array(samples), rtol=1e-9, atol=1e-9)
    period = result.resolved.servo_period
    first = next(iter(result.trajectories.values()))
    assert np.allclose(first[:, 0], np.arange(k) * period, rtol=0, atol=1e-9)


def test_plan_with_two_jobs_gives_the_same_plan(warehouse):
    path, _, _ = warehouse
    assert collmap.plan(path, jobs=2).to_dict() == collmap.plan(path, jobs=1).to_dict()


def test_the_gil_is_released_while_planning(warehouse):
    path, _, _ = warehouse
    scenario = collmap.read_scenario(path)
    done = []
    worker = threading.Thread(target=lambda: done.append(collmap.plan(scenario)))
    worker.start()
    # This thread runs only while the planning thread does not hold the GIL.
    turns = 0
    while worker.is_alive():
        turns += 1
    worker.join()
    assert done and done[0].robots
    assert turns > 1000

