"""orca-opt's search over whole-number variables against pymoo's mixed-variable search on the
same problem: `orca-opt benchmark --problem mixed` (x1 in [0, 1], x2..x10 whole numbers in
0..10, ZDT1's front where every whole number is 3), written again here for pymoo. The front's
whole-number columns are whole numbers, its objectives are the problem's (a second
implementation), the known front is reached, and the hypervolume after the same budget is within 0.1 % of
pymoo's (MixedVariableGA with NSGA-II's rank-and-crowding survival) over every design each
evaluated, medians of three seeds each. pymoo draws offspring again until they are new;
orca-opt takes repeats from its cache (counted against the budget, not simulated), so it
reaches that with about 10 % fewer simulations (docs/reports.md)."""

import csv
import json
import math
import os
import subprocess

import numpy as np
from pymoo.algorithms.moo.nsga2 import RankAndCrowdingSurvival
from pymoo.core.mixed import MixedVariableGA
from pymoo.core.problem import ElementwiseProblem
from pymoo.core.variable import Integer, Real
from pymoo.indicators.hv import HV
from pymoo.optimize import minimize

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPT = os.path.join(ROOT, "target", "release", "orca-opt")
N_VAR = 10
EVALS = 3000
POP = 100
SEEDS = [1, 2, 3]


def objectives(x):
    g = 1.0 + 9.0 * sum(abs(v - 3.0) / 10.0 for v in x[1:]) / (len(x) - 1)
    return [x[0], g * (1.0 - math.sqrt(x[0] / g))]


class Mixed(ElementwiseProblem):
    def __init__(self):
        variables = {"x1": Real(bounds=(0.0, 1.0))}
        for k in range(2, N_VAR + 1):
            variables[f"x{k}"] = Integer(bounds=(0, 10))
        super().__init__(vars=variables, n_obj=2)

    def _evaluate(self, X, out, *args, **kwargs):
        out["F"] = objectives([float(X[f"x{k}"]) for k in range(1, N_VAR + 1)])


def orca(tmp_path, seed):
    out = tmp_path / f"orca-{seed}"
    subprocess.run([OPT, "benchmark", "--problem", "mixed", "--vars", str(N_VAR), "--evals", str(EVALS),
                    "--pop", str(POP), "--seed", str(seed), "--out", str(out)], check=True, capture_output=True)
    with open(out / "designs.csv") as f:
        rows = list(csv.reader(f))
    with open(out / "summary.json") as f:
        summary = json.load(f)
    return rows[0], rows[1:], summary


def test_orca_reaches_the_known_front_with_whole_numbers_and_matches_pymoo(tmp_path):
    orca_hv, simulated, reference = [], [], None
    for seed in SEEDS:
        header, rows, summary = orca(tmp_path, seed)
        reference = summary["hypervolume_reference"]
        assert header == [f"x{k}" for k in range(1, N_VAR + 1)] + ["f1", "f2"]
        for r in rows:
            for cell in r[1:N_VAR]:
                assert cell.lstrip("-").isdigit() and 0 <= int(cell) <= 10, r
            x = [float(c) for c in r[:N_VAR]]
            f = objectives(x)
            assert abs(f[0] - float(r[N_VAR])) < 1e-12 and abs(f[1] - float(r[N_VAR + 1])) < 1e-12, r
        front = np.array([[float(c) for c in r[N_VAR:]] for r in rows])
        hv = HV(ref_point=np.array(reference))(front)
        assert abs(hv - summary["hypervolume"]) < 1e-9 * max(1.0, hv)
        orca_hv.append(hv)
        simulated.append(summary["evaluations"] - summary["cache_hits"])
        # The known front: the whole numbers at their optimum 3 on most of the front.
        at_optimum = sum(all(c == "3" for c in r[1:N_VAR]) for r in rows)
        assert at_optimum >= 0.8 * len(rows), (seed, at_optimum, len(rows))
    pymoo_hv = []
    for seed in SEEDS:
        algorithm = MixedVariableGA(pop_size=POP, survival=RankAndCrowdingSurvival())
        seen = []
        res = minimize(Mixed(), algorithm, ("n_evals", EVALS), seed=seed, verbose=False,
                       callback=lambda a: seen.extend(ind.F for ind in (a.off if a.off is not None else a.pop)))
        # Every design pymoo evaluated, as orca-opt's archive holds every design it did.
        evaluated = np.array(seen + [ind.F for ind in res.pop])
        pymoo_hv.append(HV(ref_point=np.array(reference))(evaluated))
        assert res.algorithm.evaluator.n_eval >= EVALS - POP
    # ZDT1's exact front: HV = r1 r2 - 1/3 within [0, 1], r = (1.1, 1.1) gives 0.87667.
    exact = reference[0] * reference[1] - 1.0 / 3.0
    print(f"hypervolume after {EVALS} evaluations: orca-opt {sorted(orca_hv)} ({simulated} evaluated anew),"
          f" pymoo {sorted(pymoo_hv)}, exact front {exact:.5f}")
    assert np.median(orca_hv) >= 0.99 * exact, (orca_hv, exact)
    assert np.median(orca_hv) >= 0.999 * np.median(pymoo_hv), (orca_hv, pymoo_hv)
