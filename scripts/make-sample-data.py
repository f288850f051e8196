#!/usr/bin/env python3
"""Writes the sample data files of optimiser/examples/data/: a damper dyno curve per axle,
a click map per axle and a logged stage profile. They are SYNTHETIC (made by the formulas below, not measured),
to show the file formats and to run the examples; replace them with your own measurements.

Formats (see docs/own-car.md):
- damper curve: header line, then stroke velocity [m/s], force [N] of the axle's dampers
  together (rebound positive, compression negative), strictly increasing in both columns,
  at least 3 points per branch;
- click map: a range: and a reference: line, a header naming lsc, hsc, lsr, hsr, velocity,
  force, then one row per point of a curve measured at a click setting (docs/own-car.md).
  The sample maps are made from the FMU's parametric backbone (set0's slopes, knees 0.12
  and 0.10 m/s) with the adjusters at d = 1.5 - clicks / 24 (0 clicks closed: d = 1.5; 12,
  the reference: d = 1; 24 open: d = 0.5; lsc, hsc, lsr, hsr act as d1, d2, d3, d4), so the
  force a setting should give is known exactly;
- road profile: header line, then distance [m] from the front wheel centre at t = 0 and
  height [m], distances strictly increasing.

Run: python3 scripts/make-sample-data.py   (standard library only; deterministic)
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "optimiser", "examples", "data")

# Dyno velocities [m/s], as a damper dyno programme sweeps them.
SPEEDS = [0.025, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0]


def digressive(v, c_low, v_blow, c_high):
    """A bleed-then-blow-off shape: slope c_low at rest, c_high beyond the blow-off speed."""
    return c_high * v + (c_low - c_high) * v_blow * math.tanh(v / v_blow)


def curve(axle):
    # Per-axle totals (four dampers): rebound stiffer than compression, as rally dampers are.
    if axle == "front":
        comp, reb = (14000.0, 0.12, 2600.0), (60000.0, 0.09, 9000.0)
    else:
        comp, reb = (11000.0, 0.14, 4400.0), (42000.0, 0.10, 10500.0)
    rows = [(-v, -digressive(v, *comp)) for v in reversed(SPEEDS)]
    rows += [(v, digressive(v, *reb)) for v in SPEEDS]
    return rows


# The FMU's set0 slopes per axle [N.s/m] (modelDescription/variables.toml) and knees [m/s].
SET0 = {
    "front": {"c_ls_comp": 12903.7, "c_hs_comp": 1470.41, "c_ls_reb": 83129.8, "c_hs_reb": 5580.2},
    "rear": {"c_ls_comp": 13066.4, "c_hs_comp": 4089.66, "c_ls_reb": 60016.0, "c_hs_reb": 9975.72},
}
V_KNEE_COMP, V_KNEE_REB = 0.12, 0.10
CLICK_RANGE, CLICK_REF = 24, 12
# Positions the sample dyno sheet measures each adjuster at, one at a time.
CLICK_POSITIONS = [0, 4, 8, 12, 16, 20, 24]
# Settings that move two adjusters of one branch together (lsc, hsc, lsr, hsr).
CLICK_PAIRS = [(0, 0, 12, 12), (24, 24, 12, 12), (12, 12, 0, 0), (12, 12, 24, 24)]


def multiplier(clicks):
    return 1.5 - clicks / CLICK_RANGE


def backbone_force(axle, setting, v):
    """The FMU's parametric backbone F(v) (docs/MODEL.md: v = g(F) solved for F) with the
    adjusters at the setting's multipliers."""
    if v == 0.0:
        return 0.0
    c = SET0[axle]
    d = [multiplier(x) for x in setting]
    if v > 0:
        c_ls, c_hs, vk = c["c_ls_reb"] * d[2], c["c_hs_reb"] * d[3], V_KNEE_REB
    else:
        c_ls, c_hs, vk = c["c_ls_comp"] * d[0], c["c_hs_comp"] * d[1], V_KNEE_COMP

    def g(f):
        x = f / (c_ls * vk)
        return f / c_hs + (1.0 / c_ls - 1.0 / c_hs) * f / math.sqrt(1.0 + x * x)

    lo, hi = (0.0, max(c_ls, c_hs) * v) if v > 0 else (max(c_ls, c_hs) * v, 0.0)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if g(mid) < v:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def click_settings():
    ref = (CLICK_REF,) * 4
    out = [ref]
    for a in range(4):
        for p in CLICK_POSITIONS:
            if p != CLICK_REF:
                s = list(ref)
                s[a] = p
                out.append(tuple(s))
    return out + CLICK_PAIRS


def write_click_map(axle):
    path = os.path.join(OUT, f"{axle}-clicks.csv")
    with open(path, "w") as f:
        f.write("# SYNTHETIC click map written by scripts/make-sample-data.py, not measured: the\n")
        f.write("# FMU's parametric backbone with d = 1.5 - clicks/24 per adjuster (lsc, hsc, lsr, hsr\n")
        f.write("# as d1, d2, d3, d4); clicks from closed; forces of the axle's dampers together\n")
        r = CLICK_RANGE
        f.write(f"range: lsc=0..{r} hsc=0..{r} lsr=0..{r} hsr=0..{r}\n")
        c = CLICK_REF
        f.write(f"reference: lsc={c} hsc={c} lsr={c} hsr={c}\n")
        f.write("lsc,hsc,lsr,hsr,velocity,force\n")
        for s in click_settings():
            for v in [-x for x in reversed(SPEEDS)] + SPEEDS:
                f.write("{},{},{},{},{:.6g},{:.6g}\n".format(*s, v, backbone_force(axle, s, v)))
    print("wrote", os.path.relpath(path))


def stage():
    """200 m of a gravel stage: washboard ripple, two crests and a dip, sampled every 5 cm."""
    rows = []
    for k in range(4001):
        x = 0.05 * k
        z = 0.0
        if x > 2.0:
            z += 0.012 * math.sin(2 * math.pi * (x - 2.0) / 0.9)  # washboard, 0.9 m
            z += 0.02 * math.sin(2 * math.pi * (x - 2.0) / 7.3)  # long undulation
        for centre, height, length in [(30.0, 0.12, 3.0), (85.0, 0.09, 2.2)]:
            u = x - (centre - 0.5 * length)
            if 0.0 <= u <= length:
                z += 0.5 * height * (1 - math.cos(2 * math.pi * u / length))
        u = x - 140.0
        if 0.0 <= u <= 4.0:
            z -= 0.5 * 0.08 * (1 - math.cos(2 * math.pi * u / 4.0))  # a dip
        rows.append((x, z))
    return rows


def write(name, header, rows):
    path = os.path.join(OUT, name)
    with open(path, "w") as f:
        f.write("# SYNTHETIC sample data written by scripts/make-sample-data.py, not measured\n")
        f.write(header + "\n")
        for a, b in rows:
            f.write(f"{a:.6g},{b:.6g}\n")
    print("wrote", os.path.relpath(path))


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    for axle in ["front", "rear"]:
        rows = curve(axle)
        assert all(b[0] > a[0] and b[1] > a[1] for a, b in zip(rows, rows[1:])), axle
        write(f"{axle}-damper.csv", "stroke velocity [m/s],force [N]", rows)
        write_click_map(axle)
    write("stage-road.csv", "distance [m],height [m]", stage())
