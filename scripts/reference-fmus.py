#!/usr/bin/env python3
"""Builds the Modelica Association's Reference FMUs from a checkout of
github.com/modelica/Reference-FMUs (FMI 2.0 and 3.0, Co-Simulation, with gcc; no cmake
needed) and simulates each with `orca-opt simulate --fmu` and with fmpy's Co-Simulation at
the FMU's DefaultExperiment step, printing one line per FMU: samples, last time and the
largest difference of any output, or orca-opt's refusal.

    .venv/bin/python scripts/reference-fmus.py PATH/TO/Reference-FMUs [--out DIR]

The test suite cannot run this (it has no network and carries no third-party sources);
docs/reliability.md gives its last figures.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import zipfile

import numpy as np
from fmpy import read_model_description, simulate_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OPT = os.path.join(ROOT, "target", "release", "orca-opt")
MODELS = {
    2: ["BouncingBall", "Dahlquist", "Feedthrough", "Resource", "Stair", "VanDerPol"],
    3: ["BouncingBall", "Dahlquist", "Feedthrough", "Resource", "Stair", "VanDerPol",
        "StateSpace", "Roberts"],
}
PLATFORM = {2: "linux64", 3: "x86_64-linux"}


def build(src, version, model, work):
    """One FMU: the model's sources and the shared FMI layer compiled into its archive."""
    tree = os.path.join(work, f"{model}-fmi{version}")
    shutil.rmtree(tree, ignore_errors=True)
    binaries = os.path.join(tree, "binaries", PLATFORM[version])
    os.makedirs(binaries)
    subprocess.run(["gcc", "-shared", "-fPIC", "-O2", f"-DFMI_VERSION={version}",
                    "-DDISABLE_PREFIX", "-I" + os.path.join(src, "include"),
                    "-I" + os.path.join(src, model), os.path.join(src, model, "model.c"),
                    os.path.join(src, "src", f"fmi{version}Functions.c"),
                    os.path.join(src, "src", "cosimulation.c"),
                    "-o", os.path.join(binaries, model + ".so"), "-lm"], check=True)
    shutil.copy(os.path.join(src, model, f"FMI{version}.xml"),
                os.path.join(tree, "modelDescription.xml"))
    if model == "Resource":
        os.makedirs(os.path.join(tree, "resources"))
        shutil.copy(os.path.join(src, model, "y.txt"), os.path.join(tree, "resources"))
    fmu = tree + ".fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        for base, _, files in os.walk(tree):
            for f in files:
                path = os.path.join(base, f)
                z.write(path, os.path.relpath(path, tree))
    return fmu


def compare(fmu, out):
    name = os.path.basename(fmu)[:-4]
    de = read_model_description(fmu).defaultExperiment
    step = float(de.stepSize) if de and de.stepSize else 1e-3
    stop = float(de.stopTime) if de and de.stopTime else 1.0
    run = subprocess.run([OPT, "simulate", "--fmu", fmu, "--out", out, "--force"],
                         capture_output=True, text=True, timeout=900)
    if run.returncode != 0:
        first = (run.stderr.strip().splitlines() or [""])[0]
        return f"| {name} | refused, exit {run.returncode} | `{first}` |"
    with open(os.path.join(out, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    ref = simulate_fmu(fmu, fmi_type="CoSimulation", output_interval=step, stop_time=stop)
    columns = [c for c in rows[0] if c != "time" and c in ref.dtype.names]
    n = min(len(rows), len(ref))
    worst = max((float(np.max(np.abs(np.array([float(r[c]) for r in rows[:n]])
                                       - np.array(ref[c][:n], dtype=float))))
                 for c in columns), default=0.0)
    return (f"| {name} | {len(rows)} samples (fmpy {len(ref)}), last t {rows[-1]['time']} "
            f"(fmpy {ref['time'][-1]:g}), step {step:g} | {len(columns)} outputs, largest "
            f"difference {worst:.3g} |")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("source", help="a checkout of modelica/Reference-FMUs")
    p.add_argument("--out", default=os.path.join(ROOT, "out", "reference-fmus"))
    a = p.parse_args()
    if not os.path.exists(OPT):
        sys.exit(f"{OPT} is missing: run cargo build --release first")
    os.makedirs(a.out, exist_ok=True)
    print("| FMU | orca-opt simulate against fmpy | outputs |")
    print("|---|---|---|")
    for version, models in MODELS.items():
        for model in models:
            fmu = build(a.source, version, model, a.out)
            print(compare(fmu, os.path.join(a.out, "sim-" + os.path.basename(fmu)[:-4])))


if __name__ == "__main__":
    main()
