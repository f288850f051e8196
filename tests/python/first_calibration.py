"""The prototype's parameters (the first calibration, MODEL_SPEC section 14), read from
modelDescription/first-calibration.csv, for the tests that check the prototype's figures:
they set these explicitly, so they hold whatever the FMU's start values are."""

import csv
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def first_calibration():
    """{name: value} of the first calibration."""
    with open(os.path.join(ROOT, "modelDescription", "first-calibration.csv"), newline="") as f:
        return {row["name"]: float(row["value"]) for row in csv.DictReader(f)}
