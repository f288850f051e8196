"""Fewer evaluations with `--algorithm ego`, side by side with NSGA-II: the median over seeds
1-5 of the archive hypervolume (reference point 1.1 per objective) of orca-opt ego after
1,000 evaluations, against orca-opt nsga2 after 1,000 and 6,000 and pymoo 0.6.2 NSGA-II
after 6,000; on the paper's hopa and wavy problems (4-way dampers, 8 variables; pymoo drives
the same FMU through fmpy, one process, the instance reused, one DoStep per run) and on
ZDT1, ZDT2, ZDT3 and DTLZ2 (2 objectives) with 8 variables. Then the time to quality: the
wall time until the archive reaches 99 % of pymoo's 6,000-evaluation median hypervolume.
All runs on this machine, one after another, population 100 (EGO: a Latin hypercube of 80,
10 per variable, then batches of 4). Writes benches/quality/ego-results.md.

Run: bash benches/quality/run.sh ego"""

import csv
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.core.problem import ElementwiseProblem
from pymoo.optimize import minimize
from pymoo.problems import get_problem

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPT = os.path.join(ROOT, "target", "release", "orca-opt")
FMU = os.path.join(ROOT, "fmu", "OrcaRallyCar.fmu")
SEEDS = [int(s) for s in os.environ.get("EGO_SEEDS", "1 2 3 4 5").split()]
REF = 1.1
SCENARIOS = {
    "hopa": ({"road.profile": 1, "road.height": 0.14, "road.length": 2.5, "road.start": 1.5, "vehicle.v0": 25.0},
             ("objective.peak_pitch", "objective.peak_az")),
    "wavy": ({"road.profile": 2, "road.height": 0.05, "road.length": 2.0, "road.start": 1.0, "vehicle.v0": 15.0},
             ("objective.std_az", "objective.max_std_Fz")),
}
ADJUSTERS = [f"damper.{a}.d{k}" for a in ("front", "rear") for k in (1, 2, 3, 4)]
TESTS = ["zdt1", "zdt2", "zdt3", "dtlz2"]


def hypervolume(points):
    pts = sorted((p for p in points if p[0] < REF and p[1] < REF), key=lambda p: (p[0], p[1]))
    hv, best = 0.0, REF
    for f1, f2 in pts:
        if f2 < best:
            hv += (REF - f1) * (best - f2)
            best = f2
    return hv


def running_hv(points):
    """The archive hypervolume after each evaluation (in evaluation order)."""
    out, front = [], []
    for p in points:
        front.append(p)
        out.append(hypervolume(front))
        if len(front) > 400:
            front = [q for q in front if not any(r[0] <= q[0] and r[1] <= q[1] and r != q for r in front)]
    return out


def orca(args, out):
    """Runs orca-opt; returns the objective points in evaluation order and a function from
    an evaluation count to the wall time at which it was reached (from the progress lines)."""
    t0 = time.perf_counter()
    p = subprocess.run([OPT] + args + ["--out", out], check=True, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    marks = [(0, 0.0)]
    for m in re.finditer(r"(\d+)/\d+ evaluations, (\d+) eval/s", p.stderr):
        e, rate = int(m.group(1)), float(m.group(2))
        if rate > 0:
            marks.append((e, e / rate))
    name = "archive.csv" if os.path.exists(os.path.join(out, "archive.csv")) else None
    pts = []
    if name:
        with open(os.path.join(out, name)) as f:
            for r in csv.DictReader(f):
                pts.append((float(r["w1"]), float(r["w2"])) if r["feasible"] == "true" else (9e9, 9e9))
    total = len(pts) if pts else 1
    marks.append((total, wall))

    def at(e):
        for (e0, t0_), (e1, t1) in zip(marks, marks[1:]):
            if e0 <= e <= e1 and e1 > e0:
                return t0_ + (t1 - t0_) * (e - e0) / (e1 - e0)
        return wall
    return pts, at, wall


class FmuProblem(ElementwiseProblem):
    """The paper's problem through fmpy: one instance, reset between runs, one DoStep."""

    def __init__(self, scenario):
        super().__init__(n_var=8, n_obj=2, xl=np.full(8, 0.5), xu=np.full(8, 1.5))
        self.settings, self.outputs = SCENARIOS[scenario]
        self.unzip = extract(FMU, unzipdir=tempfile.mkdtemp())
        md = read_model_description(self.unzip)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.types = {v.name: v.type for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="pymoo")
        self.fmu.instantiate()
        self.set0 = self.raw(np.ones(8))
        self.log = []
        self.t0 = None

    def raw(self, x):
        f = self.fmu
        f.reset()
        f.setupExperiment(startTime=0.0, stopTime=1.6)
        for n, v in self.settings.items():
            if self.types[n] == "Integer":
                f.setInteger([self.vr[n]], [int(v)])
            else:
                f.setReal([self.vr[n]], [float(v)])
        f.setReal([self.vr[n] for n in ADJUSTERS], list(map(float, x)))
        f.enterInitializationMode()
        f.exitInitializationMode()
        f.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.6)
        return f.getReal([self.vr[n] for n in self.outputs])

    def _evaluate(self, x, out, *args, **kwargs):
        if self.t0 is None:
            self.t0 = time.perf_counter()
        y = self.raw(x)
        w = [y[0] / self.set0[0], y[1] / self.set0[1]]
        self.log.append((time.perf_counter() - self.t0, w))
        out["F"] = w


def time_to(hvs, target, at):
    for k, h in enumerate(hvs):
        if h >= target:
            return at(k + 1)
    return None


def main():
    rows, ttq = [], []
    cases = [("hopa", "fmu"), ("wavy", "fmu")] + [(t, "test") for t in TESTS]
    only = os.environ.get("EGO_CASES")
    if only:
        cases = [c for c in cases if c[0] in only.split()]
    for name, kind in cases:
        res = {"ego": [], "nsga2_1000": [], "nsga2_6000": [], "pymoo": []}
        times = {"ego": [], "nsga2": [], "pymoo": []}
        traces = {}
        for seed in SEEDS:
            with tempfile.TemporaryDirectory() as d:
                if kind == "fmu":
                    base = ["optimise", "--algorithm", "nsga2", "--scenario", name, "--valves", "4", "--pop", "100", "--seed", str(seed), "--threads", "1"]
                    pe, ae, _ = orca(base + ["--algorithm", "ego", "--batch", "4", "--evals", "1000"], os.path.join(d, "ego"))
                    p1, _, _ = orca(base + ["--evals", "1000"], os.path.join(d, "n1"))
                    p6, a6, _ = orca(base + ["--evals", "6000"], os.path.join(d, "n6"))
                    prob = FmuProblem(name)
                    res_p = minimize(prob, NSGA2(pop_size=100), ("n_eval", 6000), seed=seed, verbose=False)
                    pp = [tuple(w) for _, w in prob.log]
                    tp = [t for t, _ in prob.log]
                    prob.fmu.terminate()
                    prob.fmu.freeInstance()
                    hv_pymoo = hypervolume(pp)
                else:
                    pe = p1 = p6 = None
                    out = {}
                    for alg, evals in (("ego", 1000), ("nsga2", 1000), ("nsga2", 6000)):
                        o = os.path.join(d, f"{alg}{evals}")
                        t0 = time.perf_counter()
                        subprocess.run([OPT, "benchmark", "--problem", name, "--vars", "8", "--evals", str(evals), "--pop", "100", "--seed", str(seed), "--algorithm", alg, "--out", o], check=True, capture_output=True)
                        with open(os.path.join(o, "summary.json")) as f:
                            out[(alg, evals)] = (json.load(f)["hypervolume"], time.perf_counter() - t0)
                    problem = get_problem(name, n_var=8, n_obj=2) if name == "dtlz2" else get_problem(name, n_var=8)
                    r = minimize(problem, NSGA2(pop_size=100), ("n_eval", 6000), seed=seed, verbose=False)
                    hv_pymoo = hypervolume(np.atleast_2d(r.F).tolist())
                    res["ego"].append(out[("ego", 1000)][0])
                    res["nsga2_1000"].append(out[("nsga2", 1000)][0])
                    res["nsga2_6000"].append(out[("nsga2", 6000)][0])
                    res["pymoo"].append(hv_pymoo)
                    continue
                res["ego"].append(hypervolume(pe))
                res["nsga2_1000"].append(hypervolume(p1))
                res["nsga2_6000"].append(hypervolume(p6))
                res["pymoo"].append(hv_pymoo)
                traces[seed] = (running_hv(pe), ae, running_hv(p6), a6, running_hv(pp), tp)
            print(name, seed, {k: round(v[-1], 5) for k, v in res.items()}, flush=True)
        med = {k: statistics.median(v) for k, v in res.items()}
        rows.append((name, med, res))
        if kind == "fmu":
            target = 0.99 * med["pymoo"]
            for seed, (he, ae, h6, a6, hp, tp) in traces.items():
                times["ego"].append(time_to(he, target, ae))
                times["nsga2"].append(time_to(h6, target, a6))
                times["pymoo"].append(time_to(hp, target, lambda e: tp[min(e, len(tp)) - 1]))
            ttq.append((name, target, times))
    lines = [
        f"Median archive hypervolume over seeds {SEEDS} (reference point 1.1 per objective), population 100; orca-opt ego: a Latin hypercube of 80, then batches of 4 (`--batch 4`), 1 thread.",
        "",
        "| problem | variables | orca-opt ego, 1,000 | orca-opt nsga2, 1,000 | orca-opt nsga2, 6,000 | pymoo NSGA-II, 6,000 | ego >= pymoo | ego range |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, med, res in rows:
        lines.append(f"| {name} | 8 | {med['ego']:.4f} | {med['nsga2_1000']:.4f} | {med['nsga2_6000']:.4f} | {med['pymoo']:.4f} | {'yes' if med['ego'] >= med['pymoo'] else 'no'} | {min(res['ego']):.4f} .. {max(res['ego']):.4f} |")
    if ttq:
        lines += ["", "Time to quality: wall time [s] until the archive reaches 99 % of pymoo's 6,000-evaluation median hypervolume (median over the seeds that reach it; how many did).", "",
                  "| problem | target HV | orca-opt ego | orca-opt nsga2 | pymoo + fmpy |", "|---|---|---|---|---|"]
        for name, target, times in ttq:
            def cell(v):
                got = [t for t in v if t is not None]
                return f"{statistics.median(got):.1f} ({len(got)}/{len(v)})" if got else f"not reached (0/{len(v)})"
            lines.append(f"| {name} | {target:.4f} | {cell(times['ego'])} | {cell(times['nsga2'])} | {cell(times['pymoo'])} |")
    text = "\n".join(lines) + "\n"
    name = os.environ.get("EGO_OUT", "ego-results.md")
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), name), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
