#!/usr/bin/env python3
"""Writes the sample data files of optimiser/examples/data/: a damper dyno curve per axle
and a logged stage profile. They are SYNTHETIC (made by the formulas below, not measured),
to show the file formats and to run the examples; replace them with your own measurements.

Formats (see docs/own-car.md):
- damper curve: header line, then stroke velocity [m/s], force [N] of the axle's dampers
  together (rebound positive, compression negative), strictly increasing in both columns,
  at least 3 points per branch;
- road profile: header line, then distance [m] from the front wheel centre at t = 0 and
  height [m], distances strictly increasing.

Run: python3 scripts/make-sample-data.py   (standard library only; deterministic)
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "optimiser", "examples", "data")

# Dyno velocities [m/s], as a damper dyno programme sweeps them.
SPEEDS = [0.025, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0]


def digressive(v, c_low, v_blow, c_high):
    """A bleed-then-blow-off shape: slope c_low at rest, c_high beyond the blow-off speed."""
    return c_high * v + (c_low - c_high) * v_blow * math.tanh(v / v_blow)


def curve(axle):
    # Per-axle totals (four dampers): rebound stiffer than compression, as rally dampers are.
    if axle == "front":
        comp, reb = (14000.0, 0.12, 2600.0), (60000.0, 0.09, 9000.0)
    else:
        comp, reb = (11000.0, 0.14, 4400.0), (42000.0, 0.10, 10500.0)
    rows = [(-v, -digressive(v, *comp)) for v in reversed(SPEEDS)]
    rows += [(v, digressive(v, *reb)) for v in SPEEDS]
    return rows


def stage():
    """200 m of a gravel stage: washboard ripple, two crests and a dip, sampled every 5 cm."""
    rows = []
    for k in range(4001):
        x = 0.05 * k
        z = 0.0
        if x > 2.0:
            z += 0.012 * math.sin(2 * math.pi * (x - 2.0) / 0.9)  # washboard, 0.9 m
            z += 0.02 * math.sin(2 * math.pi * (x - 2.0) / 7.3)  # long undulation
        for centre, height, length in [(30.0, 0.12, 3.0), (85.0, 0.09, 2.2)]:
            u = x - (centre - 0.5 * length)
            if 0.0 <= u <= length:
                z += 0.5 * height * (1 - math.cos(2 * math.pi * u / length))
        u = x - 140.0
        if 0.0 <= u <= 4.0:
            z -= 0.5 * 0.08 * (1 - math.cos(2 * math.pi * u / 4.0))  # a dip
        rows.append((x, z))
    return rows


def write(name, header, rows):
    path = os.path.join(OUT, name)
    with open(path, "w") as f:
        f.write("# SYNTHETIC sample data written by scripts/make-sample-data.py, not measured\n")
        f.write(header + "\n")
        for a, b in rows:
            f.write(f"{a:.6g},{b:.6g}\n")
    print("wrote", os.path.relpath(path))


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    for axle in ["front", "rear"]:
        rows = curve(axle)
        assert all(b[0] > a[0] and b[1] > a[1] for a, b in zip(rows, rows[1:])), axle
        write(f"{axle}-damper.csv", "stroke velocity [m/s],force [N]", rows)
    write("stage-road.csv", "distance [m],height [m]", stage())
