"""The paper's other jump criteria as fmpy reads them from the packaged FMU: each output
recomputed here, independently, from the 1 ms time series by its documented definition
(largest compression and coilover force per axle, peak seat a_x, loss of speed, jump length
and height over the longest phase with both tyres unloaded, settling time after the last
landing), and the same values whatever the output interval."""

import os

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FMU = os.environ.get("ORCA_FMU", os.path.join(ROOT, "fmu", "OrcaRallyCar.fmu"))
CRITERIA = ["objective.max_compression_front", "objective.max_compression_rear",
            "objective.max_coil_force_front", "objective.max_coil_force_rear", "objective.peak_ax",
            "objective.speed_loss", "objective.settling_time", "objective.jump_length",
            "objective.jump_height"]


def run(interval):
    return simulate_fmu(FMU, fmi_type="CoSimulation", output_interval=interval)


def longest_flight(air):
    best, k = None, 0
    while k < len(air):
        if air[k]:
            start = k
            while k < len(air) and air[k]:
                k += 1
            end = min(k, len(air) - 1)
            if best is None or end - start > best[1] - best[0]:
                best = (start, end)
        k += 1
    return best


def test_criteria_match_their_definitions():
    r = run(1e-3)
    last = {name: r[name][-1] for name in CRITERIA}
    for axle in ["front", "rear"]:
        assert last[f"objective.max_compression_{axle}"] == pytest.approx(
            max(0.0, -r[f"suspension.{axle}.stroke"].min()), rel=1e-12)
        coil = (r[f"suspension.{axle}.spring_force"] + r[f"suspension.{axle}.gas_force"]
                + r[f"suspension.{axle}.stop_force"] - r[f"damper.{axle}.force"])
        assert last[f"objective.max_coil_force_{axle}"] == pytest.approx(np.abs(coil).max(), rel=1e-9)
    assert last["objective.peak_ax"] == pytest.approx(np.abs(r["seat.accel_x"]).max(), rel=1e-12)
    assert last["objective.speed_loss"] == pytest.approx(r["body.vx"][0] - r["body.vx"].min(), rel=1e-12)
    air = (r["tyre.front.Fz"] <= 0) & (r["tyre.rear.Fz"] <= 0)
    a, b = longest_flight(air)
    assert 0.2 < r["time"][a] < 0.26 and 0.42 < r["time"][b] < 0.48
    assert last["objective.jump_length"] == pytest.approx(r["body.x"][b] - r["body.x"][a], rel=1e-12)
    assert last["objective.jump_height"] == pytest.approx(r["body.z"][a:b].max() - r["body.z"][0], rel=1e-12)
    landing = b
    unsettled = np.nonzero(np.abs(r["body.pitch_rate"]) > 0.1)[0][-1]
    assert last["objective.settling_time"] == pytest.approx(r["time"][unsettled] - r["time"][landing], abs=1e-12)
    # seat.accel_x itself, by a second route: central second differences of the seat point's
    # horizontal position x = X + x_s cos(pitch) + z_s sin(pitch) on the 1 ms grid.
    md = read_model_description(FMU)
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in ("seat.x", "seat.z")}
    xs, zs = start["seat.x"], start["seat.z"]
    pos = r["body.x"] + xs * np.cos(r["body.pitch"]) + zs * np.sin(r["body.pitch"])
    dt = r["time"][1] - r["time"][0]
    fd = (pos[2:] - 2 * pos[1:-1] + pos[:-2]) / dt ** 2
    ax = r["seat.accel_x"][1:-1]
    rms = np.sqrt(np.mean((fd - ax) ** 2)) / np.sqrt(np.mean(ax ** 2))
    assert rms < 0.05, rms


def test_criteria_do_not_depend_on_the_output_interval():
    a, b = run(1e-3), run(1.6 / 16)
    for name in CRITERIA:
        assert a[name][-1] == pytest.approx(b[name][-1], rel=1e-3, abs=1e-9), name
