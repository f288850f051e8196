"""The optimise report and its setup pages in a real browser (Debian's headless Chromium,
driven by Playwright): the interactive plots render with no script error, the Pareto plot
holds every design of pareto.csv, the table sorts and filters as pareto.csv says it should,
clicking shows a setup, a three-objective front gets a scatter matrix, set0's damper
table matches the model specification's dyno table, and the click example's setup sheet
prints to one A4 page per setup with its clicks. Screenshots go to target/browser-test/."""

import csv
import os
import re
import shutil
import subprocess

import pytest
from playwright.sync_api import sync_playwright
from pypdf import PdfReader

from first_calibration import first_calibration_problem

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPT = os.path.join(ROOT, "target", "release", "orca-opt")
SHOTS = os.path.join(ROOT, "target", "browser-test")
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]

# docs/MODEL.md §14: set0 backbone force per damper [N] (four dampers per axle).
SPEC_DYNO = {
    "front": {0.05: (152, 750), 0.1: (241, 1117), 0.5: (616, 2590), 1.0: (960, 3863),
              2.0: (1593, 6114), 3.0: (2211, 8268)},
    "rear": {0.05: (124, 453), 0.1: (220, 732), 0.5: (756, 2059), 1.0: (1353, 3422),
             2.0: (2532, 6050), 3.0: (3707, 8658)},
}


def optimise(out, *extra):
    subprocess.run([OPT, "optimise", "--algorithm", "nsga2", "--evals", "800", "--pop", "40", "--seed", "2", "--force",
                    "--out", str(out), *extra], check=True, capture_output=True)
    with open(out / "pareto.csv") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


@pytest.fixture(scope="module")
def browser():
    if not os.path.exists(CHROMIUM):
        pytest.fail("chromium is not installed (scripts/test.sh installs Debian's chromium)")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
        yield b
        b.close()


# Set by the last statement of every page's scripts (orca_optimiser::web::Page::write).
SCRIPTS_DONE = "document.documentElement.dataset.scripts === 'done'"


def open_page(browser, path):
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    requests = []
    page.on("request", lambda r: requests.append(r.url))
    page.goto("file://" + str(path))
    # Waits for a condition, never a fixed time: the page's scripts ran to their end (the
    # last statement marks it) and plotly has taken every figure.
    try:
        page.wait_for_function(SCRIPTS_DONE + " && document.querySelectorAll('.js-plotly-plot').length > 0"
                               " && document.querySelectorAll('.js-plotly-plot').length"
                               " >= document.querySelectorAll('div.plot').length",
                               timeout=20000)
    except Exception:
        pytest.fail(f"{path.name}: the scripts did not finish or no plot rendered; script errors: {errors}")
    return page, errors, requests


def fits_1400(page, wraps):
    """At 1,400 px the page never scrolls sideways, nor do the tables inside the wraps named
    by the heading before them."""
    assert page.evaluate("document.documentElement.scrollWidth") <= 1400
    widths = page.evaluate("[...document.querySelectorAll('.tablewrap')].map(w => [(w.previousElementSibling || {}).textContent || '', w.scrollWidth, w.clientWidth])")
    for heading, scroll, client in widths:
        if any(heading.startswith(h) for h in wraps):
            assert scroll <= client, (heading, scroll, client)
    assert any(h.startswith(tuple(wraps)) for h, _, _ in widths), widths


def clear_of_the_toolbar(page, plot_id):
    """The plot's title and plotly's toolbar (top right) do not overlap."""
    boxes = page.evaluate(f"""(() => {{ const d = document.getElementById('{plot_id}');
        const r = e => {{ const b = e.getBoundingClientRect(); return [b.left, b.top, b.right, b.bottom]; }};
        return [r(d.querySelector('.modebar')), r(d.querySelector('.gtitle'))]; }})()""")
    (a, b) = boxes
    overlap = a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]
    assert not overlap, (plot_id, boxes)


def test_optimise_report_is_interactive(browser, tmp_path):
    out = tmp_path / "out"
    header, rows = optimise(out)
    page, errors, requests = open_page(browser, out / "report.html")
    assert errors == []
    assert all(u.startswith("file://") for u in requests), requests
    os.makedirs(SHOTS, exist_ok=True)
    page.screenshot(path=os.path.join(SHOTS, "report.png"), full_page=False)
    # The Pareto plot, the parallel coordinates, and nothing failed to render.
    assert page.locator("#pareto.js-plotly-plot").count() == 1
    assert page.locator("#parallel .parcoords").count() >= 1
    # Every front design is a point of the first trace; set0, set1, set2 and the knee follow.
    points = page.evaluate("document.getElementById('pareto').data.map(t => t.x.length)")
    names = page.evaluate("document.getElementById('pareto').data.map(t => t.name)")
    assert points[0] == len(rows)
    assert names[:2] == ["Pareto front", "set0"] and "knee" in names
    xs = page.evaluate("document.getElementById('pareto').data[0].x")
    w1 = header.index("w1")
    assert [round(x, 12) for x in xs] == [round(float(r[w1]), 12) for r in rows]
    # The table: one row per design; a filter on w1 leaves the rows pareto.csv says.
    assert page.locator("#designs tbody tr").count() == len(rows)
    limit = sorted(float(r[w1]) for r in rows)[len(rows) // 2]
    page.fill("#designs input.filter[data-k='2']", f"<{limit}")
    expected = sum(1 for r in rows if float(r[w1]) < limit)
    assert page.locator("#designs tbody tr").count() == expected
    page.fill("#designs input.filter[data-k='2']", "")
    # Sorting by w2, descending after a second click.
    w2 = header.index("w2")
    page.click("#designs th.sortable[data-k='3']")
    page.click("#designs th.sortable[data-k='3']")
    first = page.locator("#designs tbody tr").first.locator("td").nth(3).inner_text()
    assert float(first) == pytest.approx(max(float(r[w2]) for r in rows), rel=1e-3)
    # Clicking a row shows its setup, with the command that simulates it.
    page.locator("#designs tbody tr").nth(4).click()
    panel = page.inner_text("#selected")
    assert "pareto.csv:" in panel and "damper.front.d1" in panel
    # The named setups are marked in the table.
    assert page.locator("#designs span.badge", has_text="set1").count() == 1
    page.screenshot(path=os.path.join(SHOTS, "report-table.png"), full_page=False)
    # At 1,400 px: the named setups fit, the titles are clear of the toolbar, and the
    # parallel coordinates' axis ends are rounded (the designs table may scroll: it has a
    # column per variable).
    fits_1400(page, ["Named setups"])
    clear_of_the_toolbar(page, "pareto")
    clear_of_the_toolbar(page, "parallel")
    # The colour bar stands well clear of the last axis and its labels (issue 42 item 9: it
    # sat 16 px from them at 1,400 px, and over them with longer names).
    gap = page.evaluate("(() => { const p = document.getElementById('parallel');"
                        " const cb = p.querySelector('.colorbar').getBoundingClientRect();"
                        " const right = Math.max(...[...p.querySelectorAll('text')].filter(t => !t.closest('.colorbar'))"
                        ".map(t => t.getBoundingClientRect().right)); return cb.left - right; })()")
    assert gap >= 40, gap
    ends = page.evaluate("[...document.querySelectorAll('#parallel .axis-extent-top-text, #parallel .axis-extent-bottom-text')].map(t => t.textContent)")
    digits = lambda c: len(c.lstrip('-').split('e')[0].replace('.', '').strip('0'))
    assert ends and all(digits(c) <= 3 for c in ends), ends
    page.close()


def test_setup_pages_show_forces_and_responses(browser, tmp_path):
    out = tmp_path / "out"
    # The first calibration's dampers, set explicitly: set0's table is the spec's dyno
    # table whatever the start values are.
    optimise(out, "--problem", str(first_calibration_problem(tmp_path / "first.toml")))
    for name in ["set0", "set1", "set2", "knee"]:
        page, errors, _ = open_page(browser, out / f"setup-{name}.html")
        assert errors == [], name
        # Two damper curves, five time responses (pitch, a_z, strokes, velocities, F_z) and,
        # since the damper shop asked for them, two stroke-velocity histograms; every setup
        # but set0 also has its two objectives against vehicle speed (robust setups).
        assert page.locator(".js-plotly-plot").count() == 9 + (0 if name == "set0" else 2), name
        # The histograms: each bar set is a share of time in percent, summing to 100.
        bars = page.evaluate("[...document.querySelectorAll('.js-plotly-plot')].flatMap(d => d.data.filter(t => t.type === 'bar').map(t => [t.name, t.y.reduce((a, b) => a + b, 0)]))")
        assert len(bars) == (2 if name == "set0" else 4), (name, bars)
        assert all(abs(total - 100.0) < 1e-6 for _, total in bars), bars
        # The limits table names each axle's limits against set0.
        limits = page.locator("table:has(th:text-is('limit'))")
        assert limits.count() == 1, name
        assert limits.locator("tbody tr").count() == 10, name
        assert "front: largest compression [m]" in limits.inner_text()
        # At 1,400 px the force tables and the others fit the page without scrolling.
        fits_1400(page, ["front axle", "rear axle", "Objectives against set0", "Adjusters"])
        if name == "set1":
            os.makedirs(SHOTS, exist_ok=True)
            page.screenshot(path=os.path.join(SHOTS, "setup-set1.png"), full_page=True)
        if name == "set0":
            tables = page.locator("h3:has-text('axle') + .tablewrap table")
            assert tables.count() == 2
            for axle, table in zip(["front", "rear"], [tables.nth(0), tables.nth(1)]):
                matched = set()
                for tr in table.locator("tbody tr").all():
                    cells = [c.inner_text() for c in tr.locator("td").all()]
                    v = float(cells[0])
                    if v in SPEC_DYNO[axle]:
                        comp, reb = SPEC_DYNO[axle][v]
                        assert abs(-float(cells[1]) / 4 - comp) <= 1.5, (axle, v, cells)
                        assert abs(float(cells[3]) / 4 - reb) <= 1.5, (axle, v, cells)
                        matched.add(v)
                # Every velocity of the spec's dyno table is on the page.
                assert matched == set(SPEC_DYNO[axle]), (axle, sorted(matched))
        page.close()


def test_three_objectives_get_a_scatter_matrix(browser, tmp_path):
    out = tmp_path / "out3"
    problem = os.path.join(ROOT, "optimiser", "examples", "three-criteria.toml")
    header, rows = optimise(out, "--problem", problem)
    page, errors, _ = open_page(browser, out / "report.html")
    assert errors == []
    types = page.evaluate("document.getElementById('pareto').data.map(t => t.type)")
    assert types[0] == "splom"
    dims = page.evaluate("document.getElementById('pareto').data[0].dimensions.length")
    assert dims == 3
    assert page.locator("#pareto .splom, #pareto .gl-container, #pareto canvas").count() >= 1
    assert page.locator("#designs tbody tr").count() == len(rows)
    page.close()


def static_page(browser, path, scripts=True):
    """Opens a page that may have no plots; returns the page and its script errors."""
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.goto("file://" + str(path))
    page.wait_for_load_state("load")
    try:
        if scripts:
            page.wait_for_function(SCRIPTS_DONE, timeout=20000)
    except Exception:
        pytest.fail(f"{path.name}: the scripts did not finish; script errors: {errors}")
    return page, errors


def test_simulate_study_and_sensitivity_reports_render(browser, tmp_path):
    sim = tmp_path / "sim"
    subprocess.run([OPT, "simulate", "--scenario", "wavy", "--out", str(sim)], check=True,
                   capture_output=True)
    page, errors, requests = open_page(browser, sim / "report.html")
    assert errors == [] and all(u.startswith("file://") for u in requests)
    # Pitch, seat a_z, strokes, stroke velocities, F_z.
    assert page.locator(".js-plotly-plot").count() == 5
    page.close()
    study = tmp_path / "study"
    subprocess.run([OPT, "study", "paper", "--algorithm", "nsga2", "--evals", "40", "--pop", "20", "--out", str(study)],
                   check=True, capture_output=True)
    page, errors, _ = open_page(browser, study / "report.html")
    assert errors == []
    assert page.locator(".js-plotly-plot").count() == 2  # the hopa and wavy fronts
    assert page.locator("th", has_text="verdict").count() == 1
    # Each front's axes name its scenario's objectives; fronts are points, not lines, and
    # set0 is a visible marker.
    plots = page.locator(".js-plotly-plot")
    for k, (x, y) in enumerate([("objective.peak_pitch", "objective.peak_az"),
                                ("objective.std_az", "objective.max_std_Fz")]):
        pid = plots.nth(k).get_attribute("id")
        layout = page.evaluate(f"(() => {{ const d = document.getElementById('{pid}'); return [d.layout.xaxis.title.text, d.layout.yaxis.title.text]; }})()")
        assert layout == [f"w1 = {x} / set0", f"w2 = {y} / set0"], layout
        traces = page.evaluate(f"document.getElementById('{pid}').data.map(t => [t.name, t.mode, (t.marker || {{}}).size || 0, t.x.length])")
        assert all(mode == "markers" for _, mode, _, _ in traces), traces
        set0 = [t for t in traces if t[0] == "set0"]
        assert set0 and set0[0][2] >= 10 and set0[0][3] == 1, traces
    page.close()
    sens = tmp_path / "sens"
    subprocess.run([OPT, "sensitivity", "--samples", "3", "--out", str(sens)], check=True,
                   capture_output=True)
    page, errors = static_page(browser, sens / "report.html")
    assert errors == [] and page.locator("svg").count() >= 2
    # Numbers with four significant digits (zero for what rounds to it), not seventeen; the
    # figures fit the page.
    cells = page.evaluate("[...document.querySelectorAll('td')].map(td => td.innerText)")
    numbers = [c for c in cells if c.replace('.', '', 1).replace('-', '', 1).replace('e', '', 1).isdigit()]
    digits = lambda c: len(c.lstrip('-').split('e')[0].replace('.', '').lstrip('0'))
    assert numbers and all(digits(c) <= 4 for c in numbers), [c for c in numbers if digits(c) > 4][:5]
    assert page.evaluate("document.documentElement.scrollWidth") <= 1400
    page.close()


def test_the_fmu_documentation_renders(browser):
    page, errors = static_page(browser, os.path.join(ROOT, "fmu", "documentation", "index.html"),
                               scripts=False)
    assert errors == []
    assert page.locator("h2", has_text="Bring your own car").count() == 1
    # The variable table lists every variable of the model description.
    rows = page.locator("table tr").count()
    assert rows > 150, rows
    page.close()


def test_setup_sheet_prints_one_a4_page_per_setup_with_its_clicks(browser, tmp_path):
    out = tmp_path / "clicks"
    subprocess.run([OPT, "optimise", "--algorithm", "nsga2", "--problem", os.path.join(ROOT, "optimiser", "examples", "clicks.toml"),
                    "--evals", "400", "--pop", "40", "--seed", "2", "--force", "--out", str(out)],
                   check=True, capture_output=True)
    with open(out / "setups.csv") as f:
        rows = list(csv.reader(f))
    header, setups = rows[0], rows[1:]
    adjusters = [k for k, h in enumerate(header) if re.fullmatch(r"damper\.(front|rear)\.(lsc|hsc|lsr|hsr)", h)]
    assert len(adjusters) == 8 and len(setups) >= 3
    page = browser.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto("file://" + str(out / "setup-sheet.html"))
    page.wait_for_function(SCRIPTS_DONE, timeout=20000)
    assert errors == []
    # On screen: one sheet per setup, its clicks as setups.csv has them.
    sheets = page.evaluate("[...document.querySelectorAll('section.sheet')].map(s => [s.dataset.setup,"
                           " [...s.querySelectorAll('td.clicks')].map(td => [td.dataset.adjuster, td.textContent])])")
    assert [s[0] for s in sheets] == [r[0] for r in setups]
    for (name, cells), row in zip(sheets, setups):
        assert [f"damper.{a}" for a, _ in cells] == [header[k] for k in adjusters], name
        assert [c for _, c in cells] == [row[k] for k in adjusters], name
    page.screenshot(path=os.path.join(SHOTS, "setup-sheet.png"), full_page=True)
    # Printed: one A4 page per setup, each naming its setup and its eight click values.
    pdf = out / "setup-sheet.pdf"
    page.pdf(path=str(pdf), prefer_css_page_size=True)
    page.close()
    reader = PdfReader(str(pdf))
    assert len(reader.pages) == len(setups)
    for printed, row in zip(reader.pages, setups):
        width, height = float(printed.mediabox.width), float(printed.mediabox.height)
        assert abs(width - 595.3) < 2 and abs(height - 841.9) < 2, (width, height)
        text = " ".join(printed.extract_text().split())
        assert f"Setup {row[0]}" in text
        assert re.findall(r"(?:compression|rebound)\) (\d+) ", text) == [row[k] for k in adjusters], (row[0], text)


def test_clicks_show_as_whole_numbers_and_adjusters_say_what_they_are(browser, tmp_path):
    """Issue 42 items 5 and 6: a clicks run's report panel and setup page's Adjusters table
    show clicks as whole numbers ("2", not "2.000"; range "0 .. 24"), and every adjuster
    with what it means (the FMU's description)."""
    out = tmp_path / "clicks-pages"
    subprocess.run([OPT, "optimise", "--algorithm", "nsga2", "--problem", os.path.join(ROOT, "optimiser", "examples", "clicks.toml"),
                    "--evals", "200", "--pop", "20", "--seed", "3", "--force", "--out", str(out)],
                   check=True, capture_output=True)
    with open(out / "setups.csv") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    set1 = next(r for r in rows[1:] if r[0] == "set1")
    clicks = {h: set1[k] for k, h in enumerate(header) if re.fullmatch(r"damper\.(front|rear)\.(lsc|hsc|lsr|hsr)", h)}
    assert len(clicks) == 8 and all(re.fullmatch(r"\d+", v) for v in clicks.values()), clicks
    page, errors, _ = open_page(browser, out / "setup-set1.html")
    assert errors == []
    table = page.locator("h2:text-is('Adjusters') + .tablewrap table")
    assert table.count() == 1
    seen = {}
    for tr in table.locator("tbody tr").all():
        cells = [c.inner_text() for c in tr.locator("td").all()]
        seen[cells[0]] = cells
    for name, value in clicks.items():
        cells = seen[name]
        # variable, meaning, set1, set0, range, bound
        assert cells[1], cells
        assert cells[2] == value, cells
        assert re.fullmatch(r"\d+", cells[3]), cells
        assert re.fullmatch(r"\d+ \.\. \d+", cells[4]), cells
    page.close()
    page, errors, _ = open_page(browser, out / "report.html")
    assert errors == []
    page.evaluate("window.orcaReport.select(-1, 'set1')")
    panel = page.inner_text("#selected")
    for name, value in clicks.items():
        line = next(l for l in panel.splitlines() if l.startswith(name))
        assert line.split("\t")[1] == value, line
        assert "(" in line.split("\t")[0], line
    page.close()
