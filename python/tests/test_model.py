# SPDX-License-Identifier: MIT
"""Scenarios built in code, and the NumPy views of a report."""

import math

import numpy as np
import pytest

import collmap


def paper_table1_in_code() -> collmap.Scenario:
    """data/scenarios/paper_table1.yaml, written in Python."""
    def robot(name, a, b):
        return collmap.Robot(
            name,
            collmap.Shape("disc", radius=0.3),
            collmap.Path("line", points=[a, b]),
            profile=collmap.Profile("trapezoidal", vmax=1.5, accel=0.4, start_delay=0.0))

    return collmap.Scenario(
        [robot("r1", (2.037760, 1.210551), (5.205368, 4.206664)),
         robot("r2", (2.098288, 4.297455), (5.235632, 1.230727))],
        servo_period=0.01)


def without_source(report: dict) -> dict:
    report = dict(report)
    report.pop("scenario")
    return report


def test_a_scenario_built_in_code_equals_the_one_read_from_its_file(data_dir):
    read = collmap.read_scenario(str(data_dir / "scenarios" / "paper_table1.yaml"))
    built = paper_table1_in_code()
    assert built.to_yaml() == read.to_yaml()
    assert built.source == ""
    from_code = collmap.analyze(built).to_dict()
    from_file = collmap.analyze(read).to_dict()
    # The one key that differs: the file the scenario was read from ("" when built in code).
    assert from_code["scenario"] == ""
    assert from_file["scenario"] == read.source
    assert without_source(from_code) == without_source(from_file)


def test_the_model_mirrors_the_scenario_file():
    s = collmap.parse_scenario(
        "collmap: 1\n"
        "servo_period: 0.02\n"
        "workspace: {min: [-5, -5], max: [5, 5]}\n"
        "robots:\n"
        "  - name: a\n"
        "    shape: {type: box, size: [0.4, 0.3, 0.2]}\n"
        "    path: {type: arc, center: [0, 0], radius: 2, start_deg: 0, end_deg: 90}\n"
        "    profile: {type: trapezoidal, vmax: 1, accel: 2, start_delay: 0.5}\n"
        "    heading: {mode: tangent}\n"
        "    policy: delay\n"
        "    limits: {max_delay: 20, max_translation: 3}\n"
        "obstacles:\n"
        "  - shape: {type: polygon, points: [[0, 0], [1, 0], [0, 1]], height: 0.5}\n"
        "    position: [3, 3]\n",
        "inline.yaml")
    assert s.source == "inline.yaml"
    assert s.servo_period == 0.02
    assert (s.workspace.min, s.workspace.max) == ((-5.0, -5.0), (5.0, 5.0))
    r = s.robots[0]
    assert (r.name, r.shape.type, r.shape.size) == ("a", "box", (0.4, 0.3, 0.2))
    assert (r.path.type, r.path.center, r.path.radius, r.path.end_deg) == (
        "arc", (0.0, 0.0, 0.0), 2.0, 90.0)
    assert (r.profile.type, r.profile.vmax, r.profile.accel, r.profile.start_delay) == (
        "trapezoidal", 1.0, 2.0, 0.5)
    assert (r.heading.mode, r.policy) == ("tangent", "delay")
    assert (r.limits.max_delay, r.limits.max_translation) == (20.0, 3.0)
    o = s.obstacles[0]
    assert (o.name, o.shape.type, o.shape.height, o.position) == (
        "obstacle0", "polygon", 0.5, (3.0, 3.0, 0.0))
    assert o.shape.points == ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0))


def test_changes_in_place_reach_the_scenario():
    s = paper_table1_in_code()
    s.robots[1].profile.start_delay = 0.71
    s.robots[0].shape.radius = 0.25
    s.robots.append(collmap.Robot("r3", collmap.Shape("sphere", radius=0.2),
                                  collmap.Path("polyline", points=[(0, 0, 1), (1, 0, 1), (1, 1, 1)])))
    assert len(s.robots) == 3
    text = s.to_yaml()
    assert "start_delay: 0.71}" in text
    assert "{type: disc, radius: 0.25, height: 1}" in text
    assert "{type: polyline, points: [[0, 0, 1], [1, 0, 1], [1, 1, 1]]}" in text
    read_back = collmap.parse_scenario(text, "again.yaml")
    assert read_back.to_yaml() == text
    # Whole lists are replaced by assignment.
    s.robots = [s.robots[0], s.robots[1]]
    assert [r.name for r in s.robots] == ["r1", "r2"]


def test_report_arrays_have_the_documented_shapes_and_dtypes():
    result = collmap.analyze(paper_table1_in_code())
    pair = result.pair("r1", "r2")
    assert pair.collides
    k = len(result.robots[0].trajectory)

    region = pair.region
    assert region.dtype == np.float64 and region.ndim == 2 and region.shape[1] == 3
    assert region.shape[0] == sum(len(s["s"]) for s in pair.to_dict()["region"]["samples"])
    box = pair.box
    assert region[:, 0].min() == box.t_start and region[:, 0].max() == box.t_end
    assert region[:, 1].min() == box.s_min and region[:, 2].max() == box.s_max
    assert (region[:, 1] <= region[:, 2]).all()

    tlvstc = pair.tlvstc
    assert tlvstc.dtype == np.float64 and tlvstc.shape == (k, 2)
    # Servo times k * period, and the low robot's traveled length from 0 to its path length.
    assert np.allclose(tlvstc[:, 0], np.arange(k) * 0.01, rtol=0, atol=1e-12)
    assert tlvstc[0, 1] == 0.0 and math.isclose(tlvstc[-1, 1], result.robots[1].length)

    profile = pair.speed_reduction_profile
    assert profile.dtype == np.float64 and profile.ndim == 2 and profile.shape[1] == 3
    assert profile.shape[0] >= k
    assert math.isclose(profile[-1, 1], result.robots[1].length, abs_tol=1e-9)

    # A collision-map method keeps the low robot's path: the report holds no chosen motion.
    assert pair.chosen_method == "optimal_translation"
    assert pair.chosen_path is None and pair.chosen_profile is None

    traj = result.robots[1].trajectory
    assert traj.dtype == np.float64 and traj.shape == (k, 5)
    assert result.robots[0].footprint.shape[1] == 2
    assert result.robots[0].path.shape[1] == 3
    assert pair.box == collmap.Box(**pair.to_dict()["box"])


def test_a_planned_motion_is_a_path_and_a_profile(data_dir):
    # corridor_bay: no collision-map method is accepted, the space-time planner's motion is.
    pair = collmap.analyze(str(data_dir / "scenarios" / "corridor_bay.yaml")).pairs[0]
    assert pair.chosen_method == "space_time_plan"
    chosen = pair.to_dict()["avoidance"]["chosen"]
    path, profile = pair.chosen_path, pair.chosen_profile
    assert path.dtype == np.float64 and path.shape == (len(chosen["path"]), 3)
    assert profile.dtype == np.float64 and profile.shape == (len(chosen["profile"]), 3)
    assert path.tolist() == chosen["path"] and profile.tolist() == chosen["profile"]
    # The profile runs from rest at the start of the path to its end, where it arrives.
    assert profile[0, 1] == 0.0 and profile[-1, 2] == 0.0
    assert np.all(np.diff(profile[:, 0]) > 0) and np.all(np.diff(profile[:, 1]) >= -1e-12)
    # Sampled on the scenario's grid, at least up to the arrival.
    assert profile[-1, 0] >= chosen["arrival_time"] - 1e-9
    assert "path" not in pair.chosen and "profile" not in pair.chosen


def test_no_collision_has_an_empty_region_and_no_box(data_dir):
    pair = collmap.analyze(str(data_dir / "scenarios" / "no_collision.yaml")).pairs[0]
    assert not pair.collides
    assert pair.region.shape[1] == 3
    # An empty region has no box and no rows; a region the TLVSTC misses has both.
    assert (pair.box is None) == (pair.region.shape[0] == 0)


def test_an_obstacle_without_a_name_is_named_as_in_a_file():
    s = paper_table1_in_code()
    s.obstacles.append(collmap.Obstacle(collmap.Shape("box", size=(0.2, 0.2, 1)), (9, 9)))
    report = collmap.analyze(s).to_dict()
    assert [o["name"] for o in report["obstacles"]] == ["obstacle0"]
    assert s.obstacles[0].name == ""  # the scenario itself is left as built


def test_analyses_in_threads_give_the_sequential_reports(data_dir):
    import threading
    paths = [str(data_dir / "scenarios" / name)
             for name in ("paper_table1.yaml", "detour_around_box.yaml", "faster_r1.yaml")]
    sequential = [collmap.analyze(p).to_json() for p in paths]
    parallel = [None] * len(paths)

    def run(i):
        parallel[i] = collmap.analyze(paths[i]).to_json()

    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(paths))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert parallel == sequential
