# SPDX-License-Identifier: MIT
"""collmap's errors as Python exceptions, with the command's messages."""

import pytest

import collmap


def test_the_exception_classes():
    assert issubclass(collmap.InvalidInput, collmap.Error)
    assert issubclass(collmap.InvalidInput, ValueError)
    assert issubclass(collmap.IoError, collmap.Error)
    assert issubclass(collmap.IoError, OSError)
    assert issubclass(collmap.Error, RuntimeError)


def command_message(run_collmap, *args) -> str:
    code, _, err = run_collmap(*args, check=False)
    assert code == 2, err
    assert err.startswith("collmap: ")
    return err[len("collmap: "):].rstrip("\n")


def test_a_bad_scenario_file_raises_the_command_message(tmp_path, run_collmap):
    bad = tmp_path / "bad.yaml"
    bad.write_text("collmap: 1\n"
                   "robots:\n"
                   "  - name: r1\n"
                   "    shape: {type: disc, radius: -0.3}\n"
                   "    path: {type: line, points: [[0, 0], [1, 0]]}\n")
    with pytest.raises(collmap.InvalidInput) as caught:
        collmap.read_scenario(str(bad))
    message = str(caught.value)
    assert message == f"{bad}:4: robots[0].shape.radius: must be a number > 0 m, got -0.3"
    assert message == command_message(run_collmap, "analyze", bad, "--out", tmp_path / "out")
    # analyze() given the path reads it the same way; ValueError catches it too.
    with pytest.raises(ValueError, match=r"bad\.yaml:4: robots\[0\]\.shape\.radius"):
        collmap.analyze(str(bad))


def test_a_missing_file_raises_io_error(tmp_path, run_collmap):
    missing = tmp_path / "missing.yaml"
    with pytest.raises(collmap.IoError) as caught:
        collmap.read_scenario(str(missing))
    assert str(caught.value) == (
        f"{missing}: cannot read the scenario file (No such file or directory)")
    assert str(caught.value) == command_message(run_collmap, "analyze", missing)


def test_a_bad_value_set_in_code_is_refused_with_the_readers_message():
    s = collmap.Scenario([collmap.Robot("r1", collmap.Shape("disc", radius=0.3),
                                        collmap.Path("line", points=[(0, 0), (2, 0)])),
                          collmap.Robot("r2", collmap.Shape("disc", radius=0.3),
                                        collmap.Path("line", points=[(1, -1), (1, 1)]))])
    s.robots[1].profile.vmax = -2.0
    text = s.to_yaml().splitlines()
    line = next(i for i, t in enumerate(text, 1) if "vmax: -2," in t)
    expected = f"<python>:{line}: robots[1].profile.vmax: must be a number > 0 m/s, got -2"
    for call in (s.check, lambda: collmap.analyze(s), lambda: collmap.plan(s),
                 lambda: collmap.areas(s), lambda: collmap.study_velocity(s)):
        with pytest.raises(collmap.InvalidInput) as caught:
            call()
        assert str(caught.value) == expected


def test_unknown_names_are_refused():
    with pytest.raises(collmap.InvalidInput, match=r"^shape type: unknown shape type 'blob' "
                                                   r"\(expected disc, box, sphere"):
        collmap.Shape("blob")
    with pytest.raises(collmap.InvalidInput, match=r"^path type: unknown path type 'curve'"):
        collmap.Path("curve")
    r = collmap.Robot("r", collmap.Shape(radius=0.3), collmap.Path(points=[(0, 0), (1, 0)]))
    with pytest.raises(collmap.InvalidInput, match=r"^policy: unknown policy 'fast'"):
        r.policy = "fast"
    with pytest.raises(collmap.InvalidInput,
                       match=r"^Path.points: expected \[x, y\] or \[x, y, z\], got 1 numbers"):
        collmap.Path("line", points=[(0,), (1, 0)])


def test_option_errors_carry_the_command_messages(data_dir, run_collmap, tmp_path):
    path = str(data_dir / "scenarios" / "paper_table1.yaml")
    cases = [
        (lambda: collmap.study_velocity(path, pair=("r1", "nobody")),
         ("study", "velocity", path, "--pair", "r1,nobody", "--out", tmp_path)),
        (lambda: collmap.study_velocity(path, factors=[1.0, -0.5]),
         ("study", "velocity", path, "--factors", "1,-0.5", "--out", tmp_path)),
        (lambda: collmap.areas(path, tolerance=0.0),
         ("areas", path, "--tolerance", "0", "--out", tmp_path)),
        (lambda: collmap.areas(path, footprint="outline"),
         ("areas", path, "--footprint", "outline", "--out", tmp_path)),
        (lambda: collmap.areas(path, window=(1, 0, 0, 1)),
         ("areas", path, "--window", "1,0,0,1", "--out", tmp_path)),
        (lambda: collmap.areas(path, tolerance=1e-9),
         ("areas", path, "--tolerance", "1e-09", "--out", tmp_path)),
    ]
    for call, args in cases:
        with pytest.raises(collmap.InvalidInput) as caught:
            call()
        assert str(caught.value) == command_message(run_collmap, *args)
    with pytest.raises(collmap.InvalidInput, match=r"^jobs: expected a number from 1 to 256"):
        collmap.plan(path, jobs=0)
