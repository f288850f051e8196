"""Search quality of orca-opt's NSGA-II against pymoo 0.6.2's NSGA-II with its defaults on
ZDT1, ZDT2, ZDT3 (30 variables) and DTLZ2 (12 variables, 2 objectives): 6,000 evaluations,
population 100, 5 seeds each; the median hypervolume (reference point 1.1, 1.1) of the
reported non-dominated set. Writes benches/quality/results.md.

Run: bash benches/quality/run.sh (it makes its own virtualenv with pymoo)."""

import json
import os
import statistics
import subprocess
import sys
import tempfile

import numpy as np
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.optimize import minimize
from pymoo.problems import get_problem

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPT = os.path.join(ROOT, "target", "release", "orca-opt")
PROBLEMS = [("zdt1", 30), ("zdt2", 30), ("zdt3", 30), ("dtlz2", 12)]
SEEDS = [1, 2, 3, 4, 5]
EVALS, POP = 6000, 100
REF = (1.1, 1.1)


def hypervolume(points):
    pts = sorted((p for p in points if p[0] < REF[0] and p[1] < REF[1]), key=lambda p: (p[0], p[1]))
    hv, best = 0.0, REF[1]
    for f1, f2 in pts:
        if f2 < best:
            hv += (REF[0] - f1) * (best - f2)
            best = f2
    return hv


def pymoo_run(name, n_var, seed):
    problem = get_problem(name, n_var=n_var, n_obj=2) if name == "dtlz2" else get_problem(name, n_var=n_var)
    res = minimize(problem, NSGA2(pop_size=POP), ("n_eval", EVALS), seed=seed, verbose=False)
    return hypervolume(np.atleast_2d(res.F).tolist())


def orca_run(name, n_var, seed):
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([OPT, "benchmark", "--problem", name, "--vars", str(n_var), "--evals", str(EVALS), "--pop", str(POP), "--seed", str(seed), "--out", out], check=True, capture_output=True)
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f)["hypervolume"]


def main():
    rows = []
    ok = True
    for name, n_var in PROBLEMS:
        ours = [orca_run(name, n_var, s) for s in SEEDS]
        theirs = [pymoo_run(name, n_var, s) for s in SEEDS]
        mo, mt = statistics.median(ours), statistics.median(theirs)
        ok &= mo >= mt
        rows.append(f"| {name} | {n_var} | {mo:.4f} | {mt:.4f} | {'yes' if mo >= mt else 'NO'} | {min(ours):.4f} .. {max(ours):.4f} | {min(theirs):.4f} .. {max(theirs):.4f} |")
        print(rows[-1], flush=True)
    table = ["| problem | variables | orca-opt median HV | pymoo median HV | orca-opt >= pymoo | orca-opt range | pymoo range |", "|---|---|---|---|---|---|---|"] + rows
    text = f"Median hypervolume over seeds {SEEDS}, {EVALS} evaluations, population {POP}, reference point {REF}.\n\n" + "\n".join(table) + "\n"
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "results.md"), "w") as f:
        f.write(text)
    print(text)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
