#!/usr/bin/env python3
"""Writes the worked example of `orca-opt fit` (optimiser/examples/fit/): a SYNTHETIC logged
run made by the FMU itself at stated "true" values of four parameters, on the sample stage
road (optimiser/examples/data/stage-road.csv) at 20 m/s, with the noise and time shift a real
logger adds. `fit.toml` beside it starts from the FMU's own values and recovers the truth
(docs/fit.md shows true, start and fitted values side by side).

The log's channels, as a data logger writes them:
- seat_az [m/s2]: the seat accelerometer (FMU seat.az), noise 2 % of its standard deviation;
- pot_front, pot_rear [mm]: the damper potentiometers (suspension.*.stroke in m, times 1000),
  noise 2 % of their standard deviations;
- the logger samples at 200 Hz, and its clock runs 5 ms ahead: the value logged at t is the
  car's at t + 0.005 s.

Run: python3 scripts/make-fit-example.py   (needs target/release/orca-opt; deterministic)
"""
import csv
import os
import random
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
OUT = os.path.join(ROOT, "optimiser", "examples", "fit")
OPT = os.path.join(ROOT, "target", "release", "orca-opt")
ROAD = os.path.join(ROOT, "optimiser", "examples", "data", "stage-road.csv")

TRUE = {"tyre.Ct": 1800.0, "tyre.Kt": 430000.0, "spring.front.k_main": 92000.0, "spring.rear.k_main": 76000.0}
SETTINGS = {"road.profile": 4, "road.file": ROAD, "vehicle.v0": 20.0}
# The solver's tolerances of fit.toml (docs/fit.md: at the default ones the outputs move by
# up to 0.05 m/s2 in seat.az for a 1e-12 change of a parameter, which a fit cannot resolve).
SOLVER = {"solver.rtol": 1e-9, "solver.atol_position": 1e-9, "solver.atol_velocity": 1e-8, "solver.atol_force": 1e-5}
STOP = 4.0
SHIFT_STEPS = 5  # 5 ms at the 1 ms communication step
LOG_EVERY = 5  # 200 Hz
NOISE = 0.02
CHANNELS = [("seat_az", "seat.az", 1.0), ("pot_front", "suspension.front.stroke", 1000.0),
            ("pot_rear", "suspension.rear.stroke", 1000.0)]


def simulate(values, stop):
    with tempfile.TemporaryDirectory() as d:
        args = [OPT, "simulate", "--scenario", "hopa", "--stop", str(stop), "--force", "--out", d]
        for k, v in list(SETTINGS.items()) + list(SOLVER.items()) + list(values.items()):
            args += ["--set", f"{k}={v}"]
        subprocess.run(args, check=True, capture_output=True)
        with open(os.path.join(d, "timeseries.csv")) as f:
            rows = list(csv.reader(f))
    header = rows[0]
    return {h: [float(r[k]) for r in rows[1:]] for k, h in enumerate(header)}


def main():
    os.makedirs(OUT, exist_ok=True)
    run = simulate(TRUE, STOP + 0.05)
    rng = random.Random(20261221)
    t = run["time"]
    n = sum(1 for x in t if x <= STOP + 1e-9)
    columns = {}
    for name, output, scale in CHANNELS:
        y = [scale * v for v in run[output]]
        mean = sum(y[:n]) / n
        sd = (sum((v - mean) ** 2 for v in y[:n]) / n) ** 0.5
        columns[name] = [y[k + SHIFT_STEPS] + rng.gauss(0.0, NOISE * sd) for k in range(n)]
    path = os.path.join(OUT, "run1.csv")
    with open(path, "w") as f:
        f.write("# SYNTHETIC logged run written by scripts/make-fit-example.py, not measured: the FMU at\n")
        f.write("# " + ", ".join(f"{k} = {v}" for k, v in TRUE.items()) + ",\n")
        f.write("# on optimiser/examples/data/stage-road.csv at 20 m/s; 2 % noise; 200 Hz; the logger's clock 5 ms ahead\n")
        f.write("time," + ",".join(c[0] for c in CHANNELS) + "\n")
        for k in range(0, n, LOG_EVERY):
            f.write(f"{t[k]:.4f}," + ",".join(f"{columns[c[0]][k]:.6g}" for c in CHANNELS) + "\n")
    print("wrote", os.path.relpath(path))


if __name__ == "__main__":
    main()
