"""orca-opt's NSGA-III against pymoo's (0.6.2, pinned) at equal budget on DTLZ2 with three
objectives and 12 variables: 9,200 evaluations, population 92, 12 Das-Dennis partitions
(91 directions), seeds 1 to 5. The median hypervolume (reference point 1.1 per objective,
pymoo's own HV indicator for both) of orca-opt's final population reaches pymoo's final
population's to 1 %, and what orca-opt reports (its archive of every non-dominated design
found) reaches it outright."""

import csv
import json
import os
import statistics
import subprocess

import numpy as np
import pytest
from pymoo.algorithms.moo.nsga3 import NSGA3
from pymoo.indicators.hv import HV
from pymoo.optimize import minimize
from pymoo.problems import get_problem
from pymoo.util.ref_dirs import get_reference_directions

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPT = os.path.join(ROOT, "target", "release", "orca-opt")
SEEDS = [1, 2, 3, 4, 5]
EVALS, POP, PARTITIONS = 9200, 92, 12
HV3 = HV(ref_point=np.array([1.1, 1.1, 1.1]))


def pymoo_population_hv(seed):
    problem = get_problem("dtlz2", n_var=12, n_obj=3)
    dirs = get_reference_directions("das-dennis", 3, n_partitions=PARTITIONS)
    res = minimize(problem, NSGA3(pop_size=POP, ref_dirs=dirs), ("n_eval", EVALS), seed=seed,
                   verbose=False)
    return float(HV3(np.atleast_2d(res.F)))


def orca(tmp_path, seed):
    out = tmp_path / f"nsga3-{seed}"
    subprocess.run([OPT, "benchmark", "--problem", "dtlz2", "--objectives", "3", "--vars", "12",
                    "--evals", str(EVALS), "--pop", str(POP), "--algorithm", "nsga3",
                    "--partitions", str(PARTITIONS), "--seed", str(seed), "--out", str(out)],
                   check=True, capture_output=True, timeout=600)
    with open(out / "summary.json") as f:
        summary = json.load(f)
    with open(out / "front.csv") as f:
        rows = list(csv.reader(f))
    front = np.array([[float(v) for v in r] for r in rows[1:]])
    # The archive's hypervolume by pymoo's indicator equals orca-opt's own figure.
    assert float(HV3(front)) == pytest.approx(summary["hypervolume"], rel=1e-9)
    return summary["population_hypervolume"], summary["hypervolume"]


def test_nsga3_matches_pymoo_on_three_objective_dtlz2(tmp_path):
    ours = [orca(tmp_path, s) for s in SEEDS]
    theirs = [pymoo_population_hv(s) for s in SEEDS]
    population = statistics.median(o[0] for o in ours)
    archive = statistics.median(o[1] for o in ours)
    reference = statistics.median(theirs)
    print(f"orca-opt population {population:.4f}, archive {archive:.4f}; pymoo {reference:.4f}")
    assert population >= 0.99 * reference, (ours, theirs)
    assert archive >= reference, (ours, theirs)
