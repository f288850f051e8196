"""orca-opt's hypervolume with three and four objectives, checked by an independent
implementation: the exact measure by slicing (HSO: sweep the last objective and sum slabs
of the lower-dimensional hypervolume), written here in Python, on the fronts that
`orca-opt benchmark` writes for DTLZ2; plus DTLZ2's fronts against the unit sphere."""

import csv
import json
import math
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPT = os.path.join(ROOT, "target", "release", "orca-opt")


def hso(points, ref):
    """Hypervolume by slicing objectives (While et al. 2006), exact for any dimension."""
    pts = [p for p in points if all(a < r for a, r in zip(p, ref))]
    if not pts:
        return 0.0
    if len(ref) == 1:
        return ref[0] - min(p[0] for p in pts)
    pts.sort(key=lambda p: p[-1])
    volume = 0.0
    for k, p in enumerate(pts):
        upper = pts[k + 1][-1] if k + 1 < len(pts) else ref[-1]
        if upper > p[-1]:
            volume += hso([q[:-1] for q in pts[: k + 1]], ref[:-1]) * (upper - p[-1])
    return volume


def run_benchmark(tmp_path, objectives, evals, pop, algorithm):
    out = tmp_path / f"{algorithm}-{objectives}"
    subprocess.run(
        [OPT, "benchmark", "--problem", "dtlz2", "--objectives", str(objectives), "--vars", "12",
         "--evals", str(evals), "--pop", str(pop), "--algorithm", algorithm, "--seed", "3",
         "--out", str(out)],
        check=True, capture_output=True)
    with open(out / "front.csv") as f:
        rows = list(csv.reader(f))
    assert rows[0] == [f"f{k + 1}" for k in range(objectives)]
    front = [[float(v) for v in r] for r in rows[1:]]
    with open(out / "summary.json") as f:
        summary = json.load(f)
    return front, summary


def test_hso_on_boxes():
    # One box; two overlapping boxes by inclusion-exclusion.
    assert hso([[0.5, 0.5, 0.5]], [1.0, 1.0, 1.0]) == pytest.approx(0.125)
    a, b = [0.0, 0.6, 0.2], [0.6, 0.0, 0.4]
    both = 0.4 * 0.4 * 0.6
    assert hso([a, b], [1.0, 1.0, 1.0]) == pytest.approx(0.32 + 0.24 - both)


@pytest.mark.parametrize("objectives,evals,pop,algorithm", [
    (3, 2000, 92, "nsga3"), (3, 1000, 40, "nsga2"), (4, 600, 60, "nsga3")])
def test_reported_hypervolume_matches_an_independent_computation(tmp_path, objectives, evals, pop, algorithm):
    front, summary = run_benchmark(tmp_path, objectives, evals, pop, algorithm)
    assert summary["objectives"] == objectives
    assert summary["front_size"] == len(front) > 10
    ref = [1.1] * objectives
    assert summary["hypervolume_reference"] == ref
    mine = hso(front, ref)
    assert summary["hypervolume"] == pytest.approx(mine, rel=1e-12, abs=1e-14)
    # DTLZ2: no point inside the unit sphere, and the volume below the analytic one
    # (the reference box less the sphere's orthant).
    assert all(sum(v * v for v in p) >= 1 - 1e-9 for p in front)
    exact = 1.1 ** objectives - (math.pi / 6 if objectives == 3 else math.pi ** 2 / 32)
    assert 0 < mine < exact
