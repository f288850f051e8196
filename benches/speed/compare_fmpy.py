"""Speed of orca-opt against the same FMU driven by fmpy.simulate_fmu with the same
communication step: evaluations per second of fmpy (on the already extracted FMU, with its
model description read once, which favours fmpy) against orca-opt's end-to-end hopa 4-way
study of 6,000 evaluations. Two steps: 1 ms (time histories, as a user of fmpy would
record them) and the whole 1.6 s run in one step (orca-opt's default, possible because the
objectives are computed inside the FMU). Writes benches/speed/results.md.

Run: bash benches/speed/run.sh"""

import json
import os
import pathlib
import random
import subprocess
import sys
import tempfile
import time

from fmpy import extract, read_model_description, simulate_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPT = os.path.join(ROOT, "target", "release", "orca-opt")
FMU = os.path.join(ROOT, "fmu", "OrcaRallyCar.fmu")
N_FMPY = 200
HOPA = {"road.profile": 1, "road.height": 0.14, "road.length": 2.5, "road.start": 1.5, "vehicle.v0": 25.0}
ADJUSTERS = [f"damper.{a}.d{k}" for a in ("front", "rear") for k in (1, 2, 3, 4)]


def fmpy_rate(step, n, tuned=True):
    """fmpy's evaluations per second: `tuned` reuses one extraction and one parsed model
    description; otherwise simulate_fmu is called on the .fmu file, as it usually is."""
    unzipdir = extract(FMU, unzipdir=tempfile.mkdtemp()) if tuned else FMU
    md = read_model_description(unzipdir) if tuned else None
    rng = random.Random(1)
    t0 = time.perf_counter()
    for _ in range(n):
        values = dict(HOPA)
        values.update({n: rng.uniform(0.5, 1.5) for n in ADJUSTERS})
        r = simulate_fmu(unzipdir, model_description=md, fmi_type="CoSimulation", start_values=values, stop_time=1.6, output_interval=step,
                         output=["objective.peak_pitch", "objective.peak_az"], validate=False)
        assert r["objective.peak_pitch"][-1] > 0
    return n / (time.perf_counter() - t0)


def orca_rate(threads, step):
    with tempfile.TemporaryDirectory() as out:
        cmd = [OPT, "optimise", "--algorithm", "nsga2", "--scenario", "hopa", "--valves", "4", "--evals", "6000", "--pop", "100", "--threads", str(threads), "--out", out]
        if step is not None:
            cmd += ["--step", str(step)]
        subprocess.run(cmd, check=True, capture_output=True)
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
    return s["evaluations_per_s"], s["wall_time_s"]


def main():
    cores = os.cpu_count() or 1
    lines = ["hopa, 4-way dampers, 6,000 evaluations, population 100. fmpy runs in one process; \"tuned\" reuses one extraction and one parsed model description, \"plain\" calls simulate_fmu on the .fmu file.", "",
             "| communication step | driver | evaluations/s | wall time for 6,000 [s] | orca-opt speed-up |", "|---|---|---|---|---|"]
    ok = True
    for label, step, n in [("1 ms", 1e-3, 20), ("1.6 s (one step)", None, N_FMPY)]:
        h = step if step is not None else 1.6
        tuned = fmpy_rate(h, n, tuned=True)
        plain = fmpy_rate(h, max(n // 4, 10), tuned=False)
        results = [(threads, *orca_rate(threads, step)) for threads in (1, cores)]
        best = results[-1][1]
        lines.append(f"| {label} | fmpy.simulate_fmu, plain | {plain:.0f} | {6000 / plain:.1f} | {best / plain:.1f} |")
        lines.append(f"| {label} | fmpy.simulate_fmu, tuned | {tuned:.0f} | {6000 / tuned:.1f} | {best / tuned:.1f} |")
        for threads, rate, wall in results:
            lines.append(f"| {label} | orca-opt, {threads} thread(s) | {rate:.0f} | {wall:.2f} | - |")
        ok &= results[-1][2] <= 10
    text = "\n".join(lines) + "\n"
    # The table goes beside this script, and to the terminal.
    pathlib.Path(__file__).resolve().with_name("results.md").write_text(text)
    print(text)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
