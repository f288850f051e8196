"""The FMI 3.0 FMU (fmu/OrcaRallyCar-fmi3.fmu) as fmpy sees it: a clean validation, the
description generated from the same variable table as the FMI 2.0 one (instantiation token
= GUID, unique value references, the same variables with their units, outputs, initial
unknowns, state derivatives and 36 event indicators), only FMI 3.0 symbols in its binary,
Co-Simulation objectives identical to the FMI 2.0 FMU's (to 1e-9), and Model Exchange under
fmpy's CVODE within 0.5 % of them."""

import os
import subprocess

import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from first_calibration import first_calibration

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FMU2 = os.path.join(ROOT, "fmu", "OrcaRallyCar.fmu")
FMU3 = os.path.join(ROOT, "fmu", "OrcaRallyCar-fmi3.fmu")
OBJECTIVES = ["objective.peak_pitch", "objective.peak_az", "objective.std_az",
              "objective.std_Fz_front", "objective.std_Fz_rear", "objective.az_wk_rms",
              "objective.vdv", "objective.max_coil_force_rear"]
WAVY = {"road.profile": 2, "road.height": 0.05, "road.length": 2.0, "road.start": 1.0, "vehicle.v0": 15.0}
CASES = {"hopa": {}, "wavy": WAVY, "hopa, other dampers": {"damper.front.d2": 1.7, "damper.rear.d4": 0.6}}


def test_validates_and_describes_the_same_model():
    assert validate_fmu(FMU3) == []
    md2, md3 = read_model_description(FMU2), read_model_description(FMU3)
    assert md3.fmiVersion == "3.0"
    assert md3.instantiationToken == md2.guid
    assert md3.modelExchange is not None and md3.coSimulation is not None
    assert md3.coSimulation.canHandleVariableCommunicationStepSize
    vrs = [v.valueReference for v in md3.modelVariables]
    assert len(vrs) == len(set(vrs)), "FMI 3.0 value references are unique"
    by2 = {v.name: v for v in md2.modelVariables}
    types = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}
    table = [v for v in md3.modelVariables if not v.name.startswith("event_indicator.")]
    assert [v.name for v in table] == [v.name for v in md2.modelVariables]
    for v in table:
        w = by2[v.name]
        assert v.type == types[w.type], v.name
        assert (v.causality, v.variability, v.unit) == (w.causality, w.variability, w.unit), v.name
        assert v.start == w.start, v.name
    assert len(md3.eventIndicators) == 36
    assert len(md3.derivatives) == 16
    assert [d.variable.derivative.name for d in md3.derivatives] == \
        [d.variable.derivative.name for d in md2.derivatives]
    assert [o.variable.name for o in md3.outputs] == [o.variable.name for o in md2.outputs]
    assert len(md3.initialUnknowns) == len(md2.initialUnknowns)


def test_the_binary_exports_fmi3_functions_only(tmp_path):
    d = extract(FMU3, unzipdir=str(tmp_path))
    so = os.path.join(d, "binaries", "x86_64-linux", "OrcaRallyCar.so")
    nm = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True)
    symbols = [line.split()[-1] for line in nm.stdout.splitlines() if line.strip()]
    assert symbols and all(s.startswith("fmi3") for s in symbols), symbols
    for f in ["fmi3InstantiateCoSimulation", "fmi3InstantiateModelExchange", "fmi3DoStep",
              "fmi3GetContinuousStateDerivatives", "fmi3GetEventIndicators", "fmi3UpdateDiscreteStates"]:
        assert f in symbols


@pytest.mark.parametrize("case", list(CASES))
def test_co_simulation_is_the_fmi2_fmus_and_model_exchange_agrees(case):
    start = CASES[case]
    cs2 = simulate_fmu(FMU2, fmi_type="CoSimulation", output_interval=1e-3, start_values=start, output=OBJECTIVES)
    cs3 = simulate_fmu(FMU3, fmi_type="CoSimulation", output_interval=1e-3, start_values=start, output=OBJECTIVES)
    me3 = simulate_fmu(FMU3, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-6,
                       output_interval=1e-3, start_values=start, output=OBJECTIVES)
    for name in OBJECTIVES:
        a = cs2[name][-1]
        assert cs3[name][-1] == pytest.approx(a, rel=1e-9), f"{case}: {name}"
        assert me3[name][-1] == pytest.approx(a, rel=5e-3), f"{case}: {name} (Model Exchange)"


def _open(kind, tmp_path, guid=None):
    from fmpy.fmi3 import FMU3Model, FMU3Slave
    md = read_model_description(FMU3)
    d = extract(FMU3, unzipdir=str(tmp_path / kind))
    cls = FMU3Model if kind == "me" else FMU3Slave
    fmu = cls(guid=guid or md.instantiationToken, unzipDirectory=d,
              modelIdentifier=md.modelExchange.modelIdentifier, instanceName="t")
    return md, fmu


def test_model_exchange_calls_through_fmpy(tmp_path):
    md, fmu = _open("me", tmp_path)
    fmu.instantiate()
    fmu.enterInitializationMode(startTime=0.0, stopTime=1.6)
    fmu.exitInitializationMode()
    assert fmu.getNumberOfContinuousStates() == 16
    assert fmu.getNumberOfEventIndicators() == 36
    need, terminate, _, _, defined, t_next = fmu.updateDiscreteStates()
    assert (need, terminate, defined) == (False, False, True)
    assert t_next == pytest.approx(1e-3)
    fmu.enterContinuousTimeMode()
    from ctypes import c_double
    z = (c_double * 36)()
    fmu.getEventIndicators(z, 36)
    # The event indicators are also variables, readable by value reference.
    vrs = [v.valueReference for v in md.modelVariables if v.name.startswith("event_indicator.")]
    assert len(vrs) == 36
    assert fmu.getFloat64(vrs) == list(z)
    # Tyre contact at rest: both deflections positive.
    name = {v.valueReference: v.name for v in md.modelVariables}
    assert name[vrs[0]] == "event_indicator.front.tyre_deflection" and z[0] > 0 and z[18] > 0
    # Arrays of scalars only: a wrong count is an error, said so.
    with pytest.raises(Exception):
        fmu.getFloat64([vrs[0]], nValues=2)
    # fmi3Error leaves the instance in its error state: terminating is refused, a reset is not.
    with pytest.raises(Exception):
        fmu.terminate()
    fmu.reset()
    fmu.freeInstance()


def test_co_simulation_calls_through_fmpy(tmp_path):
    md, fmu = _open("cs", tmp_path)
    fmu.instantiate()
    # The prototype's parameters, set explicitly (its figures hold whatever the start
    # values are).
    vr = {v.name: v.valueReference for v in md.modelVariables}
    for name, value in first_calibration().items():
        fmu.setFloat64([vr[name]], [value])
    fmu.enterInitializationMode(startTime=0.0, stopTime=1.6)
    fmu.exitInitializationMode()
    pitch = next(v.valueReference for v in md.modelVariables if v.name == "objective.peak_pitch")
    event, terminate, early, t = fmu.doStep(0.0, 1.6)
    assert (event, terminate, early, t) == (False, False, False, pytest.approx(1.6))
    assert abs(fmu.getFloat64([pitch])[0] * 180 / 3.141592653589793 - 11.90) < 0.12
    fmu.terminate()
    fmu.freeInstance()


def test_a_wrong_instantiation_token_is_refused(tmp_path):
    _, fmu = _open("cs", tmp_path, guid="{00000000-0000-0000-0000-000000000000}")
    messages = []
    with pytest.raises(Exception):
        fmu.instantiate(logMessage=lambda env, status, category, message: messages.append(message))
    assert any(b"wrong instantiationToken" in m for m in messages), messages


def test_messages_name_fmi3_functions_and_value_references(tmp_path):
    """Every message of an FMI 3.0 instance names the FMI 3.0 function that was called and
    the variable's FMI 3.0 value reference (its position in the FMI 3.0 description, not
    the FMI 2.0 one), and no message names an FMI 2.0 function."""
    md, fmu = _open("cs", tmp_path)
    md2 = read_model_description(FMU2)
    messages = []
    fmu.instantiate(loggingOn=True,
                    logMessage=lambda env, status, category, message: messages.append(message.decode()))
    vr3 = {v.name: v.valueReference for v in md.modelVariables}
    vr2 = {v.name: v.valueReference for v in md2.modelVariables}
    output = "objective.peak_pitch"
    assert vr3[output] != vr2[output], "the test needs a variable whose references differ"
    with pytest.raises(Exception):
        fmu.setFloat64([vr3[output]], [1.0])
    said = [m for m in messages if "cannot be set" in m]
    assert said and said[-1].startswith("fmi3SetFloat64: "), messages
    assert f'"{output}" (vr {vr3[output]})' in said[-1], said
    fmu.reset()
    with pytest.raises(Exception):
        fmu.enterInitializationMode(startTime=1.0, stopTime=0.5)
    assert any(m.startswith("fmi3EnterInitializationMode: stopTime = 0.5") for m in messages), messages
    fmu.reset()
    fmu.enterInitializationMode(startTime=0.0, stopTime=1.6)
    fmu.exitInitializationMode()
    with pytest.raises(Exception):
        fmu.doStep(0.25, 0.1)
    assert any(m.startswith("fmi3DoStep: currentCommunicationPoint = 0.25") for m in messages), messages
    fmu.reset()
    assert len(messages) >= 4
    assert not [m for m in messages if "fmi2" in m], messages
    fmu.freeInstance()
