# SPDX-License-Identifier: MIT
"""study_velocity() against `collmap study velocity`."""

import math

import numpy as np

import collmap
from conftest import read_json


def test_study_equals_the_command_outputs(data_dir, run_collmap, tmp_path):
    path = str(data_dir / "scenarios" / "paper_table1.yaml")
    run_collmap("study", "velocity", path, "--factors", "0.5,0.85,1,1.2", "--pair", "r1,r2",
                "--out", tmp_path)
    study = collmap.study_velocity(path, factors=[0.5, 0.85, 1, 1.2], pair=("r1", "r2"))
    assert study.to_dict() == read_json(tmp_path / "study.json")
    assert study.to_json() == (tmp_path / "study.json").read_text(encoding="utf-8")
    assert study.to_csv() == (tmp_path / "study.csv").read_text(encoding="utf-8")
    assert (study.high, study.low) == ("r1", "r2")
    # The default pair is the first two robots; "HIGH,LOW" text works too.
    assert collmap.study_velocity(path, factors=[1]).to_dict() == \
        collmap.study_velocity(path, factors=[1], pair="r1,r2").to_dict()


def test_study_arrays(data_dir):
    study = collmap.study_velocity(str(data_dir / "scenarios" / "paper_table1.yaml"),
                                   factors=[0.5, 1.0, 1.5])
    rows = study.to_dict()["rows"]
    assert study.factors.dtype == np.float64 and study.factors.tolist() == [0.5, 1.0, 1.5]
    assert study.collides.dtype == bool and study.collides.shape == (3,)
    assert study.paper_distances.dtype == np.float64 and study.paper_distances.shape == (3, 4)
    assert study.exact_distances.dtype == np.float64 and study.exact_distances.shape == (3, 4)
    assert study.preferred_case.dtype == np.int64 and study.preferred_case.shape == (3,)
    for i, row in enumerate(rows):
        assert study.paper_distances[i].tolist() == row["paper_distances"]
        for got, want in zip(study.exact_distances[i], row["exact_distances"]):
            assert math.isnan(got) if want is None else got == want
        assert study.preferred_case[i] == (row["preferred_case"] or 0)
        assert study.boxes[i] == (None if row["box"] is None else collmap.Box(**row["box"]))
