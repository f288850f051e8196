"""The prototype's parameters (the first calibration, docs/MODEL.md §14), read from
modelDescription/first-calibration.csv, for the tests that check the prototype's figures:
they set these explicitly, so they hold whatever the FMU's start values are."""

import csv
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def first_calibration():
    """{name: value} of the first calibration."""
    with open(os.path.join(ROOT, "modelDescription", "first-calibration.csv"), newline="") as f:
        return {row["name"]: float(row["value"]) for row in csv.DictReader(f)}


def first_calibration_problem(path):
    """Writes the paper's hopa 4-way problem (adjusters 0.5 to 1.5, objectives normalised
    by set0) with the first calibration's values fixed, and returns its path."""
    lines = ['title = "hopa, 4-way dampers, first calibration"']
    for axle in ["front", "rear"]:
        for d in ["d1", "d2", "d3", "d4"]:
            lines += ["[[design]]", f'name = "damper.{axle}.{d}"', "lower = 0.5", "upper = 1.5",
                      "baseline = 1.0"]
    lines += ["[[scenario]]", 'name = "hopa"', "stop = 1.6",
              'set = { "road.profile" = 1, "road.height" = 0.14, "road.length" = 2.5, '
              '"road.start" = 1.5, "vehicle.v0" = 25.0 }']
    for name, output in [("w1", "objective.peak_pitch"), ("w2", "objective.peak_az")]:
        lines += ["[[objective]]", f'name = "{name}"', f'output = "{output}"', "normalise = true"]
    lines += ["[fixed]"] + [f'"{k}" = {v!r}' for k, v in first_calibration().items()]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path
