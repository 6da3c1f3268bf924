# SPDX-License-Identifier: MIT
"""collmap from Python: scenarios, the collision map of every pair, areas, plans and studies.

Read a scenario (``read_scenario``) or build one (``Scenario``, ``Robot``, ``Shape``, ``Path``,
``Profile``, ...), then ``analyze``, ``areas``, ``plan`` or ``study_velocity`` it. Every result's
``to_dict()`` is the JSON document the ``collmap`` command writes for the same call
(docs/report-format.md); the curves are NumPy float64 arrays. Errors are ``collmap.InvalidInput``
(a ``ValueError``) and ``collmap.IoError`` (an ``OSError``), both ``collmap.Error``, carrying the
command's messages. The whole API is in docs/python.md.
"""

from __future__ import annotations

import os
from typing import Iterable, List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from ._collmap import (  # noqa: F401  (the public names of the package)
    Error,
    Heading,
    InvalidInput,
    IoError,
    Limits,
    Obstacle,
    ObstacleList,
    Path,
    Profile,
    Robot,
    RobotList,
    Scenario,
    Shape,
    Workspace,
    parse_scenario,
    read_scenario,
)
from . import _collmap

__all__ = [
    "Error", "InvalidInput", "IoError",
    "Scenario", "Robot", "Obstacle", "Shape", "Path", "Profile", "Heading", "Limits", "Workspace",
    "RobotList", "ObstacleList",
    "read_scenario", "parse_scenario",
    "analyze", "areas", "plan", "study_velocity",
    "Analysis", "Areas", "Plan", "VelocityStudy", "Pair", "PairAreas", "RobotSummary", "Box",
]

ScenarioLike = Union[Scenario, str, "os.PathLike[str]"]


def _scenario(scenario: ScenarioLike) -> Scenario:
    if isinstance(scenario, Scenario):
        return scenario
    return read_scenario(os.fspath(scenario))


class Box(NamedTuple):
    """The collision box of a pair: first and last colliding sample (s), shortest and longest
    traveled length of the low robot (m)."""

    t_start: float
    t_end: float
    s_min: float
    s_max: float


def _box(value: Optional[dict]) -> Optional[Box]:
    return None if value is None else Box(value["t_start"], value["t_end"], value["s_min"],
                                          value["s_max"])


class _Result:
    """A result backed by the JSON document the command writes."""

    def __init__(self, document, warnings: Sequence[str]):
        self._doc = document
        self._warnings = list(warnings)

    @property
    def warnings(self) -> List[str]:
        """Values accepted that look like a mistake ("file:line: key: ..."); the command prints
        them on stderr."""
        return list(self._warnings)

    def to_dict(self) -> dict:
        """The JSON document as Python objects (dict, list, str, int, float, bool, None): the
        structure the command writes."""
        return self._doc.to_dict()

    def to_json(self) -> str:
        """The JSON text exactly as the command writes it."""
        return self._doc.to_json()


class RobotSummary:
    """One robot of an analysed scenario (``report.json`` ``robots[i]``)."""

    def __init__(self, document, index: int):
        self._doc = document
        self._at = f"/robots/{index}"
        data = document.get(self._at)
        self.name: str = data["name"]
        self.length: float = data["length"]          #: path length, m
        self.duration: float = data["duration"]      #: time in motion, s
        self.arrival_time: float = data["arrival_time"]  #: start delay + duration, s
        self.shape: Optional[str] = data.get("shape")     #: shape type ("disc", "mesh", ...)

    @property
    def path(self) -> np.ndarray:
        """The path sampled (all vertices of lines): float64 (n, 3), columns x, y, z (m)."""
        return self._doc.array(self._at + "/path", 3)

    @property
    def footprint(self) -> np.ndarray:
        """Convex outline in the body frame: float64 (n, 2), columns x, y (m)."""
        return self._doc.array(self._at + "/footprint", 2)

    @property
    def trajectory(self) -> np.ndarray:
        """Pose at every servo sample: float64 (K, 5), columns t (s), x, y, z (m), yaw (rad)."""
        return self._doc.array(self._at + "/trajectory", 5)

    def __repr__(self) -> str:
        return f"collmap.RobotSummary({self.name!r})"


class PairAreas:
    """The collision and non-collision areas of a pair in the translation plane
    (``pairs[i].areas``; polygons are float64 (n, 2) arrays, m)."""

    def __init__(self, data: dict):
        self.status: str = data["status"]            #: "computed" or "not_planar"
        self.reason: Optional[str] = data.get("reason")
        self.window: Tuple[float, float, float, float] = tuple(data["window"])
        self.tolerance: float = data["tolerance"]
        self.collision: List[dict] = [_polygon(p) for p in data["collision"]]
        self.free: List[dict] = []
        for f in data["free"]:
            item = _polygon(f)
            item["passes_first"] = f["passes_first"]
            item["sample"] = np.asarray(f["sample"], dtype=np.float64)
            item["start_points"] = np.asarray(f["start_points"], dtype=np.float64).reshape(-1, 2)
            self.free.append(item)
        self.collision_size: float = data["collision_size"]   #: m^2
        self.free_size: float = data["free_size"]             #: m^2
        self.optimal_translation = np.asarray(data["optimal_translation"], dtype=np.float64)


def _polygon(p: dict) -> dict:
    ring = lambda r: np.asarray(r, dtype=np.float64).reshape(-1, 2)  # noqa: E731
    return {"outer": ring(p["outer"]), "holes": [ring(h) for h in p["holes"]]}


class Pair:
    """One pair (high keeps its trajectory, low avoids it): ``report.json`` ``pairs[i]``."""

    def __init__(self, document, index: int):
        self._doc = document
        self._at = f"/pairs/{index}"
        data = document.get(self._at + "/high"), document.get(self._at + "/low")
        self.high: str = data[0]
        self.low: str = data[1]
        self.collides: bool = document.get(self._at + "/collides")
        self.certified: bool = document.get(self._at + "/certified")
        self.min_clearance: Optional[float] = document.get(self._at + "/min_clearance")

    def to_dict(self) -> dict:
        """This pair of the report as Python objects."""
        return self._doc.get(self._at)

    @property
    def box(self) -> Optional[Box]:
        """The collision box, None when the region is empty."""
        return _box(self._doc.get(self._at + "/box"))

    @property
    def region(self) -> np.ndarray:
        """The collision region: float64 (n, 3), one row t (s), s_lo, s_hi (m) per interval of
        every non-empty servo sample."""
        return self._doc.array(self._at + "/region/samples", 3, intervals=True)

    @property
    def region_polygons(self) -> List[dict]:
        """The region as polygons in (t, s): {"outer": (n, 2) array, "holes": [...]}."""
        return [_polygon(p) for p in self._doc.get(self._at + "/region/polygons")]

    @property
    def tlvstc(self) -> np.ndarray:
        """The low robot's traveled length against servo time: float64 (K, 2), t (s), s (m)."""
        return self._doc.array(self._at + "/tlvstc", 2)

    @property
    def time_delay(self) -> dict:
        """``avoidance.time_delay``: paper, minimal, arrival_time (s), certified, ..."""
        return self._doc.get(self._at + "/avoidance/time_delay")

    @property
    def speed_reduction(self) -> dict:
        """``avoidance.speed_reduction`` without its profile (see speed_reduction_profile)."""
        data = self._doc.get(self._at + "/avoidance/speed_reduction")
        data.pop("profile", None)
        return data

    @property
    def speed_reduction_profile(self) -> np.ndarray:
        """The speed-reduced timing: float64 (n, 3), t (s), s (m), v (m/s); (0, 3) if none."""
        return self._doc.array(self._at + "/avoidance/speed_reduction/profile", 3)

    @property
    def translations(self) -> List[dict]:
        """``avoidance.translations``: the four cases (case, direction, paper_distance,
        exact_distance, certified_distance, ...)."""
        return self._doc.get(self._at + "/avoidance/translations")

    @property
    def optimal_translation(self) -> dict:
        """``avoidance.optimal_translation``: vector, distance, certified_vector, ..."""
        return self._doc.get(self._at + "/avoidance/optimal_translation")

    @property
    def chosen(self) -> dict:
        """``avoidance.chosen`` without path and profile: method (None when no method was
        accepted), reason, cost (s), outcomes, ..."""
        data = self._doc.get(self._at + "/avoidance/chosen")
        data.pop("path", None)
        data.pop("profile", None)
        return data

    @property
    def chosen_method(self) -> Optional[str]:
        """The method the low robot takes ("delay", "optimal_translation", ...), or None."""
        return self._doc.get(self._at + "/avoidance/chosen/method")

    @property
    def chosen_path(self) -> Optional[np.ndarray]:
        """The chosen motion's path vertices: float64 (n, 3) (m), None without a chosen motion."""
        chosen = self._doc.get(self._at + "/avoidance/chosen")
        return self._doc.array(self._at + "/avoidance/chosen/path", 3) if "path" in chosen else None

    @property
    def chosen_profile(self) -> Optional[np.ndarray]:
        """The chosen motion's timing: float64 (n, 3), t (s), s (m), v (m/s); None without one."""
        chosen = self._doc.get(self._at + "/avoidance/chosen")
        if "profile" not in chosen:
            return None
        return self._doc.array(self._at + "/avoidance/chosen/profile", 3)

    @property
    def areas(self) -> Optional[PairAreas]:
        """The areas of the pair (results of ``areas()``), None in other reports."""
        data = self._doc.get(self._at)
        return PairAreas(data["areas"]) if "areas" in data else None

    def __repr__(self) -> str:
        state = "collides" if self.collides else "free"
        return f"collmap.Pair({self.high!r}, {self.low!r}, {state})"


class Analysis(_Result):
    """The analysis of every pair of a scenario: what ``collmap analyze`` writes."""

    def __init__(self, scenario: Scenario, document, warnings: Sequence[str]):
        super().__init__(document, warnings)
        self.scenario: Scenario = scenario
        self.servo_period: float = document.get("/servo_period")
        self.robots: List[RobotSummary] = [
            RobotSummary(document, i) for i in range(len(document.get("/robots")))]
        self.obstacles: List[dict] = document.get("/obstacles")
        self.pairs: List[Pair] = [Pair(document, i) for i in range(len(document.get("/pairs")))]

    def pair(self, high: str, low: str) -> Pair:
        """The pair of the robots named high and low; KeyError when there is none."""
        for p in self.pairs:
            if p.high == high and p.low == low:
                return p
        raise KeyError(f"no pair {high}/{low}")

    def __repr__(self) -> str:
        return f"collmap.Analysis({len(self.robots)} robots, {len(self.pairs)} pairs)"


class Areas(Analysis):
    """The analysis with every pair's areas: what ``collmap areas`` writes (``Pair.areas``)."""


class Plan(_Result):
    """A prioritized plan: what ``collmap plan`` writes (report.json, resolved.yaml,
    trajectories.csv)."""

    def __init__(self, document, warnings, resolved, trajectories, csv):
        super().__init__(document, warnings)
        self.resolved: Scenario = resolved  #: the resolved trajectories (a valid scenario)
        #: robot name -> float64 (K, 5): t (s), x, y, z (m), yaw (rad) at every servo sample
        #: from 0 to the latest arrival, in priority order
        self.trajectories = trajectories
        self._csv = csv
        self.robots: List[dict] = document.get("/robots")
        self.certificate: dict = document.get("/plan")
        self.pairs: List[Pair] = [Pair(document, i) for i in range(len(document.get("/pairs")))]

    @property
    def all_certified(self) -> bool:
        """Every robot resolved and every pair that can meet certified collision-free (the
        command's exit code 0)."""
        return bool(self.certificate["all_certified"])

    def trajectories_csv(self) -> str:
        """trajectories.csv as the command writes it."""
        return self._csv

    def __repr__(self) -> str:
        return f"collmap.Plan({len(self.robots)} robots, all_certified={self.all_certified})"


class VelocityStudy(_Result):
    """The velocity study of a pair: what ``collmap study velocity`` writes (study.json,
    study.csv)."""

    def __init__(self, document, warnings, csv):
        super().__init__(document, warnings)
        self._csv = csv
        self.high: str = document.get("/high")
        self.low: str = document.get("/low")
        rows = document.get("/rows")
        self._rows = rows
        #: the speed factors f: float64 (F,)
        self.factors = np.array([r["factor"] for r in rows], dtype=np.float64)
        #: whether the scaled pair collides: bool (F,)
        self.collides = np.array([r["collides"] for r in rows], dtype=bool)
        #: the paper's distances d1..d4: float64 (F, 4), m
        self.paper_distances = np.array(
            [r["paper_distances"] for r in rows], dtype=np.float64).reshape(-1, 4)
        #: the exact distances: float64 (F, 4), m, NaN where none exists
        self.exact_distances = np.array(
            [[np.nan if d is None else d for d in r["exact_distances"]] for r in rows],
            dtype=np.float64).reshape(-1, 4)
        #: the preferred case 1..4 (0: none needed or found): int64 (F,)
        self.preferred_case = np.array(
            [r["preferred_case"] or 0 for r in rows], dtype=np.int64)
        #: the collision boxes (None where the region is empty)
        self.boxes: List[Optional[Box]] = [_box(r["box"]) for r in rows]

    def to_csv(self) -> str:
        """study.csv as the command writes it."""
        return self._csv

    def __repr__(self) -> str:
        return f"collmap.VelocityStudy({self.high!r}, {self.low!r}, {len(self.factors)} factors)"


def analyze(scenario: ScenarioLike, *, jobs: int = 1) -> Analysis:
    """Every pair of the scenario, as ``collmap analyze --jobs N``: regions, boxes, TLVSTCs,
    delays, speed reduction, translations, certificates and the chosen avoidance (with the OMPL
    space-time planner as the fallback). jobs: threads that solve each mesh or polygon pair's
    region, 1 to 256 (the same answers for any value). A path is read with read_scenario.
    Raises InvalidInput, IoError."""
    s = _scenario(scenario)
    document, warnings = _collmap._analyze(s, int(jobs))
    return Analysis(s, document, warnings)


def areas(scenario: ScenarioLike, *, window: Optional[Iterable[float]] = None,
          tolerance: float = 1e-3, footprint: str = "projection") -> Areas:
    """The analysis with every pair's collision and non-collision areas, as ``collmap areas``:
    window (xmin, ymin, xmax, ymax) in m (None: the collision area's bounding box grown by 1 m),
    tolerance in m, footprint "projection" or "hull". Raises InvalidInput (the messages name the
    command's options, e.g. "--tolerance: ..."), IoError."""
    s = _scenario(scenario)
    w = None if window is None else tuple(float(x) for x in window)
    if w is not None and len(w) != 4:
        raise InvalidInput(f"--window: expected xmin,ymin,xmax,ymax (four numbers), got {w}")
    document, warnings = _collmap._areas(s, float(tolerance), footprint, w)
    return Areas(s, document, warnings)


def plan(scenario: ScenarioLike, *, jobs: int = 1) -> Plan:
    """Resolves every robot against those above it in priority order and certifies the result,
    as ``collmap plan --jobs N`` (the OMPL space-time planner as the fallback; jobs: threads, 1 to
    256). Raises InvalidInput, IoError; an unresolved robot is a value (Plan.all_certified)."""
    s = _scenario(scenario)
    document, warnings, resolved, trajectories, csv = _collmap._plan(s, int(jobs))
    return Plan(document, warnings, resolved, trajectories, csv)


def study_velocity(scenario: ScenarioLike, *,
                   factors: Iterable[float] = (0.5, 0.75, 1.0, 1.25, 1.5),
                   pair: Union[None, str, Tuple[str, str]] = None) -> VelocityStudy:
    """The velocity study of a pair, as ``collmap study velocity``: the high robot's timing run f
    times as fast for each factor f > 0; pair is (HIGH, LOW) robot names or "HIGH,LOW" (None: the
    first two robots). Raises InvalidInput (messages name --factors and --pair), IoError."""
    s = _scenario(scenario)
    if pair is None:
        pair_text = ""
    elif isinstance(pair, str):
        pair_text = pair
    else:
        high, low = pair
        pair_text = f"{high},{low}"
    document, warnings, csv = _collmap._study_velocity(s, [float(f) for f in factors], pair_text)
    return VelocityStudy(document, warnings, csv)
