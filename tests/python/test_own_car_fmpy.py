"""Bring your own car, as fmpy sees the packaged FMU: the ISO 2631-1 comfort outputs agree
with an independent W_k weighting (scipy.signal: the standard's analog poles and zeros,
bilinear_zpk at 1 kHz, second-order sections) applied to the FMU's own seat.az series;
String parameters (a measured road file) are set by fmpy; an ISO 8608 road is the same in
two processes for one seed and differs for another."""

import hashlib
import os
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy import signal

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FMU = os.environ.get("ORCA_FMU", os.path.join(ROOT, "fmu", "OrcaRallyCar.fmu"))
STAGE = os.path.join(ROOT, "optimiser", "examples", "data", "stage-road.csv")
FS = 1000.0


def wk_zpk():
    """ISO 2631-1:1997 Annex A, W_k: band limiting (0.4 Hz high pass, 100 Hz low pass,
    Butterworth), a-v transition (f3 = f4 = 12.5 Hz, Q4 = 0.63), upward step (f5 = 2.37 Hz,
    Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91); as analog zeros, poles and gain."""
    w = lambda f: 2 * np.pi * f
    w1, w2, w3, w4, w5, w6 = w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35)
    q4, q5, q6 = 0.63, 0.91, 0.91
    num = np.polymul(np.polymul([1, 0, 0], [w2 ** 2]), np.polymul([1 / w3, 1], [1, w5 / q5, w5 ** 2]))
    den = np.polymul(np.polymul([1, np.sqrt(2) * w1, w1 ** 2], [1, np.sqrt(2) * w2, w2 ** 2]),
                     np.polymul([1 / w4 ** 2, 1 / (q4 * w4), 1], [1, w6 / q6, w6 ** 2]))
    return signal.tf2zpk(num, den)


def comfort(az):
    z, p, k = wk_zpk()
    zd, pd, kd = signal.bilinear_zpk(z, p, k, FS)
    aw = signal.sosfilt(signal.zpk2sos(zd, pd, kd), az)
    return np.sqrt(np.mean(aw ** 2)), (np.sum(aw ** 4) / FS) ** 0.25


def test_the_weighting_has_the_standard_gains():
    z, p, k = wk_zpk()
    f = np.array([1.0, 4.0, 8.0, 16.0])
    _, h = signal.freqs_zpk(z, p, k, worN=2 * np.pi * f)
    # ISO 2631-1 Table 3.
    assert np.allclose(np.abs(h), [0.482, 0.967, 1.036, 0.768], rtol=0.03)


@pytest.mark.parametrize("start", [
    {},
    {"road.profile": 2, "road.height": 0.05, "road.length": 2.0, "road.start": 1.0, "vehicle.v0": 15.0},
    {"road.profile": 3, "road.iso_class": 3, "road.seed": 4, "vehicle.v0": 20.0},
])
def test_comfort_outputs_match_an_independent_weighting(start):
    r = simulate_fmu(FMU, fmi_type="CoSimulation", output_interval=1e-3, start_values=start,
                     output=["seat.az", "objective.az_wk_rms", "objective.vdv"])
    rms, vdv = comfort(r["seat.az"])
    # docs/own-car.md's claim: the two implementations agree to 1e-13 (measured: within 5.2e-14
    # on these three roads; a Q4 of 0.6300001 instead of 0.63 fails all three).
    assert r["objective.az_wk_rms"][-1] == pytest.approx(rms, rel=1e-13, abs=0)
    assert r["objective.vdv"][-1] == pytest.approx(vdv, rel=1e-13, abs=0)
    assert rms > 0.5  # the jumps and roads shake the seat


def test_fmpy_sets_a_measured_road_file():
    r = simulate_fmu(FMU, fmi_type="CoSimulation", output_interval=1e-3,
                     start_values={"road.profile": 4, "road.file": STAGE},
                     output=["road.front.height", "road.rear.height", "objective.peak_az"])
    data = np.loadtxt(STAGE, delimiter=",", comments="#", skiprows=2)
    # The car covers about 40 m: the 0.12 m crest at 30 m passes under both wheels.
    covered = data[data[:, 0] <= 40.0]
    assert r["road.front.height"].max() == pytest.approx(covered[:, 1].max(), abs=3e-3)
    assert r["road.rear.height"].max() > 0.1
    assert np.isfinite(r["objective.peak_az"][-1])


SCRIPT = """
import hashlib, sys
from fmpy import simulate_fmu
r = simulate_fmu(sys.argv[1], fmi_type="CoSimulation", output_interval=1e-3,
                 start_values={"road.profile": 3, "road.iso_class": 4, "road.seed": int(sys.argv[2])},
                 output=["road.front.height"])
print(hashlib.sha256(r["road.front.height"].tobytes()).hexdigest())
"""


def test_an_iso_road_is_the_same_in_two_processes():
    digest = lambda seed: subprocess.run([sys.executable, "-c", SCRIPT, FMU, str(seed)], check=True,
                                         capture_output=True, text=True).stdout.strip()
    a, b, c = digest(9), digest(9), digest(10)
    assert a == b and len(a) == 64
    assert a != c
