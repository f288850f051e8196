"""The packaged FMU as an outside tool sees it: fmpy validation, Co-Simulation runs at two
output intervals, continuation from a serialized FMU state, and bad inputs that raise
fmpy's exception without killing the interpreter."""

import math
import os
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import extract, instantiate_fmu, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from first_calibration import first_calibration

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FMU = os.environ.get("ORCA_FMU", os.path.join(ROOT, "fmu", "OrcaRallyCar.fmu"))
# 34 functions of Co-Simulation and 10 of Model Exchange alone.
FMI2_FUNCTIONS = 44


@pytest.fixture(scope="module")
def unzipdir(tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu")
    return extract(FMU, unzipdir=str(d))


def test_validate_reports_no_problems():
    assert validate_fmu(FMU) == []
    fmpy_cli = shutil.which("fmpy") or os.path.join(os.path.dirname(os.sys.executable), "fmpy")
    out = subprocess.run([fmpy_cli, "validate", FMU], capture_output=True, text=True)
    assert "No problems found." in out.stdout, out.stdout + out.stderr
    assert out.returncode == 0


def test_archive_layout_and_exports(unzipdir):
    names = zipfile.ZipFile(FMU).namelist()
    for required in ["modelDescription.xml", "binaries/linux64/OrcaRallyCar.so", "documentation/index.html"]:
        assert required in names
    assert not any("\\" in n for n in names)
    so = os.path.join(unzipdir, "binaries", "linux64", "OrcaRallyCar.so")
    nm = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True)
    symbols = sorted(line.split()[-1] for line in nm.stdout.splitlines() if line.strip())
    assert len(symbols) == FMI2_FUNCTIONS, symbols
    assert all(s.startswith("fmi2") for s in symbols), symbols
    md = read_model_description(FMU)
    assert md.coSimulation.modelIdentifier == "OrcaRallyCar"
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    doc = open(os.path.join(unzipdir, "documentation", "index.html"), encoding="utf-8").read()
    assert "Bad-input policy" in doc and "damper.front.d1" in doc


def run(output_interval, **kw):
    return simulate_fmu(FMU, fmi_type="CoSimulation", output_interval=output_interval, **kw)


@pytest.mark.parametrize("interval", [1e-3, 1.6 / 500])
def test_cosimulation_reproduces_set0(interval):
    # The prototype's parameters, set explicitly (its figures hold whatever the start
    # values are).
    r = run(interval, start_values=first_calibration())
    assert math.isclose(r["time"][-1], 1.6, rel_tol=0, abs_tol=1e-12)
    pitch_deg = np.degrees(r["body.pitch"])
    assert 11.7 < pitch_deg.max() < 12.1
    # The objectives are computed inside the FMU on its own 1 kHz grid: they do not
    # depend on the master's output interval.
    assert math.isclose(np.degrees(r["objective.peak_pitch"][-1]), 11.90, rel_tol=0.01)
    assert math.isclose(r["objective.peak_az"][-1] / 9.81, 3.91, rel_tol=0.01)
    assert r["suspension.rear.stroke"].min() < -0.13
    assert np.all(np.isfinite(r["seat.az"]))


def test_objectives_agree_between_intervals():
    a = run(1e-3)
    b = run(1.6 / 500)
    for name in ["objective.peak_pitch", "objective.peak_az", "objective.std_az", "objective.max_std_Fz"]:
        assert math.isclose(a[name][-1], b[name][-1], rel_tol=1e-3), name


def test_continue_from_serialized_state(unzipdir):
    md = read_model_description(unzipdir)
    fmu = instantiate_fmu(unzipdir, md, fmi_type="CoSimulation")
    first = simulate_fmu(unzipdir, model_description=md, stop_time=0.5, output_interval=1e-3, fmu_instance=fmu, terminate=False, set_stop_time=False)
    state = fmu.getFMUState()
    blob = fmu.serializeFMUState(state)
    fmu.freeFMUState(state)
    fmu.terminate()
    fmu.freeInstance()
    assert math.isclose(first["time"][-1], 0.5)
    rest = simulate_fmu(unzipdir, fmi_type="CoSimulation", start_time=0.5, stop_time=1.6, output_interval=1e-3, fmu_state=blob, set_stop_time=False)
    whole = simulate_fmu(unzipdir, fmi_type="CoSimulation", stop_time=1.6, output_interval=1e-3, set_stop_time=False)
    for name in ["objective.peak_pitch", "objective.peak_az", "body.x", "seat.az"]:
        assert rest[name][-1] == whole[name][-1], name


@pytest.mark.parametrize("name,value", [("vehicle.mass_body", float("nan")), ("tyre.Kt", float("inf")), ("road.height", 5.0), ("vehicle.v0", -1.0)])
def test_bad_start_values_raise_and_the_interpreter_survives(name, value, capfd):
    # fmpy's default logger prints the FMU's messages. (A custom `logger=` is avoided: fmpy's
    # logging.so keeps a process-global pointer to the first Python logger it is given.)
    with pytest.raises(FMICallException):
        simulate_fmu(FMU, fmi_type="CoSimulation", start_values={name: value}, validate=False)
    printed = capfd.readouterr().out
    assert name in printed and "rejected" in printed, printed
    ok = run(0.01, stop_time=0.1)
    assert ok["time"][-1] == pytest.approx(0.1)


def test_meaningless_combination_is_refused_at_initialisation(capfd):
    with pytest.raises(FMICallException):
        simulate_fmu(FMU, fmi_type="CoSimulation", start_values={"vehicle.l1": 3.0}, validate=False)
    assert "vehicle.l1" in capfd.readouterr().out


def test_wavy_scenario():
    # The prototype's parameters, set explicitly (its figures hold whatever the start
    # values are).
    r = simulate_fmu(FMU, fmi_type="CoSimulation", output_interval=1e-2,
                     start_values={**first_calibration(), "road.profile": 2, "road.height": 0.05, "road.length": 2.0, "road.start": 1.0, "vehicle.v0": 15.0})
    assert math.isclose(r["objective.std_az"][-1] / 9.81, 0.820, rel_tol=0.01)
    assert math.isclose(r["objective.std_Fz_front"][-1], 10140.0, rel_tol=0.01)
