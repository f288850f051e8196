"""The FMU as a Model Exchange unit, integrated by fmpy's own CVODE (rtol 1e-6): its
objectives agree with the FMU's Co-Simulation to 0.5 % on the jump, the wavy road, an ISO
8608 road and a non-default damper setup; the objectives are computed from the states fmpy
integrates (time events on the 1 kHz grid), which an independent recomputation from the
recorded outputs confirms; and the Model Exchange part of the description is consistent."""

import os

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FMU = os.environ.get("ORCA_FMU", os.path.join(ROOT, "fmu", "OrcaRallyCar.fmu"))
OBJECTIVES = ["objective.peak_pitch", "objective.peak_az", "objective.std_az",
              "objective.std_Fz_front", "objective.std_Fz_rear", "objective.az_wk_rms"]
WAVY = {"road.profile": 2, "road.height": 0.05, "road.length": 2.0, "road.start": 1.0, "vehicle.v0": 15.0}
CASES = {
    "hopa": {},
    "wavy": WAVY,
    "iso": {"road.profile": 3, "road.iso_class": 3, "road.seed": 4, "vehicle.v0": 20.0},
    "hopa, stiff front rebound": {"damper.front.d3": 1.8, "damper.front.d4": 1.5, "damper.rear.d1": 0.6},
}


def model_exchange(start, output=OBJECTIVES):
    return simulate_fmu(FMU, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-6,
                        output_interval=1e-3, start_values=start, output=output)


@pytest.mark.parametrize("case", list(CASES))
def test_model_exchange_objectives_agree_with_co_simulation(case):
    start = CASES[case]
    cs = simulate_fmu(FMU, fmi_type="CoSimulation", output_interval=1e-3, start_values=start,
                      output=OBJECTIVES)
    me = model_exchange(start)
    for name in OBJECTIVES:
        a, b = cs[name][-1], me[name][-1]
        assert b == pytest.approx(a, rel=5e-3), f"{case}: {name} {b} against {a}"


def test_objectives_come_from_the_integrated_states():
    r = model_exchange(WAVY, output=["body.pitch", "seat.az", "objective.peak_pitch",
                                     "objective.std_az", "objective.samples"])
    # One sample per millisecond, at the time events, from fmpy's own states.
    assert r["objective.samples"][-1] == 1601
    grid = np.isclose((r["time"] * 1e3) % 1.0, 0.0, atol=1e-6) | np.isclose((r["time"] * 1e3) % 1.0, 1.0, atol=1e-6)
    t, idx = np.unique(np.round(r["time"][grid], 9), return_index=True)
    assert len(t) == 1601
    pitch = r["body.pitch"][grid][idx]
    az = r["seat.az"][grid][idx]
    assert r["objective.peak_pitch"][-1] == pytest.approx(np.max(np.abs(pitch)), rel=1e-9)
    assert r["objective.std_az"][-1] == pytest.approx(np.std(az), rel=1e-6)


def test_the_model_exchange_description():
    md = read_model_description(FMU)
    assert md.modelExchange is not None and md.modelExchange.modelIdentifier == "OrcaRallyCar"
    assert md.coSimulation is not None
    assert md.numberOfEventIndicators == 36
    states = [d.variable.derivative for d in md.derivatives]
    assert [s.name for s in states][:3] == ["state.body_x", "state.body_z", "state.body_pitch"]
    assert len(md.derivatives) == 16
    for d in md.derivatives:
        assert d.variable.name == f"der({d.variable.derivative.name})"
