"""orca-opt's FMI 3.0 import checked by fmpy: the fmi-import test oscillator
(fmi-import/testdata) is compiled here with the system C compiler and packed as an FMI 2.0
and an FMI 3.0 FMU; fmpy validates both, and orca-opt simulate gives the same time series
as fmpy's simulation of the FMI 3.0 FMU, and both follow the closed-form step response."""

import csv
import os
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPT = os.path.join(ROOT, "target", "release", "orca-opt")
DATA = os.path.join(ROOT, "fmi-import", "testdata")


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    d = tmp_path_factory.mktemp("oscillator")
    so = d / "oscillator.so"
    subprocess.run(["cc", "-shared", "-fPIC", "-O2", "-fvisibility=hidden", "-o", str(so),
                    os.path.join(DATA, "oscillator.c"), "-lm"], check=True)
    out = {}
    for version, platform in ((2, "linux64"), (3, "x86_64-linux")):
        path = d / f"oscillator{version}.fmu"
        with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
            z.write(os.path.join(DATA, f"modelDescription{version}.xml"), "modelDescription.xml")
            z.write(so, f"binaries/{platform}/oscillator.so")
        out[version] = str(path)
    return out


def exact(k, c, t):
    w = np.sqrt(k)
    z = c / (2 * w)
    wd = w * np.sqrt(1 - z * z)
    return 1 - np.exp(-z * w * t) * (np.cos(wd * t) + z * w / wd * np.sin(wd * t))


def test_fmpy_validates_both_packings(fmus):
    for path in fmus.values():
        assert validate_fmu(path) == []


def test_orca_opt_and_fmpy_agree_on_the_fmi3_fmu(fmus, tmp_path):
    k, c = 9.0, 1.2
    ref = simulate_fmu(fmus[3], stop_time=2.0, output_interval=0.01,
                       start_values={"k": k, "c": c, "n_sub": 20, "label": "fmpy"})
    out = tmp_path / "sim"
    subprocess.run([OPT, "simulate", "--fmu", fmus[3], "--set", f"k={k}", "--set", f"c={c}",
                    "--set", "n_sub=20", "--set", "label=orca", "--stop", "2", "--out", str(out)],
                   check=True, capture_output=True)
    with open(out / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(ref) == 201
    t = np.array([float(r["time"]) for r in rows])
    assert np.allclose(t, ref["time"], rtol=0, atol=1e-12)
    for name in ("x", "v", "peak", "iae"):
        ours = np.array([float(r[name]) for r in rows])
        assert np.allclose(ours, ref[name], rtol=1e-12, atol=1e-14), name
    assert np.max(np.abs(ref["x"] - exact(k, c, ref["time"]))) < 1e-9


def test_the_fmi3_fmu_ends_itself_in_fmpy_and_in_orca_opt(fmus, tmp_path):
    ref = simulate_fmu(fmus[3], stop_time=2.0, output_interval=0.01, start_values={"terminate_at": 0.5})
    out = tmp_path / "term"
    run = subprocess.run([OPT, "simulate", "--fmu", fmus[3], "--set", "terminate_at=0.5",
                          "--stop", "2", "--out", str(out)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    with open(out / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    assert float(rows[-1]["time"]) == 0.5
    assert ref["time"][-1] <= 0.51
    # Both stop at the model's own end: the state at 0.5 s is the same.
    i = int(np.argmin(np.abs(ref["time"] - 0.5)))
    assert abs(float(rows[-1]["x"]) - ref["x"][i]) < 1e-12
