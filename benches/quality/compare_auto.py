"""Time to quality of `--algorithm auto` beside `nsga2`, `ego` and pymoo 0.6.2 NSGA-II, side
by side in one run: the wall time until the archive (every design evaluated so far) reaches
99 % of pymoo's median hypervolume (reference point 1.1 per objective) after PYMOO_EVALS
evaluations; the median over the seeds that reach it within the budget, and how many did.
Every orca-opt run is single-threaded (`--threads 1`), population 100.

Rows: the paper's hopa and wavy problems (4-way dampers, 8 variables; pymoo drives the same
FMU through fmpy, one process, the instance reused, one DoStep per run); ZDT1, ZDT2, ZDT3 and
DTLZ2 with 8 variables (`orca-opt benchmark`, its summary's trace; pymoo on its own
vectorised problems); and the slow case, hopa with tolerances 10,000 times tighter
(benches/quality/slow-hopa.toml, about 17 times the cost of a run; pymoo sets the same
tolerances through fmpy). Then `orca-opt optimise` as a user runs it (hopa, 6,000
evaluations, all cores): auto against nsga2, wall time until pymoo's median hypervolume.
Writes benches/quality/auto-results.md.

Run: bash benches/quality/run.sh auto   (AUTO_CASES and AUTO_SEEDS choose rows and seeds;
two streams at once, as docs/auto.md ran it: AUTO_CASES="hopa wavy" and
AUTO_CASES="zdt1 zdt2 zdt3 dtlz2 slow default")"""

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.core.problem import Problem
from pymoo.optimize import minimize
from pymoo.problems import get_problem

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_ego as ce  # noqa: E402

OPT, ROOT = ce.OPT, ce.ROOT
SEEDS = [int(s) for s in os.environ.get("AUTO_SEEDS", "1 2 3").split()]
SLOW = os.path.join(ROOT, "benches", "quality", "slow-hopa.toml")
SLOW_FIXED = {"solver.rtol": 1e-10, "solver.atol_position": 1e-12, "solver.atol_velocity": 1e-10, "solver.atol_force": 1e-6, "solver.h_max": 1e-4}
# Budgets: orca-opt per algorithm, and pymoo's (which sets the target).
FMU_BUDGET = {"auto": 6000, "nsga2": 6000, "ego": 500}
# On the waves the models lead the whole run, at about 0.1 s an iteration of 4: auto's
# budget there is cut to what the time to quality needs (it reaches the target in about 100).
AUTO_BUDGET = {"wavy": 1000}
TEST_BUDGET = {"auto": 6000, "nsga2": 6000, "ego": 300}
SLOW_BUDGET = {"auto": 1000, "nsga2": 3000, "ego": 500}
PYMOO_EVALS = {"fmu": 6000, "test": 6000, "slow": 3000}
# The test problems' runs take tens of milliseconds, the machine's jitter as much: each
# auto, nsga2 and pymoo run there is repeated and its median time taken (evaluation counts
# and hypervolumes are the same in every repetition).
REPEAT = int(os.environ.get("AUTO_REPEAT", "7"))


class SlowProblem(ce.FmuProblem):
    """hopa through fmpy with the slow case's tolerances."""

    def __init__(self):
        super().__init__("hopa")
        self.settings = dict(self.settings, **SLOW_FIXED)
        self.set0 = self.raw(np.ones(8))


class Logged(Problem):
    """A pymoo test problem, vectorised, logging each design's objectives and time."""

    def __init__(self, inner):
        super().__init__(n_var=inner.n_var, n_obj=inner.n_obj, xl=inner.xl, xu=inner.xu)
        self.inner, self.log, self.t0 = inner, [], None

    def _evaluate(self, x, out, *args, **kwargs):
        if self.t0 is None:
            self.t0 = time.perf_counter()
        f = self.inner.evaluate(x, return_values_of=["F"])
        t = time.perf_counter() - self.t0
        self.log += [(t, tuple(r)) for r in np.atleast_2d(f).tolist()]
        out["F"] = f


def pymoo_fmu(problem, evals, seed):
    minimize(problem, NSGA2(pop_size=100), ("n_eval", evals), seed=seed, verbose=False)
    pts = [tuple(w) for _, w in problem.log]
    times = [t for t, _ in problem.log]
    problem.fmu.terminate()
    problem.fmu.freeInstance()
    return ce.running_hv(pts), (lambda e: times[min(e, len(times)) - 1])


def pymoo_test(name, seed):
    inner = get_problem(name, n_var=8, n_obj=2) if name == "dtlz2" else get_problem(name, n_var=8)
    p = Logged(inner)
    minimize(p, NSGA2(pop_size=100), ("n_eval", PYMOO_EVALS["test"]), seed=seed, verbose=False)
    pts = [w for _, w in p.log]
    times = [t for t, _ in p.log]
    return ce.running_hv(pts), (lambda e: times[min(e, len(times)) - 1])


# auto's cost ratio: timed on the first batch ("measure", as the tables of docs/auto.md were
# measured), or AUTO_COST_RATIO=default for the problem's modelled ratio (today's default,
# 512 per simulation of an FMU), or a number.
COST_RATIO = os.environ.get("AUTO_COST_RATIO", "measure")


def cost_args(alg):
    return ["--cost-ratio", COST_RATIO] if alg == "auto" and COST_RATIO != "default" else []


def orca_fmu(args, d, alg, evals):
    pts, at, wall = ce.orca(args + ["--algorithm", alg, "--evals", str(evals), "--batch", "4"] + cost_args(alg), d)
    summary = json.load(open(os.path.join(d, "summary.json")))
    return ce.running_hv(pts), at, summary


def orca_test(name, alg, evals, seed, d):
    """`benchmark` run; the running hypervolume from its per-generation trace."""
    t0 = time.perf_counter()
    subprocess.run([OPT, "benchmark", "--problem", name, "--vars", "8", "--evals", str(evals), "--pop", "100",
                    "--seed", str(seed), "--algorithm", alg, "--batch", "4", "--out", d] + cost_args(alg),
                   check=True, capture_output=True)
    wall = time.perf_counter() - t0
    s = json.load(open(os.path.join(d, "summary.json")))
    # The process's start-up counts: the trace's clock starts with the run.
    start = wall - s["wall_time_s"]
    trace = [(r["evaluations"], start + r["seconds"], r["hypervolume"]) for r in s["trace"]]
    return trace, s


def first(trace, target):
    return next((t for e, t, h in trace if h >= target), None)


def median_of(times):
    """The median of repeated runs' times; None where they do not reach the target."""
    return None if any(t is None for t in times) else statistics.median(times)


def cell(v):
    got = [t for t in v if t is not None]
    return f"{statistics.median(got):.2f} ({len(got)}/{len(v)})" if got else f"not reached (0/{len(v)})"


def share(summaries):
    """auto's share of designs proposed by the surrogate, median over the seeds."""
    s = [p["portfolio"]["surrogate_designs"] / max(1, p["evaluations"]) for p in summaries]
    return f"{100 * statistics.median(s):.0f} %"


def main():
    cases = os.environ.get("AUTO_CASES", "hopa wavy zdt1 zdt2 zdt3 dtlz2 slow default").split()
    rows, evals_rows, notes = [], [], []
    for name in cases:
        if name == "default":
            continue
        times = {k: [] for k in ("auto", "nsga2", "ego", "pymoo")}
        evals_to = {k: [] for k in ("auto", "nsga2", "ego")}
        runs = {k: [] for k in ("auto", "nsga2", "ego")}
        traces = []
        for seed in SEEDS:
            with tempfile.TemporaryDirectory() as d:
                if name in ("hopa", "wavy", "slow"):
                    kind = "slow" if name == "slow" else "fmu"
                    budget = SLOW_BUDGET if kind == "slow" else FMU_BUDGET
                    base = ["optimise", "--problem", SLOW] if kind == "slow" else ["optimise", "--scenario", name, "--valves", "4"]
                    base += ["--pop", "100", "--seed", str(seed), "--threads", "1"]
                    got = {}
                    for alg in ("auto", "nsga2", "ego"):
                        evals = AUTO_BUDGET.get(name, budget[alg]) if alg == "auto" else budget[alg]
                        hv, at, s = orca_fmu(base, os.path.join(d, alg), alg, evals)
                        got[alg] = (hv, at)
                        runs[alg].append(s)
                    prob = SlowProblem() if kind == "slow" else ce.FmuProblem(name)
                    got["pymoo"] = pymoo_fmu(prob, PYMOO_EVALS[kind], seed)
                    traces.append(got)
                    final = got["pymoo"][0][-1]
                else:
                    got = {}
                    for alg in ("auto", "nsga2", "ego"):
                        got[alg] = []
                        for r in range(1 if alg == "ego" else REPEAT):
                            trace, s = orca_test(name, alg, TEST_BUDGET[alg], seed, os.path.join(d, f"{alg}{r}"))
                            got[alg].append(trace)
                        runs[alg].append(s)
                    got["pymoo"] = [pymoo_test(name, seed) for _ in range(REPEAT)]
                    traces.append(got)
                    final = got["pymoo"][0][0][-1]
                print(name, seed, "pymoo", round(final, 5), flush=True)
        reps = lambda g: g["pymoo"] if isinstance(g["pymoo"], list) else [g["pymoo"]]
        target = 0.99 * statistics.median(reps(g)[0][0][-1] for g in traces)
        for got in traces:
            times["pymoo"].append(median_of([ce.time_to(hv, target, at) for hv, at in reps(got)]))
            for alg in ("auto", "nsga2", "ego"):
                if name in ("hopa", "wavy", "slow"):
                    hv, at = got[alg]
                    times[alg].append(ce.time_to(hv, target, at))
                    k = next((i + 1 for i, h in enumerate(hv) if h >= target), None)
                else:
                    times[alg].append(median_of([first(t, target) for t in got[alg]]))
                    k = next((e for e, t, h in got[alg][0] if h >= target), None)
                evals_to[alg].append(k)
        print(name, target, {k: cell(v) for k, v in times.items()}, flush=True)
        rows.append((name, target, times, share(runs["auto"])))
        evals_rows.append((name, evals_to))
    lines = []
    if rows:
        lines += [
            f"Time to quality: wall time [s] until the archive reaches 99 % of pymoo's median hypervolume after {PYMOO_EVALS['fmu']:,} evaluations ({PYMOO_EVALS['slow']:,} on the slow case), median over seeds {SEEDS} that reach it (how many did; on the test problems each seed's time is the median of {REPEAT} repetitions of the auto, nsga2 and pymoo runs); every orca-opt run on one thread, population 100, EGO and auto `--batch 4`. Budgets: auto {FMU_BUDGET['auto']} (wavy {AUTO_BUDGET['wavy']}), nsga2 {FMU_BUDGET['nsga2']}, ego {FMU_BUDGET['ego']} evaluations on hopa and wavy; {TEST_BUDGET['auto']}, {TEST_BUDGET['nsga2']}, {TEST_BUDGET['ego']} on the test problems; {SLOW_BUDGET['auto']}, {SLOW_BUDGET['nsga2']}, {SLOW_BUDGET['ego']} on the slow case.",
            "",
            "| problem | target HV | auto | nsga2 | ego | pymoo (+ fmpy) | auto / faster of nsga2, ego | auto's designs from the surrogate |",
            "|---|---|---|---|---|---|---|---|",
        ]
        for name, target, times, sh in rows:
            med = {k: statistics.median([t for t in v if t is not None]) if any(t is not None for t in v) else None for k, v in times.items()}
            best = min(v for v in (med["nsga2"], med["ego"]) if v is not None) if (med["nsga2"] or med["ego"]) else None
            ratio = f"{med['auto'] / best:.2f}" if med["auto"] and best else "-"
            lines.append(f"| {name} | {target:.4f} | {cell(times['auto'])} | {cell(times['nsga2'])} | {cell(times['ego'])} | {cell(times['pymoo'])} | {ratio} | {sh} |")
        lines += ["", "Evaluations to the target (median over the seeds that reach it):", "",
                  "| problem | auto | nsga2 | ego |", "|---|---|---|---|"]
        for name, ev in evals_rows:
            def ecell(v):
                got = [e for e in v if e is not None]
                return f"{statistics.median(got):.0f} ({len(got)}/{len(v)})" if got else f"not reached (0/{len(v)})"
            lines.append(f"| {name} | {ecell(ev['auto'])} | {ecell(ev['nsga2'])} | {ecell(ev['ego'])} |")
    if "default" in cases:
        # The user's command: hopa, 6,000 evaluations, all cores, auto (the default) against
        # nsga2, one after the other per seed; pymoo's median hypervolume as the target.
        pymoo_final = []
        res = {"auto": [], "nsga2": []}
        for seed in SEEDS:
            prob = ce.FmuProblem("hopa")
            hv, _ = pymoo_fmu(prob, 6000, seed)
            pymoo_final.append(hv[-1])
        target = statistics.median(pymoo_final)
        for seed in SEEDS:
            for alg in ("auto", "nsga2"):
                with tempfile.TemporaryDirectory() as d:
                    args = ["optimise", "--algorithm", alg, "--evals", "6000", "--seed", str(seed)] + cost_args(alg)
                    pts, at, wall = ce.orca(args, os.path.join(d, "o"))
                    hv = ce.running_hv(pts)
                    res[alg].append((ce.time_to(hv, target, at), hv[-1], wall, hv, at))
            # auto's archive when NSGA-II's whole run has ended: the hypervolume of the
            # designs auto had evaluated by that wall time.
            _, _, _, hv_a, at_a = res["auto"][-1]
            n_wall = res["nsga2"][-1][2]
            done = [k for k in range(len(hv_a)) if at_a(k + 1) <= n_wall]
            res["auto"][-1] += (hv_a[done[-1]] if done else 0.0,)
            print("default", seed, [res["auto"][-1][i] for i in (0, 1, 2, 5)], [res["nsga2"][-1][i] for i in (0, 1, 2)], flush=True)
        lines += ["", f"`orca-opt optimise --evals 6000 --seed S` (hopa, all cores), auto against `--algorithm nsga2`: wall time [s] until pymoo's median hypervolume after 6,000 evaluations ({target:.4f}), the final hypervolume, the whole run's wall time, and auto's hypervolume at the wall time NSGA-II's whole run took, per seed.", "",
                  "| seed | auto: to target | auto: final HV | auto: wall | nsga2: to target | nsga2: final HV | nsga2: wall | auto: HV at nsga2's wall |", "|---|---|---|---|---|---|---|---|"]
        fmt = lambda v: "not reached" if v is None else f"{v:.2f}"
        for seed, a, n in zip(SEEDS, res["auto"], res["nsga2"]):
            lines.append(f"| {seed} | {fmt(a[0])} | {a[1]:.4f} | {a[2]:.1f} | {fmt(n[0])} | {n[1]:.4f} | {n[2]:.1f} | {a[5]:.4f} |")
    text = "\n".join(lines) + "\n"
    name = os.environ.get("AUTO_OUT", "auto-results.md")
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), name), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
