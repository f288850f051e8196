"""`orca-opt fit` checked through fmpy: the residuals it reports at the fitted values are the
ones fmpy's own run of the FMU gives (scipy's cubic Hermite interpolation onto the log's
times, the loss's normalisation written again here), its Jacobian agrees with a central
finite-difference computation through fmpy (and its shift column with the spline's
derivative), and its report renders in headless Chromium with the correlation heat map and
a logged/start/fitted figure and a residual figure per channel."""

import csv
import json
import os
import shutil
import re
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu
from playwright.sync_api import sync_playwright
from scipy.interpolate import CubicHermiteSpline

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPT = os.path.join(ROOT, "target", "release", "orca-opt")
FMU = os.environ.get("ORCA_FMU", os.path.join(ROOT, "fmu", "OrcaRallyCar.fmu"))
EXAMPLE = os.path.join(ROOT, "optimiser", "examples", "fit")
STAGE = os.path.join(ROOT, "optimiser", "examples", "data", "stage-road.csv")
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
SOLVER = {"solver.rtol": 1e-9, "solver.atol_position": 1e-9, "solver.atol_velocity": 1e-8, "solver.atol_force": 1e-5}
CHANNELS = [("seat_az", "seat.az", 1.0), ("pot_front", "suspension.front.stroke", 0.001),
            ("pot_rear", "suspension.rear.stroke", 0.001)]
STOP = 4.0
SHIFT = (-0.02, 0.02)


@pytest.fixture(scope="module")
def fitted(tmp_path_factory):
    out = tmp_path_factory.mktemp("fit") / "out"
    subprocess.run([OPT, "fit", "--problem", os.path.join(EXAMPLE, "fit.toml"), "--starts", "0", "--out", str(out)],
                   check=True, capture_output=True)
    with open(out / "fit.json") as f:
        summary = json.load(f)
    with open(out / "jacobian.csv") as f:
        rows = list(csv.reader(f))
    return out, summary, rows[0], rows[1:]


def log_channels():
    with open(os.path.join(EXAMPLE, "run1.csv")) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header = rows[0]
    data = np.array([[float(c) for c in r] for r in rows[1:]])
    t = data[:, header.index("time")]
    # The samples every shift within the bounds keeps inside the run.
    used = (t >= -SHIFT[0]) & (t <= STOP - SHIFT[1])
    return t[used], {c: data[used, header.index(c)] * scale for c, _, scale in CHANNELS}


def simulate(values):
    start = {"road.profile": 4, "road.file": STAGE, "vehicle.v0": 20.0, **SOLVER, **values}
    r = simulate_fmu(FMU, fmi_type="CoSimulation", stop_time=STOP, output_interval=1e-3, start_values=start,
                     output=[o for _, o, _ in CHANNELS])
    return r["time"], {o: r[o] for _, o, _ in CHANNELS}


def residuals(values, shift):
    """The normalised residuals as docs/fit.md defines them, in orca-opt's order (channel by
    channel, sample by sample): sqrt(weight / n) (simulated - logged) / sd(logged)."""
    t_log, logged = log_channels()
    t, sim = simulate(values)
    out = []
    for column, output, _ in CHANNELS:
        y = logged[column]
        spline = CubicHermiteSpline(t, sim[output], np.gradient(sim[output], t))
        out.append(np.sqrt(1.0 / len(y)) * (spline(t_log + shift) - y) / y.std())
    return np.concatenate(out)


def true_values():
    """The values the synthetic log was made at, from its own header (written by
    scripts/make-fit-example.py), and the logger's clock offset [s]."""
    with open(os.path.join(EXAMPLE, "run1.csv")) as f:
        header = "".join(line[1:] for line in f if line.startswith("#"))
    values = {m.group(1): float(m.group(2)) for m in re.finditer(r"([A-Za-z_][A-Za-z_.]*) = ([0-9.]+)", header)}
    ahead = float(re.search(r"clock (\d+) ms ahead", header).group(1)) / 1000
    return values, ahead


def test_the_example_recovers_the_values_its_log_was_made_at(fitted):
    """docs/fit.md's worked example: every parameter within 0.2 % of the value the log was
    made at, the logger's 5 ms clock offset within 0.02 ms (issue 42 item 17: this was
    never compared with the truth)."""
    _, summary, _, _ = fitted
    truth, ahead = true_values()
    assert set(truth) == set(summary["parameters"]), (truth, summary["parameters"].keys())
    for name, true in truth.items():
        got = summary["parameters"][name]["value"]
        assert abs(got / true - 1) < 2e-3, f"{name}: {got} against {true}"
    shift = summary["shift"]["run1.csv"]["value"]
    assert abs(shift - ahead) < 2e-5, f"shift {shift} against {ahead}"


def test_residuals_and_jacobian_agree_with_fmpy(fitted):
    _, summary, header, rows = fitted
    names = [n for n in summary["names"] if not n.startswith("shift")]
    values = {n: summary["parameters"][n]["value"] for n in names}
    shift = list(summary["shift"].values())[0]["value"]
    reported = np.array([float(r[3]) for r in rows])
    mine = residuals(values, shift)
    assert len(mine) == len(reported)
    scale = np.abs(reported).max()
    assert np.abs(mine - reported).max() <= 1e-6 * scale, np.abs(mine - reported).max() / scale
    # The Jacobian: each parameter by central differences through fmpy (0.2 % of its range),
    # against orca-opt's forward differences (1 % of it); the shift by the spline's slope.
    for k, n in enumerate(names):
        p = summary["parameters"][n]
        h = 0.002 * (p["upper"] - p["lower"])
        up = residuals({**values, n: values[n] + h}, shift)
        down = residuals({**values, n: values[n] - h}, shift)
        central = (up - down) / (2 * h)
        column = np.array([float(r[4 + k]) for r in rows])
        rel = np.linalg.norm(column - central) / np.linalg.norm(central)
        print(f"{n}: Jacobian column within {rel:.2%} of fmpy's central difference")
        assert rel < 0.03, (n, rel)
    eps = 1e-5
    central = (residuals(values, shift + eps) - residuals(values, shift - eps)) / (2 * eps)
    column = np.array([float(r[4 + len(names)]) for r in rows])
    rel = np.linalg.norm(column - central) / np.linalg.norm(central)
    assert rel < 0.01, rel


def test_the_report_renders_with_its_figures(fitted):
    out, summary, _, _ = fitted
    if not os.path.exists(CHROMIUM):
        pytest.fail("chromium is not installed (scripts/test.sh installs Debian's chromium)")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=["--no-sandbox", "--disable-gpu"])
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.goto("file://" + str(out / "report.html"))
        page.wait_for_function("document.documentElement.dataset.scripts === 'done'"
                               " && document.querySelectorAll('.js-plotly-plot').length"
                               " >= document.querySelectorAll('div.plot').length", timeout=20000)
        assert errors == []
        # The heat map, then per channel the series and the residual.
        assert page.evaluate("document.querySelectorAll('.js-plotly-plot').length") == 1 + 2 * len(CHANNELS)
        heat = page.evaluate("document.querySelector('.js-plotly-plot').data[0].type")
        assert heat == "heatmap"
        traces = page.evaluate("[...document.querySelectorAll('.js-plotly-plot')][1].data.map(d => d.name)")
        assert traces == ["logged", "start", "fitted"]
        text = page.inner_text("body")
        for n in summary["names"]:
            assert n in text
        page.screenshot(path=str(out / "report.png"), full_page=True)
        browser.close()
