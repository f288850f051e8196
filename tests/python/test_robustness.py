"""Robust runs and `orca-opt robustness` recomputed here, independently of the Rust code:
every value of robustness.csv relative to set0 is the raw value over set0's raw value at the
same sample; a robust run's set1 (mean of w1, worst of w2 over a grid of speeds) equals the
mean and the worst recomputed from the robustness sweep over the same speeds; the printed
summary agrees; and the robustness report and the setup pages' off-design curves render in
headless Chromium."""

import csv
import json
import os
import re
import subprocess

import numpy as np
import pytest

from test_report_browser import OPT, ROOT, browser, open_page, fits_1400  # noqa: F401

ROBUST = os.path.join(ROOT, "optimiser", "examples", "robust-hopa.toml")


def rows_of(path):
    with open(path) as f:
        r = list(csv.DictReader(f))
    return r


def grid_problem(tmp_path):
    """robust-hopa with the speeds on a grid of 5 (20, 22.5, ..., 30 m/s)."""
    text = open(ROBUST).read()
    text = text.replace('plan = "latin_hypercube"', 'plan = "grid"')
    text = text.replace('distribution = "uniform"', 'distribution = "grid"\npoints = 5')
    text = text.replace("samples = 8 ", "samples = 5 ")
    p = tmp_path / "grid.toml"
    p.write_text(text)
    return p


def test_a_robust_set1_equals_its_sweep_summed_up_here(tmp_path):
    run = tmp_path / "run"
    subprocess.run([OPT, "optimise", "--algorithm", "nsga2", "--problem", str(grid_problem(tmp_path)), "--evals", "400",
                    "--pop", "40", "--seed", "3", "--out", str(run)], check=True, capture_output=True)
    summary = json.load(open(run / "summary.json"))
    assert [s[0] for s in summary["robust"]["sample_set"]] == [20.0, 22.5, 25.0, 27.5, 30.0]
    out = tmp_path / "rob"
    done = subprocess.run([OPT, "robustness", "--design", f"{run}/summary.json:set1",
                           "--design", f"{run}/summary.json:knee", "--vary", "vehicle.v0=20..30:5",
                           "--out", str(out)], check=True, capture_output=True, text=True)
    rows = rows_of(out / "robustness.csv")
    assert len(rows) == 3 * 5
    by = {}
    for r in rows:
        by.setdefault(r["design"], []).append(r)
    set0 = by["set0"]
    for name, rs in by.items():
        assert [float(r["vehicle.v0"]) for r in rs] == [20.0, 22.5, 25.0, 27.5, 30.0]
        for r, r0 in zip(rs, set0):
            for w, raw in (("w1", "objective.peak_pitch"), ("w2", "objective.peak_az")):
                assert float(r[w]) == pytest.approx(float(r[raw]) / float(r0[raw]), rel=1e-14)
    # The run's own summaries: mean of w1, worst of w2, over the same five speeds.
    w1 = np.array([float(r["w1"]) for r in by["set1"]])
    w2 = np.array([float(r["w2"]) for r in by["set1"]])
    assert summary["set1"]["w"][0] == pytest.approx(w1.mean(), rel=1e-14)
    assert summary["set1"]["w"][1] == pytest.approx(w2.max(), rel=1e-14)
    assert summary["set1"]["raw"][1] == pytest.approx(max(float(r["objective.peak_az"]) for r in by["set1"]), rel=1e-14)
    # The printed summary: mean and worst per design and objective, 4 significant digits.
    for name in ("set1", "knee"):
        for k, w in (("w1", "w1"), ("w2", "w2")):
            v = np.array([float(r[w]) for r in by[name]])
            line = re.search(rf"{name} {k}: mean (\S+), worst (\S+) .*<= 1 at (\d+) of 5", done.stdout)
            assert line, done.stdout
            assert float(line.group(1)) == pytest.approx(v.mean(), rel=6e-4)
            assert float(line.group(2)) == pytest.approx(v.max(), rel=6e-4)
            assert int(line.group(3)) == int((v <= 1.0).sum())


def test_monte_carlo_tolerances_and_the_report(browser, tmp_path):
    run = tmp_path / "run"
    subprocess.run([OPT, "optimise", "--algorithm", "nsga2", "--evals", "200", "--pop", "20", "--seed", "2", "--out", str(run)],
                   check=True, capture_output=True)
    out = tmp_path / "mc"
    subprocess.run([OPT, "robustness", "--design", f"{run}/summary.json:set1", "--samples", "12",
                    "--tolerance", "damper.*=5", "--out", str(out)], check=True, capture_output=True)
    rows = rows_of(out / "robustness.csv")
    assert len(rows) == 2 * 12
    rel = [c for c in rows[0] if c.endswith("(relative)")]
    assert len(rel) == 8
    # One sample in each of the 12 strata of every tolerance (Latin hypercube), within +-5 %.
    for c in rel:
        v = np.array([float(r[c]) for r in rows if r["design"] == "set1"])
        assert np.all(np.abs(v) <= 0.05)
        assert sorted(((v + 0.05) / 0.1 * 12).astype(int)) == list(range(12))
    page, errors, requests = open_page(browser, out / "report.html")
    assert errors == [] and all(u.startswith("file://") for u in requests)
    # A box plot and a histogram per objective; no line plots (no sweep).
    kinds = page.evaluate("[...document.querySelectorAll('.js-plotly-plot')].map(d => d.data[0].type)")
    assert kinds == ["box", "histogram", "box", "histogram"], kinds
    # The boxes fill their axis: the drawn y range is within twice the values' spread of
    # them (issue 42 item 9: the axis was forced to include set0's 1 and squashed the
    # boxes to a line).
    boxes = page.evaluate("[...document.querySelectorAll('.js-plotly-plot')].filter(d => d.data[0].type === 'box')"
                          ".map(d => [d._fullLayout.yaxis.range, d.data.flatMap(t => t.y)])")
    for (lo, hi), ys in boxes:
        spread = max(ys) - min(ys)
        assert spread > 0 and (hi - lo) <= 4 * spread, (lo, hi, min(ys), max(ys))
    assert page.locator("th", has_text="worst at").count() == 1
    fits_1400(page, ["Summary"])
    page.close()
    sweep = tmp_path / "sweep"
    subprocess.run([OPT, "robustness", "--design", f"{run}/summary.json:set1", "--vary",
                    "vehicle.v0=20..30:6", "--out", str(sweep)], check=True, capture_output=True)
    page, errors, _ = open_page(browser, sweep / "report.html")
    assert errors == []
    traces = page.evaluate("[...document.querySelectorAll('.js-plotly-plot')].map(d => d.data.map(t => [t.name, t.x.length]))")
    assert traces == [[["set0", 6], ["set1", 6]]] * 2, traces
    page.close()
    # The setup page's off-design curves: each objective against speed, 9 speeds over +-20 %
    # of 25 m/s, set0 flat at 1.
    page, errors, _ = open_page(browser, run / "setup-set1.html")
    assert errors == []
    curves = page.evaluate("[...document.querySelectorAll('.js-plotly-plot')].filter(d => (d.layout.title.text || '').includes('against speed')).map(d => d.data.map(t => [t.name, t.x[0], t.x[t.x.length - 1], t.y.length]))")
    assert len(curves) == 2, curves
    for c in curves:
        assert c[0][0] == "set1" and c[1][0] == "set0"
        assert c[0][1] == pytest.approx(20.0) and c[0][2] == pytest.approx(30.0) and c[0][3] == 9
    ys = page.evaluate("[...document.querySelectorAll('.js-plotly-plot')].filter(d => (d.layout.title.text || '').includes('against speed')).map(d => d.data[0].y)")
    mid = [y[4] for y in ys]  # 25 m/s: the design point, where the objectives are set1's own
    assert mid == pytest.approx(json.load(open(run / "summary.json"))["set1"]["w"], rel=1e-12)
    page.close()
